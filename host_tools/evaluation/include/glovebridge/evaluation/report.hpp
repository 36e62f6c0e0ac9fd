#pragma once
// `glovectl eval` output: one JSON object (--json) or a readable table.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "glovebridge/evaluation/evaluate.hpp"

namespace glovebridge::evaluation {

// Keys keep the order they are written in (joints in CSV order, groups MCP,
// PIP, DIP, thumb), so the JSON and the table read like the docs.
using Json = nlohmann::ordered_json;

// The metrics of one evaluation: overall_rms_deg, overall_mae_deg,
// joint_rms_deg / joint_mae_deg (by the 15 column names), group_rms_deg /
// group_mae_deg, motion_rms_deg / motion_mae_deg, dominant_motion_accuracy
// (null without ratios or labels), dominant_motion_by_motion, frames.
Json metrics_json(const Metrics& m);

// Cross-validated: every figure is the mean over the folds that have it (the
// protocol of the data README's figures), `frames` the sum, `pooled` the
// metrics over all test frames together, `folds` each fold's metrics.
Json folds_json(const std::vector<Fold>& folds);

std::string metrics_text(const Json& report);

}  // namespace glovebridge::evaluation
