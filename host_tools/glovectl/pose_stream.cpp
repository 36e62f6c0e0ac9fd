#include "pose_stream.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ext/stdio_filebuf.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "factories.hpp"
#include "glovebridge/hal/board.hpp"
#include "pipeline.hpp"

namespace glovebridge::glovectl {
namespace {

using nlohmann::json;

class JsonStream final : public PoseStream {
 public:
  JsonStream(const PoseStreamOptions& opt, std::vector<std::string> motions)
      : name_(opt.file == "-" ? "stdin" : opt.file),
        motions_(std::move(motions)),
        realtime_(opt.realtime && opt.file != "-") {
    if (opt.file != "-") {
      file_.open(opt.file);
      if (!file_) throw std::runtime_error(opt.file + ": cannot open");
      in_ = &file_;
    }
  }
  // Lines from a stream someone else owns (a reader's pipe), shown as they come.
  JsonStream(std::string name, std::vector<std::string> motions, std::istream& in)
      : name_(std::move(name)), motions_(std::move(motions)), realtime_(false), in_(&in) {}
  std::optional<hal::Pose> next() override {
    std::string line;
    while (std::getline(*in_, line)) {
      ++line_no_;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        hal::Pose p = parse_pose_line(line, motions_);
        pace(p);
        return p;
      } catch (const std::exception& e) {
        ++malformed_;
        std::cerr << "glovectl: " << name_ << ":" << line_no_ << ": " << e.what() << " (skipped)\n";
      }
    }
    return std::nullopt;
  }
  std::uint64_t malformed() const override { return malformed_; }

 private:
  // A file is shown at the pace it was recorded (its "t"); a pipe as it comes.
  void pace(const hal::Pose& p) {
    if (!realtime_ || p.t_us == 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (!started_) {
      started_ = true;
      t0_us_ = p.t_us;
      wall0_ = now;
      return;
    }
    const auto due = wall0_ + std::chrono::microseconds(p.t_us - t0_us_);
    if (p.t_us > t0_us_ && due > now) std::this_thread::sleep_until(due);
  }
  std::string name_;
  std::vector<std::string> motions_;
  bool realtime_;
  std::ifstream file_;
  std::istream* in_ = &std::cin;
  std::uint64_t line_no_ = 0, malformed_ = 0;
  bool started_ = false;
  std::uint64_t t0_us_ = 0;
  std::chrono::steady_clock::time_point wall0_;
};

// Single quotes for /bin/sh: the reader's arguments reach it as the user wrote them.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string self_exe() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error(std::string("/proc/self/exe: ") + std::strerror(errno));
  return std::string(buf, static_cast<std::size_t>(n));
}

// `glovectl hid|can --json ARGS` of this very program as a child: one decoder,
// one set of checks, whether a person reads the lines or the view draws them.
class ReaderStream final : public PoseStream {
 public:
  ReaderStream(const PoseStreamOptions& opt, std::vector<std::string> motions)
      : command_("glovectl " + opt.from + " --json") {
    std::string shell = shell_quote(self_exe()) + " " + opt.from + " --json";
    for (const std::string& a : opt.reader_args) {
      shell += " " + shell_quote(a);
      command_ += " " + a;
    }
    pipe_ = ::popen(shell.c_str(), "r");
    if (pipe_ == nullptr)
      throw std::runtime_error("cannot start '" + command_ + "': " + std::strerror(errno));
    buf_ = std::make_unique<__gnu_cxx::stdio_filebuf<char>>(pipe_, std::ios::in);
    in_ = std::make_unique<std::istream>(buf_.get());
    lines_ = std::make_unique<JsonStream>("glovectl " + opt.from, std::move(motions), *in_);
  }
  ~ReaderStream() override { close(); }
  std::optional<hal::Pose> next() override { return lines_->next(); }
  std::uint64_t malformed() const override { return lines_->malformed(); }
  std::string failure() override {
    const int status = close();
    if (status == 0) return "";
    if (WIFEXITED(status))
      return "'" + command_ + "' exited with status " + std::to_string(WEXITSTATUS(status));
    return "'" + command_ + "' ended abnormally";
  }

 private:
  int close() {
    if (pipe_ == nullptr) return status_;
    in_.reset();
    buf_.reset();  // a stdio_filebuf made from a FILE* leaves it open
    status_ = ::pclose(pipe_);
    pipe_ = nullptr;
    return status_;
  }
  std::string command_;  // as a person would type it, for messages
  FILE* pipe_ = nullptr;
  int status_ = 0;
  std::unique_ptr<__gnu_cxx::stdio_filebuf<char>> buf_;
  std::unique_ptr<std::istream> in_;
  std::unique_ptr<JsonStream> lines_;
};

class PlayStream final : public PoseStream {
 public:
  PlayStream(const PoseStreamOptions& opt, const model::ModelSpec& model)
      : board_(hal::parse_board("board view\nsource sim-play\n", "(glovectl view)")) {
    bridge::SourceOptions sopt;
    sopt.play_file = opt.file;
    sopt.fast = !opt.realtime;
    sopt.noise_deg = 0;
    pipe_ = std::make_unique<bridge::Pipeline>(bridge::make_source(board_, model, clock_, sopt),
                                               model, false);
    pipe_->add_sink(std::make_unique<Catch>(*this));
  }
  std::optional<hal::Pose> next() override {
    have_ = false;
    while (!have_) {
      if (!pipe_->turn(100)) return std::nullopt;
    }
    return pose_;
  }

 private:
  struct Catch final : hal::PoseSink {
    explicit Catch(PlayStream& s) : s_(s) {}
    void publish(const hal::Pose& p) override {
      s_.pose_ = p;
      s_.have_ = true;
    }
    hal::SinkStats stats() const override { return {}; }
    std::string describe() const override { return "glovectl"; }
    PlayStream& s_;
  };
  hal::Board board_;
  hal::MonotonicClock clock_;
  std::unique_ptr<bridge::Pipeline> pipe_;
  hal::Pose pose_{};
  bool have_ = false;
};

}  // namespace

hal::Pose parse_pose_line(const std::string& line, const std::vector<std::string>& motions) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error("not a JSON object");
  hal::Pose p;
  if (j.contains("seq") && j["seq"].is_number_unsigned()) p.seq = j["seq"].get<std::uint32_t>();
  if (j.contains("t") && j["t"].is_number() && j["t"].get<double>() >= 0)
    p.t_us = static_cast<std::uint64_t>(j["t"].get<double>() * 1e6);
  if (j.contains("status") && j["status"].is_number_unsigned())
    p.status = static_cast<std::uint8_t>(j["status"].get<unsigned>());
  // A two-glove bridge's lines say their hand (absent: the right hand).
  if (j.contains("hand")) {
    if (j["hand"] == "left")
      p.hand = core::Hand::left;
    else if (j["hand"] != "right")
      throw std::runtime_error("\"hand\" is not \"left\" or \"right\"");
  }
  if (!j.contains("angles")) throw std::runtime_error("no \"angles\"");
  const json& a = j["angles"];
  if (a.is_array()) {
    if (a.size() != hal::kJoints) throw std::runtime_error("\"angles\" needs 15 numbers");
    for (int k = 0; k < hal::kJoints; ++k) {
      if (!a[k].is_number())
        throw std::runtime_error("angle " + std::to_string(k) + " is not a number");
      p.angle_deg[k] = a[k].get<float>();
    }
  } else if (a.is_object()) {
    for (int k = 0; k < hal::kJoints; ++k) {
      const auto it = a.find(model::kJointNames[k]);
      if (it == a.end() || !it->is_number())
        throw std::runtime_error(std::string("angle ") + model::kJointNames[k] + " missing");
      p.angle_deg[k] = it->get<float>();
    }
  } else {
    throw std::runtime_error("\"angles\" is neither an array nor an object");
  }
  if (j.contains("ratios")) {
    const json& r = j["ratios"];
    if (r.is_array()) {
      for (std::size_t k = 0; k < r.size() && k < hal::kMaxMotionsOut; ++k)
        if (r[k].is_number()) p.ratio[k] = r[k].get<float>(), p.motion_count = k + 1;
    } else if (r.is_object()) {
      // glovebridge's lines name the motions: put them where the model has them.
      for (std::size_t k = 0; k < motions.size() && k < hal::kMaxMotionsOut; ++k) {
        const auto it = r.find(motions[k]);
        if (it != r.end() && it->is_number()) p.ratio[k] = it->get<float>();
      }
      p.motion_count =
          static_cast<std::uint8_t>(std::min<std::size_t>(motions.size(), hal::kMaxMotionsOut));
    }
  }
  return p;
}

void add_pose_source_options(CLI::App* cmd, PoseSourceArgs& a) {
  cmd->add_option("--from", a.from,
                  "json: JSON lines (glovebridge's, or glovectl hid/can --json); "
                  "play: a joint CSV through the simulated glove and the estimator; "
                  "hid / can: glovectl hid / can --json with the --reader options")
      ->check(CLI::IsMember({"json", "play", "hid", "can"}));
  cmd->add_option("file", a.file, "the file to read; '-' = stdin (json)");
  cmd->add_option("--reader", a.reader,
                  "--from hid|can: the reader's options, as one string (e.g. \"--device "
                  "/dev/hidraw3\", \"--iface can0\", \"--file reports.bin\"; see glovectl hid "
                  "--help and glovectl can --help)");
}

PoseStreamOptions pose_stream_options(const PoseSourceArgs& a, bool realtime) {
  const bool child = a.from == "hid" || a.from == "can";
  if (child && a.file != "-")
    throw std::invalid_argument("--from " + a.from + " reads through glovectl " + a.from +
                                ": give its options with --reader, not a file");
  if (!child && !a.reader.empty())
    throw std::invalid_argument("--reader is only for --from hid|can");
  PoseStreamOptions o{a.from, a.file, realtime, {}};
  std::istringstream words(a.reader);
  for (std::string w; words >> w;) o.reader_args.push_back(w);
  return o;
}

std::unique_ptr<PoseStream> open_pose_stream(const PoseStreamOptions& opt,
                                             const model::ModelSpec& model) {
  std::vector<std::string> names;
  for (const auto& m : model.motions) names.push_back(m.name);
  if (opt.from == "json") return std::make_unique<JsonStream>(opt, names);
  if (opt.from == "play") return std::make_unique<PlayStream>(opt, model);
  if (opt.from == "hid" || opt.from == "can") return std::make_unique<ReaderStream>(opt, names);
  throw std::runtime_error("--from " + opt.from + ": expected json, play, hid or can");
}

}  // namespace glovebridge::glovectl
