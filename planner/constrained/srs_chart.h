#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/srs_solver.h"
#include "planner/constrained/tool_constraint.h"

namespace srsplan::planner {

/** Options of the SRS chart (the `srs_chart` planning space). */
struct SrsChartOptions {
  /** Weight of a metre of tool travel against a radian of the chart's angles in the chart's distance
   *  (rad/m): about the joint motion a metre of tool motion takes on the iiwa. */
  double length_weight_rad_per_m{2.0};
  /** Relaxation passes over the waypoints of a simplified solution (each moves every interior waypoint
   *  halfway towards the midpoint of its neighbours when both motions stay valid and the joint path gets
   *  shorter); 0 = none. */
  int relax_passes{30};
  /** The longest motion RRTConnect, BiTRRT and KPIECE1 add in one step, in the chart's distance; 0 = OMPL's
   *  default (a fifth of the chart's maximum extent). */
  double range{0.0};
  /** The sampler draws the swivel from the interval between the start's and the goal's swivel widened by
   *  this on both sides (rad) with probability swivel_band_share, else from the whole turn. */
  double swivel_band_margin_rad{0.5};
  double swivel_band_share{0.9};
  /** IK tolerance of a chart state (m and rad; g's acceptance of its one candidate, Eq. 39). */
  double ik_tolerance{1e-9};
};

/** What a chart coordinate measures. */
enum class ChartCoordinateKind {
  kLength,    ///< m, an interval
  kAngle,     ///< rad, periodic (SO(2)), [-pi, pi)
  kBoundedAngle,  ///< rad, an interval shorter than a turn (the azimuth of a region away from the base axis)
  kQuaternion,    ///< the first of four slots holding a unit quaternion (w, x, y, z) of a free rotation
};

struct ChartCoordinate {
  std::string name;  ///< "radius_m", "azimuth_rad", "height_m", "u_m", "v_m", "t_m", "roll_rad", "rotation", "swivel_rad"
  ChartCoordinateKind kind{ChartCoordinateKind::kLength};
  double lower{0.0};   ///< bounds (kLength, kBoundedAngle)
  double upper{0.0};
  double weight{1.0};  ///< in the chart's distance (per m or per rad)
  /** A polar radius: uniform samples draw r^2 uniformly (uniform over the area, not crowding the axis). */
  bool radial{false};
};

/**
 * An explicit chart of a tool constraint's manifold for a 7-DOF SRS arm, on one branch: the free task
 * coordinates of the tool frame E plus the elbow's swivel angle psi map to joints by the SRS IK in closed
 * form (SrsSolver::SolveOnBranch), with no iteration towards the manifold.
 *
 * The coordinates are joint-aligned, in the arm's canonical base frame C (z along joint 1's axis):
 *  - position: cylindrical (radius, azimuth, height) about joint 1's axis without a positional part; on a
 *    plane facing up or down (|n . z| >= cos 45 deg) polar (radius, azimuth) about the point where that
 *    axis meets the plane; on a steeper plane Cartesian (u horizontal, v up the plane) from the shoulder's
 *    foot on it; on a line the distance t along it;
 *  - rotation: with an axis held, the roll about it measured from the azimuth (so turning joint 1 moves
 *    azimuth alone); with the orientation held, none; with no rotational part, a quaternion of the
 *    rotation relative to the azimuth;
 *  - the swivel angle psi (SrsSolver::SwivelAngle), periodic.
 * Bounds come from the region (the cylindrical hull of the box, or its hull in the plane's or line's
 * coordinates), or from the arm's reach around the shoulder, widened to hold the start and the goal.
 * Immutable; Solve is allocation-free given a workspace.
 */
class SrsChart {
 public:
  struct Workspace {
    std::unique_ptr<IkWorkspace> ik;
    IkResult result;
  };

  /** Precondition: ValidateToolConstraint(f.spec()) is nullopt. `theta_init` picks among a roll joint's
   *  2 pi shifts (the start: the same chart state always maps to the same joints). `ends` are widened
   *  into the bounds (the start and the goal). The solver and f must outlive the chart. */
  SrsChart(const SrsSolver& solver, const ToolConstraintFunction& f, const SrsBranch& branch,
           const Eigen::VectorXd& theta_init, const std::optional<ToolRegion>& region,
           const std::vector<Eigen::VectorXd>& ends, const SrsChartOptions& options = {});

  Workspace MakeWorkspace() const;

  /** Number of doubles of a chart state (a quaternion takes four). */
  int size() const { return size_; }
  /** The manifold's dimension (a quaternion counts three). */
  int dimension() const;
  const std::vector<ChartCoordinate>& coordinates() const { return coordinates_; }
  /** Slot of coordinate i in a state. */
  int slot(int i) const { return slots_[static_cast<std::size_t>(i)]; }
  const SrsBranch& branch() const { return branch_; }
  const SrsSolver& solver() const { return solver_; }
  const ToolConstraintFunction& constraint() const { return f_; }
  /** "cylindrical", "polar in plane", "cartesian in plane", "line". */
  const char* position_chart() const;

  /** The tool pose X_BE of chart state x (satisfies the constraint by construction). */
  Eigen::Isometry3d ToolPose(const double* x) const;
  /** Chart state of a configuration that satisfies the constraint (FK, then the inverse of ToolPose,
   *  and SwivelAngle); angles in [-pi, pi). */
  void CoordinatesOf(const Eigen::Ref<const Eigen::VectorXd>& q, double* x) const;
  /** Joints of chart state x on the chart's branch: false when the IK has no answer inside the limits
   *  (out of reach, a bend of the other sign, a joint beyond its limit). */
  bool Solve(const double* x, Workspace& workspace, Eigen::Ref<Eigen::VectorXd> q) const;

  /** Weighted Euclidean distance (angles the short way, a quaternion by its rotation angle). */
  double Distance(const double* a, const double* b) const;
  /** The point at t in [0, 1] of the straight chart segment a -> b (angles the short way, slerp). */
  void Interpolate(const double* a, const double* b, double t, double* out) const;
  /** Clamps intervals, wraps periodic angles, normalises the quaternion. */
  void EnforceBounds(double* x) const;
  bool SatisfiesBounds(const double* x) const;
  /** The swivel band of the sampler: centre and half width (rad; SrsChartOptions::swivel_band_margin_rad). */
  double swivel_band_centre() const { return swivel_centre_; }
  double swivel_band_half_width() const { return swivel_half_width_; }
  const SrsChartOptions& options() const { return options_; }

  /** Largest distance between two states inside the bounds (the diagonal of the box). */
  double MaximumExtent() const;
  /** Product of the weighted extents. */
  double Measure() const;

 private:
  enum class PositionChart { kCylindrical, kPolarInPlane, kCartesianInPlane, kLine };
  enum class RotationChart { kFixed, kRoll, kFree };
  void ComputeBounds(const std::optional<ToolRegion>& region, const std::vector<Eigen::VectorXd>& ends);

  const SrsSolver& solver_;
  const ToolConstraintFunction& f_;
  SrsBranch branch_;
  Eigen::VectorXd theta_init_;
  SrsChartOptions options_;
  IkOptions ik_options_;
  Eigen::Isometry3d X_CB_, X_BC_, X_ET_;
  PositionChart position_{PositionChart::kCylindrical};
  RotationChart rotation_{RotationChart::kFixed};
  // Position: origin o and in-plane axes e1, e2 (C), the line's point and direction (C).
  Eigen::Vector3d origin_C_{Eigen::Vector3d::Zero()}, e1_C_{Eigen::Vector3d::UnitX()}, e2_C_{Eigen::Vector3d::UnitY()};
  // Rotation: R_align (C) maps the tool's z onto the held axis; the roll's azimuth factor k.
  Eigen::Matrix3d R_align_C_{Eigen::Matrix3d::Identity()};
  Eigen::Matrix3d R_held_C_{Eigen::Matrix3d::Identity()};
  int roll_azimuth_factor_{0};
  bool has_azimuth_{false};
  std::vector<ChartCoordinate> coordinates_;
  std::vector<int> slots_;
  int size_{0};
  int i_radius_{-1}, i_azimuth_{-1}, i_height_{-1}, i_u_{-1}, i_v_{-1}, i_t_{-1}, i_roll_{-1}, i_rot_{-1}, i_swivel_{-1};
  double reach_m_{0.0};
  double swivel_centre_{0.0}, swivel_half_width_{M_PI};
};

/** The chart's IK and the validity as WalkChartMotion sees them (the caller may cache either). */
class ChartMotionStates {
 public:
  virtual ~ChartMotionStates() = default;
  /** The joints of chart state x, false when the chart has no answer; `index` 0 is the motion's start,
   *  1 its end, -1 a state between. */
  virtual bool Solve(const double* x, int index, Eigen::Ref<Eigen::VectorXd> q) = 0;
  /** Whether the state (x, q) is valid. */
  virtual bool Valid(const double* x, int index, const Eigen::Ref<const Eigen::VectorXd>& q) = 0;
};

/** What WalkChartMotion found. */
struct ChartWalk {
  bool valid{false};        ///< every state solved (and valid, when checked), every step within the motion step
  bool continuous{true};    ///< false: the joints kept jumping however short the step
  double t_valid{0.0};      ///< the fraction of the motion walked before the first failure (1 when valid)
  double joint_length_rad{0.0};  ///< of the walked part
  int states{0};            ///< states accepted after the start
};

/**
 * The motion a -> b of the srs_chart space: linear in the chart's coordinates (SrsChart::Interpolate),
 * walked with a step controller so that no joint moves more than `step_rad` between two accepted
 * states; with `check`, every accepted state must also be valid (the start first). A joint motion that
 * keeps jumping however short the step (a branch boundary or a singular configuration of the swivel
 * parametrisation, the wrist on joint 1's axis, on the way) is not continuous and fails. `scratch` holds
 * SrsChart::size() doubles; `out` (when given) receives the joints of every accepted state after a. A
 * walk whose joint path grows longer than max_length_rad stops there (not valid).
 */
ChartWalk WalkChartMotion(const SrsChart& chart, const double* a, const double* b, double step_rad, bool check,
                          ChartMotionStates& states, double* scratch, std::vector<Eigen::VectorXd>* out = nullptr,
                          double max_length_rad = std::numeric_limits<double>::infinity());

}  // namespace srsplan::planner
