// files::write_file_atomically's last step, the folder's fsync (issue 26's
// power-loss runs): a rename is durable only once the folder is synced, so a
// folder that cannot be synced is an error, not a silent success.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "glovebridge/files/atomic_file.hpp"

namespace glovebridge::files {
namespace {

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What write_file_atomically says, as the child below reports it.
enum ChildResult { kThrewNamingTheFolder = 10, kNoError = 11, kOtherError = 12 };

}  // namespace

TEST(AtomicFile, AFolderThatCannotBeSyncedIsAnError) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gb_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "m.gbm";
  write_file_atomically(file.string(), "old\n");
  EXPECT_EQ(contents(file), "old\n");
  // Write and search but no read permission: mkstemp, write, fsync and rename
  // all work, and only opening the folder to sync it fails (EACCES). Root is
  // never refused, so as root the writer runs as nobody, owning the folder.
  const bool root = ::geteuid() == 0;
  constexpr uid_t kNobody = 65534;
  if (root) {
    ASSERT_EQ(::chown(dir.c_str(), kNobody, kNobody), 0);
    ASSERT_EQ(::chown(file.c_str(), kNobody, kNobody), 0);
  }
  ASSERT_EQ(::chmod(dir.c_str(), 0300), 0);
  int said[2];
  ASSERT_EQ(::pipe(said), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(said[0]);
    // What the writer said goes back through the pipe, for a failure's message.
    auto report = [&](int result, const std::string& what) {
      if (::write(said[1], what.data(), what.size()) < 0) result = kOtherError;
      ::_exit(result);
    };
    if (root && (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)) report(kOtherError, "setuid");
    try {
      write_file_atomically(file.string(), "new\n");
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      report(what.find("folder " + dir.string() + " could not be synced") != std::string::npos &&
                     what.find("Permission denied") != std::string::npos
                 ? kThrewNamingTheFolder
                 : kOtherError,
             what);
    }
    report(kNoError, "no error");
  }
  ::close(said[1]);
  std::string what;
  char buf[512];
  for (ssize_t n; (n = ::read(said[0], buf, sizeof buf)) > 0;) what.append(buf, std::size_t(n));
  ::close(said[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_EQ(::chmod(dir.c_str(), 0700), 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kThrewNamingTheFolder) << what;
  // The new contents are in place (the rename happened); only their
  // durability is in doubt, which the error says.
  EXPECT_EQ(contents(file), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  // A folder that can be synced: no error.
  write_file_atomically(file.string(), "again\n");
  EXPECT_EQ(contents(file), "again\n");
  fs::remove_all(dir);
}

}  // namespace glovebridge::files
