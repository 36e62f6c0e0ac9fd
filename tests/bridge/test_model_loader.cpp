// Reload never stalls frames (issue 18): the model is read, parsed and
// compiled on the loader's thread while the frame loop runs. Judged by frame
// counts, never by wall time: a load that the test holds open must not stop
// a single turn from making a pose.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "glovebridge/sim/sim_glove.hpp"
#include "model_loader.hpp"
#include "pipeline.hpp"

namespace glovebridge::bridge {

namespace {

bridge::Pipeline sim_pipeline(hal::ManualClock& clock) {
  sim::SimGloveConfig cfg;
  cfg.realtime = false;
  cfg.calibration = model::default_model().calibration;
  return bridge::Pipeline(std::make_unique<sim::SimGlove>(sim::make_synthetic_cycle(), cfg, clock),
                          model::default_model(), true);
}

// Polls the loader between turns until it gives a result (bounded generously).
std::optional<bridge::LoadedModel> turn_until_loaded(bridge::Pipeline& pipe,
                                                     bridge::ModelLoader& loader) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    if (auto r = loader.poll()) return r;
    EXPECT_TRUE(pipe.turn(0));
  }
  return std::nullopt;
}

}  // namespace

TEST(ModelLoader, FramesGoOnWhileAModelIsLoading) {
  hal::ManualClock clock;
  bridge::Pipeline pipe = sim_pipeline(clock);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<bool> reading{false};
  bridge::ModelLoader loader([&] {
    reading = true;
    released.wait();  // a file that takes as long to read as the test likes
    model::ModelSpec s = model::default_model();
    s.name = "reloaded";
    return std::make_pair(s, s);
  });
  loader.request();
  while (!reading) std::this_thread::yield();
  // The load is in progress and stays so: every turn still makes a pose.
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(pipe.turn(0));
    ASSERT_FALSE(loader.poll());
  }
  EXPECT_EQ(pipe.stats().poses, 500u);
  EXPECT_TRUE(loader.busy());
  release.set_value();
  auto r = turn_until_loaded(pipe, loader);
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->compiled) << r->error;
  pipe.install_model(std::move(r->compiled), r->running, false);
  EXPECT_EQ(pipe.spec().name, "reloaded");
  EXPECT_EQ(pipe.stats().model_reloads, 1u);
  ASSERT_TRUE(pipe.turn(0));
  EXPECT_GT(pipe.stats().poses, 500u);
}

TEST(ModelLoader, ARefusedFileIsReportedAndTheModelStays) {
  hal::ManualClock clock;
  bridge::Pipeline pipe = sim_pipeline(clock);
  const auto dir =
      std::filesystem::temp_directory_path() / ("gb-loader-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto big = dir / "huge.gbm";
  {
    // A 200 MB model file (sparse: no disk is used): refused by the size cap
    // at once, never read into memory, never stalling a turn.
    std::ofstream f(big);
  }
  std::filesystem::resize_file(big, 200u << 20);
  bridge::ModelLoader loader([&] {
    model::ModelSpec s = model::read_model_file(big.string());
    return std::make_pair(s, s);
  });
  loader.request();
  auto r = turn_until_loaded(pipe, loader);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->compiled);
  EXPECT_NE(r->error.find("huge.gbm"), std::string::npos) << r->error;
  pipe.count_model_refusal();  // as the bridge does, for --stats
  EXPECT_EQ(pipe.stats().model_refusals, 1u);
  EXPECT_EQ(pipe.stats().model_reloads, 0u);
  EXPECT_EQ(pipe.spec().name, model::default_model().name);
  std::filesystem::remove_all(dir);
}

TEST(ModelLoader, ASecondRequestDuringALoadLoadsOnceMore) {
  std::atomic<int> loads{0};
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  bridge::ModelLoader loader([&] {
    if (loads++ == 0) released.wait();
    model::ModelSpec s = model::default_model();
    s.name = "load-" + std::to_string(loads.load());  // a model name is one word
    return std::make_pair(s, s);
  });
  loader.request();
  while (loads == 0) std::this_thread::yield();
  loader.request();  // the file changed again while it was read
  loader.request();  // and again: still one more load, not two
  release.set_value();
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (loader.busy() && std::chrono::steady_clock::now() < end) std::this_thread::yield();
  auto r = loader.poll();
  ASSERT_TRUE(r);
  EXPECT_EQ(loads.load(), 2);
  ASSERT_TRUE(r->compiled) << r->error;
  EXPECT_EQ(r->running.name, "load-2");  // the newest file wins
}

}  // namespace glovebridge::bridge
