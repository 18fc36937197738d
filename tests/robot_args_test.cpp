// Unit tests of app/robot_args: the advice added to robot errors names the option the user can set, in
// the terms of where the robot came from (command line or scenario file).
#include "planner/scenario/robot_args.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

using ::testing::HasSubstr;
using srsplan::testing::ReadText;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

std::string LoadError(const RobotArgs& args, RobotArgsContext context) {
  try {
    LoadRobot(args, context);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected ModelError";
  return "";
}

TEST(RobotArgs, AnUnresolvablePackageNamesThePackagePathOptions) {
  // The iiwa URDF copied out of its package: package:// URIs then resolve only through a package path.
  ScopedTempDir dir("robot_args");
  WriteText(dir / "arm.urdf", ReadText(srsplan::testing::IiwaUrdfPath()));
  RobotArgs args;
  args.urdf = (dir / "arm.urdf").string();
  const std::string cli = LoadError(args, RobotArgsContext::kCommandLine);
  EXPECT_THAT(cli, HasSubstr("package 'iiwa14_description' not found"));
  EXPECT_THAT(cli, HasSubstr("add the folder that holds the package to --package-path (colon-separated) or to the "
                             "ROS_PACKAGE_PATH environment variable"));
  const std::string file = LoadError(args, RobotArgsContext::kScenarioFile);
  EXPECT_THAT(file, HasSubstr("robot.package_path (a list of folders)"));
  args.package_path = srsplan::testing::MeshesDir();
  EXPECT_EQ(LoadRobot(args).num_joints(), 7);
}

TEST(RobotArgs, SeveralLeafLinksNameTheTipOptionAndTheCandidates) {
  ScopedTempDir dir("robot_args");
  std::string text = ReadText(srsplan::testing::IiwaUrdfPath());
  text = srsplan::testing::ReplaceOnce(text, "</robot>", R"(<joint name="cam" type="fixed"><parent link="iiwa_link_3"/>
  <child link="camera"/></joint><link name="camera"/></robot>)");
  WriteText(dir / "urdf/arm.urdf", text);
  RobotArgs args;
  args.urdf = (dir / "urdf/arm.urdf").string();
  args.package_path = srsplan::testing::MeshesDir();
  EXPECT_THAT(LoadError(args, RobotArgsContext::kCommandLine),
              HasSubstr("2 leaf links ('camera', 'iiwa_flange'); choose the tip link by name; choose one with --tip"));
  EXPECT_THAT(LoadError(args, RobotArgsContext::kScenarioFile), HasSubstr("choose one with robot.tip_link"));
}

TEST(RobotArgs, AdviceForAnSrsOffsetNamesTheToleranceOption) {
  EXPECT_THAT(RobotAdvice(ModelErrorKind::kSrsOffset, RobotArgsContext::kCommandLine), HasSubstr("--srs-tolerance-mm"));
  EXPECT_THAT(RobotAdvice(ModelErrorKind::kSrsOffset, RobotArgsContext::kScenarioFile),
              HasSubstr("robot.srs_tolerance_mm"));
  EXPECT_EQ(RobotAdvice(ModelErrorKind::kOther, RobotArgsContext::kCommandLine), "");
}

}  // namespace
}  // namespace srsplan::scenario
