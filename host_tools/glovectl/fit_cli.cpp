#include "fit_cli.hpp"

#include <cstdio>

#include "glovebridge/model/model_file.hpp"

namespace glovebridge::glovectl {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

void FitCli::add_to(CLI::App& cmd) {
  cmd.add_option("--data", data, "joint CSV file, or a folder of them")->required();
  cmd.add_option("--motions", motions,
                 "choose and rename motion labels: label=motion,... (a bare label keeps its name; "
                 "labels not listed are left out)");
  cmd.add_option("--label-source", label_source,
                 "where labels come from: the `motion` column, the file name without S<k>_, or "
                 "variant (motion/file: one trajectory per object, scored by motion)")
      ->check(CLI::IsMember({"column", "file", "variant"}))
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
  cmd.add_flag("--clamp,!--no-clamp", clamp,
               "hold S inside each cubic's fitted range (default; --no-clamp: extrapolate)");
  cmd.add_option("--calibration-from", calibration_from,
                 "keep the eq. 4 calibration of this model file (default: 0.1 deg/count, -100 deg)")
      ->check(CLI::ExistingFile);
  cmd.add_flag("--paper-model", paper_model,
               "fit the paper's mixed model (cubics, eq. 3) instead of the natural method");
  cmd.add_option("--lambda-pool", natural.lambda_pool, "natural: ridge strength of the pooled map")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--prior-dip", natural.prior_dip,
                 "natural: pull the pooled map (by --lambda-pool) toward the equal split of "
                 "each sensor with DIP = this times PIP")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_flag("--no-prior", no_prior,
               "natural: pull the pooled map toward zero instead (before issue 15)");
  cmd.add_option("--lambda-bias", natural.lambda_bias,
                 "natural: pull of the pooled map's bias toward zero (0: not penalised), and of "
                 "each motion's bias toward the pooled one by --lambda-motion")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--prior-blend", natural.prior_blend,
                 "natural: move a population model's maps this fraction (0..1) of the way to "
                 "the anatomical prior (every joint but thumb CMC)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--lambda-personal", natural.lambda_personal,
                 "natural: pull of a personal map toward the population's")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--lambda-motion", natural.lambda_motion,
                 "natural: pull of each motion's map toward the pooled one")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--mix-sigma", mix_sigma,
                 "natural: width of a motion's likelihood in degrees of distance (default: " +
                     num(natural.mix.sigma_deg) + ", a personal model " +
                     num(natural.personal_mix.sigma_deg) + ")")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--mix-stay", mix_stay,
                 "natural: per-frame probability that the motion stays the same (default: " +
                     num(natural.mix.stay) + ")")
      ->check(CLI::Range(0.0, 1.0));
  cmd.add_option("--mix-reset", mix_reset,
                 "natural: restart the motion belief while S is within this fraction of the "
                 "grasp's extent of the open hand, 0: never (default: " +
                     num(natural.mix.reset) + ")")
      ->check(CLI::Range(0.0, 0.99));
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
  cmd.add_flag("--variant-maps", natural.variant_maps,
               "natural, with --label-source variant: a joint map per variant (default: one per "
               "motion, shared by its variants)");
  cmd.add_flag("--no-squares", no_squares,
               "natural: no square terms in a personal model's joint maps (affine maps, as the "
               "microcontroller build needs)");
  cmd.add_flag("--no-smooth", no_smooth, "natural: no smoothing of S");
  cmd.add_flag("--no-range", no_range, "natural: no joint ranges (+-180 degrees)");
}

fitting::NaturalOptions FitCli::natural_options(double frame_rate_hz) const {
  fitting::NaturalOptions n = natural;
  if (frame_rate_hz > 0) n.smooth.rate_hz = frame_rate_hz;
  n.smooth.enabled = !no_smooth;
  for (model::MixFilter* m : {&n.mix, &n.personal_mix}) {  // an option given sets both
    if (mix_sigma) m->sigma_deg = *mix_sigma;
    if (mix_stay) m->stay = *mix_stay;
    if (mix_reset) m->reset = *mix_reset;
  }
  n.squares = !no_squares;
  if (no_prior) n.prior_dip = -1;
  if (no_mix_filter) n.mix.sigma_deg = n.personal_mix.sigma_deg = 0;
  if (no_range) n.range_margin_deg = 1e6;  // every range is then the anatomical limit
  return n;
}

fitting::LabelOptions FitCli::labels() const {
  fitting::LabelOptions l;
  l.source = label_source == "file"      ? fitting::LabelSource::file
             : label_source == "variant" ? fitting::LabelSource::variant
                                         : fitting::LabelSource::column;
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
  a += " --label-source " + label_source;
  a += " --points " + std::to_string(points) + " --pairing " + pairing + " --dip " + dip +
       " --distance " + distance;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", rate_hz);
  a += std::string(" --rate ") + rate;
  a += clamp ? " --clamp" : " --no-clamp";
  if (!calibration_from.empty()) a += " --calibration-from " + calibration_from;
  if (paper_model) return a + " --paper-model";
  char nat[256];
  std::snprintf(nat, sizeof nat,
                " --lambda-pool %g --lambda-personal %g --lambda-motion %g --smooth-cutoff %g "
                "--smooth-beta %g --smooth-rate %g",
                natural.lambda_pool, natural.lambda_personal, natural.lambda_motion,
                natural.smooth.min_cutoff_hz, natural.smooth.beta, natural.smooth.rate_hz);
  a += nat;
  if (mix_sigma) a += " --mix-sigma " + num(*mix_sigma);
  if (mix_stay) a += " --mix-stay " + num(*mix_stay);
  if (mix_reset) a += " --mix-reset " + num(*mix_reset);
  if (no_prior)
    a += " --no-prior";
  else
    a += " --prior-dip " + num(natural.prior_dip);
  if (natural.lambda_bias > 0) a += " --lambda-bias " + num(natural.lambda_bias);
  a += " --prior-blend " + num(natural.prior_blend);
  if (natural.variant_maps) a += " --variant-maps";
  if (no_mix_filter) a += " --no-mix-filter";
  if (no_squares) a += " --no-squares";
  if (no_smooth) a += " --no-smooth";
  if (no_range) a += " --no-range";
  return a;
}

}  // namespace glovebridge::glovectl
