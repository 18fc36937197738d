#pragma once

#include <vector>

#include <Eigen/Core>

#include "ik/robot_model.h"
#include "scene/physics/part_model.h"
#include "scene/robot_geometry.h"

namespace srsplan::bench {

/** The step cost of a plain Bullet arm with a gripper, the reference of srsplan_physics_benchmark:
 *  a btMultiBodyDynamicsWorld built the way Bullet's own examples build one (fixed-base btMultiBody
 *  from the model's inertials with diagonal inertia at the centre of mass, joint motors bounded by the
 *  URDF efforts, the same capsule colliders, the gripper's palm fixed to the flange and its fingers on
 *  prismatic joints coupled by btMultiBodyGearConstraint, Bullet's default sequential-impulse solver
 *  and contact handling), tracking the joint points `q` (each held `steps_per_point` steps) with
 *  nothing to grip. */
struct PlainBulletRun {
  int steps{0};
  /** The stepping thread's CPU time per step (us). */
  double us_per_step{0.0};
  /** Largest |q - q_ref| over the run (rad): it tracks like our world. */
  double max_tracking_error_rad{0.0};
};
PlainBulletRun RunPlainBulletArm(const RobotModel& model, const RobotGeometry& geometry, const physics::PartModel& gripper,
                                 const std::vector<Eigen::VectorXd>& q, int steps_per_point, double time_step_s,
                                 int iterations);

}  // namespace srsplan::bench
