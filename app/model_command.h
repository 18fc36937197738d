#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "app/robot_args.h"

namespace srsplan::app {

/** Arguments of `srsplan model`. */
struct ModelArgs {
  RobotArgs robot;
  /** Write the report as JSON to this file ("-" = standard output) instead of the table. */
  std::string json_path;
};

/**
 * The `srs` object of `srsplan model --json`: is_srs, tolerance_mm, error (null when SRS), and, when the
 * structure can be measured (at the tolerance, or relaxed to 50 mm to say by how much a non-SRS chain
 * misses), lengths_m (l1..l4), sign, offsets_mm (shoulder, elbow, wrist, straight, max) and paper_frame
 * (position_m, quaternion_wxyz). The error carries the advice of `context`'s option names.
 */
nlohmann::json SrsReportJson(const RobotModel& model, double srs_tolerance_mm, RobotArgsContext context);

/**
 * `srsplan model URDF`: loads the robot and prints its chain (joints, axes, limits), the SRS check with
 * its offsets, l1..l4, the paper's sign vector and where the paper's frame lies, and every mesh parsed
 * (its triangle count, or why it cannot be read). Returns 0, or 1 when a mesh is missing or broken (the
 * report still lists all of them). Throws ModelError when the URDF itself cannot be loaded.
 */
int RunModel(const ModelArgs& args);

}  // namespace srsplan::app
