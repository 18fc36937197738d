#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/physics/physics_world.h"

namespace srsplan::physics {

/** How the screw task is played in the world (the paper's Section 3.2 with a gripper in the loop). */
struct ScrewSimulationOptions {
  /** Every joint moves at most this fraction of its URDF velocity limit between path points. */
  double speed_fraction{0.5};
  /** The approach starts this far above the grip pose (m, along -g, i.e. world +z). */
  double approach_lift_m{0.02};
  /** Time the gripper is given to close on the head, and to open (s). */
  double close_time_s{0.5};
  double open_time_s{0.3};
  /** Hold after the approach before closing (s). */
  double settle_time_s{0.2};
  /** Keep one sample of the time series every this many steps. */
  int sample_every_steps{10};
};

/** One task: a solver's joint trajectory of a screw path (strokes and resets, as GeneratePath makes
 *  them) and the world it runs in. */
struct ScrewSimulationInput {
  WorldSpec world;  ///< robot, geometry, gripper, bolt (its X_WH is set from q_start), obstacles, settings
  /** Joints of every path point: strokes * screw_points + (strokes - 1) * reset_points rows. */
  std::vector<Eigen::VectorXd> q;
  int strokes{2};
  int screw_points{250};
  int reset_points{164};
  /** Tool roll per stroke the task commands (rad): the commanded depth is pitch * turns. */
  double roll_per_stroke_rad{0.0};
  /** The task's start joints: the hole is placed so that the bolt head is at the tool at FK(q_start). */
  Eigen::VectorXd q_start;
  ScrewSimulationOptions options;
};

/** Phases of the task. */
enum class ScrewPhase { kApproach, kClose, kStroke, kOpen, kReset };
const char* to_string(ScrewPhase phase);

/** One sample of the time series. */
struct ScrewSample {
  double time_s{0.0};
  ScrewPhase phase{ScrewPhase::kApproach};
  int stroke{0};
  double depth_m{0.0};
  double commanded_depth_m{0.0};
  /** Gripper roll minus bolt roll since the stroke began (deg); 0 outside strokes. */
  double slip_deg{0.0};
  double tracking_error_rad{0.0};
  double grip_force_n{0.0};
  double finger_m{0.0};
};

/** Contact of a robot link with an obstacle over consecutive steps. */
struct ContactInterval {
  std::string robot_link;
  std::string obstacle;
  double begin_s{0.0};
  double end_s{0.0};
  double max_depth_m{0.0};
  double max_force_n{0.0};
};

enum class ScrewSimulationStatus { kOk, kWorldInvalid, kTrajectoryInvalid, kApproachUnreachable };
const char* to_string(ScrewSimulationStatus status);

struct ScrewSimulationResult {
  ScrewSimulationStatus status{ScrewSimulationStatus::kOk};
  std::string message;
  /** Bolt travel into the hole at the end and what the task commands (pitch * turns). */
  double depth_m{0.0};
  double commanded_depth_m{0.0};
  /** Largest |slip| within each stroke (deg). */
  std::vector<double> slip_deg_per_stroke;
  double max_slip_deg_per_stroke{0.0};
  double max_penetration_m{0.0};
  double max_contact_force_n{0.0};
  double max_grip_force_n{0.0};
  double max_tracking_error_rad{0.0};
  std::vector<ContactInterval> robot_scene_contacts;
  int steps{0};
  /** Steps on which MLCP failed and fell back to sequential impulse. */
  int mlcp_fallbacks{0};
  double simulated_s{0.0};
  /** Time spent in PhysicsWorld::Step: wall (s) and the thread's CPU time (s; what one core spends,
   *  without the time other processes hold it), the CPU time per step (us), simulated time over CPU
   *  time (the real-time factor on one core) and over wall time. */
  double wall_s{0.0};
  double cpu_s{0.0};
  double us_per_step{0.0};
  double real_time_factor{0.0};
  double wall_real_time_factor{0.0};
  std::vector<ScrewSample> samples;
  /** Where the hole was placed (the plate's frame in the world) and the thread's pitch (m per turn):
   *  the bolt's frame is the part's q = 0 pose slid by -depth along the hole's z and turned by
   *  -2 pi depth / pitch about it (right-hand thread). */
  Eigen::Isometry3d X_WH{Eigen::Isometry3d::Identity()};
  double pitch_m{0.0};
  /** For every path point (row of `q`), the time the reference reaches it (s): maps replay frames to
   *  the samples' time. */
  std::vector<double> point_time_s;
};

/** Builds a fresh world from `input.world` (the hole under the tool at FK(q_start)) and plays the task:
 *  approach from above with the gripper open, close on the head, stroke, open, reset, close, next
 *  stroke, open. The trajectory is time-parameterised within the joints' velocity limits
 *  (ScrewSimulationOptions::speed_fraction) and tracked by the joint motors. */
ScrewSimulationResult SimulateScrewTask(const ScrewSimulationInput& input);

}  // namespace srsplan::physics
