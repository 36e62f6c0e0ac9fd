#include "board_io.hpp"

#include <iostream>

#include "glovebridge/calibration/calibration_flow.hpp"
#include "glovebridge/hal/inputs/button_led.hpp"
#include "glovebridge/hal/inputs/source_factory.hpp"

namespace glovebridge::bridge {

BoardIo::BoardIo(const hal::Board& board, MotionNames motions) {
  bool with_motions = true;  // `set calibrate_motions=yes|no` (refused with its line otherwise)
  for (const hal::BoardEntry* e : board.all("set"))
    with_motions = e->get_bool("calibrate_motions", with_motions);
  if (with_motions) motions_ = std::move(motions);
  const auto sources = board.sources();
  hands_ = sources.size() < 2 ? 1 : 2;
  for (int h = 0; h < hands_; ++h)
    hand_names_[h] = core::hand_name(hal::source_hand(*sources[static_cast<std::size_t>(h)]));
  for (const hal::BoardEntry* e : board.all("gpio")) {
    if (e->type == "button") {
      button_ = hal::inputs::make_gpio_button(*e);
      std::cerr << "glovebridge: button on " << button_->describe() << "\n";
    } else if (e->type == "led") {
      led_ = hal::inputs::make_gpio_led(*e);
      std::cerr << "glovebridge: status LED on " << led_->describe() << "\n";
    } else {
      throw hal::BoardError(e->where() + ": gpio role '" + e->type + "' is not button or led");
    }
  }
  driver_ = std::make_unique<hal::inputs::LedDriver>(led_.get());
}

BoardIo::BoardIo(std::unique_ptr<hal::inputs::Button> button, std::vector<std::string> hand_names,
                 MotionNames motions)
    : button_(std::move(button)), motions_(std::move(motions)) {
  hands_ = hand_names.size() < 2 ? 1 : 2;
  for (int h = 0; h < hands_ && h < static_cast<int>(hand_names.size()); ++h)
    hand_names_[h] = hand_names[static_cast<std::size_t>(h)];
  driver_ = std::make_unique<hal::inputs::LedDriver>(nullptr);
}

BoardIo::~BoardIo() {
  if (led_) led_->set(false);  // leave the LED dark, the lines are released after
}

void BoardIo::begin(const char* who) {
  // The presses and prompts are shared, so two hands capture motions only
  // when their models name the same ones in the same order (else a hand
  // would file the other's prompted grasps under its own names).
  std::vector<std::string> names[2];
  for (int h = 0; h < hands_; ++h)
    if (motions_) names[h] = motions_(h);
  if (hands_ == 2 && names[0] != names[1]) {
    std::cerr << "glovebridge: the two hands' models have different motions: the button "
                 "calibrates eq. 4 alone (capture each hand's motions with glovectl, "
                 "docs/PERSONAL_MODEL.md)\n";
    names[0].clear();
    names[1].clear();
  }
  for (int h = 0; h < hands_; ++h) {
    calibration::CalibrationOptions o;
    o.motions = names[h];
    flows_[h] = std::make_unique<calibration::CalibrationFlow>(o);
  }
  outcome_.clear();
  std::cerr << "glovebridge: " << who << ": calibration started"
            << (hands_ == 2 ? " (both hands)" : "") << "\n";
}

void BoardIo::press_all(std::uint64_t now_us) {
  // The press at the loop's clock, the one tick() and the frames use
  // (a GPIO event's own stamp may be another clock's).
  for (auto& fl : flows_)
    if (fl) fl->press(now_us);
}

bool BoardIo::start(const char* who) {
  if (calibrating()) return false;
  begin(who);
  return true;
}

bool BoardIo::next(const char* who, std::uint64_t now_us) {
  if (!calibrating()) return false;
  std::cerr << "glovebridge: " << who << " (calibration step " << lead()->step() << ")\n";
  press_all(now_us);
  return true;
}

bool BoardIo::abort(const std::string& why) {
  if (!calibrating()) return false;
  outcome_ = "calibration stopped, nothing changed: " + why;
  std::cerr << "glovebridge: " << outcome_ << "\n";
  flows_[0].reset();
  flows_[1].reset();
  last_prompt_.clear();
  last_error_.clear();
  return true;
}

BoardIo::State BoardIo::state() const {
  State st;
  st.outcome = outcome_;
  const auto* f = lead();
  if (!f) return st;
  using Phase = calibration::CalibrationFlow::Phase;
  st.running = true;
  st.step = f->step();
  st.steps = f->steps();
  st.phase = f->phase() == Phase::waiting    ? "waiting"
             : f->phase() == Phase::settling ? "settling"
                                             : "capturing";
  st.prompt = f->prompt();
  st.error = f->error();
  return st;
}

BoardIo::Results BoardIo::turn(const Frames& frames, bool source_ok, std::uint64_t now_us) {
  Results done;
  const char* both = hands_ == 2 ? " (both hands)" : "";
  if (button_) {
    while (auto ev = button_->wait(0)) {
      if (ev->pressed && !start("button pressed")) next("button pressed", now_us);
    }
  }
  using Phase = calibration::CalibrationFlow::Phase;
  for (int h = 0; h < hands_; ++h) {
    auto& flow = flows_[h];
    if (!flow) continue;
    if (frames[static_cast<std::size_t>(h)]) flow->frame(*frames[static_cast<std::size_t>(h)]);
    flow->tick(now_us);
    if (flow.get() == lead() && flow->error() != last_error_) {
      // A step to do again (too few frames: the glove stalled) is said, as
      // its prompt is the same as before.
      last_error_ = flow->error();
      if (!last_error_.empty() && flow->phase() == Phase::waiting)
        std::cerr << "glovebridge: calibration" << both << ": " << last_error_ << "\n";
    }
    if (flow.get() == lead() && flow->prompt() != last_prompt_) {
      last_prompt_ = flow->prompt();
      std::cerr << "glovebridge: calibration" << both << ": " << last_prompt_ << "\n";
    }
    if (flow->phase() == Phase::done && flow->result()) {
      Finished fin;
      fin.cal.gain = flow->result()->gain;
      fin.cal.offset = flow->result()->offset;
      for (const auto& m : flow->motions()) {
        model::MotionCapture c;
        c.motion = m.motion;
        for (const hal::RawFrame& f : m.frames) {
          c.t_us.push_back(f.t_us);
          c.counts.push_back(f.counts);
        }
        fin.motions.push_back(std::move(c));
      }
      done[static_cast<std::size_t>(h)] = std::move(fin);
      outcome_.clear();  // the caller says how it was applied
      flow.reset();
    } else if (flow->phase() == Phase::failed) {
      outcome_ = (hands_ == 2 ? hand_names_[h] + " hand: " : "") +
                 "calibration failed, nothing changed: " + flow->error();
      std::cerr << "glovebridge: " << outcome_ << "\n";
      flow.reset();
    }
  }
  // Two hands step together: if one asked for a step again (its glove gave
  // too few frames) while the other moved on, the next grasp would be filed
  // under different steps, so both stop, nothing changed, and say why.
  if (flows_[0] && flows_[1] && flows_[0]->step() != flows_[1]->step()) {
    outcome_ = "calibration (both hands) stopped, nothing changed: the " +
               (flows_[0]->step() < flows_[1]->step() ? hand_names_[0] : hand_names_[1]) +
               " hand's glove gave too few frames for a step the other hand took; press to "
               "start again";
    std::cerr << "glovebridge: " << outcome_ << "\n";
    flows_[0].reset();
    flows_[1].reset();
  }
  if (!calibrating()) {
    last_prompt_.clear();
    last_error_.clear();
  }
  if (led_) {
    if (const auto* f = lead())
      driver_->show(f->led(), f->step());
    else
      driver_->show(source_ok ? hal::inputs::LedPattern::running : hal::inputs::LedPattern::fault);
    driver_->update(now_us);
  }
  return done;
}

}  // namespace glovebridge::bridge
