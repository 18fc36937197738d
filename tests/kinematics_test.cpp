// Unit tests of ik/kinematics: FK, joint frames, the geometric Jacobian, manipulability (paper Eq. 4)
// and the pose errors of Eq. (40), each against an oracle computed here independently.
#include "ik/kinematics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace srsplan {
namespace {

using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::RandomJoints;
using srsplan::testing::IiwaDhForwardKinematics;
using srsplan::testing::Reproducer;

using srsplan::testing::Iiwa;

// Rotation vector (axis * angle) of R, the matrix logarithm.
Eigen::Vector3d RotationLog(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

// Geometric Jacobian by central differences of FK.
Jacobian NumericJacobian(const RobotModel& model, const Eigen::VectorXd& q, double h) {
  Jacobian J(6, model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d Xp = ForwardKinematics(model, qp);
    const Eigen::Isometry3d Xm = ForwardKinematics(model, qm);
    J.col(i).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
    J.col(i).tail<3>() = RotationLog(Xp.linear() * Xm.linear().transpose()) / (2 * h);
  }
  return J;
}

// sqrt(det(J J^T)) as the product of J's singular values: the same quantity by another route.
double SvdManipulability(const Jacobian& J) {
  const Eigen::VectorXd s = srsplan::testing::SingularValues(J);
  double w = 1.0;
  for (int i = 0; i < s.size(); ++i) w *= s[i];
  return w;
}

TEST(Kinematics, ZeroConfigurationPutsFlangeStraightUp) {
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(X.translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(X.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(X.translation().z(), 1.306, 1e-12);
  EXPECT_TRUE(X.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12)) << X.linear();
}

TEST(Kinematics, MatchesIndependentDhModelAtRandomJoints) {
  constexpr std::uint64_t kSeed = 20240501;
  std::mt19937_64 rng(kSeed);
  for (int s = 0; s < 500; ++s) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("FK vs DH", kSeed, s, q));
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
    const Eigen::Isometry3d X_dh = IiwaDhForwardKinematics(q);
    ASSERT_LE((X.translation() - X_dh.translation()).norm(), 1e-12);
    ASSERT_LE((X.linear() - X_dh.linear()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Kinematics, DhModelCheckAlsoHoldsOutsideTheLimits) {
  // Angles beyond the joint ranges: FK is a pure function of q, limits play no part.
  Eigen::VectorXd q(7);
  q << 3.5, -2.8, 4.0, 2.9, -3.9, 2.5, -3.2;
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  const Eigen::Isometry3d X_dh = IiwaDhForwardKinematics(q);
  EXPECT_LE((X.matrix() - X_dh.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Kinematics, JointFramesAreConsistentWithForwardKinematics) {
  const RobotModel& model = Iiwa();
  // Chains ending at each link: their FK is the pose of that joint's frame in the full chain.
  std::vector<RobotModel> prefixes;
  for (int k = 1; k <= 7; ++k) {
    RobotModelOptions options;
    options.tip_link = "iiwa_link_" + std::to_string(k);
    prefixes.push_back(RobotModel::FromUrdfFile(IiwaUrdfPath(), options));
    ASSERT_EQ(prefixes.back().num_joints(), k);
  }
  constexpr std::uint64_t kSeed = 7;
  std::mt19937_64 rng(kSeed);
  std::vector<Eigen::Isometry3d> X_BJ;
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = RandomJoints(model, rng);
    SCOPED_TRACE(Reproducer("JointFrames", kSeed, s, q));
    JointFrames(model, q, &X_BJ);
    ASSERT_EQ(X_BJ.size(), 8u);
    const Eigen::Isometry3d X_BT = ForwardKinematics(model, q);
    EXPECT_LE((X_BJ[7].matrix() - X_BT.matrix()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE(((X_BJ[6] * model.X_NT()).matrix() - X_BT.matrix()).cwiseAbs().maxCoeff(), 1e-14);
    for (int k = 1; k <= 7; ++k) {
      const Eigen::Isometry3d X_prefix = ForwardKinematics(prefixes[static_cast<std::size_t>(k - 1)], q.head(k));
      EXPECT_LE((X_BJ[static_cast<std::size_t>(k - 1)].matrix() - X_prefix.matrix()).cwiseAbs().maxCoeff(), 1e-14)
          << "joint frame " << k;
    }
  }
}

TEST(Kinematics, JointFrameOriginsAtZeroConfiguration) {
  std::vector<Eigen::Isometry3d> X_BJ;
  JointFrames(Iiwa(), Eigen::VectorXd::Zero(7), &X_BJ);
  const double heights[8] = {0.1575, 0.36, 0.5645, 0.78, 0.9645, 1.18, 1.261, 1.306};
  ASSERT_EQ(X_BJ.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d expected(0.0, 0.0, heights[i]);
    EXPECT_LE((X_BJ[static_cast<std::size_t>(i)].translation() - expected).norm(), 1e-12) << "frame " << i;
  }
}

TEST(Kinematics, JointFramesReusesAndResizesTheOutput) {
  std::vector<Eigen::Isometry3d> X_BJ(20, Eigen::Isometry3d::Identity());
  JointFrames(Iiwa(), Eigen::VectorXd::Zero(7), &X_BJ);
  EXPECT_EQ(X_BJ.size(), 8u);
}

TEST(Kinematics, GeometricJacobianMatchesCentralDifferences) {
  constexpr std::uint64_t kSeed = 99;
  constexpr double kH = 1e-6;
  std::mt19937_64 rng(kSeed);
  Jacobian J;
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("Jacobian", kSeed, s, q));
    GeometricJacobian(Iiwa(), q, &J);
    ASSERT_EQ(J.rows(), 6);
    ASSERT_EQ(J.cols(), 7);
    const Jacobian J_num = NumericJacobian(Iiwa(), q, kH);
    EXPECT_LE((J.topRows<3>() - J_num.topRows<3>()).cwiseAbs().maxCoeff(), 1e-8) << "linear part\n"
                                                                                  << J << "\nvs\n" << J_num;
    EXPECT_LE((J.bottomRows<3>() - J_num.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-8) << "angular part\n"
                                                                                     << J << "\nvs\n" << J_num;
  }
}

TEST(Kinematics, GeometricJacobianAtZeroConfiguration) {
  // Straight arm: joints 1, 3, 5, 7 only spin the flange about z; joints 2, 4, 6 swing it along x.
  Jacobian J;
  GeometricJacobian(Iiwa(), Eigen::VectorXd::Zero(7), &J);
  const double lever[3] = {1.306 - 0.36, 1.306 - 0.78, 1.306 - 1.18};
  const double sense[3] = {1.0, -1.0, 1.0};  // joint 4 turns about -y
  for (int i = 0; i < 7; ++i) {
    Eigen::Matrix<double, 6, 1> expected = Eigen::Matrix<double, 6, 1>::Zero();
    if (i % 2 == 0) {
      expected[5] = 1.0;
    } else {
      expected[0] = sense[i / 2] * lever[i / 2];
      expected[4] = sense[i / 2];
    }
    EXPECT_LE((J.col(i) - expected).cwiseAbs().maxCoeff(), 1e-12) << "column " << i << ": " << J.col(i).transpose();
  }
}

TEST(Kinematics, ManipulabilityMatchesDeterminantAndSingularValues) {
  constexpr std::uint64_t kSeed = 4;
  std::mt19937_64 rng(kSeed);
  Jacobian J;
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("Manipulability", kSeed, s, q));
    GeometricJacobian(Iiwa(), q, &J);
    const double w = Manipulability(J);
    EXPECT_DOUBLE_EQ(Manipulability(Iiwa(), q), w);
    // Eq. (4) on the numerical Jacobian, evaluated by a different factorisation.
    const Jacobian J_num = NumericJacobian(Iiwa(), q, 1e-6);
    const Eigen::Matrix<double, 6, 6> JJt = J_num * J_num.transpose();
    const double det = JJt.ldlt().vectorD().prod();
    const double w_det = std::sqrt(std::max(0.0, det));
    EXPECT_NEAR(w, w_det, 1e-6 * std::max(1e-3, w_det));
    EXPECT_NEAR(w, SvdManipulability(J), 1e-9 * std::max(1e-3, w));
    EXPECT_GE(w, 0.0);
  }
}

TEST(Kinematics, ManipulabilityIsZeroForTheStraightArm) {
  EXPECT_NEAR(Manipulability(Iiwa(), Eigen::VectorXd::Zero(7)), 0.0, 1e-12);
  // Elbow straight (q4 = 0) with shoulder and wrist bent: axes 3 and 5 are collinear, so J has rank 6
  // and w = 0 in exact arithmetic. Here det(J J^T) is ~1e-17 of rounding rather than exactly 0, and
  // the square root lifts that to ~1e-9: assert the sqrt(eps) level, far below the ~1e-2 of a
  // regular configuration.
  Eigen::VectorXd q(7);
  q << 0.3, 0.7, -0.4, 0.0, 0.9, -0.6, 0.2;
  Jacobian J;
  GeometricJacobian(Iiwa(), q, &J);
  EXPECT_LT(SvdManipulability(J), 1e-14);
  EXPECT_LT(Manipulability(Iiwa(), q), 1e-7);
  q[3] = 1.0;
  EXPECT_GT(Manipulability(Iiwa(), q), 1e-3);
}

TEST(Kinematics, PoseErrorOfKnownRotationsAndTranslations) {
  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, -2, 0.5).normalized(),
                                   Eigen::Vector3d(-0.3, 0.1, 0.9).normalized()};
  const double angles[] = {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.5, 1.0, M_PI / 2, 2.5, 3.1, M_PI - 1e-7};
  Eigen::Isometry3d X_desired = Eigen::Isometry3d::Identity();
  X_desired.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, -0.9).normalized()).toRotationMatrix();
  X_desired.translation() << 0.4, -0.2, 0.9;
  for (const auto& axis : axes) {
    for (double angle : angles) {
      SCOPED_TRACE("angle " + std::to_string(angle));
      Eigen::Isometry3d X_actual = X_desired;
      X_actual.linear() = X_desired.linear() * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      X_actual.translation() += Eigen::Vector3d(3e-3, -4e-3, 0.0);
      const PoseError e = ComputePoseError(X_actual, X_desired);
      EXPECT_NEAR(e.position_m, 5e-3, 1e-15);
      // Near zero the error must be relative (acos would return 0 or ~1e-8 for 1e-9 rad).
      EXPECT_NEAR(e.rotation_rad, angle, std::max(1e-15, 1e-6 * angle));
      const PoseError back = ComputePoseError(X_desired, X_actual);
      EXPECT_NEAR(back.rotation_rad, e.rotation_rad, 1e-15 + 1e-9 * angle);
    }
  }
}

TEST(Kinematics, PoseErrorIsZeroForIdenticalPoses) {
  Eigen::VectorXd q(7);
  q << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7;
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  const PoseError e = ComputePoseError(X, X);
  EXPECT_EQ(e.position_m, 0.0);
  EXPECT_NEAR(e.rotation_rad, 0.0, 1e-15);
}

TEST(Kinematics, PoseErrorOfHalfTurnIsPi) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(ComputePoseError(X, Eigen::Isometry3d::Identity()).rotation_rad, M_PI, 1e-12);
}

// RotationBetween against what defines it: R maps the first direction onto the second, R is a rotation,
// and its angle (from the trace) is the angle between the directions, with the axis normal to both;
// on random pairs and on the parallel and opposite corner cases.
TEST(Kinematics, RotationBetweenIsTheSmallestRotationOntoTheTarget) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs = {
      {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()},
      {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()},
      {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-2, -4, -6)},
      {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(1e-13, 0, 1)}};
  for (int k = 0; k < 200; ++k) {
    pairs.push_back({Eigen::Vector3d(normal(rng), normal(rng), normal(rng)),
                     Eigen::Vector3d(normal(rng), normal(rng), normal(rng))});
  }
  for (const auto& [a, b] : pairs) {
    const Eigen::Matrix3d R = RotationBetween(a, b);
    const Eigen::Vector3d ua = a.normalized(), ub = b.normalized();
    EXPECT_LT((R * ua - ub).norm(), 1e-12);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    const double angle = std::acos(std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0));
    EXPECT_NEAR(angle, std::acos(std::clamp(ua.dot(ub), -1.0, 1.0)), 1e-6);
    // The axis (fixed by R) is normal to both directions unless they are (anti)parallel.
    if (ua.cross(ub).norm() > 1e-6) {
      const Eigen::Vector3d axis = ua.cross(ub).normalized();
      EXPECT_LT((R * axis - axis).norm(), 1e-12);
    }
  }
}

}  // namespace
}  // namespace srsplan
