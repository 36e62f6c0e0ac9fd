#pragma once
// Replaces a file so that a crash or power cut leaves the old contents or the
// new, never a mix: write a temporary file in the same folder, fsync it, rename
// it over the target, fsync the folder. The temporary name is unique (mkstemp),
// so two writers never share one; it is removed on any failure. Throws
// std::runtime_error naming the path (also when only the folder's fsync fails:
// the new contents are then in place but a power cut may undo the rename).
// Used for model files, calibrations and recordings alike.
// A successful write also removes the temporaries of this target that writers
// killed mid-write left behind (older than ten minutes).
#include <string>

namespace glovebridge::files {

void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace glovebridge::files
