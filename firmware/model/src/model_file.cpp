#include "glovebridge/model/model_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/files/atomic_file.hpp"
#include "glovebridge/files/number_parse.hpp"
#include "glovebridge/model/compile.hpp"

namespace glovebridge::model {
namespace {

constexpr const char* kMagic = "glovebridge-model";

std::uint32_t crc32_of(const std::string& s) {
  return static_cast<std::uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())));
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The words of the settings that take one of a few (method, distance, clamp):
// one table each, which the parser reads and format_model writes, so the two
// cannot come to disagree. The first word is what an unknown value is written as.
template <typename E>
struct Word {
  E value;
  const char* text;
};
template <typename E>
using Words = std::initializer_list<Word<E>>;
const Words<Method> kMethodWords = {
    {Method::mixed, "mixed"}, {Method::baseline, "baseline"}, {Method::natural, "natural"}};
const Words<MixDistance> kDistanceWords = {{MixDistance::polyline, "polyline"},
                                           {MixDistance::points, "points"}};
const Words<bool> kClampWords = {{true, "on"}, {false, "off"}};

template <typename E>
const char* word_of(const Words<E>& words, E v) {
  for (const auto& w : words)
    if (w.value == v) return w.text;
  return words.begin()->text;
}

int joint_index(const std::string& name) {
  for (int j = 0; j < kJoints; ++j)
    if (name == kJointNames[j]) return j;
  return -1;
}

int finger_index(const std::string& name) {
  for (int f = 0; f < kFingers; ++f)
    if (name == kFingerNames[f]) return f;
  return -1;
}

// Only what differs from the defaults is written, so a model without gesture
// settings is written as before.
void format_gestures(std::ostream& o, const GestureSpec& g) {
  const GestureSpec d;
  bool said = false;
  const auto head = [&] {
    if (!said) o << "# gestures (docs/GESTURES.md): curls 0..1 from the open hand\n";
    said = true;
  };
  for (int k = 0; k < 2; ++k) {
    const bool open = k == 0;
    if (!(open ? g.has_open : g.has_full)) continue;
    head();
    o << "hand " << (open ? "open" : "full");
    for (double v : open ? g.open : g.full) o << " " << num(v);
    o << "\n";
  }
  for (int f = 0; f < kFingers; ++f)
    if (g.open_below[f] != d.open_below[f] || g.closed_above[f] != d.closed_above[f]) {
      head();
      o << "gesture " << kFingerNames[f] << " " << num(g.open_below[f]) << " "
        << num(g.closed_above[f]) << "\n";
    }
  if (g.hysteresis != d.hysteresis) {
    head();
    o << "gesture hysteresis " << num(g.hysteresis) << "\n";
  }
  if (g.grab != d.grab || g.pinch != d.pinch || g.trigger != d.trigger) {
    head();
    o << "gesture opengloves " << num(g.grab) << " " << num(g.pinch) << " " << num(g.trigger)
      << "\n";
  }
}

using Tokens = std::vector<std::string>;

Tokens tokens(const std::string& line) {
  Tokens out;
  std::istringstream in(line);
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

// One model file read line by line: each keyword's line goes to its own
// on_KEYWORD (the table kKeywords below), which checks it and fills spec_.
class Parser {
 public:
  Parser(const std::string& name) : name_(name) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw ModelFileError(name_ + ":" + std::to_string(line_) + ": " + why);
  }

  ModelSpec parse(const std::string& text);

 private:
  using Handler = void (Parser::*)(const Tokens&);
  struct Keyword {
    const char* name;
    Handler on;
  };
  static const Keyword kKeywords[];

  void on_name(const Tokens& t);
  void on_method(const Tokens& t);
  void on_range(const Tokens& t);
  void on_mix(const Tokens& t);
  void on_hand(const Tokens& t);
  void on_gesture(const Tokens& t);
  void on_smooth(const Tokens& t);
  void on_distance(const Tokens& t);
  void on_clamp(const Tokens& t);
  void on_calibration(const Tokens& t);
  void on_dip(const Tokens& t);
  void on_baseline(const Tokens& t);
  void on_motion(const Tokens& t);
  void on_map(const Tokens& t);
  void on_point(const Tokens& t);
  void on_cubic(const Tokens& t);
  void on_end(const Tokens& t);
  void on_checksum(const Tokens& t);
  void on_header(const Tokens& t);
  void finish();

  double number(const std::string& tok) const {
    const auto v = files::parse_finite(tok);
    if (!v) fail("'" + tok + "' is not a number");
    return *v;
  }
  void expect_count(const Tokens& t, std::size_t n, const std::string& form) const {
    if (t.size() != n) fail("expected '" + form + "'");
  }
  // "KEYWORD WORD" with WORD one of words: its value, or a failure that lists them.
  template <typename E>
  E one_of(const Tokens& t, const Words<E>& words) const {
    std::string form = t[0] + " ", listed = t[0] + " must be ";
    std::size_t k = 0;
    // Appended piece by piece: GCC 12's -Wrestrict misfires on `"..." + std::string`
    // here at -O2 (a false positive, fatal under the MCU generator's -Werror).
    for (const auto& w : words) {
      if (k) form += '|';
      form += w.text;
      listed += k == 0 ? "" : k + 1 == words.size() ? " or " : ", ";
      listed += w.text;
      ++k;
    }
    expect_count(t, 2, form);
    for (const auto& w : words)
      if (t[1] == w.text) return w.value;
    fail(listed);
  }
  // The finger of a "KEYWORD FINGER ..." line of n tokens, which each finger
  // may have once: `have` is marked, and a second line for it refused.
  int finger_once(const Tokens& t, std::size_t n, const char* form,
                  std::array<bool, kFingers>& have) const {
    expect_count(t, n, form);
    const int f = finger(t[1]);
    once(have[f], t);
    return f;
  }
  // Marks what a "KEYWORD NAME ..." line sets as given, refusing it the second time.
  void once(bool& have, const Tokens& t) const {
    if (have) fail(t[0] + " for " + t[1] + " given twice");
    have = true;
  }
  int finger(const std::string& tok) const {
    int f = finger_index(tok);
    if (f < 0) fail("'" + tok + "' is not a finger (thumb index middle ring little)");
    return f;
  }

  int joint(const std::string& tok) const {
    int j = joint_index(tok);
    if (j < 0) fail("'" + tok + "' is not a joint (the joint CSV column names)");
    return j;
  }

  std::string name_;
  int line_ = 0;
  std::string text_;            // the whole file (the checksum covers what comes before it)
  std::size_t line_start_ = 0;  // where the current line starts in text_
  ModelSpec spec_;
  std::vector<std::string> provenance_;
  bool have_header_ = false, have_checksum_ = false;
  std::array<bool, kFingers> have_cal_{}, have_dip_{}, have_base_{};
  Motion* motion_ = nullptr;  // the motion being read (between 'motion' and 'end')
  std::size_t motion_points_ = 0;
  std::array<std::array<bool, kCubicSlots>, kFingers> have_cubic_{};
  std::array<bool, kJoints> have_map_{}, have_range_{};
  bool have_mix_ = false, have_smooth_ = false;
  std::array<bool, kFingers> have_gesture_{};
  bool have_hysteresis_ = false, have_og_ = false;
};

const Parser::Keyword Parser::kKeywords[] = {
    {"name", &Parser::on_name},     {"method", &Parser::on_method},
    {"range", &Parser::on_range},   {"mix", &Parser::on_mix},
    {"hand", &Parser::on_hand},     {"gesture", &Parser::on_gesture},
    {"smooth", &Parser::on_smooth}, {"distance", &Parser::on_distance},
    {"clamp", &Parser::on_clamp},   {"calibration", &Parser::on_calibration},
    {"dip", &Parser::on_dip},       {"baseline", &Parser::on_baseline},
    {"motion", &Parser::on_motion}, {"map", &Parser::on_map},
    {"point", &Parser::on_point},   {"cubic", &Parser::on_cubic},
    {"end", &Parser::on_end},       {"checksum", &Parser::on_checksum},
};

ModelSpec Parser::parse(const std::string& text) {
  text_ = text;
  std::size_t pos = 0;
  while (pos < text_.size()) {
    std::size_t end = text_.find('\n', pos);
    if (end == std::string::npos) end = text_.size();
    const std::string raw = text_.substr(pos, end - pos);
    line_start_ = pos;
    pos = end + 1;
    ++line_;
    if (have_checksum_) {
      if (!tokens(raw).empty()) fail("text after the checksum line");
      continue;
    }
    if (raw.rfind("provenance", 0) == 0 && (raw.size() == 10 || raw[10] == ' ')) {
      provenance_.push_back(raw.size() > 11 ? raw.substr(11) : "");
      continue;
    }
    const Tokens t = tokens(raw.substr(0, raw.find('#')));
    if (t.empty()) continue;
    const std::string& kw = t[0];
    if (!have_header_) {
      on_header(t);
      continue;
    }
    if (motion_ != nullptr && kw != "point" && kw != "cubic" && kw != "map" && kw != "end")
      fail("'" + kw + "' inside motion " + motion_->name + " (missing 'end'?)");
    const Keyword* k = nullptr;
    for (const auto& candidate : kKeywords)
      if (kw == candidate.name) k = &candidate;
    if (!k) fail("unknown keyword '" + kw + "'");
    (this->*k->on)(t);
  }
  finish();
  return spec_;
}

void Parser::on_header(const Tokens& t) {
  if (t[0] != kMagic) fail(std::string("not a model file: expected '") + kMagic + " 1' first");
  expect_count(t, 2, "glovebridge-model VERSION");
  if (t[1] != "1" && t[1] != std::to_string(kModelFormatVersion))
    fail("format version " + t[1] + " is not supported (this build reads " +
         std::to_string(kModelFormatVersion) + ")");
  have_header_ = true;
}

// What the whole file must have said, once it has ended.
void Parser::finish() {
  if (!have_header_) fail("empty file");
  if (motion_ != nullptr) fail("motion " + motion_->name + " is not closed by 'end'");
  if (!have_checksum_) fail("no checksum line at the end (the file may be truncated)");
  for (int f = 0; f < kFingers; ++f) {
    if (!have_cal_[f]) fail(std::string("no calibration line for ") + kFingerNames[f]);
    if (!have_dip_[f]) fail(std::string("no dip line for ") + kFingerNames[f]);
    if (!have_base_[f]) fail(std::string("no baseline line for ") + kFingerNames[f]);
  }
  for (std::size_t i = 0; i < provenance_.size(); ++i)
    spec_.provenance += (i ? "\n" : "") + provenance_[i];
  if (std::string why = validate(spec_); !why.empty()) fail(why);
}

void Parser::on_name(const Tokens& t) {
  expect_count(t, 2, "name NAME");
  spec_.name = t[1];
}

void Parser::on_method(const Tokens& t) { spec_.method = one_of(t, kMethodWords); }

void Parser::on_range(const Tokens& t) {
  expect_count(t, 4, "range JOINT MIN MAX");
  const int j = joint(t[1]);
  once(have_range_[j], t);
  spec_.angle_min[j] = number(t[2]);
  spec_.angle_max[j] = number(t[3]);
  if (!(spec_.angle_min[j] < spec_.angle_max[j])) fail("MIN must be below MAX");
}

void Parser::on_mix(const Tokens& t) {
  if (t.size() != 5) expect_count(t, 4, "mix filter SIGMA STAY [RESET]");
  if (have_mix_) fail("mix given twice");
  if (t[1] != "filter") fail("mix kind must be filter");
  spec_.mix.sigma_deg = number(t[2]);
  spec_.mix.stay = number(t[3]);
  if (!(spec_.mix.sigma_deg > 0)) fail("SIGMA must be above 0 degrees");
  if (!(spec_.mix.stay >= 0 && spec_.mix.stay <= 1)) fail("STAY must be 0..1");
  spec_.mix.reset = t.size() == 5 ? number(t[4]) : 0.0;
  if (!(spec_.mix.reset >= 0 && spec_.mix.reset < 1)) fail("RESET must be 0..1 (below 1)");
  have_mix_ = true;
}

void Parser::on_hand(const Tokens& t) {
  if (t.size() != 2 + kJoints || (t[1] != "open" && t[1] != "full"))
    fail("expected 'hand open|full' and 15 angles (degrees, thumb_cmc .. little_dip)");
  const bool open = t[1] == "open";
  bool& have = open ? spec_.gestures.has_open : spec_.gestures.has_full;
  if (have) fail("hand " + t[1] + " given twice");
  auto& a = open ? spec_.gestures.open : spec_.gestures.full;
  for (int j = 0; j < kJoints; ++j) a[j] = number(t[2 + j]);
  have = true;
}

void Parser::on_gesture(const Tokens& t) {
  if (t.size() >= 2 && t[1] == "hysteresis") {
    expect_count(t, 3, "gesture hysteresis CURL");
    if (have_hysteresis_) fail("gesture hysteresis given twice");
    spec_.gestures.hysteresis = number(t[2]);
    have_hysteresis_ = true;
  } else if (t.size() >= 2 && t[1] == "opengloves") {
    expect_count(t, 5, "gesture opengloves GRAB PINCH TRIGGER");
    if (have_og_) fail("gesture opengloves given twice");
    spec_.gestures.grab = number(t[2]);
    spec_.gestures.pinch = number(t[3]);
    spec_.gestures.trigger = number(t[4]);
    have_og_ = true;
  } else {
    const int f = finger_once(t, 4, "gesture FINGER OPEN_BELOW CLOSED_ABOVE", have_gesture_);
    spec_.gestures.open_below[f] = number(t[2]);
    spec_.gestures.closed_above[f] = number(t[3]);
  }
}

void Parser::on_smooth(const Tokens& t) {
  expect_count(t, 5, "smooth RATE_HZ MIN_CUTOFF_HZ BETA D_CUTOFF_HZ");
  if (have_smooth_) fail("smooth given twice");
  spec_.smooth.enabled = true;
  spec_.smooth.rate_hz = number(t[1]);
  spec_.smooth.min_cutoff_hz = number(t[2]);
  spec_.smooth.beta = number(t[3]);
  spec_.smooth.d_cutoff_hz = number(t[4]);
  if (!(spec_.smooth.rate_hz >= 1 && spec_.smooth.rate_hz <= 10000 &&
        spec_.smooth.rate_hz == std::floor(spec_.smooth.rate_hz)))
    fail("RATE_HZ must be a whole number 1..10000");
  if (!(spec_.smooth.min_cutoff_hz > 0) || !(spec_.smooth.d_cutoff_hz > 0) ||
      !(spec_.smooth.beta >= 0))
    fail("cut-offs must be above 0 Hz and BETA at least 0");
  have_smooth_ = true;
}

void Parser::on_distance(const Tokens& t) { spec_.distance = one_of(t, kDistanceWords); }

void Parser::on_clamp(const Tokens& t) { spec_.clamp_cubics = one_of(t, kClampWords); }

void Parser::on_calibration(const Tokens& t) {
  const int f = finger_once(t, 4, "calibration FINGER GAIN OFFSET", have_cal_);
  spec_.calibration.gain[f] = number(t[2]);
  spec_.calibration.offset[f] = number(t[3]);
  if (spec_.calibration.gain[f] == 0) fail("calibration gain must not be 0");
}

void Parser::on_dip(const Tokens& t) {
  const int f = finger_once(t, 4, "dip FINGER RATIO OFFSET", have_dip_);
  spec_.dip.ratio[f] = number(t[2]);
  spec_.dip.offset[f] = number(t[3]);
}

void Parser::on_baseline(const Tokens& t) {
  const int f = finger_once(t, 6, "baseline FINGER A B C D", have_base_);
  spec_.baseline.a[f] = number(t[2]);
  spec_.baseline.b[f] = number(t[3]);
  spec_.baseline.c[f] = number(t[4]);
  spec_.baseline.d[f] = number(t[5]);
}

void Parser::on_motion(const Tokens& t) {
  expect_count(t, 3, "motion NAME POINTS");
  for (const auto& m : spec_.motions)
    if (m.name == t[1]) fail("motion " + t[1] + " given twice");
  const double n = number(t[2]);
  if (n < 2 || n > core::kMaxPoints || n != std::floor(n))
    fail("POINTS must be a whole number 2.." + std::to_string(core::kMaxPoints) +
         " (the core's capacity)");
  spec_.motions.push_back(Motion{});
  motion_ = &spec_.motions.back();
  motion_->name = t[1];
  motion_points_ = static_cast<std::size_t>(n);
  have_cubic_ = {};
  have_map_ = {};
}

void Parser::on_map(const Tokens& t) {
  if (motion_ == nullptr) fail("'map' outside a motion");
  if (t.size() != 3 + 2 * kFingers)
    expect_count(t, 3 + kFingers,
                 "map JOINT BIAS W_THUMB W_INDEX W_MIDDLE W_RING W_LITTLE [Q_THUMB .. Q_LITTLE]");
  const int j = joint(t[1]);
  once(have_map_[j], t);
  motion_->map.bias[j] = number(t[2]);
  for (int f = 0; f < kFingers; ++f) motion_->map.w[j][f] = number(t[3 + f]);
  if (t.size() == 3 + 2 * kFingers)
    for (int f = 0; f < kFingers; ++f) motion_->map.w2[j][f] = number(t[3 + kFingers + f]);
}

void Parser::on_point(const Tokens& t) {
  if (motion_ == nullptr) fail("'point' outside a motion");
  expect_count(t, 1 + kFingers, "point S_THUMB S_INDEX S_MIDDLE S_RING S_LITTLE");
  if (motion_->trajectory.size() == motion_points_)
    fail("more points than the " + std::to_string(motion_points_) + " announced");
  std::array<double, kFingers> p{};
  for (int f = 0; f < kFingers; ++f) p[f] = number(t[1 + f]);
  motion_->trajectory.push_back(p);
}

void Parser::on_cubic(const Tokens& t) {
  if (motion_ == nullptr) fail("'cubic' outside a motion");
  expect_count(t, 9, "cubic FINGER SLOT C0 C1 C2 C3 S_MIN S_MAX");
  int f = finger(t[1]);
  if (t[2] != "0" && t[2] != "1") fail("SLOT must be 0 (joint 3) or 1 (joint 2)");
  int j = t[2] == "1";
  if (have_cubic_[f][j]) fail("cubic " + t[1] + " " + t[2] + " given twice");
  Cubic& c = motion_->cubic[f][j];
  for (int k = 0; k < 4; ++k) c.c[k] = number(t[3 + k]);
  c.s_min = number(t[7]);
  c.s_max = number(t[8]);
  if (!(c.s_min < c.s_max)) fail("S_MIN must be below S_MAX");
  have_cubic_[f][j] = true;
}

void Parser::on_end(const Tokens&) {
  if (motion_ == nullptr) fail("'end' outside a motion");
  if (motion_->trajectory.size() != motion_points_)
    fail("motion " + motion_->name + " has " + std::to_string(motion_->trajectory.size()) +
         " points, announced " + std::to_string(motion_points_));
  for (int f = 0; f < kFingers; ++f)
    for (int j = 0; j < kCubicSlots; ++j)
      if (!have_cubic_[f][j])
        fail("motion " + motion_->name + " lacks cubic " + kFingerNames[f] + " " +
             std::to_string(j));
  if (spec_.method == Method::natural)
    for (int j = 0; j < kJoints; ++j)
      if (!have_map_[j])
        fail("motion " + motion_->name + " lacks the map for " + kJointNames[j] +
             " (method natural; 'method' must come before the motions)");
  motion_ = nullptr;
}

void Parser::on_checksum(const Tokens& t) {
  expect_count(t, 3, "checksum crc32 0xXXXXXXXX");
  if (t[1] != "crc32") fail("checksum kind must be crc32");
  unsigned long want = 0;
  auto [p, ec] = std::from_chars(t[2].data() + (t[2].rfind("0x", 0) == 0 ? 2 : 0),
                                 t[2].data() + t[2].size(), want, 16);
  if (ec != std::errc() || p != t[2].data() + t[2].size()) fail("bad checksum value");
  const std::uint32_t got = crc32_of(text_.substr(0, line_start_));
  if (got != want) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "checksum mismatch: file says %08lx, content is %08x", want,
                  got);
    fail(buf);
  }
  have_checksum_ = true;
}
}  // namespace

// Everything the loader (Parser above) refuses in a value is refused here too,
// so a tool that validates before writing never writes a file the bridge will
// not load (issue 18: a finger that never moved gave S_MIN == S_MAX; a 1e308
// input gave NaN, written as "-nan").
std::string validate_structure(const ModelSpec& spec) {
  if (spec.motions.size() > static_cast<std::size_t>(core::kMaxMotions))
    return "at most " + std::to_string(core::kMaxMotions) + " motions (the core's capacity)";
  if (spec.method != Method::baseline && spec.motions.empty())
    return "methods mixed and natural need at least one motion";
  for (int j = 0; j < kJoints; ++j)
    if (!(spec.angle_min[j] < spec.angle_max[j]))
      return std::string("range of ") + kJointNames[j] + ": MIN must be below MAX";
  for (const auto& m : spec.motions) {
    if (m.trajectory.size() < 2 || m.trajectory.size() > static_cast<std::size_t>(core::kMaxPoints))
      return "motion " + m.name + ": 2.." + std::to_string(core::kMaxPoints) +
             " trajectory points (the core's capacity)";
    if (m.name.empty() || m.name.find_first_of(" \t#") != std::string::npos)
      return "motion names must be one word";
  }
  if (spec.name.empty() || spec.name.find_first_of(" \t#") != std::string::npos)
    return "the model name must be one word";
  return "";
}

std::string validate_gestures(const GestureSpec& g) {
  const auto unit = [](double v) { return std::isfinite(v) && v >= 0 && v <= 1; };
  for (int f = 0; f < kFingers; ++f) {
    const std::string where = std::string("gesture ") + kFingerNames[f] + ": ";
    if (!unit(g.open_below[f]) || !unit(g.closed_above[f]))
      return where + "thresholds must be curls 0..1";
    if (!(g.open_below[f] < g.closed_above[f]))
      return where + "OPEN_BELOW must be below CLOSED_ABOVE";
  }
  if (!(std::isfinite(g.hysteresis) && g.hysteresis >= 0 && g.hysteresis < 0.5))
    return "gesture hysteresis: must be 0..0.5 (a curl)";
  if (!unit(g.grab) || !unit(g.pinch) || !unit(g.trigger))
    return "gesture opengloves: thresholds must be curls 0..1";
  for (int j = 0; j < kJoints; ++j) {
    if ((g.has_open && !(std::abs(g.open[j]) <= 180)) ||
        (g.has_full && !(std::abs(g.full[j]) <= 180)))
      return std::string("hand: ") + kJointNames[j] +
             " must be a finite angle within +-180 degrees";
    if (g.has_open && g.has_full && !(g.full[j] >= g.open[j] + 1))
      return std::string("hand full: ") + kJointNames[j] +
             " must be at least 1 degree past the open hand";
  }
  return "";
}

// Everything the loader (Parser above) refuses in a value is refused here too,
// so a tool that validates before writing never writes a file the bridge will
// not load (issue 18: a finger that never moved gave S_MIN == S_MAX; a 1e308
// input gave NaN, written as "-nan").
std::string validate(const ModelSpec& spec) {
  if (std::string why = validate_structure(spec); !why.empty()) return why;
  const auto finite = [](std::initializer_list<double> vs) {
    for (double v : vs)
      if (!std::isfinite(v)) return false;
    return true;
  };
  for (int f = 0; f < kFingers; ++f) {
    const std::string finger = kFingerNames[f];
    if (!finite({spec.calibration.gain[f], spec.calibration.offset[f]}))
      return "calibration of " + finger + ": not a finite number";
    if (spec.calibration.gain[f] == 0) return "calibration of " + finger + ": gain must not be 0";
    if (!finite({spec.dip.ratio[f], spec.dip.offset[f]}))
      return "dip of " + finger + ": not a finite number";
    if (!finite({spec.baseline.a[f], spec.baseline.b[f], spec.baseline.c[f], spec.baseline.d[f]}))
      return "baseline of " + finger + ": not a finite number";
  }
  for (int j = 0; j < kJoints; ++j)
    if (!finite({spec.angle_min[j], spec.angle_max[j]}))
      return std::string("range of ") + kJointNames[j] + ": not a finite number";
  if (spec.method == Method::natural && spec.mix.sigma_deg > 0) {
    if (!std::isfinite(spec.mix.sigma_deg)) return "mix filter: SIGMA is not a finite number";
    if (!(spec.mix.stay >= 0 && spec.mix.stay <= 1)) return "mix filter: STAY must be 0..1";
    if (!(spec.mix.reset >= 0 && spec.mix.reset < 1))
      return "mix filter: RESET must be 0..1 (below 1)";
  }
  if (spec.method == Method::natural && spec.smooth.enabled) {
    const auto& sm = spec.smooth;
    if (!(sm.rate_hz >= 1 && sm.rate_hz <= 10000 && sm.rate_hz == std::floor(sm.rate_hz)))
      return "smooth: RATE_HZ must be a whole number 1..10000";
    if (!finite({sm.min_cutoff_hz, sm.beta, sm.d_cutoff_hz}) || !(sm.min_cutoff_hz > 0) ||
        !(sm.d_cutoff_hz > 0) || !(sm.beta >= 0))
      return "smooth: cut-offs must be above 0 Hz and BETA at least 0";
  }
  if (std::string why = validate_gestures(spec.gestures); !why.empty()) return why;
  for (const auto& m : spec.motions) {
    for (const auto& p : m.trajectory)
      for (double v : p)
        if (!std::isfinite(v)) return "motion " + m.name + ": a point is not a finite number";
    for (int f = 0; f < kFingers; ++f)
      for (int k = 0; k < kCubicSlots; ++k) {
        const Cubic& c = m.cubic[f][k];
        const std::string where =
            "motion " + m.name + ": cubic " + kFingerNames[f] + " " + std::to_string(k) + ": ";
        if (!finite({c.c[0], c.c[1], c.c[2], c.c[3], c.s_min, c.s_max}))
          return where + "not a finite number";
        if (!(c.s_min < c.s_max))
          return where + "S_MIN must be below S_MAX (did this finger's sensor never move?)";
      }
    if (spec.method == Method::natural)
      for (int j = 0; j < kJoints; ++j) {
        bool ok = std::isfinite(m.map.bias[j]);
        for (double w : m.map.w[j]) ok = ok && std::isfinite(w);
        if (m.map.has_squares())
          for (double w : m.map.w2[j]) ok = ok && std::isfinite(w);
        if (!ok) return "motion " + m.name + ": map of " + kJointNames[j] + ": not a finite number";
      }
  }
  return "";
}

std::string format_model(const ModelSpec& spec) {
  std::ostringstream o;
  o << "# glovebridge model file, format described in docs/MODEL_FORMAT.md\n";
  o << kMagic << " " << kModelFormatVersion << "\n";
  o << "name " << spec.name << "\n";
  o << "method " << word_of(kMethodWords, spec.method) << "\n";
  o << "distance " << word_of(kDistanceWords, spec.distance) << "\n";
  o << "clamp " << word_of(kClampWords, spec.clamp_cubics) << "\n";
  if (!spec.provenance.empty()) {
    std::istringstream p(spec.provenance);
    std::string l;
    while (std::getline(p, l)) o << "provenance " << l << "\n";
  }
  o << "# eq. 4: S = gain * counts + offset\n";
  for (int f = 0; f < kFingers; ++f)
    o << "calibration " << kFingerNames[f] << " " << num(spec.calibration.gain[f]) << " "
      << num(spec.calibration.offset[f]) << "\n";
  o << "# eq. 3: joint 1 = ratio * joint 2 + offset\n";
  for (int f = 0; f < kFingers; ++f)
    o << "dip " << kFingerNames[f] << " " << num(spec.dip.ratio[f]) << " "
      << num(spec.dip.offset[f]) << "\n";
  o << "# eqs. 1-3: joint 3 = a S + b, joint 1 = c joint 3 + d\n";
  for (int f = 0; f < kFingers; ++f)
    o << "baseline " << kFingerNames[f] << " " << num(spec.baseline.a[f]) << " "
      << num(spec.baseline.b[f]) << " " << num(spec.baseline.c[f]) << " " << num(spec.baseline.d[f])
      << "\n";
  const bool natural = spec.method == Method::natural;
  if (natural) {
    o << "# natural method: joint ranges (degrees), motion filter, 1-euro smoothing of S\n";
    for (int j = 0; j < kJoints; ++j)
      o << "range " << kJointNames[j] << " " << num(spec.angle_min[j]) << " "
        << num(spec.angle_max[j]) << "\n";
    if (spec.mix.sigma_deg > 0) {
      o << "mix filter " << num(spec.mix.sigma_deg) << " " << num(spec.mix.stay);
      if (spec.mix.reset > 0) o << " " << num(spec.mix.reset);
      o << "\n";
    }
    if (spec.smooth.enabled)
      o << "smooth " << num(spec.smooth.rate_hz) << " " << num(spec.smooth.min_cutoff_hz) << " "
        << num(spec.smooth.beta) << " " << num(spec.smooth.d_cutoff_hz) << "\n";
  }
  format_gestures(o, spec.gestures);
  for (const auto& m : spec.motions) {
    o << "motion " << m.name << " " << m.trajectory.size() << "\n";
    for (const auto& p : m.trajectory) {
      o << "point";
      for (double v : p) o << " " << num(v);
      o << "\n";
    }
    for (int f = 0; f < kFingers; ++f)
      for (int j = 0; j < kCubicSlots; ++j) {
        const Cubic& c = m.cubic[f][j];
        o << "cubic " << kFingerNames[f] << " " << j;
        for (double v : c.c) o << " " << num(v);
        o << " " << num(c.s_min) << " " << num(c.s_max) << "\n";
      }
    if (natural)
      for (int j = 0; j < kJoints; ++j) {
        o << "map " << kJointNames[j] << " " << num(m.map.bias[j]);
        for (double w : m.map.w[j]) o << " " << num(w);
        if (m.map.has_squares())
          for (double w : m.map.w2[j]) o << " " << num(w);
        o << "\n";
      }
    o << "end\n";
  }
  std::string body = o.str();
  char buf[48];
  std::snprintf(buf, sizeof buf, "checksum crc32 0x%08x\n", crc32_of(body));
  return body + buf;
}

ModelSpec parse_model(const std::string& text, const std::string& name) {
  return Parser(name).parse(text);
}

ModelSpec read_model_file(const std::string& path) {
  // Non-blocking open and a regular file only: a FIFO at the model path froze
  // the bridge (SIGTERM ignored), /dev/zero ate 1 GB (issue 18). The size cap
  // bounds the time a reload takes in the frame loop.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw ModelFileError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ModelFileError(path + ": not a regular file");
  }
  if (st.st_size > static_cast<off_t>(kMaxModelFileBytes)) {
    ::close(fd);
    throw ModelFileError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                         std::to_string(kMaxModelFileBytes) + " a model file may have");
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw ModelFileError(path + ": read failed: " + std::strerror(e));
    }
    if (n == 0) break;  // shrank while read: the parser finds it truncated
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(done);
  return parse_model(text, path);
}

void write_model_file(const std::string& path, const ModelSpec& spec) {
  if (std::string why = validate(spec); !why.empty())
    throw ModelFileError(path + ": refusing to write an invalid model: " + why);
  const std::string text = format_model(spec);
  // The file must load as written (the text form is what the bridge reads),
  // and the bridge must accept what it loads (the core's fixed-point ranges).
  try {
    const CompileResult core = compile(parse_model(text, path));
    if (!core.ok()) throw ModelFileError("the bridge's core refuses it: " + core.errors.front());
  } catch (const ModelFileError& e) {
    throw ModelFileError(path + ": refusing to write a model that would not load: " + e.what());
  }
  try {
    files::write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw ModelFileError(e.what());
  }
}

}  // namespace glovebridge::model
