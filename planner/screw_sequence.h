#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/physics/physics_world.h"

namespace srsplan::planner {

/** How the screw task is played in the physics world (the paper's Section 3.2 with a gripper in the
 *  loop): the sequence of approach, close, stroke, open and reset, each phase ending on an event of
 *  the world (contact, open fingers) or when the reference reaches the phase's last path point. */
struct ScrewSimulationOptions {
  /** Every joint moves at most this fraction of its URDF velocity limit between path points. */
  double speed_fraction{0.5};
  /** The approach starts this far above the grip pose (m, along -g, i.e. world +z). */
  double approach_lift_m{0.02};
  /** Hold after the approach before closing (s). */
  double settle_time_s{0.2};
  /** The most time the gripper is given to close on the head: the stroke starts once both pads
   *  press on it with the grip force (kGripHoldSteps steps in a row); past this the run stops with
   *  ScrewSimulationStatus::kGripNotEstablished (s). */
  double close_timeout_s{2.0};
  /** The most time the gripper is given to open: the reset starts once both fingers are back at
   *  their open position and no pad touches the head; past this the run stops with
   *  ScrewSimulationStatus::kGripperDidNotOpen (s). */
  double open_timeout_s{2.0};
  /** Keep one sample of the time series every this many steps (the sample's forces are means over
   *  them). */
  int sample_every_steps{10};
};

/** A stroke starts once, kGripHoldSteps steps in a row, both pads touch the head (each within
 *  kPadTouchTolerance_m: the mimic-coupled fingers of a rigid gripper centre on their own axis, so on a
 *  head a few micrometres off it one pad presses and the other stops at that distance) and press it
 *  with a mean normal force of at least kGripEstablishedFraction of the grip force; a reset once, as
 *  many steps in a row, both fingers rest at their open position without touching the head. */
constexpr int kGripHoldSteps = 20;
constexpr double kGripEstablishedFraction = 0.95;
constexpr double kPadTouchTolerance_m = 1e-5;
/** Finger position within this of the open position counts as open (m). */
constexpr double kFingerOpenTolerance_m = 1e-4;
/** A bolt whose slide is this far from its helix (or past the seat) is in an impossible state (m). */
constexpr double kHelixTolerance_m = 1e-5;

/** One task: a solver's joint trajectory of a screw path (strokes and resets, as GeneratePath makes
 *  them) and the world it runs in. */
struct ScrewSimulationInput {
  physics::WorldSpec world;  ///< robot, geometry, gripper, bolt (its X_WH is set from q_start), obstacles, settings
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

/** What the bolt's joints say: on its helix above the plate, seated (the head on the plate), or a
 *  state the thread forbids (the slide off its helix, or past the seat; kHelixTolerance_m). */
enum class BoltState { kThreaded, kSeated, kOffHelix, kPastSeat };
const char* to_string(BoltState state);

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
  /** The grip: the force of the fingers' motors (physics::StepContacts::grip_force_n), the mean over
   *  the sample's steps (N; at most the grip force commanded). */
  double grip_force_n{0.0};
  /** The larger pad's normal force on the bolt, the mean over the sample's steps (N): the grip plus
   *  whatever the arm or a finger's joint adds. */
  double pad_force_n{0.0};
  double finger_m{0.0};
  BoltState bolt_state{BoltState::kThreaded};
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

enum class ScrewSimulationStatus {
  kOk,
  kWorldInvalid,
  kTrajectoryInvalid,
  kApproachUnreachable,
  /** The pads did not come to press on the head with the grip force within close_timeout_s. */
  kGripNotEstablished,
  /** The fingers did not get back to their open position, clear of the head, within open_timeout_s. */
  kGripperDidNotOpen,
  /** The bolt's joints left what the thread allows (BoltState::kOffHelix or kPastSeat). */
  kImpossibleState,
};
const char* to_string(ScrewSimulationStatus status);

struct ScrewSimulationResult {
  ScrewSimulationStatus status{ScrewSimulationStatus::kOk};
  /** What went wrong (phase, stroke, time), empty when kOk. */
  std::string message;
  /** Bolt travel into the hole at the end and what the task commands (pitch * turns). */
  double depth_m{0.0};
  double commanded_depth_m{0.0};
  /** Largest |slip| within each stroke (deg). */
  std::vector<double> slip_deg_per_stroke;
  double max_slip_deg_per_stroke{0.0};
  double max_penetration_m{0.0};
  double max_contact_force_n{0.0};
  /** Largest sample of the grip, the fingers' motor force (N; a mean over sample_every_steps steps;
   *  at most the grip force commanded). */
  double max_grip_force_n{0.0};
  /** Largest sample of the larger pad's normal force (N; a mean over sample_every_steps steps). */
  double max_pad_force_n{0.0};
  /** How far max_pad_force_n exceeds the grip force commanded (N, >= 0): a load on a pad from outside
   *  the gripper's drive (physics::StepContacts::pad_overload_n), reported apart from the grip. */
  double max_pad_overload_n{0.0};
  double max_tracking_error_rad{0.0};
  /** The head reached the plate (first time, s; < 0 when it did not), and how far the bolt turned
   *  while seated (deg: tightening beyond the seat needs the seating torque). */
  bool seated{false};
  double seated_at_s{-1.0};
  double turn_while_seated_deg{0.0};
  /** Time each stroke started (both pads pressing with the grip force) and each reset started
   *  (fingers open and clear of the head) (s). */
  std::vector<double> stroke_start_s;
  std::vector<double> reset_start_s;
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
  /** For every path point (row of `q`), the time the reference reaches it (s; -1 when the run stopped
   *  before it): maps replay frames to the samples' time. */
  std::vector<double> point_time_s;
};

/** Builds a fresh world from `input.world` (the hole under the tool at FK(q_start)) and plays the task:
 *  approach from above with the gripper open, close on the head and wait until both pads press with the
 *  grip force, stroke, open and wait until the fingers are clear, reset, close, next stroke, open. Each
 *  move between path points is a straight joint move timed so that no joint exceeds speed_fraction of its
 *  velocity limit, tracked by the joint motors. Every sample's bolt state is checked against the thread
 *  (helix and seat, kHelixTolerance_m). */
ScrewSimulationResult SimulateScrewTask(const ScrewSimulationInput& input);

}  // namespace srsplan::planner
