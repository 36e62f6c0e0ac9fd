// The gadget's refusal when configfs is not there: our one line, and nothing
// of libusbgx's own on stderr (issue 25: usbg_init printed "usbg_init() No
// such file or directory: couldn't init gadget state" first). The real library
// is called; this machine has no configfs, and an empty folder stands for one
// without the usb_gadget tree (no libcomposite).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "glovebridge/hal/outputs/usb_gadget.hpp"

namespace glovebridge::hal::outputs {
namespace {

// What gadget_up(c) wrote to stderr (fd 2), and its GadgetError's message.
std::pair<std::string, std::string> stderr_and_error(const GadgetConfig& c) {
  std::fflush(stderr);
  char path[] = "/tmp/gb-stderr-XXXXXX";
  const int tmp = ::mkstemp(path);
  const int saved = ::dup(STDERR_FILENO);
  ::dup2(tmp, STDERR_FILENO);
  std::string error;
  try {
    gadget_up(c);
  } catch (const GadgetError& e) {
    error = e.what();
  }
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  std::string said;
  ::lseek(tmp, 0, SEEK_SET);
  char buf[512];
  for (ssize_t n; (n = ::read(tmp, buf, sizeof buf)) > 0;)
    said.append(buf, static_cast<std::size_t>(n));
  ::close(tmp);
  ::unlink(path);
  return {said, error};
}

TEST(UsbGadget, NoConfigfsIsOneClearLineAndNoLibraryNoise) {
  char dir[] = "/tmp/gb-configfs-XXXXXX";
  ASSERT_NE(::mkdtemp(dir), nullptr);
  for (const std::string& root : {std::string("/nonexistent"), std::string(dir)}) {
    GadgetConfig c;
    c.configfs = root;
    const auto [said, error] = stderr_and_error(c);
    EXPECT_EQ(said, "") << root;
    EXPECT_EQ(error, "usb gadget: cannot open configfs at " + root +
                         " (is it mounted and is the libcomposite module loaded?): No such file "
                         "or directory");
  }
  std::filesystem::remove(dir);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
