#pragma once
// The usable range of a home-made flex sensor: what it reads with the hand open
// and in a fist, in 12-bit counts. A DIY divider rarely spans the whole ADC, and
// half of them read lower when bent; mapping open -> 0 and fist -> 4095 gives the
// estimator the same direction and a comparable span as a 5DT glove.
#include <array>
#include <cstdint>
#include <string>

#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::inputs {

struct FlexRange {
  std::array<std::uint16_t, kFingers> open{};
  std::array<std::uint16_t, kFingers> fist{};
};

// "" when usable, else which finger is wrong (open == fist cannot be mapped).
std::string validate(const FlexRange& range);

// Maps each count linearly so open -> 0 and fist -> 4095, clamped.
void apply_range(const FlexRange& range, std::array<std::uint16_t, kFingers>& counts);

// Averages frames for one pose (open hand, then fist) during range capture.
class PoseAverager {
 public:
  void add(const RawFrame& f);
  std::size_t count() const { return n_; }
  std::array<std::uint16_t, kFingers> mean() const;
  void clear() { *this = PoseAverager{}; }

 private:
  std::array<std::uint64_t, kFingers> sum_{};
  std::size_t n_ = 0;
};

}  // namespace glovebridge::hal::inputs
