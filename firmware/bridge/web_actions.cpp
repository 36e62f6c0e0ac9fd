#include "web_actions.hpp"

#include "glovebridge/hal/number_text.hpp"
#include "web_codec.hpp"

namespace glovebridge::bridge {

std::string BoardActions::post(Request r) {
  std::lock_guard lk(m_);
  // A start waiting to be taken counts as running (two quick clicks).
  bool running = running_;
  for (const Request w : waiting_)
    running = w == Request::start ? true : w == Request::abort ? false : running;
  if (r == Request::start && running) return "a calibration is running: finish or stop it first";
  if (r != Request::start && !running) return "no calibration is running: start one first";
  if (waiting_.size() >= kMaxWaiting) return "too many requests waiting: try again";
  waiting_.push_back(r);
  return "";
}

std::vector<BoardActions::Request> BoardActions::take() {
  std::lock_guard lk(m_);
  std::vector<Request> out;
  out.swap(waiting_);
  return out;
}

void BoardActions::publish(std::string state_json, bool running) {
  std::lock_guard lk(m_);
  state_ = std::move(state_json);
  running_ = running;
}

std::string BoardActions::state_json() const {
  std::lock_guard lk(m_);
  return state_;
}

}  // namespace glovebridge::bridge

namespace glovebridge::bridge {
namespace {

void append_numbers(std::string& s, const std::array<double, model::kFingers>& v) {
  s += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ',';
    hal::append_fixed(s, v[i], 4);
  }
  s += ']';
}

}  // namespace

void run_page_requests(BoardActions& actions, BoardIo& io, std::uint64_t now_us) {
  for (const BoardActions::Request r : actions.take()) {
    if (r == BoardActions::Request::start)
      io.start("web page");
    else if (r == BoardActions::Request::next)
      io.next("web page: next step", now_us);
    else
      io.abort("stopped from the web page");
  }
}

std::string calibration_state_json(const BoardIo::State& st,
                                   const std::vector<AppliedCalibration>& applied) {
  std::string s = std::string("{\"running\":") + (st.running ? "true" : "false");
  s += ",\"step\":" + std::to_string(st.step) + ",\"steps\":" + std::to_string(st.steps);
  s += ",\"phase\":";
  append_json_string(s, st.phase);
  s += ",\"prompt\":";
  append_json_string(s, st.prompt);
  s += ",\"error\":";
  append_json_string(s, st.error);
  // How the last one ended: failed or stopped (BoardIo), else as applied.
  std::string outcome = st.outcome;
  if (outcome.empty())
    for (const auto& a : applied) outcome += (outcome.empty() ? "" : " ") + a.said;
  s += ",\"outcome\":";
  append_json_string(s, outcome);
  s += ",\"hands\":[";
  for (std::size_t i = 0; i < applied.size() && st.outcome.empty(); ++i) {
    if (i) s += ',';
    s += "{\"hand\":";
    append_json_string(s, applied[i].hand);
    s += ",\"gain\":";
    append_numbers(s, applied[i].cal.gain);
    s += ",\"offset\":";
    append_numbers(s, applied[i].cal.offset);
    s += '}';
  }
  s += "]}";
  return s;
}

}  // namespace glovebridge::bridge
