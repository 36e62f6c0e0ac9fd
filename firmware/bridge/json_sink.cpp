#include "json_sink.hpp"

#include <array>
#include <cerrno>
#include <cstring>

#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::bridge {
namespace {

// The keys of every line, quoted and with their colon, made once: appending one
// string a key costs a fraction of a quote, a name (strlen) and a colon apart.
struct JsonKeys {
  std::array<std::string, hal::kJoints> joint;
  std::array<std::string, model::kFingers> finger;
};

const JsonKeys& json_keys() {
  static const JsonKeys keys = [] {
    JsonKeys k;
    for (int j = 0; j < hal::kJoints; ++j)
      k.joint[j] = std::string("\"") + model::kJointNames[j] + "\":";
    for (int f = 0; f < model::kFingers; ++f)
      k.finger[f] = std::string("\"") + model::kFingerNames[f] + "\":";
    return k;
  }();
  return keys;
}

}  // namespace

void append_pose_json(std::string& s, const hal::Pose& p, const std::vector<std::string>& motions) {
  s += "{\"seq\":";
  hal::append_unsigned(s, p.seq);
  s += ",\"t\":";
  hal::append_fixed(s, static_cast<double>(p.t_us) / 1e6, 6);
  s += p.hand == core::Hand::left ? ",\"hand\":\"left\"" : ",\"hand\":\"right\"";
  const JsonKeys& keys = json_keys();
  s += ",\"angles\":{";
  for (int j = 0; j < hal::kJoints; ++j) {
    if (j) s += ',';
    s += keys.joint[j];
    hal::append_fixed(s, p.angle_deg[j], 2);
  }
  s += "},\"ratios\":{";
  for (int m = 0; m < p.motion_count; ++m) {
    if (m) s += ',';
    s += '"';
    if (m < static_cast<int>(motions.size())) {
      s += motions[m];
    } else {
      s += "motion";
      hal::append_unsigned(s, static_cast<unsigned>(m));
    }
    s += "\":";
    hal::append_fixed(s, p.ratio[m], 4);
  }
  // Gestures (docs/GESTURES.md): finger curls 0..1 from the open hand, each
  // finger's state, the 5DT number, OpenGloves' grab / pinch / trigger.
  s += "},\"curl\":{";
  for (int f = 0; f < model::kFingers; ++f) {
    if (f) s += ',';
    s += keys.finger[f];
    const auto c = [&](int k) { return static_cast<double>(p.joint_curl[3 * f + k]); };
    hal::append_fixed(s, (c(0) + c(1) + c(2)) / 3, 4);
  }
  s += "},\"fingers\":{";
  for (int f = 0; f < model::kFingers; ++f) {
    if (f) s += ',';
    s += keys.finger[f];
    s += (p.fingers_open >> f & 1u)     ? "\"open\""
         : (p.fingers_closed >> f & 1u) ? "\"closed\""
                                        : "\"between\"";
  }
  s += "},\"gesture\":";
  if (p.gesture < 0) {
    s += '-';
    hal::append_unsigned(s, static_cast<unsigned>(-p.gesture));
  } else {
    hal::append_unsigned(s, static_cast<unsigned>(p.gesture));
  }
  s += ",\"grab\":";
  s += p.buttons & hal::kButtonGrab ? "true" : "false";
  s += ",\"pinch\":";
  s += p.buttons & hal::kButtonPinch ? "true" : "false";
  s += ",\"trigger\":";
  s += p.buttons & hal::kButtonTrigger ? "true" : "false";
  s += ",\"status\":";
  hal::append_unsigned(s, p.status);
  s += '}';
}

std::string pose_json(const hal::Pose& p, const std::vector<std::string>& motions) {
  std::string s;
  append_pose_json(s, p, motions);
  return s;
}

JsonLinesSink::JsonLinesSink(std::FILE* out, std::vector<std::string> motion_names)
    : out_(out), motions_(std::move(motion_names)) {
  // A line is about 400 bytes with four motions; the buffer only grows, so
  // after the first long line no pose allocates.
  line_.reserve(1024);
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
  line_.clear();  // keeps its capacity: the steady state allocates nothing
  append_pose_json(line_, pose, motions_);
  line_ += '\n';
  errno = 0;
  if (std::fwrite(line_.data(), 1, line_.size(), out_) != line_.size() || std::fflush(out_) != 0) {
    ++stats_.errors;
    closed_ = output_gone(out_, errno, "JSON sink");
    return;
  }
  ++stats_.sent;
}

}  // namespace glovebridge::bridge
