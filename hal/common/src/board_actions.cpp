#include "glovebridge/hal/board_actions.hpp"

namespace glovebridge::hal {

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

bool BoardActions::running() const {
  std::lock_guard lk(m_);
  return running_;
}

}  // namespace glovebridge::hal
