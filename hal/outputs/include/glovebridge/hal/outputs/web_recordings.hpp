#pragma once
// The recordings the board's page lists and serves for download, read-only
// (issue 27, must-hold 3): the regular files directly in one folder
// (`sink web recordings=DIR`; under systemd $STATE_DIRECTORY/recordings), by
// name. A name is refused unless it is 1..128 of [A-Za-z0-9._-] not starting
// with '.' (so no '/', no "..", nothing hidden), and it is opened relative to
// the folder with O_NOFOLLOW: a symlink or a subfolder is not served.
#include <cstdint>
#include <string>

namespace glovebridge::hal::outputs {

class RecordingsDir {
 public:
  explicit RecordingsDir(std::string dir = {}) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  // {"dir":"...","files":[{"name":"a.csv","size":123,"mtime":1700000000},...]}
  // sorted by name; "error" says why there are none (no folder set, cannot read it).
  std::string list_json() const;

  // An open descriptor of the file and its size, or -1 with `status` (400 a
  // bad name, 404 none such) and `why`.
  int open(const std::string& name, std::uint64_t& size, unsigned& status, std::string& why) const;

  // Empty when `name` may be served, else why not.
  static std::string name_problem(const std::string& name);

 private:
  std::string dir_;
};

}  // namespace glovebridge::hal::outputs
