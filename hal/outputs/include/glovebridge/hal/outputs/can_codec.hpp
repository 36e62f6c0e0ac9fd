#pragma once
// The glovebridge CAN frame layout (docs/CAN.md; hal/outputs/can/glovebridge.dbc
// describes the same frames for standard tools). All integers little-endian.
//
// Classic CAN, per pose, in this order (the status frame last, so a receiver can
// take it as "this pose is complete"):
//   base+1..base+5  finger (thumb..little): 3 x int16 centidegrees, curl u8, seq8
//   base+6          mix 4..7 (only when more than 4 motions): 4 x u8 ratio, seq8
//   base+7          gestures: 5DT number, buttons, fingers open, closed; seq8
//   base+0          status/heartbeat: seq u16, status, motion count, ratios 0..3
// CAN FD: one 64-byte frame at base+8 carrying the whole pose.
// Each hand has its own base: `base` for the right hand (the only one of a
// one-glove board), `left_base` for the left hand, the same frames above it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/outputs/can_frame.hpp"
#include "glovebridge/hal/pose.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::outputs::can {

inline constexpr std::uint32_t kDefaultBaseId = 0x300;
inline constexpr std::uint32_t kDefaultLeftBaseId = 0x310;
inline constexpr std::uint32_t kStatusOffset = 0;
inline constexpr std::uint32_t kFingerOffset = 1;  // + finger index 0..4
inline constexpr std::uint32_t kMixOffset = 6;
inline constexpr std::uint32_t kGestureOffset = 7;
inline constexpr std::uint32_t kFdPoseOffset = 8;
inline constexpr std::uint32_t kIdSpan = 9;      // ids base..base+8 are ours
inline constexpr int kFdPoseLength = 64;         // DLC 15
inline constexpr std::size_t kFdGestureAt = 48;  // the gesture bytes in the FD frame
inline constexpr int kMaxFramesPerPose = 8;

struct Layout {
  std::uint32_t base_id = kDefaultBaseId;  // the right hand's
  bool extended = false;                   // 29-bit identifiers
  bool fd = false;   // one CAN FD frame per pose instead of 6 or 7 classic ones
  bool brs = false;  // FD: ask for the bit-rate switch
  std::uint32_t left_base_id = kDefaultLeftBaseId;  // the left hand's
};

// The base id of `hand`'s frames.
constexpr std::uint32_t base_of(const Layout& l, core::Hand hand) {
  return hand == core::Hand::left ? l.left_base_id : l.base_id;
}

// The left hand's base when the board does not say: 0x10 above the right
// hand's, or 0x10 below it when that would leave the id width.
constexpr std::uint32_t default_left_base(std::uint32_t base, bool extended) {
  const std::uint32_t max_id = extended ? 0x1FFFFFFFu : 0x7FFu;
  return base <= max_id - 0x10 - (kIdSpan - 1) ? base + 0x10 : base - 0x10;
}

// Throws std::invalid_argument when base..base+8 (of either hand) does not fit
// the id width, or the two hands' ids overlap.
void check_layout(const Layout& layout);

struct FrameSet {
  std::array<CanFrame, kMaxFramesPerPose> frames{};
  int count = 0;
};

// Values out of range are saturated; the encoded status then has kStatusClamped.
FrameSet encode_pose(const Pose& pose, const Layout& layout);

struct DecodedPose {
  core::Hand hand = core::Hand::right;  // whose base the frames came on
  std::uint16_t seq = 0;
  std::uint8_t status = 0;
  std::uint8_t motion_count = 0;
  std::array<float, kJoints> angle_deg{};
  std::array<float, kMaxMotionsOut> ratio{};
  std::array<float, kFingers> curl{};
  std::int8_t gesture = -1;  // 5DT number
  std::uint8_t buttons = 0;  // hal::ButtonBits
  std::uint8_t fingers_open = 0, fingers_closed = 0;
  bool fd = false;
};

struct DecoderStats {
  std::uint64_t poses = 0;
  std::uint64_t incomplete = 0;  // status frame came without all its finger frames
  std::uint64_t malformed = 0;   // our id with a wrong length or out-of-range value
  std::uint64_t foreign = 0;     // frames with ids that are not ours
};

// Reassembles one hand's poses from frames in bus order (the other hand's
// frames count as foreign: a two-glove bus takes a decoder per hand).
class Decoder {
 public:
  explicit Decoder(Layout layout, core::Hand hand = core::Hand::right)
      : layout_(layout), hand_(hand), base_(base_of(layout, hand)) {}
  // Returns a pose when `frame` completes one. A malformed frame of ours sets
  // `error` (what was wrong, with the byte offset) and is skipped.
  std::optional<DecodedPose> feed(const CanFrame& frame, std::string* error = nullptr);
  const DecoderStats& stats() const { return stats_; }

 private:
  Layout layout_;
  core::Hand hand_;
  std::uint32_t base_;
  DecoderStats stats_;
  std::array<std::array<std::int16_t, 3>, kFingers> angles_{};
  std::array<std::uint8_t, kFingers> curl_{};
  std::array<int, kFingers> finger_seq_{-1, -1, -1, -1, -1};
  std::array<std::uint8_t, 4> mix2_{};
  int mix2_seq_ = -1;
  DecodedPose gesture_{};  // the gesture frame's fields
  int gesture_seq_ = -1;
};

}  // namespace glovebridge::hal::outputs::can
