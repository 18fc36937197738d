#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planner/constrained/tool_constraint.h"
#include "scene/collision_world.h"

namespace srsplan::planner {

/** What CheckPlanPath found on a path. */
struct PlanPathCheck {
  bool valid{true};
  /** The first failure ("state 12: in collision", "segment 45-46: joint step 1.997 rad > motion step
   *  0.05 rad", ...); empty when valid. */
  std::string failure;
  double max_violation{0.0};          ///< largest ||F|| of a state
  double max_segment_violation{0.0};  ///< largest ||F|| at a segment's midpoint (reported, not checked)
  double min_clearance_m{0.0};        ///< smallest obstacle clearance of a state (+inf without obstacles)
  double max_joint_step_rad{0.0};     ///< largest joint change between neighbours (infinity norm)
};

/** Options of CheckPlanPath. */
struct PlanPathCheckOptions {
  /** ||F|| a state may have. */
  double tolerance{1e-6};
  /** Largest change of any joint between neighbouring states (rad). */
  double motion_step_rad{0.05};
  /** States keep every link farther than this from every obstacle (m); 0 = no contact. */
  double clearance_margin_m{0.0};
};

/**
 * Re-checks a planned joint path the same way for every planning space: every state inside the joint
 * limits, collision-free (obstacles and self-collision of `world`, when given) beyond the clearance
 * margin and on the constraint (||F|| <= tolerance); neighbours at most motion_step_rad apart on every
 * joint, so that the straight joint motion between them, checked at that resolution, is checked by its
 * end states. A path that jumps (a state far from its neighbour, e.g. through an obstacle) fails. On such
 * a segment the constraint holds up to ||F(q_a)|| / 2 + ||F(q_b)|| / 2 + max ||F''|| / 8 with
 * ||F''|| <= 2 max(1, L) (sum_j |dq_j|)^2 per row (L the chain's length), so the midpoint's ||F||,
 * reported as max_segment_violation, needs no check of its own. Fewer than two states fail.
 */
PlanPathCheck CheckPlanPath(const ToolConstraintFunction& f, const CollisionWorld* world,
                            const std::vector<Eigen::VectorXd>& path, const PlanPathCheckOptions& options);

}  // namespace srsplan::planner
