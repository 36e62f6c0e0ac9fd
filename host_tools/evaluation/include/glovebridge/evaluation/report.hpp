#pragma once
// `glovectl eval` output: one JSON object (--json) or a readable table.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glovebridge/evaluation/evaluate.hpp"

namespace glovebridge::evaluation {

// The metrics of one evaluation: overall_rms_deg, overall_mae_deg,
// joint_rms_deg / joint_mae_deg (by the 15 column names), group_rms_deg /
// group_mae_deg, motion_rms_deg / motion_mae_deg, dominant_motion_accuracy
// (null without ratios or labels), dominant_motion_by_motion, frames.
nlohmann::json metrics_json(const Metrics& m);

// Cross-validated: every figure is the mean over the folds that have it (the
// protocol of the data README's figures), `frames` the sum, `pooled` the
// metrics over all test frames together, `folds` each fold's metrics.
nlohmann::json folds_json(const std::vector<Fold>& folds);

std::string metrics_text(const nlohmann::json& report);

}  // namespace glovebridge::evaluation
