#include "glovebridge/core/joint_map.hpp"

#include <type_traits>

#include "glovebridge/core/anatomical_clamp.hpp"
#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

// One motion's map at one joint, in Q16 degrees: bias Q16 << 16 and w Q16 *
// S Q16 are Q32; |w| <= 64 and |S| <= 512 keep each product below 2^47,
// |w2| <= 1024 keeps w2 * sq below 2^47, and the sum of eleven stays below
// 2^51. The sums run in the same order in both builds below, so they agree
// bit for bit (firmware/mcu's check).
bool map_joints(const Model& m, const Ratios& r, const Sensors& s, Angles& out) {
  bool held = false;
  // The motions' ratios summed per map (a key motion's variants share its
  // map): sum_p r_p v_map(p) = sum_i (sum of r_p over map i's motions) v_i, in
  // integers, so sharing a map changes no bit of the result. Q16, summing to 1.
  std::array<std::int32_t, kMaxMaps> rm{};
  for (int p = 0; p < m.motion_count; ++p) rm[m.map_of[p]] += r[p].raw;
  auto finish = [&](int j, std::int64_t acc) {
    // acc: ratio Q16 * angle Q16 summed over the motions, Q32. The ratios sum
    // to 1, so acc / 2^16 lies between the motions' angles.
    Q16 v = Q16::from_raw(saturate32(round_shift(acc, 16)));
    held |= clamp_anatomically(m, j, v);
    out[j] = v;
  };
  if constexpr (kMapSquares) {
    // Motion by motion, so each map is read once and in order, with S and
    // (S / 100)^2 (Q16, below 2^21 for |S| <= 512) in registers: 5 motions
    // with square terms fit the 10,000-instruction budget. The square is
    // x^2 / (100^2 2^16) from S in Q16 (x^2 < 2^50), rounded to nearest once.
    constexpr std::int64_t kDiv = 10000LL << 16;
    // n / kDiv, or the same by multiplications where nothing divides (armhf).
    constexpr Divisor64 kByDiv = make_divisor64(kDiv);
    std::array<std::int32_t, kFingers> x{}, sq{};
    for (int f = 0; f < kFingers; ++f) {
      x[f] = s[f].raw;
      sq[f] = static_cast<std::int32_t>(
          divide(static_cast<std::uint64_t>(std::int64_t{x[f]} * x[f] + kDiv / 2), kByDiv));
    }
    std::array<std::int64_t, kJoints> acc{};
    // A model without square terms (Model::map_squares false: the shipped
    // one) runs the same sums without the five products of zeros; the loop is
    // chosen once, not tested per joint, so that each stays straight code.
    const auto blend = [&](auto with_squares) __attribute__((always_inline)) {
      for (int i = 0; i < m.map_count; ++i) {
        if (rm[i] == 0) continue;
        const JointMap& map = m.map[i];
        for (int j = 0; j < kJoints; ++j) {
          std::int64_t a = std::int64_t{map.bias[j].raw} << 16;
          for (int f = 0; f < kFingers; ++f) a += std::int64_t{map.w[j][f].raw} * x[f];
          if constexpr (decltype(with_squares)::value)
            for (int f = 0; f < kFingers; ++f) a += std::int64_t{m.square[i][j][f].raw} * sq[f];
          acc[j] += std::int64_t{rm[i]} * saturate32(round_shift(a, 16));
        }
      }
    };
    if (m.map_squares) {
      blend(std::true_type{});
    } else {
      blend(std::false_type{});
    }
    for (int j = 0; j < kJoints; ++j) finish(j, acc[j]);
  } else {
    // Affine maps only (the microcontroller's build): joint by joint, the
    // smaller code and stack.
    for (int j = 0; j < kJoints; ++j) {
      std::int64_t acc = 0;
      for (int i = 0; i < m.map_count; ++i) {
        if (rm[i] == 0) continue;
        const JointMap& map = m.map[i];
        std::int64_t a = std::int64_t{map.bias[j].raw} << 16;
        for (int f = 0; f < kFingers; ++f) a += std::int64_t{map.w[j][f].raw} * s[f].raw;
        acc += std::int64_t{rm[i]} * saturate32(round_shift(a, 16));
      }
      finish(j, acc);
    }
  }
  return held;
}

}  // namespace glovebridge::core
