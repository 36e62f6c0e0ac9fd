#pragma once
// The OpenGloves sink's port, I/O only: the tty the driver reads, opened raw
// at the line's speed, or a PTY of the bridge's own (its slave raw, a link to
// it) for a reader on the same machine, and what a tty's driver still holds.
// The sink (opengloves_sink.hpp) is the policy on top: which line goes when.
#include <cstddef>
#include <string>

namespace glovebridge::hal::outputs {

// Opens `device` non-blocking, raw 8N1 at `baud` when it is a terminal (a
// rate that is not standard: 115200). The descriptor, or -errno.
int open_opengloves_tty(const std::string& device, int baud);

struct OpenGlovesPty {
  int fd = -1;        // the master, non-blocking
  std::string slave;  // the path a reader opens
};
// A new PTY whose slave is raw at `baud`, linked from `link` when it is not
// empty. Throws std::runtime_error with the reason.
OpenGlovesPty create_opengloves_pty(int baud, const std::string& link);

// Empties what the master wrote and no reader took: it sits in the slave's
// input queue, and only a flush on the slave side empties it. False when the
// slave could not be opened (nothing was discarded).
bool discard_pty_input(const std::string& slave);

// Bytes a tty's driver still holds to send (0 when it cannot say).
std::size_t tty_bytes_queued(int fd);

}  // namespace glovebridge::hal::outputs
