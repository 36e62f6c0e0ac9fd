#include "fit_cli.hpp"

#include <cstdio>

#include "glovebridge/model/model_file.hpp"

namespace glovebridge::glovectl {

void FitCli::add_to(CLI::App& cmd) {
  cmd.add_option("--data", data, "joint CSV file, or a folder of them")->required();
  cmd.add_option("--motions", motions,
                 "choose and rename motion labels: label=motion,... (a bare label keeps its name; "
                 "labels not listed are left out)");
  cmd.add_option("--label-source", label_source,
                 "where labels come from: the `motion` column, or the file name without S<k>_")
      ->check(CLI::IsMember({"column", "file"}))
      ->capture_default_str();
  cmd.add_option("--points", points, "K, trajectory points per motion (2..64)")
      ->check(CLI::Range(2, fitting::kMaxPoints))
      ->capture_default_str();
  cmd.add_option("--pairing", pairing,
                 "cubic samples: pooled (every sample of the motion) or time (the paper: averaged "
                 "trajectories paired by normalised time)")
      ->check(CLI::IsMember({"pooled", "time"}))
      ->capture_default_str();
  cmd.add_option("--dip", dip, "eq. 3: paper (2/3 joint 2) or fit (ratio and offset per finger)")
      ->check(CLI::IsMember({"paper", "fit"}))
      ->capture_default_str();
  cmd.add_option("--distance", distance, "eq. 5 distance: polyline or points")
      ->check(CLI::IsMember({"polyline", "points"}))
      ->capture_default_str();
  cmd.add_option("--rate", rate_hz, "resample trials to this rate in Hz (0: rows as recorded)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_flag("--clamp", clamp, "hold S inside each cubic's fitted range");
  cmd.add_option("--calibration-from", calibration_from,
                 "keep the eq. 4 calibration of this model file (default: 0.1 deg/count, -100 deg)")
      ->check(CLI::ExistingFile);
  cmd.add_flag("--paper-model", paper_model,
               "fit the paper's mixed model (cubics, eq. 3) instead of the natural method");
  cmd.add_option("--lambda-pool", natural.lambda_pool, "natural: ridge strength of the pooled map")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--lambda-personal", natural.lambda_personal,
                 "natural: pull of a personal map toward the population's")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--lambda-motion", natural.lambda_motion,
                 "natural: pull of each motion's map toward the pooled one")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--mix-sigma", natural.mix.sigma_deg,
                 "natural: width of a motion's likelihood in degrees of distance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--mix-stay", natural.mix.stay,
                 "natural: per-frame probability that the motion stays the same")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_flag("--no-mix-filter", no_mix_filter,
               "natural: inverse-distance ratios (eq. 5) instead of the motion filter");
  cmd.add_option("--smooth-cutoff", natural.smooth.min_cutoff_hz,
                 "natural: 1-euro filter cut-off of a still hand, Hz")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--smooth-beta", natural.smooth.beta,
                 "natural: 1-euro filter cut-off rise, Hz per degree/second")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--smooth-rate", natural.smooth.rate_hz,
                 "natural: frame rate of the glove the model is for, Hz (eval: --rate)")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str();
  cmd.add_flag("--no-smooth", no_smooth, "natural: no smoothing of S");
  cmd.add_flag("--no-range", no_range, "natural: no joint ranges (+-180 degrees)");
}

fitting::NaturalOptions FitCli::natural_options(double frame_rate_hz) const {
  fitting::NaturalOptions n = natural;
  if (frame_rate_hz > 0) n.smooth.rate_hz = frame_rate_hz;
  n.smooth.enabled = !no_smooth;
  if (no_mix_filter) n.mix.sigma_deg = 0;
  if (no_range) n.range_margin_deg = 1e6;  // every range is then the anatomical limit
  return n;
}

fitting::LabelOptions FitCli::labels() const {
  fitting::LabelOptions l;
  l.source = label_source == "file" ? fitting::LabelSource::file : fitting::LabelSource::column;
  if (!motions.empty()) l.map = fitting::parse_motion_map(motions);
  return l;
}

fitting::FitOptions FitCli::fit_options() const {
  fitting::FitOptions o;
  o.points = points;
  o.pairing = pairing == "time" ? fitting::Pairing::time : fitting::Pairing::pooled;
  o.dip = dip == "fit" ? fitting::DipFit::fitted : fitting::DipFit::paper;
  o.distance = distance == "points" ? model::MixDistance::points : model::MixDistance::polyline;
  o.rate_hz = rate_hz;
  o.clamp_cubics = clamp;
  if (!calibration_from.empty())
    o.calibration = model::read_model_file(calibration_from).calibration;
  return o;
}

std::string FitCli::arguments() const {
  std::string a = "--data " + data;
  if (!motions.empty()) a += " --motions " + motions;
  if (label_source != "column") a += " --label-source " + label_source;
  a += " --points " + std::to_string(points) + " --pairing " + pairing + " --dip " + dip +
       " --distance " + distance;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", rate_hz);
  a += std::string(" --rate ") + rate;
  if (clamp) a += " --clamp";
  if (!calibration_from.empty()) a += " --calibration-from " + calibration_from;
  if (paper_model) return a + " --paper-model";
  char nat[256];
  std::snprintf(nat, sizeof nat,
                " --lambda-pool %g --lambda-personal %g --lambda-motion %g --mix-sigma %g "
                "--mix-stay %g --smooth-cutoff %g --smooth-beta %g --smooth-rate %g",
                natural.lambda_pool, natural.lambda_personal, natural.lambda_motion,
                natural.mix.sigma_deg, natural.mix.stay, natural.smooth.min_cutoff_hz,
                natural.smooth.beta, natural.smooth.rate_hz);
  a += nat;
  if (no_mix_filter) a += " --no-mix-filter";
  if (no_smooth) a += " --no-smooth";
  if (no_range) a += " --no-range";
  return a;
}

}  // namespace glovebridge::glovectl
