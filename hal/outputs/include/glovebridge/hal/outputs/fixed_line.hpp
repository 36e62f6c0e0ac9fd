#pragma once
// One line of at most N bytes in storage fixed at construction, sent from the
// front: the OpenGloves sink's pending lines (the newest pose's, the one on the
// wire, the info reply). N is the format's bound, so no pose and no request
// ever grows a buffer: a std::string sized by the lines seen so far grew (and
// allocated) when a longer line came later (issue 30).
#include <array>
#include <cassert>
#include <cstddef>
#include <cstring>

namespace glovebridge::hal::outputs {

template <std::size_t N>
class FixedLine {
 public:
  static constexpr std::size_t kCapacity = N;

  // Write up to N bytes at room(), then say where they end.
  char* room() { return bytes_.data(); }
  void set_end(const char* end) {
    assert(end >= bytes_.data() && end <= bytes_.data() + N);
    begin_ = 0;
    end_ = static_cast<std::size_t>(end - bytes_.data());
  }
  // Takes `other`'s unsent bytes (a copy of at most N bytes, no allocation).
  void take(const FixedLine& other) {
    std::memcpy(bytes_.data(), other.data(), other.size());
    begin_ = 0;
    end_ = other.size();
  }

  const char* data() const { return bytes_.data() + begin_; }
  std::size_t size() const { return end_ - begin_; }
  bool empty() const { return begin_ == end_; }
  // The first n bytes have gone out.
  void consume(std::size_t n) {
    assert(n <= size());
    begin_ += n;
  }
  void clear() { begin_ = end_ = 0; }

 private:
  std::array<char, N> bytes_{};
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
};

}  // namespace glovebridge::hal::outputs
