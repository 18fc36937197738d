#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"
#include "scene/obstacle.h"
#include "scene/physics/part_model.h"
#include "scene/robot_geometry.h"

namespace srsplan::physics {

/** Bullet's constraint solvers offered: sequential impulse (projected Gauss-Seidel, a fixed number of
 *  iterations) or the MLCP formulation solved by Dantzig's pivoting method (a direct solve; Bullet falls
 *  back to sequential impulse on a step where it fails, counted in mlcp_fallbacks()). */
enum class SolverKind { kSequentialImpulse, kMlcpDantzig };

/** "sequential_impulse", "mlcp_dantzig". */
const char* to_string(SolverKind kind);
std::optional<SolverKind> ParseSolverKind(const std::string& name);

/** Which of the scene's robot geometries becomes the arm's colliders (RobotGeometry's models). */
enum class LinkCollider { kCapsule, kConvexHull };
const char* to_string(LinkCollider kind);
std::optional<LinkCollider> ParseLinkCollider(const std::string& name);

/** Largest time step accepted (s). Measured on the gripped head (40 N per pad, a quarter turn): the
 *  pads' penetration on closing grows from 0.013 mm at 1 ms to 0.043, 0.070 and 0.24 mm at 2, 3 and 5 ms,
 *  and at 8 ms the grip force no longer settles to the commanded one (28 of 40 N). */
constexpr double kMaxStableTimeStep_s = 5e-3;

/** How the world integrates. Every figure is printed with the results. */
struct PhysicsSettings {
  SolverKind solver{SolverKind::kSequentialImpulse};
  /** Fixed time step (s); one Bullet step per call, no sub-stepping. */
  double time_step_s{1e-3};
  /** Constraint solver iterations per step (sequential impulse, and MLCP's fallback to it). */
  int solver_iterations{100};
  Eigen::Vector3d gravity_m_s2{0.0, 0.0, -9.81};
  /** Coulomb friction coefficient of every collider (the pair uses the product of the two, so the
   *  default 0.9 gives 0.81 between two parts: rubber-faced pad on steel, our assumption). */
  double friction{0.9};
  double restitution{0.0};
  /** Collision margin of boxes, cylinders and hulls (Bullet's default, 0.04 m, exceeds the parts). */
  double collision_margin_m{2e-4};
  /** Bullet's per-coordinate velocity clamp (default 100, which stalls the light bolt's joints). */
  double max_coordinate_velocity{1e4};
  /** Joint motor position gain: the fraction of the position error a motor removes per step. */
  double position_gain{0.2};
  /** Position correction of the thread's and the fingers' gear constraints (fraction per step). */
  double gear_erp{0.2};
  LinkCollider link_collider{LinkCollider::kCapsule};
  /** The solver stops iterating once the squared residual is below this (Bullet's
   *  m_leastSquaresResidualThreshold; 0 = always run every iteration, Bullet's default). */
  double residual_threshold{0.0};
  /** Warm-start the multibody constraints (joint motors, limits, gears, multibody contacts) with
   *  the last step's impulses (Bullet's SOLVER_USE_ARTICULATED_WARMSTARTING; off by default). */
  bool articulated_warm_start{false};
  /** Friction in two tangent directions at each contact point (SOLVER_USE_2_FRICTION_DIRECTIONS, the
   *  multibody world's default: sequential impulse clamps the pair to Coulomb's cone, MLCP each row to
   *  mu times the normal impulse). Off: one tangent direction, the other frictionless. */
  bool cone_friction{true};
  /** Constraint force mixing of every constraint row (Bullet's m_globalCfm, scaled by 1 / time step
   *  on the MLCP's diagonal). The pads' contacts on the bolt and the joint rows are linearly dependent,
   *  so the MLCP matrix is singular without it (Dantzig failed on 4784 of 5393 steps at 0); at 1e-6 the
   *  regularised contacts creep under load (2.6 deg over a 270 deg turn at 85 % of the pads' torque
   *  capacity), at 1e-8 to 1e-10 they do not (0.06 deg). */
  double global_cfm{1e-8};
  /** Passes over the non-contact rows (motors, limits, gears) per solver iteration. */
  int non_contact_inner_iterations{1};
  /** Drop every contact point before each step so that each step's contacts are found afresh. Bullet
   *  keeps up to four points per pair from earlier steps and refreshes their positions but not their
   *  normals: on the gripped, turning head the kept normals turn away from the pads' (by the angle
   *  turned since they were found) and push the head around and the pads apart. */
  bool fresh_contacts{true};
  /** Couple the fingers' and the thread's joints with Bullet's btMultiBodyGearConstraint instead of our
   *  one-row coupling (measurements only: Bullet's MLCP solver assembles the gear's row without the cross
   *  term of its two halves, and fails on every step of a world that has one). */
  bool bullet_gear_constraint{false};
  /** Bullet's split impulse flag (on by default; Bullet 3.24 implements it for rigid bodies only). */
  bool split_impulse{true};
};

/** The gripper mounted on the flange. */
struct GripperMount {
  PartModel part;
  /** Pose of the gripper's root link in the robot's tip (flange) frame. */
  Eigen::Isometry3d X_TG{Eigen::Isometry3d::Identity()};
  /** Name of the fixed link whose origin is the tool centre point. */
  std::string tcp_link{"gripper_tcp"};
  /** Force limit of each finger's closing motor (N): the grip force of each pad. */
  double grip_force_n{40.0};
  /** Closing and opening speed of each finger (m/s). */
  double finger_speed_m_s{0.05};
  /** Finger joint position the fingers open to (m from fully open); unset = fully open. */
  std::optional<double> open_position_m;
};

/** How the thread's friction torque enters the world. */
enum class ThreadFriction { kMotor, kExplicit };

/** The bolt in its threaded hole: the part's root is the plate (fixed at X_WH), below it a prismatic
 *  and then a revolute link along the hole's axis. */
struct BoltMount {
  PartModel part;
  /** Pose of the hole frame (the part's root) in the world (= the robot's base frame). */
  Eigen::Isometry3d X_WH{Eigen::Isometry3d::Identity()};
  /** Thread pitch (m per turn); the slide follows the turn by pitch / 2 pi (right-hand thread). */
  double pitch_m{0.001};
  /** Friction torque of the thread (N m): the torque the turn needs while the head is off the plate. */
  double friction_torque_nm{0.05};
  /** Torque the turn needs once the head bears on the plate (N m): the seated bolt turns further in
   *  (tightening, the slide held at the seat) or back out only above it. */
  double seating_torque_nm{10.0};
  /** How the thread's friction is applied: a bounded zero-velocity motor constraint on the turn, or an
   *  explicit regularised Coulomb torque -T sat(w / w0) added before each step. */
  ThreadFriction thread_friction{ThreadFriction::kMotor};
  /** w0 of the explicit torque (rad/s). */
  double explicit_regularisation_rad_s{0.05};
  /** Reflected inertia added to the turn joint (kg m^2) and weightless mass added to the slide (kg)
   *  (armature): conditions the solver, whose iterations move momentum between light and heavy bodies. */
  double turn_armature_kg_m2{1e-5};
  double slide_armature_kg{0.0};
  /** After each step, put the slide back on the helix (mass-weighted projection of position and
   *  velocity): the helix is a hard coupling whatever the solver's residual. */
  bool project_helix{true};
  /** A loose bolt: no thread, the bolt a free body (6 degrees of freedom) starting at its q = 0 pose,
   *  the plate a static body it can rest on (tests of dropping and holding it). */
  bool free{false};
};

/** What to build. The pointers must outlive the world. */
struct WorldSpec {
  const RobotModel* robot{nullptr};
  const RobotGeometry* geometry{nullptr};
  std::optional<GripperMount> gripper;
  std::optional<BoltMount> bolt;
  std::vector<Obstacle> obstacles;
  PhysicsSettings settings;
};

enum class BuildStatus { kOk, kInvalidSettings, kMissingInertia, kInvalidPart };
const char* to_string(BuildStatus status);

/** The gap reported for a finger farther from the bolt than Bullet's contact threshold (m). */
constexpr double kFarGap_m = 1.0;

/** A robot link in contact with an obstacle during one step. */
struct RobotSceneContact {
  std::string robot_link;
  std::string obstacle;
  double depth_m{0.0};
  double force_n{0.0};
};

/** Figures of one step's contacts. */
struct StepContacts {
  /** Deepest penetration of any contact (m, >= 0). */
  double max_penetration_m{0.0};
  /** Largest normal force of one contact point (applied impulse / time step, N). */
  double max_contact_force_n{0.0};
  /** Normal force of each finger's pad on the bolt (N; the first finger, then its mimic). */
  std::array<double, 2> pad_force_n{0.0, 0.0};
  /** The bolt's contact force on each finger along the finger's joint axis, positive opening it (N):
   *  the part of the pad's load that the finger's drive has to hold; the rest is taken by the joint. */
  std::array<double, 2> pad_axial_force_n{0.0, 0.0};
  /** The grip: the force the fingers' motors apply, the mean of the two (N). At most
   *  GripperMount::grip_force_n by construction: that force itself while a pad presses on the bolt,
   *  the velocity motor's impulse / time step while the fingers move. */
  double grip_force_n{0.0};
  /** How far the larger pad's normal force exceeds the grip (N, >= 0): a load from outside the
   *  gripper's drive (the arm pushing the bolt into a finger, a finger held at its joint limit, a pad's
   *  edge or a finger's side pressed on the head), reported apart from the grip. */
  double pad_overload_n{0.0};
  /** Gap between each finger and the bolt (m): 0 when touching, the nearest point's distance when
   *  within Bullet's contact threshold (a few tenths of a millimetre), infinity when farther. */
  std::array<double, 2> pad_gap_m{kFarGap_m, kFarGap_m};
  std::vector<RobotSceneContact> robot_scene;
};

/** Gripper motor command. */
enum class GripperCommand { kOpen, kClose };

/**
 * The Bullet multibody world (btMultiBodyDynamicsWorld, double precision): the robot as a btMultiBody
 * built from the RobotModel and its URDF inertials (each body's link frame is its principal frame of
 * inertia), joint limit constraints and effort-bounded joint motors; the gripper fixed to the flange,
 * its fingers prismatic, coupled by a gear constraint and each closed by a force-limited motor; the
 * bolt as a multibody on the hole frame whose prismatic and revolute links are coupled by a gear
 * constraint (ratio -pitch / 2 pi) and whose turn is held back by a bounded-impulse zero-velocity
 * motor (thread friction); obstacles as static bodies. Nothing attaches bolt and gripper but contact.
 *
 * Single-threaded and deterministic: the same spec and the same calls give the same bits.
 */
class PhysicsWorld {
 public:
  struct BuildResult {
    BuildStatus status{BuildStatus::kOk};
    /** What is wrong, naming the setting or part field (empty when kOk). */
    std::string message;
    std::unique_ptr<PhysicsWorld> world;
  };
  static BuildResult Build(const WorldSpec& spec);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsSettings& settings() const;
  double time_s() const;

  /** Puts the robot at q with zero velocity (motor targets q, gripper fingers at `finger_m`). */
  void ResetRobot(const Eigen::VectorXd& q, double finger_m = 0.0);
  /** Joint motor targets for the next steps: position q (rad) and velocity qd (rad/s). */
  void SetJointTargets(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  Eigen::VectorXd joint_positions() const;
  Eigen::VectorXd joint_velocities() const;
  /** World pose of every body frame (base, then the frame of each joint rotated by q_i) and the tip:
   *  the same list as JointFrames of ik/kinematics.h, read from the multibody's link transforms. */
  std::vector<Eigen::Isometry3d> BodyFrames() const;
  /** World pose of the tool centre point (the gripper's tcp link); the tip when there is no gripper. */
  Eigen::Isometry3d ToolFrame() const;

  /** Closes (force-limited at grip_force_n per finger) or opens (to GripperMount::open_position_m,
   *  the joint's lower limit when unset). */
  void CommandGripper(GripperCommand command);
  /** Finger joint position of the first finger (m from fully open). */
  double finger_position_m() const;
  /** The position the fingers open to (GripperMount::open_position_m, else fully open; m). */
  double finger_open_position_m() const;

  /** The bolt's slide along the hole axis (m, decreasing as it goes in) and turn about it (rad); for a
   *  free bolt the slide is its frame's height above the q = 0 pose along the hole axis, the turn 0. */
  double bolt_slide_m() const;
  double bolt_turn_rad() const;
  bool bolt_is_free() const;
  /** Adds a torque about the hole axis to the bolt for the next step only (tests, N m). */
  void ApplyBoltTorque(double torque_nm);
  /** Adds a force along the hole axis (+ out of the hole) to the bolt for the next step only (N). */
  void ApplyBoltForce(double force_n);
  /** Adds a force (robot base frame, N) at the centre of a free bolt's head for the next step only (tests:
   *  a known load pushing the bolt into a pad); no effect on a threaded bolt. */
  void ApplyFreeBoltForce(const Eigen::Vector3d& force_n);
  /** Puts the threaded bolt at this turn (rad) on its helix (the slide follows; at rest). */
  void ResetBolt(double turn_rad);
  /** Slide of the seat: the head's bearing face on the plate (m, the slide's lower limit). */
  double bolt_seat_slide_m() const;
  /** True when the threaded bolt's head bears on the plate. */
  bool bolt_seated() const;
  /** World pose of the bolt link frame (its origin on the head's bearing face, z out of the hole). */
  Eigen::Isometry3d BoltFrame() const;

  /** Steps on which the MLCP solver failed and Bullet fell back to sequential impulse (0 for SI). */
  int mlcp_fallbacks() const;

  /** Advances one time step; returns that step's contact figures. */
  StepContacts Step();

 private:
  struct Impl;
  explicit PhysicsWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/** Where a bolt's hole must be so that, with the robot at the tool pose X_WT (z into the hole), the
 *  bolt's grip point (the centre of its widest cylinder collider, the head) is at the tool centre:
 *  the hole frame's z is -z of the tool, its origin below the head by the slide's q = 0 offset. */
Eigen::Isometry3d HoleFrameUnderTool(const PartModel& bolt, const Eigen::Isometry3d& X_WT);

}  // namespace srsplan::physics
