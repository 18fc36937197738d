#pragma once

#include <optional>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "ik/kinematics.h"
#include "ik/robot_model.h"

namespace srsplan::planner {

/** A Cartesian constraint on the tool frame E = tip * X_TE, in the model's base frame B. Each part is
 *  optional; at most one rotational part (axis or orientation) and one positional part (plane or line)
 *  may be combined. */
struct ToolConstraintSpec {
  /** Pose of the tool frame E in the tip link frame T (the scenario's tool offset). */
  Eigen::Isometry3d X_TE{Eigen::Isometry3d::Identity()};
  /** `axis`: the tool's z axis held along this direction (normalised on use), roll free. */
  std::optional<Eigen::Vector3d> axis_B;
  /** `orientation`: the whole rotation R_BE held. */
  std::optional<Eigen::Matrix3d> orientation_B;
  /** `plane`: the tool point on the plane through point_B with normal normal_B. */
  struct Plane {
    Eigen::Vector3d point_B{Eigen::Vector3d::Zero()};
    Eigen::Vector3d normal_B{Eigen::Vector3d::UnitZ()};
  };
  std::optional<Plane> plane;
  /** `line`: the tool point on the line through point_B along direction_B. */
  struct Line {
    Eigen::Vector3d point_B{Eigen::Vector3d::Zero()};
    Eigen::Vector3d direction_B{Eigen::Vector3d::UnitZ()};
  };
  std::optional<Line> line;
  /** isSatisfied holds when ||F(q)|| <= tolerance (F mixes rad and m rows). */
  double tolerance{1e-6};
};

/** nullopt when the spec is usable, else a message naming the field ("axis: expected a nonzero
 *  direction", "orientation: cannot be combined with axis", ...); the caller prefixes file and task. */
std::optional<std::string> ValidateToolConstraint(const ToolConstraintSpec& spec);

/** An axis-aligned box of tool points (m, base frame): where the sampler draws the free directions. */
struct ToolRegion {
  Eigen::Vector3d min_B{Eigen::Vector3d::Zero()};
  Eigen::Vector3d max_B{Eigen::Vector3d::Zero()};
};

/**
 * F(q) and its Jacobian for a ToolConstraintSpec, on the model's joints. Rows, in order: the rotational
 * part (axis: e1.z, e2.z with e1, e2 spanning the plane normal to the held axis, 2 rows; orientation:
 * log(R_held^T R_BE(q)) as a rotation vector, 3 rows), then the positional part (plane: n.(p - p0),
 * 1 row; line: e1.(p - p0), e2.(p - p0), 2 rows). The Jacobian is built from the geometric Jacobian
 * (ik/kinematics.h). Immutable; every method is const and allocation-free given sized outputs.
 */
class ToolConstraintFunction {
 public:
  /** Preconditions: ValidateToolConstraint(spec) is nullopt and the chain has at most 16 joints. */
  ToolConstraintFunction(const RobotModel& model, const ToolConstraintSpec& spec);

  const RobotModel& model() const { return model_; }
  const ToolConstraintSpec& spec() const { return spec_; }
  int rows() const { return rows_; }

  /** X_BE(q) = FK(q) * X_TE. */
  Eigen::Isometry3d ToolPose(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /** F(q); precondition: F.size() == rows(). */
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> F) const;
  /** dF/dq (rows() x n). `scratch` holds the tip's geometric Jacobian (resized once). */
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> J,
                        Jacobian* scratch) const;
  /** ||F(q)||. */
  double Violation(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /** The pose nearest X_BE that satisfies the constraint: the rotation turned by the least angle onto
   *  the held axis (or replaced by the held rotation), the tool point projected onto the plane or line
   *  (orthogonally), the free parts left as they are. */
  Eigen::Isometry3d NearestSatisfyingPose(const Eigen::Isometry3d& X_BE) const;

  /** A pose satisfying the constraint with its free parts drawn uniformly: roll about the held axis in
   *  [-pi, pi), a uniformly random rotation when no rotation is held, the tool point uniform in
   *  `region` (then projected orthogonally onto the plane; on a line, uniform over the line's chord
   *  through the region). */
  Eigen::Isometry3d SamplePose(const ToolRegion& region, std::mt19937_64& rng) const;

  /** True when the tool's z axis points along the held axis (z . d > 0); true without an axis part. */
  bool OnHeldBranch(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  const RobotModel& model_;
  ToolConstraintSpec spec_;
  int rows_{0};
  Eigen::Vector3d axis_{Eigen::Vector3d::UnitZ()}, axis_e1_, axis_e2_;
  Eigen::Vector3d plane_normal_{Eigen::Vector3d::UnitZ()};
  Eigen::Vector3d line_dir_{Eigen::Vector3d::UnitZ()}, line_e1_, line_e2_;
};

}  // namespace srsplan::planner
