// The desktop simulator (boards/sim.board, what scripts/run.sh shows) plays
// the shipped model's own motions in turn, and the motion mix recognises each:
// over one cycle, each motion (the sum of its variants) is the largest share in
// most late frames of its own segment (issue 13). The motions are read from the model, not listed
// here.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "factories.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/model/default_model.hpp"
#include "pipeline.hpp"

#ifndef GLOVEBRIDGE_SOURCE_DIR
#error "GLOVEBRIDGE_SOURCE_DIR must name the source tree"
#endif

namespace glovebridge {
namespace {

class Keep final : public hal::PoseSink {
 public:
  explicit Keep(std::vector<hal::Pose>* into) : into_(into) {}
  void publish(const hal::Pose& p) override { into_->push_back(p); }
  hal::SinkStats stats() const override { return {}; }
  std::string describe() const override { return "test"; }

 private:
  std::vector<hal::Pose>* into_;
};

TEST(DefaultSimulation, EachOfTheModelsMotionsIsRecognisedInItsOwnSegment) {
  const hal::Board board =
      hal::load_board(std::string(GLOVEBRIDGE_SOURCE_DIR) + "/boards/sim.board");
  const hal::BoardEntry& src = board.source();
  ASSERT_EQ(src.get("cycle").value_or(""), "model") << "sim.board should play the model's motions";
  const double rate = src.get_double("rate_hz", 75.0, 1.0, 10000.0);
  const double period = src.get_double("period_s", 3.0, 0.1, 3600.0);
  const model::ModelSpec spec = model::default_model();
  const std::size_t motions = spec.motions.size();
  ASSERT_GE(motions, 2u);

  hal::MonotonicClock clock;
  bridge::SourceOptions opt;
  opt.fast = true;  // the board's noise stays: the mix must cope with it
  bridge::Pipeline pipe(bridge::make_source(board, spec, clock, opt), spec, true);
  std::vector<hal::Pose> poses;
  pipe.add_sink(std::make_unique<Keep>(&poses));
  const auto per = static_cast<std::size_t>(period * rate);
  while (poses.size() < per * motions && pipe.turn(100)) {
  }
  ASSERT_EQ(poses.size(), per * motions);

  // A motion's share is the sum of its variants' ratios (model_spec.hpp): the
  // shipped model has two harness objects, which name the same motion.
  std::vector<std::string> key(motions);
  for (std::size_t k = 0; k < motions; ++k) key[k] = model::key_motion(spec.motions[k].name);
  for (std::size_t m = 0; m < motions; ++m) {
    // Late frames: from the end of the closing (30 % of the segment) to the
    // start of the opening (70 %), once the mix has had time to settle.
    std::size_t wins = 0, late = 0;
    for (std::size_t i = m * per + per * 3 / 10; i < m * per + per * 7 / 10; ++i, ++late) {
      const hal::Pose& p = poses[i];
      ASSERT_EQ(p.motion_count, motions);
      std::map<std::string, float> share;
      for (std::size_t k = 0; k < motions; ++k) share[key[k]] += p.ratio[k];
      const auto top = std::max_element(share.begin(), share.end(),
                                        [](auto& a, auto& b) { return a.second < b.second; });
      wins += top->first == key[m];
    }
    EXPECT_GT(wins * 2, late) << spec.motions[m].name << ": " << key[m]
                              << " is the largest share in only " << wins << " of " << late
                              << " late frames of its segment";
  }
}

}  // namespace
}  // namespace glovebridge
