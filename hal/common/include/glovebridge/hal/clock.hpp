#pragma once
#include <cstdint>

namespace glovebridge::hal {

// Monotonic microseconds. The Linux backend reads CLOCK_MONOTONIC; a simulated
// clock lets tests step time by hand.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::uint64_t now_us() const = 0;
};

class MonotonicClock final : public Clock {
 public:
  std::uint64_t now_us() const override;
};

class ManualClock final : public Clock {
 public:
  std::uint64_t now_us() const override { return now_; }
  void advance_us(std::uint64_t us) { now_ += us; }
  void set_us(std::uint64_t us) { now_ = us; }

 private:
  std::uint64_t now_ = 0;
};

}  // namespace glovebridge::hal
