#include "glovebridge/files/atomic_file.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace glovebridge::files {
namespace {

[[noreturn]] void sys_fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

// A writer killed between mkstemp and rename (kill -9, power cut) leaves its
// temporary behind: ".NAME." and mkstemp's six characters. Every later write
// removes those of the same target older than ten minutes, so they never pile
// up beside a model that is rewritten on every calibration. The age keeps a
// concurrent writer's file, which lives for milliseconds, out of reach (unless
// the wall clock jumps ten minutes during that write, as a board without a
// clock can at its first NTP sync: that writer's rename then fails and says so).
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& name) {
  namespace fs = std::filesystem;
  const std::string prefix = "." + name + ".";
  const auto now = fs::file_time_type::clock::now();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.size() != prefix.size() + 6 || f.compare(0, prefix.size(), prefix) != 0) continue;
    // mkstemp's six are letters and digits: ".m.gbm.backup" is someone's file.
    if (!std::all_of(f.end() - 6, f.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)); }))
      continue;
    std::error_code ec2;
    // A symbolic link is never one of ours (mkstemp makes a regular file).
    if (!fs::is_regular_file(it->symlink_status(ec2)) || ec2) continue;
    const auto written = fs::last_write_time(it->path(), ec2);
    if (!ec2 && now - written > std::chrono::minutes(10)) fs::remove(it->path(), ec2);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Built by appending: GCC 12's -Wrestrict misfires on "." + string + "..." at -O3.
  std::string tmpl = dir.string();
  tmpl += "/.";
  tmpl += target.filename().string();
  tmpl += ".XXXXXX";
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) sys_fail(tmpl);
  auto abandon = [&](const std::string& what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    errno = saved;
    sys_fail(what);
  };
  std::size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon(tmpl);
    }
    done += static_cast<std::size_t>(n);
  }
  // mkstemp makes the file 0600; a calibration is not a secret.
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) abandon(tmpl);
  if (::close(fd) != 0) {
    ::unlink(tmpl.c_str());
    sys_fail(tmpl);
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmpl.c_str());
    errno = saved;
    sys_fail("rename to " + path);
  }
  remove_stale_temporaries(dir, target.filename().string());
  // The rename is durable only once the folder entry is on disk: until then a
  // power cut can bring the old file back, so a folder that cannot be synced
  // is an error the caller hears (the new contents are in place, not yet safe).
  const std::string unsynced = path + " is written but may not survive a power cut: its folder " +
                               dir.string() + " could not be synced";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) sys_fail(unsynced);
  if (::fsync(dfd) != 0) {
    const int saved = errno;
    ::close(dfd);
    errno = saved;
    sys_fail(unsynced);
  }
  ::close(dfd);
}

}  // namespace glovebridge::files
