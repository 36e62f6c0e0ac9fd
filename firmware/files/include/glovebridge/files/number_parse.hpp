#pragma once
// The one reading of a decimal number in the text files the project reads
// (model files, board files, joint CSV recordings), so that a number one of
// them takes, every one takes.
#include <optional>
#include <string_view>

namespace glovebridge::files {

// The whole of `text` as std::from_chars reads a double (C locale, no leading
// space or '+', no hex), and finite; nullopt otherwise (also for a value beyond
// the double range). The caller says where and why it refuses.
std::optional<double> parse_finite(std::string_view text);

}  // namespace glovebridge::files
