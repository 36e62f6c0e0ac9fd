#pragma once
// Opens a serial device raw (termios): given baud, 8N1, no flow control,
// non-blocking, so reads return what is there and a silent glove never blocks.
#include <string>

namespace glovebridge::hal::inputs {

// True if `baud` is one we can set (1200..230400, the standard rates).
bool baud_supported(int baud);

// Returns the fd, or -1 with `why` set ("/dev/ttyUSB0: No such file or directory").
int open_serial(const std::string& path, int baud, std::string& why);

}  // namespace glovebridge::hal::inputs
