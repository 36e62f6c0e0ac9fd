#pragma once
// Test helpers for a hand's run: a glove that reads the same counts on every
// call, and a path in the test's temporary folder.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "glovebridge/hal/glove_source.hpp"

namespace glovebridge::testing {

// The same reading on every call (two hands given one each see one glove's
// counts, so any difference in their angles is their models').
class SteadyGlove final : public hal::GloveSource {
 public:
  hal::ReadResult read(hal::RawFrame& out, int) override {
    out.counts = {1800, 2200, 2600, 2400, 2000};
    out.t_us = ++n_;
    return hal::ReadResult::frame;
  }
  hal::SourceStats stats() const override { return {}; }
  std::string describe() const override { return "steady"; }

 private:
  std::uint64_t n_ = 0;
};

inline std::string temp_path(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

}  // namespace glovebridge::testing
