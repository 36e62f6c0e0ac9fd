#pragma once
// The descriptor behind every fd port (CAN_RAW socket or socketpair, candump
// log, /dev/hidgN, datagram socket, file): one write(2) per record, a short
// write an error (it would split a frame or a report), and the descriptor
// closed when the error says the device or its reader went away, so that the
// port opens it again on its next try. One list of those errors for all.
#include <cstddef>

namespace glovebridge::hal::outputs {

// The errno values after which a descriptor is dead for good: the node went
// (ENODEV, ENXIO: a gadget unbound, a FIFO without reader), the descriptor is
// not one (EBADF), the reader of a socket went away (ECONNREFUSED, ENOTCONN).
bool device_gone(int err);

class FdWriter {
 public:
  explicit FdWriter(int fd = -1) : fd_(fd) {}
  ~FdWriter() { close(); }
  FdWriter(const FdWriter&) = delete;
  FdWriter& operator=(const FdWriter&) = delete;

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void adopt(int fd) {
    close();
    fd_ = fd;
  }
  void close();
  // 0 when all `n` bytes went in one write; EIO for a short write; otherwise
  // write's errno, the descriptor closed first when device_gone(errno).
  int write_whole(const void* data, std::size_t n);

 private:
  int fd_;
};

}  // namespace glovebridge::hal::outputs
