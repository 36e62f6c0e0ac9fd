#include "source_reporter.hpp"

namespace glovebridge::bridge {

void SourceReporter::after_turn(const hal::GloveSource& source, bool had_frame) {
  const hal::SourceStats s = source.stats();
  if (s.losses > losses_) {
    losses_ = s.losses;
    said_ = source.why_no_glove();
    out_ << "glovebridge: glove lost (loss " << losses_ << ")"
         << (said_.empty() ? "" : ": " + said_) << "; retrying\n";
    have_glove_ = false;
  }
  if (had_frame) {
    if (!have_glove_) {
      if (ever_) {
        ++reconnects_;
        out_ << "glovebridge: glove back (reconnect " << reconnects_ << ", losses " << losses_
             << ")\n";
      } else {
        out_ << "glovebridge: first frame from the glove\n";
      }
    }
    have_glove_ = ever_ = true;
    said_.clear();
  } else if (!have_glove_) {
    const std::string why = source.why_no_glove();
    if (!why.empty() && why != said_) {
      out_ << "glovebridge: no glove: " << why << "; retrying\n";
      said_ = why;
    }
  }
  // Most packets rejected: the bytes come, but the checksum or the layout is
  // not the glove's. Said once; the counts go on in --stats.
  const std::uint64_t seen = s.frames + s.malformed;
  if (!warned_rejects_ && seen >= kJudgeAfter && s.malformed * 2 > seen) {
    warned_rejects_ = true;
    out_ << "glovebridge: the source rejects most packets (" << s.malformed << " of " << seen
         << " malformed): the checksum or packet layout does not match this glove (see the "
            "board's source options)\n";
  }
}

}  // namespace glovebridge::bridge
