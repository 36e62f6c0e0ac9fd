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
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (root && (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)) ::_exit(kOtherError);
    int result = kNoError;
    try {
      write_file_atomically(file.string(), "new\n");
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      result = what.find("folder " + dir.string() + " could not be synced") != std::string::npos &&
                       what.find("Permission denied") != std::string::npos
                   ? kThrewNamingTheFolder
                   : kOtherError;
    }
    ::_exit(result);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_EQ(::chmod(dir.c_str(), 0700), 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kThrewNamingTheFolder);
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
