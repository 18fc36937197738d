#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "ik/robot_model.h"
#include "ik/srs_structure.h"
#include "planner/scenario/robot_args.h"

namespace srsplan::scenario {

/** The SRS check of a robot as `srsplan model` reports it. */
struct SrsReport {
  double tolerance_mm{0.0};
  /** The structure at the tolerance; unset when the chain is not SRS within it. */
  std::optional<SrsStructure> srs;
  /** The structure measured (at the tolerance, or with the check relaxed to 50 mm to say by how much a
   *  chain misses); unset when the chain has no joints for one at all. */
  std::optional<SrsStructure> measured;
  /** Why the chain is not SRS, with the advice of the context's option names; empty when it is. */
  std::string error;
};

/** Checks `model` at `tolerance_mm`. */
SrsReport CheckSrs(const RobotModel& model, double tolerance_mm, RobotArgsContext context);

/**
 * The `srs` object of `srsplan model --json`: is_srs, tolerance_mm, error (null when SRS), and, when the
 * structure was measured, lengths_m (l1..l4), sign, offsets_mm (shoulder, elbow, wrist, straight, max)
 * and paper_frame (position_m, quaternion_wxyz).
 */
nlohmann::json SrsReportJson(const SrsReport& report);

}  // namespace srsplan::scenario
