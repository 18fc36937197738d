#pragma once

#include <optional>

#include "ik/robot_model.h"
#include "ik/srs_structure.h"
#include "planner/cartesian_task.h"

namespace srsplan::planner {

/** A path point whose wrist point P4 (paper Fig. 1) the arm cannot place. */
struct ReachViolation {
  int point{0};
  /** Distance shoulder P2 to the wrist point the target needs (m), and the range the arm spans with
   *  its elbow joint inside its limits (m). */
  double distance_m{0.0};
  double min_m{0.0};
  double max_m{0.0};
};

/**
 * Checks every target of `path` before solving: an SRS arm places its wrist point at
 * P4 = p_7 - l4 z_7, and can do so only if l2, l3 and the elbow angle |θ4| <= the joint-4 limit span
 * the distance |P4 - P2| (law of cosines). For an arm that is SRS only within a tolerance the range is
 * widened by the idealisation bound (ReachableWristRange), so that no pose the URDF's arm reaches is
 * refused. Returns the first point that is out of reach, if any. Orientation reachability (the wrist's
 * limits) is left to the solvers.
 */
std::optional<ReachViolation> FindPointOutOfReach(const RobotModel& model, const SrsStructure& srs,
                                                  const CartesianPath& path);

}  // namespace srsplan::planner
