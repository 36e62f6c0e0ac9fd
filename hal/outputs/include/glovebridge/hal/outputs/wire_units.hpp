#pragma once
// Conversions shared by every wire format: floating-point pose values to the
// saturated integers the reports and frames carry, and little-endian packing.
// Saturation is explicit: each converter reports whether it had to clamp, so
// the encoded status byte can say so (kStatusClamped).
#include <cmath>
#include <cstdint>
#include <span>

namespace glovebridge::hal::outputs::wire {

inline constexpr int kCentidegMax = 18000;   // +-180.00 degrees
inline constexpr int kRatioScale = 10000;    // HID: ratio 1.0 = 10000
inline constexpr int kRatioByteScale = 200;  // CAN: ratio 1.0 = 200 (0.5 % steps)

// std::lround (half away from zero) for a float inside int's range, without
// libm's call (two to a pose's every angle and ratio, on HID and CAN: 1,200
// instructions a frame, docs/PERFORMANCE.md). The truncation t is exact, and so
// is v - t: for |v| < 2^23 both have v's exponent or less, and a larger float is
// an integer (v - t = 0).
inline int round_half_away(float v) {
  const int t = static_cast<int>(v);
  const float frac = v - static_cast<float>(t);
  return t + (frac >= 0.5f ? 1 : 0) - (frac <= -0.5f ? 1 : 0);
}

// Rounds `v` to the nearest integer within [lo, hi]; NaN becomes 0. Sets
// `clamped` when the value had to be changed by more than rounding.
inline int saturate_round(float v, int lo, int hi, bool& clamped) {
  if (std::isnan(v)) {
    clamped = true;
    return 0;
  }
  if (v < static_cast<float>(lo)) {
    clamped = true;
    return lo;
  }
  if (v > static_cast<float>(hi)) {
    clamped = true;
    return hi;
  }
  return round_half_away(v);
}

inline std::int16_t to_centideg(float deg, bool& clamped) {
  return static_cast<std::int16_t>(
      saturate_round(deg * 100.0f, -kCentidegMax, kCentidegMax, clamped));
}
inline float from_centideg(std::int16_t cd) { return static_cast<float>(cd) / 100.0f; }

inline void put_le16(std::span<std::uint8_t> out, std::size_t at, std::uint16_t v) {
  out[at] = static_cast<std::uint8_t>(v & 0xffu);
  out[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline std::uint16_t get_le16(std::span<const std::uint8_t> in, std::size_t at) {
  return static_cast<std::uint16_t>(in[at] | (in[at + 1] << 8));
}
inline void put_le32(std::span<std::uint8_t> out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint32_t get_le32(std::span<const std::uint8_t> in, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[at + i]) << (8 * i);
  return v;
}

}  // namespace glovebridge::hal::outputs::wire
