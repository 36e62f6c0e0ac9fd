#include "glovebridge/hal/inputs/serial_framer.hpp"

#include <algorithm>
#include <stdexcept>

#include "glovebridge/hal/inputs/scale.hpp"

namespace glovebridge::hal::inputs {

SerialFramer::SerialFramer(PacketLayout layout) : layout_(std::move(layout)) {
  if (auto why = validate_layout(layout_); !why.empty())
    throw std::invalid_argument("packet layout '" + layout_.model + "': " + why);
  buf_.reserve(4 * layout_.length);
  if (layout_.detect_checksum && layout_.checksum != Checksum::none) {
    // The configured variant first (it wins ties), then the other kind, then
    // both over the other start byte (with / without the header).
    const std::size_t from = layout_.checksum_from;
    const std::size_t alt = from == 0 ? layout_.header.size() : 0;
    const Checksum other = layout_.checksum == Checksum::sum8 ? Checksum::xor8 : Checksum::sum8;
    variants_ = {{layout_.checksum, from}, {other, from}};
    if (alt < layout_.checksum_to &&
        !(layout_.checksum_at >= alt && layout_.checksum_at < layout_.checksum_to))
      variants_.insert(variants_.end(), {{layout_.checksum, alt}, {other, alt}});
  }
}

namespace {
std::string describe_variant(Checksum kind, std::size_t from, std::size_t to) {
  return std::string(kind == Checksum::xor8 ? "XOR" : "8-bit sum") + " of bytes " +
         std::to_string(from) + "-" + std::to_string(to - 1);
}
}  // namespace

void SerialFramer::tally_checksums(const std::uint8_t* p) {
  const PacketLayout& l = layout_;
  for (Variant& v : variants_) {
    if (compute_checksum(v.kind, p, v.from, l.checksum_to) != p[l.checksum_at]) continue;
    if (++v.hits < kDetectAfter) continue;
    const bool same = v.kind == l.checksum && v.from == l.checksum_from;
    note_ =
        "checksum " + describe_variant(v.kind, v.from, l.checksum_to) +
        (same ? " confirmed" : " detected") + " by the first " + std::to_string(kDetectAfter) +
        " packets" +
        (same ? ""
              : " (configured: " + describe_variant(l.checksum, l.checksum_from, l.checksum_to) +
                    ")") +
        "; the board's checksum= and checksum_range= fix it";
    layout_.checksum = v.kind;
    layout_.checksum_from = v.from;
    variants_.clear();
    return;
  }
}

void SerialFramer::push(const std::uint8_t* data, std::size_t n) {
  // Compact first so the buffer holds at most one partial packet plus this chunk.
  if (head_ > 0) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  buf_.insert(buf_.end(), data, data + n);
}

void SerialFramer::clear() {
  buf_.clear();
  head_ = 0;
  in_sync_ = false;
  after_packet_ = false;
}

void SerialFramer::drop_byte() {
  ++stats_.skipped_bytes;
  if (in_sync_) ++stats_.resyncs;
  in_sync_ = false;
  after_packet_ = false;
  ++head_;
}

bool SerialFramer::matches(const std::vector<std::uint8_t>& prefix, std::size_t avail) const {
  const std::size_t k = std::min(avail, prefix.size());
  return std::equal(prefix.begin(), prefix.begin() + static_cast<std::ptrdiff_t>(k),
                    buf_.begin() + static_cast<std::ptrdiff_t>(head_));
}

bool SerialFramer::next(RawFrame& out) {
  const PacketLayout& l = layout_;
  for (;;) {
    const std::size_t avail = buf_.size() - head_;
    if (avail == 0) return false;
    const std::uint8_t* p = buf_.data() + head_;

    if (after_packet_ && l.pad_after && p[0] == *l.pad_after && p[0] != l.header[0]) {
      ++stats_.pads;
      after_packet_ = false;
      ++head_;
      continue;
    }
    if (!matches(l.header, avail)) {
      // Not our header: maybe one of the glove's other packets, else noise.
      bool other = false;
      for (const auto& o : l.others) {
        if (!matches(o.header, avail)) continue;
        if (avail < o.header.size()) return false;  // cannot tell yet
        if (avail < o.length) return false;
        ++stats_.others;
        head_ += o.length;
        after_packet_ = false;
        other = true;
        break;
      }
      if (!other) drop_byte();
      continue;
    }
    if (avail < l.length) return false;  // a possible packet: wait for the rest
    if (!variants_.empty()) tally_checksums(p);

    if (l.checksum != Checksum::none &&
        compute_checksum(l.checksum, p, l.checksum_from, l.checksum_to) != p[l.checksum_at]) {
      ++stats_.checksum_failures;
      drop_byte();
      continue;
    }
    if (l.check_at && std::find(l.check_values.begin(), l.check_values.end(), p[*l.check_at]) ==
                          l.check_values.end()) {
      ++stats_.check_failures;
      drop_byte();
      continue;
    }
    const bool left = l.check_at && l.left_mark ? p[*l.check_at] == *l.left_mark : left_glove_;
    const bool reversed = left && l.left_little_first;
    for (int f = 0; f < kFingers; ++f) {
      const std::size_t off = l.finger_offset[static_cast<std::size_t>(f)];
      const std::int64_t v = l.value_width == 1 ? p[off] : (std::int64_t{p[off]} << 8) | p[off + 1];
      const int finger = reversed ? kFingers - 1 - f : f;  // field f holds this finger
      out.counts[static_cast<std::size_t>(finger)] = scale_to_12bit(v, l.value_bits);
    }
    head_ += l.length;
    in_sync_ = true;
    after_packet_ = true;
    ++stats_.packets;
    return true;
  }
}

}  // namespace glovebridge::hal::inputs
