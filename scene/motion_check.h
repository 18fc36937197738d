#pragma once

#include <optional>

#include <Eigen/Core>

#include "scene/collision_world.h"

namespace srsplan {

/** How the motion between two configurations is checked. */
enum class MotionCheckMode {
  /** Linear interpolation in joint space at steps of at most max_step_rad on every joint. */
  kResolution,
  /** Conservative advancement: from each checked configuration, step as far as its clearance allows
   *  given a bound on how fast any point of each link can move per radian of every joint before it
   *  (a link's point moves at most sum_j |dq_j| r_jk, r_jk bounding its distance from joint j). No
   *  step moves any point further than its clearance, except the floor of tolerance_m: only a
   *  penetration shallower than tolerance_m can be missed. Far from obstacles the steps are long. */
  kConservative,
};

struct MotionCheckOptions {
  MotionCheckMode mode{MotionCheckMode::kResolution};
  /** kResolution: largest joint change between two checked configurations (rad). */
  double max_step_rad{0.01};
  /** kConservative: the shortest step moves no point of the robot more than this (m). */
  double tolerance_m{1e-4};
  /** kConservative: at most this many configurations are checked (then the result is kCollision at
   *  the last one, as the motion could not be certified). */
  int max_checks{100000};
  /** Link model of the checks (default: the world's). */
  std::optional<CollisionModel> model;
  /** Check q_b itself (the motion's start q_a is never checked: the caller has). */
  bool include_end{true};
};

enum class MotionStatus {
  kFree,          ///< no checked configuration collides
  kCollision,     ///< see the fields of the first colliding configuration
  kInvalidInput,  ///< wrong sizes or non-finite joints
};
std::string to_string(MotionStatus status);

/** The first colliding configuration of a motion, if any. */
struct MotionCheckResult {
  MotionStatus status{MotionStatus::kFree};
  /** Configurations evaluated. */
  int checks{0};
  /** Where the first collision is: q = q_a + s (q_b - q_a), s in (0, 1]. */
  double s{0.0};
  Eigen::VectorXd q;
  /** Its clearance query (links, the colliding link and obstacle or self pair). */
  ClearanceResult at;
  /** Minimum obstacle clearance over the checked configurations (m). */
  double min_clearance_m{std::numeric_limits<double>::infinity()};
};

/** Checks the straight joint-space motion from q_a to q_b in `world`. Reuses the storage of `result`. */
void CheckMotion(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q_a,
                 const Eigen::Ref<const Eigen::VectorXd>& q_b, const MotionCheckOptions& options,
                 CollisionWorld::Workspace& workspace, MotionCheckResult* result);

}  // namespace srsplan
