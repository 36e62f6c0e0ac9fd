#pragma once
// Replaces a file so that a crash or power cut leaves the old contents or the
// new, never a mix: write a temporary file in the same folder, fsync it, rename
// it over the target, fsync the folder. Throws std::runtime_error naming the path.
#include <string>

namespace glovebridge::hal::inputs {

void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace glovebridge::hal::inputs
