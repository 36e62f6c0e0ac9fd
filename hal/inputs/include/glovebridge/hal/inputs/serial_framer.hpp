#pragma once
// Cuts a serial byte stream into packets of one PacketLayout. A data byte may
// equal the header byte, so on a failed check the framer moves on by ONE byte
// and looks again: it resynchronises byte by byte and never waits for more
// than one packet's worth of bytes. Everything it throws away is counted.
#include <cstdint>
#include <string>
#include <vector>

#include "glovebridge/hal/inputs/serial_layout.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::inputs {

struct FramerStats {
  std::uint64_t packets = 0;            // good packets decoded
  std::uint64_t checksum_failures = 0;  // candidates whose checksum did not match
  std::uint64_t check_failures = 0;     // candidates whose check byte was wrong
  std::uint64_t skipped_bytes = 0;      // bytes dropped while hunting for a header
  std::uint64_t resyncs = 0;            // times sync was lost after a good packet
  std::uint64_t others = 0;             // interleaved non-data packets skipped
  std::uint64_t pads = 0;               // pad bytes after packets skipped
};

class SerialFramer {
 public:
  // Throws std::invalid_argument naming the problem if the layout is not usable.
  explicit SerialFramer(PacketLayout layout);

  void push(const std::uint8_t* data, std::size_t n);
  // Takes the next good packet out of the buffered bytes; false when there is
  // none yet. `out.t_us` is left alone.
  bool next(RawFrame& out);
  // Forgets buffered bytes (after a reconnect); the counters stay.
  void clear();
  // Whether the glove is a left one, when its packets do not say (the info
  // block, the board): with the layout's left_little_first its fingers are
  // read little first.
  void set_left_glove(bool left) { left_glove_ = left; }

  const FramerStats& stats() const { return stats_; }
  // What the checksum detection decided, one line for stderr; "" while it has
  // not decided (or the layout does not detect). Candidates: an 8-bit sum and
  // XOR, over the layout's bytes and over them with or without the header.
  // The first variant kDetectAfter candidate packets match is used from then
  // on; the configured one wins a tie. Until then the configured one is used.
  const std::string& checksum_note() const { return note_; }
  static constexpr std::uint32_t kDetectAfter = 8;
  const PacketLayout& layout() const { return layout_; }
  std::size_t buffered() const { return buf_.size() - head_; }

 private:
  void drop_byte();
  void tally_checksums(const std::uint8_t* p);
  struct Variant {
    Checksum kind;
    std::size_t from;
    std::uint32_t hits = 0;
  };
  std::vector<Variant> variants_;  // empty: not detecting
  std::string note_;
  bool matches(const std::vector<std::uint8_t>& prefix, std::size_t avail) const;

  PacketLayout layout_;
  bool left_glove_ = false;
  std::vector<std::uint8_t> buf_;
  std::size_t head_ = 0;
  bool in_sync_ = false;
  bool after_packet_ = false;
  FramerStats stats_;
};

}  // namespace glovebridge::hal::inputs
