#include "source_hub.hpp"

#include <chrono>

namespace glovebridge::bridge {

class SourceHub::QueuedSource final : public hal::GloveSource {
 public:
  QueuedSource(SourceHub& hub, Hand& hand) : hub_(hub), hand_(hand) {}

  hal::ReadResult read(hal::RawFrame& out, int timeout_ms) override {
    std::unique_lock<std::mutex> lock(hub_.mutex_);
    if (hand_.count == 0 && !hand_.ended && timeout_ms > 0) {
      hub_.queued_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                            [&] { return hand_.count > 0 || hand_.ended; });
    }
    if (hand_.count == 0 && hand_.error) std::rethrow_exception(hand_.error);
    if (hand_.count == 0) return hand_.ended ? hal::ReadResult::ended : hal::ReadResult::timeout;
    const Item& item = hand_.queue[static_cast<std::size_t>(hand_.head)];
    const hal::ReadResult r = item.result;
    if (r == hal::ReadResult::frame) out = item.frame;
    hand_.head = (hand_.head + 1) % kQueue;
    --hand_.count;
    // `ended` stays the answer once the queue before it is empty.
    if (r == hal::ReadResult::ended) hand_.count = 0;
    lock.unlock();
    hub_.room_.notify_all();
    return r;
  }
  // The reading thread's last stats and texts, under the hub's lock.
  hal::SourceStats stats() const override { return locked(&Hand::stats); }
  std::string describe() const override { return locked(&Hand::describe); }
  std::string why_no_glove() const override { return locked(&Hand::why_no_glove); }
  std::string notice() const override { return locked(&Hand::notice); }

 private:
  template <class T>
  T locked(T Hand::*field) const {
    std::lock_guard<std::mutex> lock(hub_.mutex_);
    return hand_.*field;
  }

  SourceHub& hub_;
  Hand& hand_;
};

SourceHub::SourceHub(std::vector<std::unique_ptr<hal::GloveSource>> sources) {
  for (auto& s : sources) {
    auto h = std::make_unique<Hand>();
    h->inner = std::move(s);
    copy_texts(*h);  // no thread runs yet
    hands_.push_back(std::move(h));
  }
}

SourceHub::~SourceHub() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  room_.notify_all();
  for (auto& h : hands_)
    if (h->thread.joinable()) h->thread.join();
}

void SourceHub::start() {
  if (started_) return;
  started_ = true;
  for (auto& h : hands_) h->thread = std::thread([this, hp = h.get()] { run(*hp); });
}

std::unique_ptr<hal::GloveSource> SourceHub::take_source(std::size_t i) {
  return std::make_unique<QueuedSource>(*this, *hands_.at(i));
}

bool SourceHub::wait(int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto any = [&] {
    for (const auto& h : hands_)
      if (h->count > 0 || h->error) return true;
    return false;
  };
  return queued_.wait_for(lock, std::chrono::milliseconds(timeout_ms), any);
}

void SourceHub::copy_texts(Hand& h) {
  h.describe = h.inner->describe();
  h.why_no_glove = h.inner->why_no_glove();
  h.notice = h.inner->notice();
}

void SourceHub::run(Hand& h) {
  hal::RawFrame frame;
  hal::ReadResult last = hal::ReadResult::timeout;
  for (;;) {
    hal::ReadResult r = hal::ReadResult::timeout;
    try {
      r = h.inner->read(frame, kReadTimeoutMs);
    } catch (...) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        h.error = std::current_exception();
        h.ended = true;
      }
      queued_.notify_all();
      return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    h.stats = h.inner->stats();
    // The texts change when the glove comes or goes, not from frame to frame:
    // copied then (and while there is no glove), so a frame costs no string.
    if (r != hal::ReadResult::frame || last != hal::ReadResult::frame) copy_texts(h);
    last = r;
    if (stop_) return;
    if (r == hal::ReadResult::timeout) continue;
    room_.wait(lock, [&] { return h.count < kQueue || stop_; });
    if (stop_) return;
    Item& slot = h.queue[static_cast<std::size_t>((h.head + h.count) % kQueue)];
    slot.result = r;
    if (r == hal::ReadResult::frame) slot.frame = frame;
    ++h.count;
    if (r == hal::ReadResult::ended) h.ended = true;
    lock.unlock();
    queued_.notify_all();
    if (r == hal::ReadResult::ended) return;
  }
}

}  // namespace glovebridge::bridge
