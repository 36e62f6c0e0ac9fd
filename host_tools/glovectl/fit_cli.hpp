#pragma once
// The options `fit` and `eval --cross-validate` share: which data, which
// motions, and how a model is fitted from them.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/natural_fit.hpp"

namespace glovebridge::glovectl {

struct FitCli {
  std::string data;
  std::string motions;  // --motions map text
  // The defaults are the shipped model's options (PROVENANCE.md), so that
  // `glovectl fit --data D` fits what ships and `eval` scores it.
  std::string label_source = "variant";
  int points = 32;
  std::string pairing = "pooled";
  std::string dip = "paper";
  std::string distance = "polyline";
  double rate_hz = 100.0;
  bool clamp = true;
  std::string calibration_from;  // a model file whose eq. 4 calibration is kept
  // The natural method (the default); --paper-model fits the paper's instead.
  bool paper_model = false;
  fitting::NaturalOptions natural;
  bool no_smooth = false;
  bool no_squares = false;
  bool no_prior = false;  // the pooled map toward zero (before issue 15)
  // Given: sets the mix of population and personal models alike.
  std::optional<double> mix_sigma, mix_stay, mix_reset;
  bool no_mix_filter = false;
  bool no_range = false;

  void add_to(CLI::App& cmd);
  fitting::LabelOptions labels() const;
  fitting::FitOptions fit_options() const;
  // frame_rate_hz: the rate the smoothing and the motion filter will see.
  fitting::NaturalOptions natural_options(double frame_rate_hz) const;
  // The options as a command line, for a model's provenance.
  std::string arguments() const;
};

}  // namespace glovebridge::glovectl
