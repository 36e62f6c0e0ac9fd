#include "live_view.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>

#include "glovebridge/model/model_spec.hpp"
#include "json_sink.hpp"

namespace glovebridge::bridge {
namespace {

std::string bar(double value, double full, int width) {
  const int n = static_cast<int>(std::lround(std::clamp(value / full, 0.0, 1.0) * width));
  return std::string(static_cast<std::size_t>(n), '#') +
         std::string(static_cast<std::size_t>(width - n), '.');
}

}  // namespace

std::string render_live_view(const hal::Pose& p, const std::vector<std::string>& motions,
                             const std::string& title) {
  static const char* kSlotNames[2][3] = {{"cmc", "mcp", "ip "}, {"mcp", "pip", "dip"}};
  std::string s = title + "   frame " + std::to_string(p.seq) + "\n";
  char line[160];
  for (int f = 0; f < model::kFingers; ++f) {
    std::snprintf(line, sizeof line, "%-7s", model::kFingerNames[f]);
    s += line;
    for (int k = 0; k < 3; ++k) {
      const double a = p.angle_deg[f * 3 + k];
      std::snprintf(line, sizeof line, " %s %6.1f %s", kSlotNames[f == 0 ? 0 : 1][k], a,
                    bar(a, 110.0, 10).c_str());
      s += line;
    }
    s += "\n";
  }
  s += "mix   ";
  for (int m = 0; m < p.motion_count; ++m) {
    const std::string name = m < static_cast<int>(motions.size()) ? motions[m] : "?";
    std::snprintf(line, sizeof line, " %s %3.0f%% %s", name.c_str(), p.ratio[m] * 100.0,
                  bar(p.ratio[m], 1.0, 8).c_str());
    s += line;
  }
  if (p.motion_count == 0) s += " (baseline: one motion)";
  // The recognised motion: the largest ratio (the first of equals).
  int top = -1;
  for (int m = 0; m < p.motion_count; ++m)
    if (top < 0 || p.ratio[m] > p.ratio[top]) top = m;
  if (top >= 0)
    s += "  -> " + (top < static_cast<int>(motions.size()) ? motions[top] : std::string("?"));
  s += "\n";
  std::string st;
  if (p.status & hal::kStatusSourceOk) st += " glove-ok";
  if (p.status & hal::kStatusSourceLost) st += " GLOVE-LOST";
  if (p.status & hal::kStatusCalibrating) st += " calibrating";
  if (p.status & hal::kStatusClamped) st += " clamped";
  if (p.status & hal::kStatusDefaultModel) st += " default-model";
  s += "status" + st + "\n";
  return s;
}

LiveView::LiveView(std::FILE* out, std::vector<std::string> motion_names, std::string title)
    : out_(out), motions_(std::move(motion_names)), title_(std::move(title)) {}

LiveView::~LiveView() {
  if (drawn_ && !closed_) std::fputs("\n", out_);
}

void LiveView::publish(const hal::Pose& pose) {
  if (closed_) {
    ++stats_.dropped;
    return;
  }
  // Draw at most every 50 ms of glove time; the rest are not shown.
  if (drawn_ && pose.t_us < last_draw_us_ + 50000 && pose.t_us >= last_draw_us_) {
    ++stats_.dropped;
    return;
  }
  last_draw_us_ = pose.t_us;
  const std::string text = render_live_view(pose, motions_, title_);
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  if (drawn_) std::fprintf(out_, "\x1b[%dA", lines);  // back to the top of the view
  std::string out;
  for (char c : text) {
    if (c == '\n') out += "\x1b[K";  // clear what is left of the old line
    out += c;
  }
  errno = 0;
  if (std::fputs(out.c_str(), out_) < 0 || std::fflush(out_) != 0) {
    ++stats_.errors;
    closed_ = output_gone(out_, errno, "live view");
    return;
  }
  drawn_ = true;
  ++stats_.sent;
}

}  // namespace glovebridge::bridge
