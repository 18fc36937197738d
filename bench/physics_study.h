#pragma once

#include "ik/robot_model.h"
#include "scene/physics/physics_world.h"
#include "scene/robot_geometry.h"

namespace srsplan::bench {

/** The thread and pad experiments of srsplan_physics_benchmark --study, each in a fresh world with the
 *  settings given (the bolt's thread, the pads' friction): the iiwa at the screw start pose closes the
 *  gripper on the head for 1 s, then turns the tool 270 deg about its axis at 1.18 rad/s (joint 7's
 *  half speed, the screw task's rate) with 0.2 s ramps, descending by the pitch per turn (240 joint
 *  waypoints from damped least squares). The expected values are the laws': held below the pads'
 *  torque capacity 2 mu F r, slipping above it; frictionless pads turn nothing; the advance per turn is
 *  the pitch whatever the tool's descent; a push without torque, or a torque below the seating torque
 *  on a seated bolt, moves nothing. */
struct StudyFigures {
  /** Slip over the turn (tool roll minus bolt roll, deg) with the thread torque at 0.85 and 1.15 times
   *  2 mu F r (grip 40 N, pad-pair friction 0.81, head radius 5 mm). */
  double slip_deg_below{0.0};
  double slip_deg_above{0.0};
  /** Bolt turn with frictionless pads (deg). */
  double mu0_turn_deg{0.0};
  /** Advance per turn over the pitch, minus 1 (%), with the tool descending 2 mm per turn on a 1 mm
   *  thread. */
  double mismatch_advance_error_pct{0.0};
  /** Slide change under a 10 N push into the hole for 1 s, gripper open (mm). */
  double push_mm{0.0};
  /** Turn of a seated bolt under 0.4 N m for 1 s (deg; seating torque 10 N m). */
  double seated_turn_deg{0.0};
  /** Largest off-helix distance seen (|slide - pitch turn / 2 pi|, mm) and MLCP fallback steps. */
  double max_off_helix_mm{0.0};
  int mlcp_fallbacks{0};
  int steps{0};
  /** CPU time per step of the turns (us). */
  double us_per_step{0.0};
};

/** One row of the study: a label, the world's settings and the bolt's thread options. */
struct StudyConfig {
  const char* label;
  physics::PhysicsSettings settings;
  physics::BoltMount thread;  ///< only the thread options (friction model, armature, projection) are used
};

StudyFigures RunStudy(const RobotModel& model, const RobotGeometry& geometry, const physics::PartModel& gripper,
                      const physics::PartModel& bolt, const StudyConfig& config);

/** The configurations the study measures (the landed world, each option on its own, the shipped one). */
std::vector<StudyConfig> StudyConfigs();

}  // namespace srsplan::bench
