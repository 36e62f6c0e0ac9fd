#include "glovebridge/hal/outputs/fd_writer.hpp"

#include <unistd.h>

#include <cerrno>

namespace glovebridge::hal::outputs {

bool device_gone(int err) {
  return err == ENODEV || err == ENXIO || err == EBADF || err == ECONNREFUSED || err == ENOTCONN;
}

void FdWriter::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

int FdWriter::write_whole(const void* data, std::size_t n) {
  const ssize_t w = ::write(fd_, data, n);
  if (w == static_cast<ssize_t>(n)) return 0;
  if (w >= 0) return EIO;
  const int err = errno;
  if (device_gone(err)) close();
  return err;
}

}  // namespace glovebridge::hal::outputs
