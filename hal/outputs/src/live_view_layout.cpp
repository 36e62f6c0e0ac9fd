#include "glovebridge/hal/outputs/live_view_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::hal::outputs {
namespace {

constexpr int kSideGap = 3;       // " | " between two hands side by side
constexpr int kMaxBar = 20;       // a joint's bar, at most
constexpr int kMixGap = 2;        // between two key motions on one line
constexpr int kMaxKeyWidth = 10;  // a key motion's name, cut beyond this

// s cut or padded to exactly `width` characters.
std::string fit(std::string s, int width) {
  s.resize(static_cast<std::size_t>(std::max(width, 0)), ' ');
  return s;
}

// s cut to at most `width` characters (not padded).
std::string cut(std::string s, int width) {
  if (static_cast<int>(s.size()) > width) s.resize(static_cast<std::size_t>(std::max(width, 0)));
  return s;
}

std::string bar(double value, double full, int width) {
  if (!std::isfinite(value)) value = 0;
  const int n = static_cast<int>(std::lround(std::clamp(value / full, 0.0, 1.0) * width));
  return std::string(static_cast<std::size_t>(n), '#') +
         std::string(static_cast<std::size_t>(width - n), '.');
}

std::string status_words(std::uint8_t status) {
  std::string st;
  if (status & hal::kStatusSourceOk) st += " glove-ok";
  if (status & hal::kStatusSourceLost) st += " GLOVE-LOST";
  if (status & hal::kStatusCalibrating) st += " calibrating";
  if (status & hal::kStatusClamped) st += " clamped";
  if (status & hal::kStatusDefaultModel) st += " default-model";
  return st;
}

std::string gesture_text(const hal::Pose& p) {
  std::string s = "gesture ";
  s += p.gesture < 0 ? std::string("-") : std::to_string(p.gesture);
  s += p.buttons & hal::kButtonGrab ? "  grab yes" : "  grab no";
  s += p.buttons & hal::kButtonPinch ? "  pinch yes" : "  pinch no";
  s += p.buttons & hal::kButtonTrigger ? "  trigger yes" : "  trigger no";
  return s;
}

// One finger: "index  mcp  45.0 ####..  pip ..." with bars of `bar_width`.
std::string finger_line(const hal::Pose& p, int f, int bar_width) {
  static const char* kSlotNames[2][3] = {{"cmc", "mcp", "ip "}, {"mcp", "pip", "dip"}};
  std::string s = fit(core::kFingerNames[static_cast<std::size_t>(f)], 6);
  for (int k = 0; k < 3; ++k) {
    // Shown in -999.9..999.9 so the column never widens.
    const double a = std::clamp(
        static_cast<double>(p.angle_deg[static_cast<std::size_t>(f * 3 + k)]), -999.9, 999.9);
    char num[16];
    std::snprintf(num, sizeof num, "%6.1f", std::isfinite(a) ? a : 0.0);
    s += std::string(" ") + kSlotNames[f == 0 ? 0 : 1][k] + " " + num + " " +
         bar(a, 110.0, bar_width);
  }
  return s;
}
// A finger line's width for bars of width b: name 6, three of " slot angle bar".
constexpr int finger_width(int b) { return 6 + 3 * (1 + 3 + 1 + 6 + 1 + b); }

// One key motion in a cell of `width`: "> harness  62% ####.... untied".
std::string mix_cell(const KeyMotionShare& k, bool leading, int key_width, int width) {
  std::string s = leading ? "> " : "  ";
  s += fit(cut(k.key, kMaxKeyWidth), key_width);
  char pct[8];
  std::snprintf(pct, sizeof pct, " %3.0f%%", std::clamp(k.share, 0.0, 1.0) * 100.0);
  s += pct;
  // The variant without its key's prefix ("harness_untied" -> "untied"), and
  // the bar in what it leaves (3 to 10 characters).
  std::string variant = k.leading_variant;
  if (variant.size() > k.key.size() + 1 && variant.compare(0, k.key.size(), k.key) == 0 &&
      (variant[k.key.size()] == '_' || variant[k.key.size()] == '-'))
    variant.erase(0, k.key.size() + 1);
  const int rest = width - static_cast<int>(s.size()) - 1;
  const int room = variant.empty() ? rest : rest - 1 - static_cast<int>(variant.size());
  const int bar_width = std::clamp(room, std::min(3, rest), 10);
  if (bar_width > 0) s += " " + bar(k.share, 1.0, bar_width);
  if (!variant.empty()) s += " " + variant;
  return fit(s, width);
}

// How one hand's block is packed: mix cells per line and whether the gesture
// gets its own line.
struct Packing {
  int per_line = 1;
  bool gesture_line = true;
};

std::vector<std::string> hand_block(const LiveViewContent& c, core::Hand hand, int width,
                                    const Packing& pk) {
  std::vector<std::string> out;
  const auto& last = c.last[static_cast<std::size_t>(hand)];
  const std::string name = std::string(core::hand_name(hand)) + " hand";
  if (!last) {
    out.push_back(fit(name + ": waiting for the glove", width));
    return out;
  }
  const hal::Pose& p = *last;
  if (pk.gesture_line) {
    out.push_back(fit(name + ":" + status_words(p.status), width));
    out.push_back(fit(gesture_text(p), width));
  } else {
    out.push_back(fit(name + ":" + status_words(p.status) + "  " + gesture_text(p), width));
  }
  const int b = std::clamp((width - finger_width(0)) / 3, 0, kMaxBar);
  for (int f = 0; f < core::kFingers; ++f) out.push_back(fit(finger_line(p, f, b), width));
  const auto mix = mix_by_key_motion(p, c.motions);
  if (mix.empty()) {
    out.push_back(fit("mix: baseline (one motion)", width));
    return out;
  }
  std::size_t top = 0;
  int key_width = 0;
  for (std::size_t m = 0; m < mix.size(); ++m) {
    if (mix[m].share > mix[top].share) top = m;
    key_width = std::max(key_width,
                         static_cast<int>(std::min<std::size_t>(mix[m].key.size(), kMaxKeyWidth)));
  }
  const int cell = (width - (pk.per_line - 1) * kMixGap) / pk.per_line;
  for (std::size_t m = 0; m < mix.size(); m += static_cast<std::size_t>(pk.per_line)) {
    std::string line;
    for (std::size_t k = m; k < std::min(mix.size(), m + static_cast<std::size_t>(pk.per_line));
         ++k) {
      if (k > m) line += std::string(kMixGap, ' ');
      line += mix_cell(mix[k], k == top, key_width, cell);
    }
    out.push_back(fit(line, width));
  }
  return out;
}

// Blocks placed side by side (`side`) or one above the other under a header.
std::vector<std::string> arrange(const std::string& header,
                                 const std::vector<std::vector<std::string>>& blocks, bool side,
                                 int block_width) {
  std::vector<std::string> lines{header};
  if (!side) {
    for (const auto& b : blocks) lines.insert(lines.end(), b.begin(), b.end());
    return lines;
  }
  std::size_t rows = 0;
  for (const auto& b : blocks) rows = std::max(rows, b.size());
  for (std::size_t r = 0; r < rows; ++r) {
    std::string line;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      if (k) line += " | ";
      line += r < blocks[k].size() ? blocks[k][r]
                                   : std::string(static_cast<std::size_t>(block_width), ' ');
    }
    lines.push_back(line);
  }
  return lines;
}

std::uint32_t latest_frame(const LiveViewContent& c) {
  std::uint32_t n = 0;
  for (const auto& p : c.last)
    if (p) n = std::max(n, p->seq);
  return n;
}

// Trailing blanks go: a line is what it shows (and fit() padded the blocks).
std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

std::vector<KeyMotionShare> mix_by_key_motion(const hal::Pose& pose,
                                              const std::vector<std::string>& motions) {
  std::vector<KeyMotionShare> out;
  std::vector<double> leading_ratio;
  const int count = std::min<int>(pose.motion_count, hal::kMaxMotionsOut);
  for (int m = 0; m < count; ++m) {
    const std::string name = m < static_cast<int>(motions.size())
                                 ? motions[static_cast<std::size_t>(m)]
                                 : "motion" + std::to_string(m);
    const std::size_t slash = name.find('/');
    const std::string key = name.substr(0, slash);
    const std::string variant = slash == std::string::npos ? key : name.substr(slash + 1);
    const double r = std::isfinite(pose.ratio[static_cast<std::size_t>(m)])
                         ? pose.ratio[static_cast<std::size_t>(m)]
                         : 0.0;
    auto it =
        std::find_if(out.begin(), out.end(), [&](const KeyMotionShare& k) { return k.key == key; });
    if (it == out.end()) {
      out.push_back({key, variant == key ? std::string() : variant, r});
      leading_ratio.push_back(r);
      continue;
    }
    it->share += r;
    const std::size_t i = static_cast<std::size_t>(it - out.begin());
    if (r > leading_ratio[i]) {
      leading_ratio[i] = r;
      it->leading_variant = variant == key ? std::string() : variant;
    }
  }
  return out;
}

std::string compact_live_line(const LiveViewContent& c, int columns) {
  std::string s = c.title + " frame " + std::to_string(latest_frame(c));
  for (const core::Hand h : c.hands) {
    const auto& p = c.last[static_cast<std::size_t>(h)];
    s += std::string(" | ") + (h == core::Hand::left ? "L" : "R");
    if (!p) {
      s += " waiting";
      continue;
    }
    s += p->status & hal::kStatusSourceLost ? " LOST"
                                            : (p->status & hal::kStatusSourceOk ? " ok" : " -");
    const auto mix = mix_by_key_motion(*p, c.motions);
    std::size_t top = 0;
    for (std::size_t m = 0; m < mix.size(); ++m)
      if (mix[m].share > mix[top].share) top = m;
    if (!mix.empty()) {
      char pct[8];
      std::snprintf(pct, sizeof pct, " %.0f%%", std::clamp(mix[top].share, 0.0, 1.0) * 100.0);
      s += " " + mix[top].key + pct;
    }
    s += " g" + (p->gesture < 0 ? std::string("-") : std::to_string(p->gesture));
    if (p->buttons & hal::kButtonGrab) s += " grab";
    if (p->buttons & hal::kButtonPinch) s += " pinch";
  }
  if (!c.web_url.empty()) s += " | " + c.web_url;
  return cut(s, columns);
}

LiveViewFrame layout_live_view(const LiveViewContent& c, int columns, int rows, bool full_allowed) {
  LiveViewFrame frame;
  std::string header = c.title + "   frame " + std::to_string(latest_frame(c));
  if (!c.web_url.empty()) header += "   web " + c.web_url;
  header = cut(header, columns);
  if (full_allowed && columns >= kFullColumns && rows >= kFullRows) {
    const bool side = c.hands.size() > 1 && columns >= 2 * kFullColumns + kSideGap;
    const int n = static_cast<int>(c.hands.size());
    const int width = side ? (columns - (n - 1) * kSideGap) / n : columns;
    // The roomiest packing that fits the rows: one key motion a line, then
    // two, three; then the gesture on the status line.
    for (const bool gesture_line : {true, false}) {
      for (int per_line = 1; per_line <= 3; ++per_line) {
        std::vector<std::vector<std::string>> blocks;
        for (const core::Hand h : c.hands)
          blocks.push_back(hand_block(c, h, width, {per_line, gesture_line}));
        std::vector<std::string> lines = arrange(header, blocks, side, width);
        if (static_cast<int>(lines.size()) > rows) continue;
        for (auto& l : lines) l = trimmed(cut(l, columns));
        frame.lines = std::move(lines);
        return frame;
      }
    }
  }
  frame.compact = true;
  frame.lines.push_back(compact_live_line(c, columns));
  return frame;
}

}  // namespace glovebridge::hal::outputs
