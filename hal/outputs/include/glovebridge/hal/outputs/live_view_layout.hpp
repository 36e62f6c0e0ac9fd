#pragma once
// What the terminal live view shows, laid out for a terminal of a given size:
// text only (live_view.cpp puts it on the screen). Every line is at most the
// terminal's width, so nothing wraps.
//
// At 60 x 20 and above (kFullColumns x kFullRows), the full view: a header
// (title, frame number, the web view's address when it is on), then for each
// hand its glove status, the recognised gesture and OpenGloves' grab / pinch /
// trigger, every joint's angle with a bar, and the mix by key motion (the
// model's motions are KEY/VARIANT: a key motion's share is the sum of its
// variants', docs/ACCURACY.md, and its leading variant is named). Two hands
// side by side when the width holds two 60-column blocks, else one above the
// other. When the terminal is smaller, or the view does not fit it (a model
// with more key motions than rows), one compact line instead.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/pose.hpp"

namespace glovebridge::hal::outputs {

inline constexpr int kFullColumns = 60;
inline constexpr int kFullRows = 20;

// A key motion's share of the mix: its variants' ratios summed, and the
// variant with the largest ratio (the first of equals).
struct KeyMotionShare {
  std::string key;
  std::string leading_variant;  // empty when the key motion's only variant is the key itself
  double share = 0;
};
// The mix of `pose` by key motion, in the order each key first appears in
// `motions` (so the lines do not jump about as the mix changes).
std::vector<KeyMotionShare> mix_by_key_motion(const hal::Pose& pose,
                                              const std::vector<std::string>& motions);

struct LiveViewContent {
  std::string title;    // "glovebridge sim"
  std::string web_url;  // empty: no web view
  std::vector<std::string> motions;
  // The hands the board has gloves for, and the last pose of each (none yet:
  // "waiting for the glove").
  std::vector<core::Hand> hands;
  std::array<std::optional<hal::Pose>, core::kMaxHands> last;
};

struct LiveViewFrame {
  bool compact = false;
  std::vector<std::string> lines;  // each at most `columns` characters
};

// The view for a terminal of `columns` x `rows`; `full_allowed` false (a
// terminal that cannot move the cursor) gives the compact line whatever the size.
LiveViewFrame layout_live_view(const LiveViewContent& content, int columns, int rows,
                               bool full_allowed = true);

// The compact line alone, at most `columns` characters.
std::string compact_live_line(const LiveViewContent& content, int columns);

}  // namespace glovebridge::hal::outputs
