#pragma once

#include <string>

#include "planner/scenario/robot_args.h"

namespace srsplan::app {

/** Arguments of `srsplan model`. */
struct ModelArgs {
  scenario::RobotArgs robot;
  /** Write the report as JSON to this file ("-" = standard output) instead of the table. */
  std::string json_path;
};

/**
 * `srsplan model URDF`: loads the robot and prints its chain (joints, axes, limits), the SRS check with
 * its offsets, l1..l4, the paper's sign vector and where the paper's frame lies, and every mesh parsed
 * (its triangle count, or why it cannot be read). Returns 0, or 1 when a mesh is missing or broken (the
 * report still lists all of them). Throws ModelError when the URDF itself cannot be loaded.
 */
int RunModel(const ModelArgs& args);

}  // namespace srsplan::app
