#include "source_reporter.hpp"

namespace glovebridge::bridge {

void SourceReporter::after_turn(const hal::GloveSource& source, bool had_frame) {
  const hal::SourceStats s = source.stats();
  if (s.losses > losses_) {
    losses_ = s.losses;
    said_ = source.why_no_glove();
    out_ << prefix_ << "glove lost (loss " << losses_ << ")" << (said_.empty() ? "" : ": " + said_)
         << "; retrying\n";
    have_glove_ = false;
  }
  if (had_frame) {
    if (!have_glove_) {
      if (ever_) {
        ++reconnects_;
        out_ << prefix_ << "glove back (reconnect " << reconnects_ << ", losses " << losses_
             << ")\n";
      } else {
        out_ << prefix_ << "first frame from the glove\n";
      }
    }
    have_glove_ = ever_ = true;
    said_.clear();
  } else if (!have_glove_) {
    const std::string why = source.why_no_glove();
    if (!why.empty() && why != said_) {
      out_ << prefix_ << "no glove: " << why << "; retrying\n";
      said_ = why;
    }
  }
  if (const std::string n = source.notice(); n != notice_) {
    notice_ = n;
    if (!n.empty()) out_ << prefix_ << "" << n << "\n";
  }
  // Most packets rejected: the bytes come, but the checksum or the layout is
  // not the glove's. Judged over each run of kJudgeAfter packets; said when it
  // starts and when it stops (a change), not for every run; the counts go on
  // in --stats.
  const std::uint64_t seen = s.frames + s.malformed;
  if (seen >= judged_seen_ + kJudgeAfter) {
    const std::uint64_t bad = s.malformed - judged_bad_, all = seen - judged_seen_;
    const bool rejecting = bad * 2 > all;
    if (rejecting && !warned_rejects_)
      out_ << prefix_ << "the source rejects most packets (" << bad << " of " << all
           << " malformed): the checksum or packet layout does not match this glove (see the "
              "board's source options)\n";
    else if (!rejecting && warned_rejects_)
      out_ << prefix_ << "packets match again (" << bad << " of " << all << " malformed)\n";
    warned_rejects_ = rejecting;
    judged_seen_ = seen;
    judged_bad_ = s.malformed;
  }
}

}  // namespace glovebridge::bridge
