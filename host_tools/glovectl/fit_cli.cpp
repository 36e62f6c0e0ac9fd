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
  return a;
}

}  // namespace glovebridge::glovectl
