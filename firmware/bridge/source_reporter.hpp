#pragma once
// Says on stderr what happens to the glove, loudly but once: why there is no
// glove (the open error, once, and again when it changes), each loss and each
// reconnect with their counts, and a source that rejects most of its packets
// (a checksum or layout that does not match the glove).
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>

#include "glovebridge/hal/glove_source.hpp"

namespace glovebridge::bridge {

class SourceReporter {
 public:
  // `prefix` starts every line: "glovebridge: ", or "glovebridge: left hand: "
  // on a two-glove board.
  explicit SourceReporter(std::ostream& out, std::string prefix = "glovebridge: ")
      : out_(out), prefix_(std::move(prefix)) {}
  // After every pipeline turn; `had_frame`: that turn delivered a frame.
  void after_turn(const hal::GloveSource& source, bool had_frame);

  // Packets looked at before judging the reject rate, and the share that is "most".
  static constexpr std::uint64_t kJudgeAfter = 50;

 private:
  std::ostream& out_;
  std::string prefix_;
  std::string said_;  // the reason last said, so it is not repeated
  bool have_glove_ = false;
  bool ever_ = false;
  bool warned_rejects_ = false;
  std::uint64_t judged_seen_ = 0, judged_bad_ = 0;  // counts at the last judgement
  std::string notice_;
  std::uint64_t losses_ = 0;
  std::uint64_t reconnects_ = 0;
};

}  // namespace glovebridge::bridge
