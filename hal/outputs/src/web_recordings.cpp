#include "glovebridge/hal/outputs/web_recordings.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <vector>

#include "glovebridge/hal/outputs/web_codec.hpp"

namespace glovebridge::hal::outputs {
namespace {

struct Entry {
  std::string name;
  std::uint64_t size;
  std::int64_t mtime;
};

// The folder's descriptor, closed when done.
struct DirFd {
  int fd;
  explicit DirFd(const std::string& d)
      : fd(::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {}
  ~DirFd() {
    if (fd >= 0) ::close(fd);
  }
  DirFd(const DirFd&) = delete;
  DirFd& operator=(const DirFd&) = delete;
};

}  // namespace

std::string RecordingsDir::name_problem(const std::string& name) {
  if (name.empty() || name.size() > 128) return "a recording's name is 1 to 128 characters";
  if (name[0] == '.') return "a recording's name does not start with '.'";
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return "a recording's name is letters, digits, '.', '_' and '-' only (no folders)";
  return "";
}

std::string RecordingsDir::list_json() const {
  std::string s = "{\"dir\":";
  append_json_string(s, dir_);
  if (dir_.empty())
    return s + ",\"files\":[],\"error\":\"no recordings folder (sink web recordings=DIR)\"}";
  const DirFd d(dir_);
  DIR* list = d.fd >= 0 ? ::fdopendir(::dup(d.fd)) : nullptr;
  if (!list) {
    s += ",\"files\":[],\"error\":";
    append_json_string(s, "cannot read " + dir_ + ": " + std::strerror(errno));
    return s + "}";
  }
  std::vector<Entry> files;
  while (const dirent* e = ::readdir(list)) {
    const std::string name = e->d_name;
    struct stat st {};
    if (!name_problem(name).empty() || ::fstatat(d.fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 ||
        !S_ISREG(st.st_mode))
      continue;
    files.push_back(
        {name, static_cast<std::uint64_t>(st.st_size), static_cast<std::int64_t>(st.st_mtime)});
  }
  ::closedir(list);
  std::sort(files.begin(), files.end(),
            [](const Entry& a, const Entry& b) { return a.name < b.name; });
  s += ",\"files\":[";
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (i) s += ',';
    s += "{\"name\":";
    append_json_string(s, files[i].name);
    s += ",\"size\":" + std::to_string(files[i].size) +
         ",\"mtime\":" + std::to_string(files[i].mtime) + "}";
  }
  return s + "]}";
}

int RecordingsDir::open(const std::string& name, std::uint64_t& size, unsigned& status,
                        std::string& why) const {
  why = name_problem(name);
  if (!why.empty()) {
    status = 400;
    return -1;
  }
  status = 404;
  if (dir_.empty()) {
    why = "no recordings folder";
    return -1;
  }
  const DirFd d(dir_);
  const int fd =
      d.fd >= 0 ? ::openat(d.fd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK) : -1;
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd >= 0) ::close(fd);
    why = "no recording " + name;
    return -1;
  }
  size = static_cast<std::uint64_t>(st.st_size);
  return fd;
}

}  // namespace glovebridge::hal::outputs
