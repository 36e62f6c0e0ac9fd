#include "glovebridge/files/number_parse.hpp"

#include <charconv>
#include <cmath>

namespace glovebridge::files {

std::optional<double> parse_finite(std::string_view text) {
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

}  // namespace glovebridge::files
