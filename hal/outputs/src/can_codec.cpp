#include "glovebridge/hal/outputs/can_codec.hpp"

#include <cstdio>
#include <span>
#include <stdexcept>

#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "glovebridge/hal/outputs/wire_units.hpp"

namespace glovebridge::hal::outputs::can {
namespace {

std::uint8_t ratio_byte(float r, bool& clamped) {
  return static_cast<std::uint8_t>(
      wire::saturate_round(r * wire::kRatioByteScale, 0, wire::kRatioByteScale, clamped));
}
std::uint8_t curl_byte(float c) {
  bool ignored = false;  // curl is already clamped to [0, 1]
  return static_cast<std::uint8_t>(
      wire::saturate_round(c * wire::kRatioByteScale, 0, wire::kRatioByteScale, ignored));
}

// The next frame of `out`, its header set and its data zero (a FrameSet starts
// zeroed): filled in place, not built and then copied (8 frames of 72 bytes a
// pose on a classic bus).
CanFrame& next_frame(FrameSet& out, const Layout& l, core::Hand hand, std::uint32_t offset,
                     int len) {
  CanFrame& f = out.frames[static_cast<std::size_t>(out.count++)];
  f.id = base_of(l, hand) + offset;
  f.extended = l.extended;
  f.fd = l.fd;
  f.brs = l.fd && l.brs;
  f.len = static_cast<std::uint8_t>(len);
  return f;
}

// Gesture bytes (docs/CAN.md): 5DT number (int8, -1 in between), buttons
// (bit 0 grab, 1 pinch, 2 trigger), fingers open, fingers closed (bit f =
// finger f, thumb bit 0).
void put_gestures(const Pose& pose, std::uint8_t* d) {
  d[0] = static_cast<std::uint8_t>(pose.gesture);
  d[1] = static_cast<std::uint8_t>(pose.buttons & 0x7u);
  d[2] = static_cast<std::uint8_t>(pose.fingers_open & 0x1fu);
  d[3] = static_cast<std::uint8_t>(pose.fingers_closed & 0x1fu);
}

// Checks and reads them back; returns the offset of a bad byte, or -1.
int get_gestures(const std::uint8_t* d, DecodedPose& p) {
  const auto n = static_cast<std::int8_t>(d[0]);
  if (n < -1 || n > 15) return 0;
  if (d[1] > 7) return 1;
  if (d[2] > 0x1f) return 2;
  if (d[3] > 0x1f || (d[2] & d[3]) != 0) return 3;
  p.gesture = n;
  p.buttons = d[1];
  p.fingers_open = d[2];
  p.fingers_closed = d[3];
  return -1;
}

}  // namespace

void check_layout(const Layout& l) {
  const std::uint32_t max_id = l.extended ? 0x1FFFFFFFu : 0x7FFu;
  auto hex = [](std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%X", v);
    return std::string(buf);
  };
  for (const std::uint32_t base : {l.base_id, l.left_base_id}) {
    if (base > max_id - (kIdSpan - 1)) {
      throw std::invalid_argument("CAN base id " + hex(base) + " leaves no room for its 9 ids in " +
                                  (l.extended ? "29" : "11") + " bits");
    }
  }
  const std::uint32_t gap =
      l.base_id > l.left_base_id ? l.base_id - l.left_base_id : l.left_base_id - l.base_id;
  if (gap < kIdSpan) {
    throw std::invalid_argument("the right hand's ids (base " + hex(l.base_id) +
                                ") and the left hand's (left_base " + hex(l.left_base_id) +
                                ") overlap: they need 9 ids each");
  }
}

FrameSet encode_pose(const Pose& pose, const Layout& l) {
  FrameSet out;
  bool clamped = false;
  std::array<std::int16_t, kJoints> cd{};
  for (int j = 0; j < kJoints; ++j) {
    cd[static_cast<std::size_t>(j)] =
        wire::to_centideg(pose.angle_deg[static_cast<std::size_t>(j)], clamped);
  }
  const int count = pose.motion_count > kMaxMotionsOut ? kMaxMotionsOut : pose.motion_count;
  if (pose.motion_count > kMaxMotionsOut) clamped = true;
  std::array<std::uint8_t, kMaxMotionsOut> ratio{};
  for (int m = 0; m < count; ++m) {
    ratio[static_cast<std::size_t>(m)] =
        ratio_byte(pose.ratio[static_cast<std::size_t>(m)], clamped);
  }
  std::array<std::uint8_t, kFingers> curl{};
  for (int f = 0; f < kFingers; ++f)
    curl[static_cast<std::size_t>(f)] = curl_byte(finger_curl(pose, f));
  const auto seq16 = static_cast<std::uint16_t>(pose.seq & 0xffffu);
  const auto seq8 = static_cast<std::uint8_t>(pose.seq & 0xffu);
  const auto status = static_cast<std::uint8_t>(pose.status | (clamped ? kStatusClamped : 0));

  if (l.fd) {
    CanFrame& f = next_frame(out, l, pose.hand, kFdPoseOffset, kFdPoseLength);
    for (int j = 0; j < kJoints; ++j) {
      wire::put_le16(f.data, 2 * static_cast<std::size_t>(j),
                     static_cast<std::uint16_t>(cd[static_cast<std::size_t>(j)]));
    }
    wire::put_le16(f.data, 30, seq16);
    f.data[32] = status;
    f.data[33] = static_cast<std::uint8_t>(count);
    for (int m = 0; m < kMaxMotionsOut; ++m)
      f.data[34 + static_cast<std::size_t>(m)] = ratio[static_cast<std::size_t>(m)];
    for (int k = 0; k < kFingers; ++k)
      f.data[42 + static_cast<std::size_t>(k)] = curl[static_cast<std::size_t>(k)];
    put_gestures(pose, f.data.data() + kFdGestureAt);
    return out;
  }

  for (int k = 0; k < kFingers; ++k) {
    CanFrame& f = next_frame(out, l, pose.hand, kFingerOffset + static_cast<std::uint32_t>(k), 8);
    for (int j = 0; j < 3; ++j) {
      wire::put_le16(f.data, 2 * static_cast<std::size_t>(j),
                     static_cast<std::uint16_t>(cd[static_cast<std::size_t>(3 * k + j)]));
    }
    f.data[6] = curl[static_cast<std::size_t>(k)];
    f.data[7] = seq8;
  }
  if (count > 4) {
    CanFrame& f = next_frame(out, l, pose.hand, kMixOffset, 8);
    for (int m = 0; m < 4; ++m)
      f.data[static_cast<std::size_t>(m)] = ratio[4 + static_cast<std::size_t>(m)];
    f.data[7] = seq8;
  }
  CanFrame& g = next_frame(out, l, pose.hand, kGestureOffset, 8);
  put_gestures(pose, g.data.data());
  g.data[7] = seq8;
  CanFrame& s = next_frame(out, l, pose.hand, kStatusOffset, 8);
  wire::put_le16(s.data, 0, seq16);
  s.data[2] = status;
  s.data[3] = static_cast<std::uint8_t>(count);
  for (int m = 0; m < 4; ++m)
    s.data[4 + static_cast<std::size_t>(m)] = ratio[static_cast<std::size_t>(m)];
  return out;
}

std::optional<DecodedPose> Decoder::feed(const CanFrame& f, std::string* error) {
  auto bad = [&](std::size_t offset, const std::string& why) -> std::optional<DecodedPose> {
    ++stats_.malformed;
    if (error != nullptr) *error = "byte " + std::to_string(offset) + ": " + why;
    return std::nullopt;
  };
  if (f.extended != layout_.extended || f.id < base_ || f.id >= base_ + kIdSpan) {
    ++stats_.foreign;
    return std::nullopt;
  }
  const std::uint32_t off = f.id - base_;
  const std::span<const std::uint8_t> d(f.data.data(), f.len);
  auto angle = [&](std::size_t at, std::int16_t& out) {
    out = static_cast<std::int16_t>(wire::get_le16(d, at));
    return out >= -wire::kCentidegMax && out <= wire::kCentidegMax;
  };
  auto ratio_ok = [&](std::size_t from, std::size_t n) -> int {
    for (std::size_t i = from; i < from + n; ++i) {
      if (d[i] > wire::kRatioByteScale) return static_cast<int>(i);
    }
    return -1;
  };
  // Sequence (2 bytes), status and motion count from `at` on, in this order in
  // both pose layouts (FD at 30, the status frame at 0); false for more than 8
  // motions.
  auto status_fields = [&](std::size_t at, DecodedPose& p) {
    p.seq = wire::get_le16(d, at);
    p.status = d[at + 2];
    p.motion_count = d[at + 3];
    return p.motion_count <= kMaxMotionsOut;
  };

  if (off == kFdPoseOffset) {
    if (f.len != kFdPoseLength) {
      return bad(f.len, "FD pose frame has " + std::to_string(f.len) + " bytes, expected " +
                            std::to_string(kFdPoseLength));
    }
    DecodedPose p;
    p.hand = hand_;
    p.fd = true;
    for (int j = 0; j < kJoints; ++j) {
      std::int16_t cd = 0;
      if (!angle(2 * static_cast<std::size_t>(j), cd))
        return bad(2 * static_cast<std::size_t>(j), "angle out of range");
      p.angle_deg[static_cast<std::size_t>(j)] = wire::from_centideg(cd);
    }
    if (!status_fields(30, p)) return bad(33, "motion count above 8");
    if (const int at = ratio_ok(34, 13); at >= 0)
      return bad(static_cast<std::size_t>(at), "ratio/curl above 200");
    for (int m = 0; m < kMaxMotionsOut; ++m)
      p.ratio[static_cast<std::size_t>(m)] = d[34 + static_cast<std::size_t>(m)] / 200.0f;
    for (int k = 0; k < kFingers; ++k)
      p.curl[static_cast<std::size_t>(k)] = d[42 + static_cast<std::size_t>(k)] / 200.0f;
    if (const int at = get_gestures(d.data() + kFdGestureAt, p); at >= 0)
      return bad(kFdGestureAt + static_cast<std::size_t>(at), "gesture byte out of range");
    ++stats_.poses;
    return p;
  }
  if (f.len != 8) return bad(f.len, "frame has " + std::to_string(f.len) + " bytes, expected 8");

  if (off >= kFingerOffset && off < kFingerOffset + kFingers) {
    const std::size_t k = off - kFingerOffset;
    std::array<std::int16_t, 3> a{};
    for (std::size_t j = 0; j < 3; ++j) {
      if (!angle(2 * j, a[j])) return bad(2 * j, "angle out of range");
    }
    if (d[6] > wire::kRatioByteScale) return bad(6, "curl above 200");
    angles_[k] = a;
    curl_[k] = d[6];
    finger_seq_[k] = d[7];
    return std::nullopt;
  }
  if (off == kGestureOffset) {
    if (const int at = get_gestures(d.data(), gesture_); at >= 0)
      return bad(static_cast<std::size_t>(at), "gesture byte out of range");
    gesture_seq_ = d[7];
    return std::nullopt;
  }
  if (off == kMixOffset) {
    if (const int at = ratio_ok(0, 4); at >= 0)
      return bad(static_cast<std::size_t>(at), "ratio above 200");
    for (std::size_t m = 0; m < 4; ++m) mix2_[m] = d[m];
    mix2_seq_ = d[7];
    return std::nullopt;
  }
  // The status frame closes a pose.
  DecodedPose p;
  p.hand = hand_;
  if (!status_fields(0, p)) return bad(3, "motion count above 8");
  if (const int at = ratio_ok(4, 4); at >= 0)
    return bad(static_cast<std::size_t>(at), "ratio above 200");
  const int seq8 = p.seq & 0xff;
  bool complete = true;
  for (int k = 0; k < kFingers; ++k)
    complete = complete && finger_seq_[static_cast<std::size_t>(k)] == seq8;
  if (p.motion_count > 4) complete = complete && mix2_seq_ == seq8;
  complete = complete && gesture_seq_ == seq8;
  finger_seq_.fill(-1);
  mix2_seq_ = -1;
  gesture_seq_ = -1;
  if (!complete) {
    ++stats_.incomplete;
    return std::nullopt;
  }
  for (int k = 0; k < kFingers; ++k) {
    for (int j = 0; j < 3; ++j) {
      p.angle_deg[static_cast<std::size_t>(3 * k + j)] =
          wire::from_centideg(angles_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]);
    }
    p.curl[static_cast<std::size_t>(k)] = curl_[static_cast<std::size_t>(k)] / 200.0f;
  }
  p.gesture = gesture_.gesture;
  p.buttons = gesture_.buttons;
  p.fingers_open = gesture_.fingers_open;
  p.fingers_closed = gesture_.fingers_closed;
  for (std::size_t m = 0; m < 4; ++m) p.ratio[m] = d[4 + m] / 200.0f;
  if (p.motion_count > 4) {
    for (std::size_t m = 0; m < 4; ++m) p.ratio[4 + m] = mix2_[m] / 200.0f;
  }
  ++stats_.poses;
  return p;
}

}  // namespace glovebridge::hal::outputs::can
