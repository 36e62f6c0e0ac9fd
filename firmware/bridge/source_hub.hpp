#pragma once
// Two gloves, one loop: each glove's source is read on its own thread, so a
// glove that is unplugged, silent or reconnecting (a read that waits its whole
// timeout, an open that fails once a second) never holds up the other hand.
// The loop waits for either hand (wait()) and takes frames from each hand's
// queue without blocking (source(i).read(frame, 0)).
//
// A queue holds a few results (frames, losses, the end); when it is full the
// reading thread waits for room instead of dropping, so nothing is lost when
// the loop is slow for a moment (the glove's driver buffers meanwhile), and a
// recording read as fast as possible (--fast) is not thinned.
#include <array>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "glovebridge/hal/glove_source.hpp"

namespace glovebridge::bridge {

class SourceHub {
 public:
  explicit SourceHub(std::vector<std::unique_ptr<hal::GloveSource>> sources);
  ~SourceHub();
  SourceHub(const SourceHub&) = delete;
  SourceHub& operator=(const SourceHub&) = delete;

  // Starts the reading threads (once; the sources are not read before).
  void start();
  // Until some hand has a result queued, or timeout_ms passes. True if one has.
  bool wait(int timeout_ms);
  std::size_t size() const { return hands_.size(); }
  // Hand i's source as the pipeline sees it: read() takes from its queue and
  // waits at most its timeout; stats and texts are the reading thread's last.
  // The hub keeps ownership.
  std::unique_ptr<hal::GloveSource> take_source(std::size_t i);

 private:
  static constexpr int kQueue = 8;
  static constexpr int kReadTimeoutMs = 50;  // how soon a reading thread sees stop
  struct Item {
    hal::ReadResult result = hal::ReadResult::timeout;
    hal::RawFrame frame{};
  };
  struct Hand {
    std::unique_ptr<hal::GloveSource> inner;
    std::array<Item, kQueue> queue{};
    int head = 0, count = 0;
    bool ended = false;  // the thread saw `ended` (or an exception) and stopped
    // What the source threw on its thread: rethrown by its read() once the
    // results before it are taken, as the one-glove loop would have seen it.
    std::exception_ptr error;
    hal::SourceStats stats{};
    std::string describe, why_no_glove, notice;
    std::thread thread;
  };
  class QueuedSource;

  void run(Hand& h);
  // Under mutex_: refreshes a hand's texts from its source.
  static void copy_texts(Hand& h);

  std::vector<std::unique_ptr<Hand>> hands_;
  std::mutex mutex_;
  std::condition_variable queued_;  // something was queued (the loop waits)
  std::condition_variable room_;    // something was taken (a full queue's thread waits)
  bool stop_ = false;
  bool started_ = false;
};

}  // namespace glovebridge::bridge
