#include "glovebridge/hal/outputs/json_sink.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/hal/pose_curl.hpp"

namespace glovebridge::hal::outputs {
namespace {

// Constant text of a line: the keys, quoted and with their colon (and the comma
// before every key but an object's first), stored padded so that each is
// copied by one fixed-size move, whose length the compiler knows.
constexpr std::size_t kKeyRoom = 24;
struct Key {
  char text[kKeyRoom]{};
  std::size_t len = 0;
};
struct JsonKeys {
  std::array<Key, hal::kJoints> joint;
  std::array<Key, core::kFingers> finger;
};

Key make_key(bool comma, const char* name) {
  Key k;
  std::string t = std::string(comma ? "," : "") + "\"" + name + "\":";
  if (t.size() > kKeyRoom) t = "\"?\":";  // no joint or finger name is this long
  std::memcpy(k.text, t.data(), t.size());
  k.len = t.size();
  return k;
}

const JsonKeys& json_keys() {
  static const JsonKeys keys = [] {
    JsonKeys k;
    for (int j = 0; j < hal::kJoints; ++j) k.joint[j] = make_key(j > 0, core::kJointNames[j]);
    for (int f = 0; f < core::kFingers; ++f) k.finger[f] = make_key(f > 0, core::kFingerNames[f]);
    return k;
  }();
  return keys;
}

char* put_key(char* out, const Key& k) {
  std::memcpy(out, k.text, kKeyRoom);
  return out + k.len;
}

// A literal, copied with its length known at compile time.
template <std::size_t N>
char* put(char* out, const char (&text)[N]) {
  std::memcpy(out, text, N - 1);
  return out + (N - 1);
}

char* put_bool(char* out, bool v) { return v ? put(out, "true") : put(out, "false"); }

// The largest line for these motion names: the constant text (about 400
// characters) and every number at its largest (hal::kNumberRoom).
std::size_t line_room(const std::vector<std::string>& motions, int motion_count) {
  std::size_t room = 512 + (hal::kJoints + 2 * core::kFingers + 2) * (kKeyRoom + hal::kNumberRoom);
  for (int m = 0; m < motion_count; ++m) {
    const std::size_t name = m < static_cast<int>(motions.size()) ? motions[m].size() : 8;
    room += name + 8 + hal::kNumberRoom;
  }
  return room;
}

}  // namespace

std::size_t pose_json_room(const std::vector<std::string>& motions) {
  return line_room(motions, hal::kMaxMotionsOut);
}

// The line is written straight into the caller's buffer: building it by
// std::string appends, a call and a copy per piece, was a third of a whole
// bridge frame (docs/PERFORMANCE.md, the whole frame).
char* write_pose_json(char* out, const hal::Pose& p, const std::vector<std::string>& motions) {
  out = put(out, "{\"seq\":");
  out = hal::write_unsigned(out, p.seq);
  out = put(out, ",\"t\":");
  out = hal::write_fixed(out, static_cast<double>(p.t_us) / 1e6, 6);
  out =
      p.hand == core::Hand::left ? put(out, ",\"hand\":\"left\"") : put(out, ",\"hand\":\"right\"");
  const JsonKeys& keys = json_keys();
  out = put(out, ",\"angles\":{");
  for (int j = 0; j < hal::kJoints; ++j) {
    out = put_key(out, keys.joint[j]);
    out = hal::write_fixed(out, p.angle_deg[j], 2);
  }
  out = put(out, "},\"ratios\":{");
  const int motion_count =
      p.motion_count < hal::kMaxMotionsOut ? p.motion_count : hal::kMaxMotionsOut;
  for (int m = 0; m < motion_count; ++m) {
    if (m) *out++ = ',';
    *out++ = '"';
    if (m < static_cast<int>(motions.size())) {
      std::memcpy(out, motions[m].data(), motions[m].size());
      out += motions[m].size();
    } else {
      out = put(out, "motion");
      out = hal::write_unsigned(out, static_cast<unsigned>(m));
    }
    out = put(out, "\":");
    out = hal::write_fixed(out, p.ratio[m], 4);
  }
  // Gestures (docs/GESTURES.md): finger curls 0..1 from the open hand, each
  // finger's state, the 5DT number, OpenGloves' grab / pinch / trigger.
  out = put(out, "},\"curl\":{");
  for (int f = 0; f < core::kFingers; ++f) {
    out = put_key(out, keys.finger[f]);
    out = hal::write_fixed(out, hal::finger_curl<double>(p, f), 4);
  }
  out = put(out, "},\"fingers\":{");
  for (int f = 0; f < core::kFingers; ++f) {
    out = put_key(out, keys.finger[f]);
    out = (p.fingers_open >> f & 1u)     ? put(out, "\"open\"")
          : (p.fingers_closed >> f & 1u) ? put(out, "\"closed\"")
                                         : put(out, "\"between\"");
  }
  out = put(out, "},\"gesture\":");
  if (p.gesture < 0) {
    *out++ = '-';
    out = hal::write_unsigned(out, static_cast<unsigned>(-p.gesture));
  } else {
    out = hal::write_unsigned(out, static_cast<unsigned>(p.gesture));
  }
  out = put(out, ",\"grab\":");
  out = put_bool(out, p.buttons & hal::kButtonGrab);
  out = put(out, ",\"pinch\":");
  out = put_bool(out, p.buttons & hal::kButtonPinch);
  out = put(out, ",\"trigger\":");
  out = put_bool(out, p.buttons & hal::kButtonTrigger);
  out = put(out, ",\"status\":");
  out = hal::write_unsigned(out, p.status);
  *out++ = '}';
  return out;
}

void append_pose_json(std::string& s, const hal::Pose& p, const std::vector<std::string>& motions) {
  const std::size_t at = s.size();
  s.resize(at + line_room(motions, p.motion_count));
  char* const end = write_pose_json(s.data() + at, p, motions);
  s.resize(static_cast<std::size_t>(end - s.data()));
}

std::string pose_json(const hal::Pose& p, const std::vector<std::string>& motions) {
  std::string s;
  append_pose_json(s, p, motions);
  return s;
}

JsonLinesSink::JsonLinesSink(std::FILE* out, std::vector<std::string> motion_names)
    : out_(out), fd_(::fileno(out)), motions_(std::move(motion_names)) {
  std::fflush(out_);  // anything already buffered goes first
  // Room for the longest line these motion names can make (and its newline),
  // allocated once: no pose allocates.
  line_.resize(pose_json_room(motions_) + 1);
}

int write_whole(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w > 0) {
      p += w;
      n -= static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else {
      return w < 0 ? errno : EIO;
    }
  }
  return 0;
}

bool output_gone(std::FILE* out, int err, const char* what) {
  std::clearerr(out);
  if (err != EPIPE && err != EIO && err != ENXIO) return false;
  std::fprintf(stderr, "glovebridge: stdout is closed (%s): the %s stops\n", std::strerror(err),
               what);
  return true;
}

void JsonLinesSink::publish(const hal::Pose& pose) {
  if (closed_) {
    ++stats_.dropped;
    return;
  }
  char* end = write_pose_json(line_.data(), pose, motions_);
  *end++ = '\n';
  // One write(2) of the whole line, not stdio: each line was flushed at once
  // anyway, and fwrite's copy into its buffer and the flush cost more than
  // the line's 25 numbers (docs/PERFORMANCE.md, the whole frame). Nothing
  // else writes this stream through stdio (the live view replaces this sink).
  if (const int err =
          write_whole(fd_, line_.data(), static_cast<std::size_t>(end - line_.data()))) {
    ++stats_.errors;
    closed_ = output_gone(out_, err, "JSON sink");
    return;
  }
  ++stats_.sent;
}

}  // namespace glovebridge::hal::outputs
