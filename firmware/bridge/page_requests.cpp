#include "page_requests.hpp"

#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/hal/outputs/web_codec.hpp"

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

bool run_page_requests(hal::BoardActions& actions, BoardIo& io, std::uint64_t now_us) {
  const auto requests = actions.take();
  for (const hal::BoardActions::Request r : requests) {
    if (r == hal::BoardActions::Request::start)
      io.start("web page");
    else if (r == hal::BoardActions::Request::next)
      io.next("web page: next step", now_us);
    else
      io.abort("stopped from the web page");
  }
  return !requests.empty();
}

std::string calibration_state_json(const BoardIo::State& st,
                                   const std::vector<AppliedCalibration>& applied) {
  std::string s = std::string("{\"running\":") + (st.running ? "true" : "false");
  s += ",\"step\":" + std::to_string(st.step) + ",\"steps\":" + std::to_string(st.steps);
  s += ",\"phase\":";
  hal::outputs::append_json_string(s, st.phase);
  s += ",\"prompt\":";
  hal::outputs::append_json_string(s, st.prompt);
  s += ",\"error\":";
  hal::outputs::append_json_string(s, st.error);
  // How the last one ended: failed or stopped (BoardIo), else as applied.
  std::string outcome = st.outcome;
  if (outcome.empty())
    for (const auto& a : applied) outcome += (outcome.empty() ? "" : " ") + a.said;
  s += ",\"outcome\":";
  hal::outputs::append_json_string(s, outcome);
  s += ",\"hands\":[";
  for (std::size_t i = 0; i < applied.size() && st.outcome.empty(); ++i) {
    if (i) s += ',';
    s += "{\"hand\":";
    hal::outputs::append_json_string(s, applied[i].hand);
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
