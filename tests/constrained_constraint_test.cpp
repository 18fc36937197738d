// Tool constraints: F against closed forms computed from an independent DH model of the iiwa, and the
// analytic Jacobian against central differences of F.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/constrained/tool_constraint.h"
#include "test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::IiwaDhForwardKinematics;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

Eigen::Isometry3d ToolOffset() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.01, -0.02, 0.11);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return X;
}

ToolConstraintSpec Spec(bool axis, bool orientation, bool plane, bool line) {
  ToolConstraintSpec s;
  s.X_TE = ToolOffset();
  if (axis) s.axis_B = Eigen::Vector3d(0.2, -0.1, -1.0);
  if (orientation) s.orientation_B = Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
  if (plane) s.plane = ToolConstraintSpec::Plane{Eigen::Vector3d(0.5, 0.1, 0.3), Eigen::Vector3d(0.1, 0.2, 1.0)};
  if (line) s.line = ToolConstraintSpec::Line{Eigen::Vector3d(0.4, -0.2, 0.5), Eigen::Vector3d(1.0, 0.5, -0.3)};
  return s;
}

struct Combo {
  const char* name;
  bool axis, orientation, plane, line;
};
const std::vector<Combo> kCombos = {
    {"axis", true, false, false, false},          {"orientation", false, true, false, false},
    {"plane", false, false, true, false},         {"line", false, false, false, true},
    {"axis+plane", true, false, true, false},     {"axis+line", true, false, false, true},
    {"orientation+plane", false, true, true, false}, {"orientation+line", false, true, false, true},
};

// ||F|| from its geometric meaning, by the DH model: the sine of the angle between the tool's z axis and
// the held axis; the angle between the rotations; the distance to the plane; the distance to the line.
double ViolationOracle(const ToolConstraintSpec& s, const Eigen::VectorXd& q) {
  const Eigen::Isometry3d X = IiwaDhForwardKinematics(q) * s.X_TE;
  double sq = 0.0;
  if (s.axis_B) {
    const double c = X.linear().col(2).dot(s.axis_B->normalized());
    sq += 1.0 - c * c;
  }
  if (s.orientation_B) {
    const Eigen::Quaterniond dq(Eigen::Matrix3d(s.orientation_B->transpose() * X.linear()));
    const double angle = 2.0 * std::atan2(dq.vec().norm(), std::abs(dq.w()));
    sq += angle * angle;
  }
  if (s.plane) {
    const double d = s.plane->normal_B.normalized().dot(X.translation() - s.plane->point_B);
    sq += d * d;
  }
  if (s.line) {
    const Eigen::Vector3d u = s.line->direction_B.normalized();
    const Eigen::Vector3d r = X.translation() - s.line->point_B;
    sq += (r - r.dot(u) * u).squaredNorm();
  }
  return std::sqrt(std::max(0.0, sq));
}

TEST(ToolConstraint, ViolationMatchesTheGeometricDistances) {
  const RobotModel& model = Iiwa();
  std::mt19937_64 rng(11);
  for (const Combo& c : kCombos) {
    const ToolConstraintSpec spec = Spec(c.axis, c.orientation, c.plane, c.line);
    ASSERT_FALSE(ValidateToolConstraint(spec)) << c.name;
    const ToolConstraintFunction f(model, spec);
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = RandomJoints(model, rng);
      SCOPED_TRACE(Reproducer(c.name, 11, k, q));
      EXPECT_NEAR(f.Violation(q), ViolationOracle(spec, q), 1e-9);
    }
  }
}

TEST(ToolConstraint, JacobianMatchesCentralDifferences) {
  const RobotModel& model = Iiwa();
  std::mt19937_64 rng(12);
  const double h = 1e-6;
  for (const Combo& c : kCombos) {
    const ToolConstraintFunction f(model, Spec(c.axis, c.orientation, c.plane, c.line));
    Jacobian scratch;
    Eigen::MatrixXd J(f.rows(), 7), J_fd(f.rows(), 7);
    Eigen::VectorXd Fp(f.rows()), Fm(f.rows());
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = RandomJoints(model, rng, 0.01);
      SCOPED_TRACE(Reproducer(c.name, 12, k, q));
      f.EvaluateJacobian(q, J, &scratch);
      for (int i = 0; i < 7; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        f.Evaluate(qp, Fp);
        f.Evaluate(qm, Fm);
        J_fd.col(i) = (Fp - Fm) / (2 * h);
      }
      // Skip the branch cut of the rotation vector near pi, where log is not differentiable.
      if (c.orientation) {
        Eigen::VectorXd F(f.rows());
        f.Evaluate(q, F);
        if (F.head<3>().norm() > M_PI - 0.05) continue;
      }
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(ToolConstraint, NearestSatisfyingPoseSatisfiesAndIsAFixedPoint) {
  const RobotModel& model = Iiwa();
  std::mt19937_64 rng(13);
  for (const Combo& c : kCombos) {
    const ToolConstraintSpec spec = Spec(c.axis, c.orientation, c.plane, c.line);
    const ToolConstraintFunction f(model, spec);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Isometry3d X = f.ToolPose(RandomJoints(model, rng));
      const Eigen::Isometry3d Y = f.NearestSatisfyingPose(X);
      // Satisfied: the held axis, the held rotation, on the plane or line (checked by hand).
      if (spec.axis_B) {
        EXPECT_NEAR(Y.linear().col(2).dot(spec.axis_B->normalized()), 1.0, 1e-12) << c.name;
      }
      if (spec.orientation_B) {
        EXPECT_LT((Y.linear() - *spec.orientation_B).norm(), 1e-12) << c.name;
      }
      if (spec.plane) {
        EXPECT_NEAR(spec.plane->normal_B.normalized().dot(Y.translation() - spec.plane->point_B), 0.0, 1e-12);
      }
      if (spec.line) {
        const Eigen::Vector3d u = spec.line->direction_B.normalized(), r = Y.translation() - spec.line->point_B;
        EXPECT_LT((r - r.dot(u) * u).norm(), 1e-12) << c.name;
      }
      const Eigen::Isometry3d Z = f.NearestSatisfyingPose(Y);
      EXPECT_LT((Z.matrix() - Y.matrix()).norm(), 1e-12) << c.name;
    }
  }
}

TEST(ToolConstraint, InvalidSpecsNameTheField) {
  ToolConstraintSpec none;
  EXPECT_EQ(ValidateToolConstraint(none).value_or(""), "constraint: expected at least one of axis, orientation, plane, line");
  ToolConstraintSpec both = Spec(true, true, false, false);
  EXPECT_EQ(ValidateToolConstraint(both).value_or(""), "orientation: cannot be combined with axis");
  ToolConstraintSpec two = Spec(false, false, true, true);
  EXPECT_EQ(ValidateToolConstraint(two).value_or(""), "line: cannot be combined with plane");
  ToolConstraintSpec zero;
  zero.axis_B = Eigen::Vector3d::Zero();
  EXPECT_EQ(ValidateToolConstraint(zero).value_or(""), "axis: expected a nonzero direction");
  ToolConstraintSpec tol = Spec(true, false, false, false);
  tol.tolerance = 0.0;
  EXPECT_EQ(ValidateToolConstraint(tol).value_or(""), "tolerance: expected a positive number");
}

}  // namespace
}  // namespace srsplan::planner
