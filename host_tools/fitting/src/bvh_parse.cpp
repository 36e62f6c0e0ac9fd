// The BVH text format: HIERARCHY (ROOT / JOINT blocks with OFFSET, CHANNELS,
// End Site), then MOTION (Frames, Frame Time, one line of numbers a frame).
#include <charconv>
#include <cmath>
#include <sstream>

#include "glovebridge/fitting/bvh.hpp"

namespace glovebridge::fitting {
namespace {

struct Lines {
  std::istringstream in;
  std::string path;
  int number = 0;
  bool next(std::vector<std::string>& words) {
    std::string line;
    while (std::getline(in, line)) {
      ++number;
      words.clear();
      std::istringstream w(line);
      for (std::string s; w >> s;) words.push_back(s);
      if (!words.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw sim::RecordingError(path + ":" + std::to_string(number) + ": " + why);
  }
  double number_of(const std::string& word) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(v))
      fail("'" + word + "' is not a number");
    return v;
  }
};

char channel_code(const std::string& name, const Lines& lines) {
  if (name.size() == 9 && name.compare(1, 8, "rotation") == 0 && name[0] >= 'X' && name[0] <= 'Z')
    return name[0];
  if (name.size() == 9 && name.compare(1, 8, "position") == 0 && name[0] >= 'X' && name[0] <= 'Z')
    return static_cast<char>(name[0] - 'X' + 'x');
  lines.fail("unknown channel '" + name + "'");
}

Eigen::Vector3d offset_of(const std::vector<std::string>& w, const Lines& lines) {
  if (w.size() != 4) lines.fail("OFFSET needs 3 numbers");
  return {lines.number_of(w[1]), lines.number_of(w[2]), lines.number_of(w[3])};
}

// Reads the hierarchy up to MOTION: joints, their offsets and channels.
void read_hierarchy(Lines& lines, Bvh& bvh, int& columns) {
  std::vector<std::string> w;
  if (!lines.next(w) || w[0] != "HIERARCHY") lines.fail("expected HIERARCHY");
  std::vector<int> open;  // the joint of each open brace; -2 for an End Site
  int pending = -1;       // the joint or End Site ('-2') whose brace comes next
  bool pending_set = false;
  while (lines.next(w)) {
    if (w[0] == "ROOT" || w[0] == "JOINT") {
      if (w.size() != 2) lines.fail(w[0] + " needs a name");
      if ((w[0] == "ROOT") != open.empty()) lines.fail(w[0] + " " + w[1] + " in the wrong place");
      BvhJoint j;
      j.name = w[1];
      j.parent = open.empty() ? -1 : open.back();
      if (j.parent == -2) lines.fail("a joint inside an End Site");
      bvh.joints.push_back(j);
      pending = static_cast<int>(bvh.joints.size()) - 1;
      pending_set = true;
    } else if (w[0] == "End") {
      if (open.empty() || open.back() < 0) lines.fail("End Site outside a joint");
      pending = -2;
      pending_set = true;
    } else if (w[0] == "{") {
      if (!pending_set) lines.fail("'{' without ROOT, JOINT or End Site");
      open.push_back(pending);
      pending_set = false;
    } else if (w[0] == "}") {
      if (open.empty()) lines.fail("unmatched '}'");
      open.pop_back();
    } else if (w[0] == "OFFSET") {
      if (open.empty()) lines.fail("OFFSET outside a joint");
      if (open.back() == -2)
        bvh.joints[open[open.size() - 2]].end_site = offset_of(w, lines);
      else
        bvh.joints[open.back()].offset = offset_of(w, lines);
    } else if (w[0] == "CHANNELS") {
      if (open.empty() || open.back() < 0) lines.fail("CHANNELS outside a joint");
      BvhJoint& j = bvh.joints[open.back()];
      if (w.size() < 2 || lines.number_of(w[1]) != static_cast<double>(w.size() - 2))
        lines.fail("CHANNELS: the count does not match the names");
      j.first_column = columns;
      for (std::size_t k = 2; k < w.size(); ++k) j.channels += channel_code(w[k], lines);
      columns += static_cast<int>(j.channels.size());
    } else if (w[0] == "MOTION") {
      if (!open.empty()) lines.fail("MOTION before the hierarchy's last '}'");
      if (bvh.joints.empty()) lines.fail("no joints");
      return;
    } else {
      lines.fail("unexpected '" + w[0] + "'");
    }
  }
  lines.fail("no MOTION section");
}

}  // namespace

Bvh parse_bvh(const std::string& text, const std::string& path) {
  Lines lines{std::istringstream(text), path};
  Bvh bvh;
  bvh.path = path;
  int columns = 0;
  read_hierarchy(lines, bvh, columns);
  std::vector<std::string> w;
  if (!lines.next(w) || w.size() != 2 || w[0] != "Frames:") lines.fail("expected 'Frames: N'");
  const double frames = lines.number_of(w[1]);
  if (frames < 1 || frames > 1e7 || frames != std::floor(frames))
    lines.fail("Frames must be a whole number from 1 to 10000000");
  if (!lines.next(w) || w.size() != 3 || w[0] != "Frame" || w[1] != "Time:")
    lines.fail("expected 'Frame Time: SECONDS'");
  bvh.frame_time = lines.number_of(w[2]);
  if (!(bvh.frame_time > 0 && bvh.frame_time < 10)) lines.fail("Frame Time must be 0 to 10 s");
  bvh.frames.reserve(static_cast<std::size_t>(frames));
  while (lines.next(w)) {
    if (bvh.frames.empty()) bvh.first_frame_line = lines.number;
    if (static_cast<int>(w.size()) != columns)
      lines.fail(std::to_string(w.size()) + " values, the hierarchy has " +
                 std::to_string(columns) + " channels");
    std::vector<double> f(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) f[k] = lines.number_of(w[k]);
    bvh.frames.push_back(std::move(f));
  }
  if (bvh.frames.size() != static_cast<std::size_t>(frames))
    lines.fail("Frames: " + std::to_string(static_cast<long>(frames)) + ", but " +
               std::to_string(bvh.frames.size()) + " frame lines");
  return bvh;
}

}  // namespace glovebridge::fitting
