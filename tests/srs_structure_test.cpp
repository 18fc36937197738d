// Unit tests of ik/srs_structure: the paper's link lengths and joint signs from the iiwa URDF, the
// paper-to-URDF angle mapping, and the errors for chains that are not SRS.
#include "ik/srs_structure.h"

#include <cmath>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using srsplan::testing::IiwaMeshOptions;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::RandomJoints;
using srsplan::testing::ReadText;
using srsplan::testing::ReplaceOnce;
using srsplan::testing::Reproducer;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

using srsplan::testing::Iiwa;

// Loads a variant of the iiwa URDF (edited by the caller) from a temporary file.
RobotModel LoadVariant(const ScopedTempDir& dir, const std::string& name, const std::string& text,
                       RobotModelOptions options = IiwaMeshOptions()) {
  const auto path = dir / name;
  WriteText(path, text);
  return RobotModel::FromUrdfFile(path.string(), options);
}

std::string SrsErrorOf(const RobotModel& model) {
  try {
    ExtractSrsStructure(model);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(SrsStructure, IiwaLinkLengthsAndSigns) {
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  EXPECT_NEAR(srs.l1, 0.36, 1e-12);
  EXPECT_NEAR(srs.l2, 0.42, 1e-12);
  EXPECT_NEAR(srs.l3, 0.40, 1e-12);
  EXPECT_NEAR(srs.l4, 0.126, 1e-12);
  const std::array<double, 7> expected_sign{{1, 1, 1, -1, 1, 1, 1}};
  EXPECT_EQ(srs.sign, expected_sign);
  EXPECT_LE(srs.max_offset_m, 1e-12);
  // The iiwa's base frame is already the paper's canonical frame, and its flange frame is frame 7.
  EXPECT_TRUE(srs.X_BC.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  EXPECT_TRUE(srs.X_7T.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
}

TEST(SrsStructure, ToPaperAndFromPaperFlipJointFour) {
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  Eigen::VectorXd q(7);
  q << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6, -0.7;
  const Eigen::Matrix<double, 7, 1> theta = srs.ToPaper(q);
  Eigen::Matrix<double, 7, 1> expected;
  expected << 0.1, -0.2, 0.3, -0.4, -0.5, 0.6, -0.7;
  EXPECT_EQ(theta, expected);
  EXPECT_EQ(srs.FromPaper(theta), q);
}

TEST(SrsStructure, PaperSection31InitialJointsMapOntoTheRealArm) {
  // Paper Section 3.1: Theta_init = [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526] (paper convention);
  // Section 4.1 gives theta4 = +1.430 for the same task, the real arm's (URDF) convention.
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  Eigen::Matrix<double, 7, 1> theta_init;
  theta_init << 0.526, -0.609, 0.0, -1.431, 0.0, -1.102, 0.526;
  const Eigen::VectorXd q = srs.FromPaper(theta_init);
  EXPECT_DOUBLE_EQ(q[3], 1.431);
  EXPECT_TRUE(Iiwa().WithinLimits(q));
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  // Where the flange is, by the tests' own DH product of the real arm (the real arm's convention).
  Eigen::VectorXd q_real(7);
  q_real << 0.526, -0.609, 0.0, 1.431, 0.0, -1.102, 0.526;
  EXPECT_LE((X.translation() - srsplan::testing::IiwaDhForwardKinematics(q_real).translation()).norm(), 1e-12)
      << X.translation().transpose();
  EXPECT_GT(X.linear().col(2).dot(Eigen::Vector3d(0, 0, -1)), 0.9999) << "flange z " << X.linear().col(2).transpose();

  // Read in the URDF convention as written, theta4 = -1.431 does not point down.
  Eigen::VectorXd q_unmapped(7);
  for (int i = 0; i < 7; ++i) q_unmapped[i] = theta_init[i];
  const Eigen::Isometry3d X_wrong = ForwardKinematics(Iiwa(), q_unmapped);
  EXPECT_LT(X_wrong.linear().col(2).dot(Eigen::Vector3d(0, 0, -1)), 0.9);
}

TEST(SrsStructure, PaperForwardKinematicsReproducesTheUrdfAtRandomJoints) {
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  constexpr std::uint64_t kSeed = 31;
  std::mt19937_64 rng(kSeed);
  for (int s = 0; s < 300; ++s) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("paper DH vs URDF", kSeed, s, q));
    const Eigen::Isometry3d X_urdf = ForwardKinematics(Iiwa(), q);
    const Eigen::Isometry3d X_paper = srs.X_BC * PaperForwardKinematics(srs, srs.ToPaper(q)) * srs.X_7T;
    ASSERT_LE((X_paper.matrix() - X_urdf.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(SrsStructure, PaperForwardKinematicsAtZeroIsTheStraightArm) {
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  const Eigen::Isometry3d X = PaperForwardKinematics(srs, Eigen::Matrix<double, 7, 1>::Zero());
  EXPECT_LE((X.translation() - Eigen::Vector3d(0, 0, srs.l1 + srs.l2 + srs.l3 + srs.l4)).norm(), 1e-12);
  EXPECT_TRUE(X.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(SrsStructure, MountedArmWithToolKeepsItsStructure) {
  // A mount link below the arm (lifted and turned) and a tool 0.1 m beyond the flange: the canonical
  // frame C and X_7T absorb both.
  ScopedTempDir dir("srs");
  std::string text = ReadText(IiwaUrdfPath());
  text = ReplaceOnce(text, R"(<link name="iiwa_link_0">)", R"(<link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="iiwa_link_0"/>
    <origin xyz="0.5 -0.2 0.8" rpy="0.3 0 1.0"/>
  </joint>
  <link name="iiwa_link_0">)");
  text = ReplaceOnce(text, "</robot>", R"(  <joint name="tool_joint" type="fixed">
    <parent link="iiwa_flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.5"/>
  </joint>
  <link name="tool0"/>
</robot>)");
  const RobotModel model = LoadVariant(dir, "mounted.urdf", text);
  ASSERT_EQ(model.base_link(), "world");
  ASSERT_EQ(model.tip_link(), "tool0");
  const SrsStructure srs = ExtractSrsStructure(model);
  EXPECT_NEAR(srs.l2, 0.42, 1e-12);
  EXPECT_NEAR(srs.l3, 0.40, 1e-12);
  EXPECT_NEAR(srs.l4, 0.126 + 0.1, 1e-12);  // P5 is the tip, on axis 7
  const Eigen::Matrix3d R_mount = (Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  EXPECT_LE((srs.X_BC.linear() - R_mount).cwiseAbs().maxCoeff(), 1e-12);
  // C's origin P1 is on axis 1, l1 below the shoulder.
  const Eigen::Vector3d shoulder = Eigen::Vector3d(0.5, -0.2, 0.8) + R_mount * Eigen::Vector3d(0, 0, 0.36);
  EXPECT_LE((srs.X_BC.translation() + srs.l1 * srs.X_BC.linear().col(2) - shoulder).norm(), 1e-12);
  EXPECT_NEAR(srs.X_7T.translation().norm(), 0.0, 1e-12);
  EXPECT_LE((srs.X_7T.linear() - Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix())
                .cwiseAbs().maxCoeff(), 1e-12);
  constexpr std::uint64_t kSeed = 32;
  std::mt19937_64 rng(kSeed);
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = RandomJoints(model, rng);
    SCOPED_TRACE(Reproducer("mounted paper DH vs URDF", kSeed, s, q));
    const Eigen::Isometry3d X_paper = srs.X_BC * PaperForwardKinematics(srs, srs.ToPaper(q)) * srs.X_7T;
    ASSERT_LE((X_paper.matrix() - ForwardKinematics(model, q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }

  // With the arm's own base link as the base, l1 is the iiwa's again.
  RobotModelOptions options = IiwaMeshOptions();
  options.base_link = "iiwa_link_0";
  const SrsStructure own = ExtractSrsStructure(RobotModel::FromUrdfFile((dir / "mounted.urdf").string(), options));
  EXPECT_NEAR(own.l1, 0.36, 1e-12);
  EXPECT_NEAR(own.l4, 0.226, 1e-12);
}

TEST(SrsStructure, ShoulderJointShiftedSidewaysIsNotSrs) {
  ScopedTempDir dir("srs");
  const std::string text = ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<origin xyz="0 0 0.2025" rpy="0 0 0"/>)",
                                       R"(<origin xyz="0.03 0 0.2025" rpy="0 0 0"/>)");
  const std::string message = SrsErrorOf(LoadVariant(dir, "shifted_shoulder.urdf", text));
  EXPECT_THAT(message, HasSubstr("shifted_shoulder.urdf"));
  EXPECT_THAT(message, HasSubstr("not an SRS arm"));
  EXPECT_THAT(message, AllOf(HasSubstr("'iiwa_joint_1'"), HasSubstr("'iiwa_joint_2'"), HasSubstr("'iiwa_joint_3'")));
  EXPECT_THAT(message, HasSubstr("30.000 mm"));
}

TEST(SrsStructure, WristOffsetIsNotSrs) {
  ScopedTempDir dir("srs");
  // Joint 6 moved 20 mm sideways: axes 5 and 7 no longer meet axis 6 in one point.
  const std::string text = ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<origin xyz="0 0 0.2155" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>)",
                                       R"(<origin xyz="0.02 0 0.2155" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>)");
  const std::string message = SrsErrorOf(LoadVariant(dir, "wrist_offset.urdf", text));
  EXPECT_THAT(message, HasSubstr("wrist_offset.urdf"));
  EXPECT_THAT(message, HasSubstr("wrist point"));
  EXPECT_THAT(message, AllOf(HasSubstr("'iiwa_joint_5'"), HasSubstr("'iiwa_joint_6'"), HasSubstr("'iiwa_joint_7'")));
  EXPECT_THAT(message, HasSubstr("20.000 mm"));
}

TEST(SrsStructure, ElbowOffsetIsNotSrs) {
  ScopedTempDir dir("srs");
  // Joint 4 moved 15 mm along x: its axis misses the arm line of joints 3 and 5.
  const std::string text = ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<origin xyz="0 0 0.2155" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>)",
                                       R"(<origin xyz="0.015 0 0.2155" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>)");
  const std::string message = SrsErrorOf(LoadVariant(dir, "elbow_offset.urdf", text));
  EXPECT_THAT(message, HasSubstr("elbow_offset.urdf"));
  EXPECT_THAT(message, AllOf(HasSubstr("'iiwa_joint_3'"), HasSubstr("'iiwa_joint_4'"), HasSubstr("'iiwa_joint_5'")));
  EXPECT_THAT(message, HasSubstr("15.000 mm"));
}

TEST(SrsStructure, OffsetWithinToleranceIsAccepted) {
  ScopedTempDir dir("srs");
  const std::string text = ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<origin xyz="0 0 0.2025" rpy="0 0 0"/>)",
                                       R"(<origin xyz="0.00002 0 0.2025" rpy="0 0 0"/>)");
  const RobotModel model = LoadVariant(dir, "tiny_offset.urdf", text);
  const SrsStructure srs = ExtractSrsStructure(model, 1e-4);
  EXPECT_GT(srs.max_offset_m, 1e-6);
  EXPECT_LE(srs.max_offset_m, 1e-4);
  EXPECT_EQ(SrsErrorOf(model), "");  // the default tolerance is 0.1 mm too
  try {
    ExtractSrsStructure(model, 1e-5);
    FAIL() << "expected ModelError at a 0.01 mm tolerance";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("'iiwa_joint_2'"), HasSubstr("0.020 mm"), HasSubstr("tolerance 0.010 mm")));
  }
}

TEST(SrsStructure, SixJointChainIsNotSrs) {
  RobotModelOptions options;
  options.tip_link = "iiwa_link_6";
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
  const std::string message = SrsErrorOf(model);
  EXPECT_THAT(message, AllOf(HasSubstr(IiwaUrdfPath()), HasSubstr("not an SRS arm"), HasSubstr("'iiwa_link_0'"),
                             HasSubstr("'iiwa_link_6'"), HasSubstr("has 6 movable joints"), HasSubstr("has 7")));
}

TEST(SrsStructure, ContinuousJointIsRejected) {
  ScopedTempDir dir("srs");
  const std::string text = ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<joint name="iiwa_joint_7" type="revolute">)",
                                       R"(<joint name="iiwa_joint_7" type="continuous">)");
  const std::string message = SrsErrorOf(LoadVariant(dir, "continuous.urdf", text));
  EXPECT_THAT(message, AllOf(HasSubstr("continuous.urdf"), HasSubstr("'iiwa_joint_7'"), HasSubstr("continuous")));
}

TEST(SrsStructure, NegatedJointFourAxisFlipsItsSign) {
  ScopedTempDir dir("srs");
  const std::string text =
      ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<axis xyz="0 -1 0"/>)", R"(<axis xyz="0 1 0"/>)");
  const RobotModel model = LoadVariant(dir, "paper_sense.urdf", text);
  const SrsStructure srs = ExtractSrsStructure(model);
  const std::array<double, 7> expected_sign{{1, 1, 1, 1, 1, 1, 1}};
  EXPECT_EQ(srs.sign, expected_sign);
  EXPECT_NEAR(srs.l2, 0.42, 1e-12);
  constexpr std::uint64_t kSeed = 33;
  std::mt19937_64 rng(kSeed);
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = RandomJoints(model, rng);
    SCOPED_TRACE(Reproducer("negated joint 4", kSeed, s, q));
    const Eigen::Isometry3d X_paper = srs.X_BC * PaperForwardKinematics(srs, srs.ToPaper(q)) * srs.X_7T;
    ASSERT_LE((X_paper.matrix() - ForwardKinematics(model, q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  // In this model the paper's Section 3.1 angles apply unchanged.
  Eigen::Matrix<double, 7, 1> theta_init;
  theta_init << 0.526, -0.609, 0.0, -1.431, 0.0, -1.102, 0.526;
  const Eigen::Isometry3d X = ForwardKinematics(model, srs.FromPaper(theta_init));
  Eigen::VectorXd q_real(7);
  q_real << 0.526, -0.609, 0.0, 1.431, 0.0, -1.102, 0.526;  // the real arm's convention (Section 4.1)
  EXPECT_LE((X.translation() - srsplan::testing::IiwaDhForwardKinematics(q_real).translation()).norm(), 1e-12);
}

TEST(SrsStructure, BentZeroConfigurationIsNotSrs) {
  ScopedTempDir dir("srs");
  // Link 4 tilted at q = 0: the arm is not straight in the paper's zero configuration.
  const std::string text = ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<origin xyz="0 0 0.1845" rpy="0 0 0"/>)",
                                       R"(<origin xyz="0 0 0.1845" rpy="0 0.2 0"/>)");
  const std::string message = SrsErrorOf(LoadVariant(dir, "bent.urdf", text));
  EXPECT_THAT(message, AllOf(HasSubstr("bent.urdf"), HasSubstr("not an SRS arm")));
}

}  // namespace
}  // namespace srsplan
