// FdWriter replaced the write-and-close code of the CAN fd port (which closed
// on ENODEV, ENXIO, EBADF) and the report port (which also closed on
// ECONNREFUSED and ENOTCONN, a reader gone). The CAN twin was wrong: a
// socketpair's reader gone left it writing into a dead socket for ever. Real
// sockets here; the errors the kernel cannot make on this machine are the
// FaultScript tests' (port_faults.hpp).
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

#include "glovebridge/hal/outputs/can_port.hpp"
#include "glovebridge/hal/outputs/fd_writer.hpp"
#include "glovebridge/hal/outputs/report_port.hpp"

namespace glovebridge::hal::outputs {
namespace {

TEST(FdWriter, DeviceGoneIsTheReportPortsSetAndHoldsTheCanPorts) {
  for (int e : {ENODEV, ENXIO, EBADF, ECONNREFUSED, ENOTCONN}) EXPECT_TRUE(device_gone(e)) << e;
  for (int e : {0, EAGAIN, EINTR, EIO, ENOSPC, ESHUTDOWN, ENETDOWN, ENOBUFS, EMSGSIZE})
    EXPECT_FALSE(device_gone(e)) << e;  // busy, or a fault the sink reports and retries
}

TEST(FdWriter, WritesWholeRecordsAndClosesWhenTheReaderIsGone) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0, sv), 0);
  FdWriter w(sv[0]);
  const std::uint8_t rec[3] = {1, 2, 3};
  ASSERT_EQ(w.write_whole(rec, sizeof rec), 0);
  std::uint8_t got[8];
  EXPECT_EQ(::read(sv[1], got, sizeof got), 3);
  ::close(sv[1]);
  const int err = w.write_whole(rec, sizeof rec);
  EXPECT_TRUE(device_gone(err)) << err;
  EXPECT_FALSE(w.is_open());
}

TEST(FdWriter, TheCanAndReportPortsLetAGoneReaderGo) {
  for (const bool can : {true, false}) {
    SCOPED_TRACE(can ? "can" : "report");
    int sv[2];
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0, sv), 0);
    auto can_port = can ? make_fd_can_port(sv[0], "pair") : nullptr;
    auto report_port = can ? nullptr : make_fd_report_port(sv[0], "pair");
    const std::uint8_t report[4] = {2, 0, 0, 0};
    const auto send = [&] {
      return can ? can_port->send(CanFrame{}) : report_port->write_report(report);
    };
    ASSERT_EQ(send(), 0);
    ::close(sv[1]);
    EXPECT_TRUE(device_gone(send()));
    // Closed: the next try says so (CAN: ENODEV; a report port reopens, and an
    // adopted descriptor cannot be reopened: EBADF), not the dead socket's error.
    EXPECT_EQ(send(), can ? ENODEV : EBADF);
  }
}

}  // namespace
}  // namespace glovebridge::hal::outputs
