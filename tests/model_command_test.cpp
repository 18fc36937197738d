// CLI tests of `srsplan model` and of `--srs-tolerance-mm`: the real program on the bundled iiwa and on
// variants written here (a sub-millimetre vendor-style offset, a missing and a broken mesh, a non-SRS
// arm). Oracles: the iiwa's datasheet lengths, the offsets built into the variants, and an FK-checked
// benchmark whose strict rate must show the offset the SRS IK ignores.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using srsplan::testing::CliRun;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::ReadText;
using srsplan::testing::ReplaceOnce;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

// The iiwa with joint 2's origin moved `dx_m` sideways (its axis then misses axes 1 and 3 by dx).
std::string ShiftedShoulder(double dx_m) {
  return ReplaceOnce(ReadText(IiwaUrdfPath()), R"(<origin xyz="0 0 0.2025" rpy="0 0 0"/>)",
                     "<origin xyz=\"" + std::to_string(dx_m) + " 0 0.2025\" rpy=\"0 0 0\"/>");
}

std::string Package() { return " --package-path '" + srsplan::testing::MeshesDir() + "'"; }

TEST(ModelCommand, PrintsTheChainTheSrsCheckAndEveryMesh) {
  ScopedTempDir dir("model");
  const CliRun r = RunSrsplan(dir.path(), "model '" + IiwaUrdfPath() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("chain 'iiwa_link_0' -> 'iiwa_flange', 7 movable joints"));
  EXPECT_THAT(r.out, HasSubstr("iiwa_joint_4       revolute   [0, -1, 0]"));
  EXPECT_THAT(r.out, HasSubstr("SRS: yes"));
  EXPECT_THAT(r.out, HasSubstr("l1..l4: 0.360000 0.420000 0.400000 0.126000 m"));  // the datasheet's
  EXPECT_THAT(r.out, HasSubstr("sign (theta_paper = sign * q_urdf): [1, 1, 1, -1, 1, 1, 1]"));
  EXPECT_THAT(r.out, HasSubstr("meshes: 18 (0 missing or broken)"));

  const fs::path json = dir / "model.json";
  ASSERT_EQ(RunSrsplan(dir.path(), "model '" + IiwaUrdfPath() + "' --json '" + json.string() + "'").exit_code, 0);
  const auto j = nlohmann::json::parse(ReadText(json));
  ASSERT_EQ(j.at("joints").size(), 7u);
  EXPECT_EQ(j["joints"][1].at("name"), "iiwa_joint_2");
  EXPECT_NEAR(j["joints"][1].at("upper").get<double>(), 120.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(j["joints"][1].at("lower").get<double>(), -120.0 * M_PI / 180.0, 1e-6);
  const auto& srs = j.at("srs");
  EXPECT_TRUE(srs.at("is_srs").get<bool>());
  const std::vector<double> lengths = srs.at("lengths_m");
  const std::vector<double> expected = {0.36, 0.42, 0.40, 0.126};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(lengths[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)], 1e-12);
  EXPECT_EQ(srs.at("sign"), nlohmann::json({1, 1, 1, -1, 1, 1, 1}));
  EXPECT_LE(srs.at("offsets_mm").at("max").get<double>(), 1e-9);
  ASSERT_EQ(j.at("meshes").size(), 18u);
  for (const auto& m : j["meshes"]) {
    EXPECT_GT(m.at("triangles").get<int>(), 0) << m;
    EXPECT_TRUE(fs::exists(m.at("path").get<std::string>())) << m;
    EXPECT_TRUE(m.at("error").is_null());
  }
}

TEST(ModelCommand, ASubMillimetreOffsetIsReportedAndAcceptedWithATolerance) {
  ScopedTempDir dir("model");
  WriteText(dir / "vendor.urdf", ShiftedShoulder(0.000436));
  const std::string urdf = (dir / "vendor.urdf").string();
  CliRun r = RunSrsplan(dir.path(), "model '" + urdf + "'" + Package());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("SRS: no: "));
  EXPECT_THAT(r.out, HasSubstr("miss a common shoulder point by 0.436 mm (tolerance 0.100 mm)"));
  EXPECT_THAT(r.out, HasSubstr("--srs-tolerance-mm"));
  EXPECT_THAT(r.out, HasSubstr("offsets: shoulder 0.436 mm"));

  r = RunSrsplan(dir.path(), "model '" + urdf + "'" + Package() + " --srs-tolerance-mm 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("SRS: yes (axes meet within 0.500 mm)"));

  // Without the tolerance the SRS IK refuses the arm and says how to accept it.
  r = RunSrsplan(dir.path(), "bench ik --urdf '" + urdf + "'" + Package() + " --solvers srs_exact --samples 5 --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--srs-tolerance-mm"));

  // With it and without refinement the IK runs on the idealised arm: its own flag says solved, the FK
  // check against the URDF sees the offset (hundreds of µm, far above tol = 1e-6) and the strict rate says
  // so.
  const fs::path json = dir / "bench.json";
  r = RunSrsplan(dir.path(), "bench ik --urdf '" + urdf + "'" + Package() +
                                 " --srs-tolerance-mm 0.5 --srs-refine off --solvers srs_exact,kdl --samples 40 --tol 1e-6 "
                                 "--quiet --json '" + json.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("SRS tolerance 0.500 mm; axis offsets measured: shoulder 0.436 mm"));
  EXPECT_THAT(r.out, HasSubstr("not refined (srs_exact): strict errors up to about"));
  auto j = nlohmann::json::parse(ReadText(json));
  EXPECT_DOUBLE_EQ(j.at("srs_tolerance_mm").get<double>(), 0.5);
  EXPECT_NEAR(j.at("srs_offsets_mm").at("shoulder").get<double>(), 0.436, 1e-6);
  EXPECT_EQ(j.at("srs_refinement").at("srs_exact"), false);
  const auto& srs = j.at("solvers").at(0);
  EXPECT_EQ(srs.at("name"), "srs_exact");
  EXPECT_GE(srs.at("own_success_rate").get<double>(), 0.9);
  EXPECT_LE(srs.at("solve_rate").get<double>(), 0.1);
  const auto& kdl = j.at("solvers").at(1);
  EXPECT_GT(kdl.at("solve_rate").get<double>(), 0.2) << "KDL works on the URDF itself";

  // By default an approximate arm's answers are refined on the URDF's kinematics: strict, to tol.
  r = RunSrsplan(dir.path(), "bench ik --urdf '" + urdf + "'" + Package() +
                                 " --srs-tolerance-mm 0.5 --solvers srs_exact --samples 40 --tol 1e-6 --quiet --json '" +
                                 json.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("refined on the URDF's kinematics (srs_exact): strict errors up to the tolerance (1e-06 m)"));
  j = nlohmann::json::parse(ReadText(json));
  EXPECT_EQ(j.at("srs_refinement").at("srs_exact"), true);
  EXPECT_GE(j.at("solvers").at(0).at("solve_rate").get<double>(), 0.95);
}

TEST(ModelCommand, MissingAndBrokenMeshesAreAllReported) {
  ScopedTempDir dir("model");
  std::string text = ReadText(IiwaUrdfPath());
  text = ReplaceOnce(text, "package://iiwa14_description/meshes/collision/link_3.stl", "meshes/nowhere.stl");
  text = ReplaceOnce(text, "package://iiwa14_description/meshes/collision/link_5.stl", "meshes/broken.stl");
  WriteText(dir / "urdf/arm.urdf", text);
  WriteText(dir / "urdf/meshes/broken.stl", "this is not an STL file\n");
  const std::string urdf = (dir / "urdf/arm.urdf").string();
  CliRun r = RunSrsplan(dir.path(), "model '" + urdf + "'" + Package());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("meshes: 18 (2 missing or broken)"));
  EXPECT_THAT(r.out, HasSubstr("meshes/nowhere.stl: file not found; tried '" + (dir / "urdf/meshes/nowhere.stl").string()));
  EXPECT_THAT(r.out, HasSubstr("meshes/broken.stl: "));
  EXPECT_THAT(r.err, HasSubstr("2 of 18 meshes are missing or cannot be read"));

  const fs::path json = dir / "model.json";
  r = RunSrsplan(dir.path(), "model '" + urdf + "'" + Package() + " --json '" + json.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(ReadText(json));
  int broken = 0;
  for (const auto& m : j.at("meshes")) {
    if (!m.at("error").is_null()) {
      ++broken;
      EXPECT_TRUE(m.at("triangles").is_null());
    }
  }
  EXPECT_EQ(broken, 2);
}

TEST(ModelCommand, ANonSrsArmIsReportedWithItsOffsets) {
  ScopedTempDir dir("model");
  WriteText(dir / "arm.urdf", ShiftedShoulder(0.03));
  const CliRun r = RunSrsplan(dir.path(), "model '" + (dir / "arm.urdf").string() + "'" + Package() + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("srs").at("is_srs").get<bool>());
  EXPECT_THAT(j["srs"].at("error").get<std::string>(), HasSubstr("30.000 mm"));
  EXPECT_NEAR(j["srs"].at("offsets_mm").at("shoulder").get<double>(), 30.0, 1e-6);
}

TEST(ModelCommand, XacroAndMissingFiles) {
  ScopedTempDir dir("model");
  WriteText(dir / "arm.urdf.xacro",
            "<robot name=\"a\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:include filename=\"arm.xacro\"/>\n</robot>\n");
  CliRun r = RunSrsplan(dir.path(), "model '" + (dir / "arm.urdf.xacro").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("this is a xacro file, not a URDF (element <xacro:include> on line 2): expand it first"));
  r = RunSrsplan(dir.path(), "model '" + (dir / "nothing.urdf").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("nothing.urdf: cannot open URDF file"));
}

// A package:// URI no folder resolves: `model` names the package and gives the advice `bench ik` gives for
// the same file (the folder to add to --package-path), not a bare "file not found" per mesh.
TEST(ModelCommand, AnUnresolvedPackageGetsTheSameAdviceAsBench) {
  ScopedTempDir dir("model");
  const std::string urdf = (dir / "arm.urdf").string();
  WriteText(urdf, ReadText(IiwaUrdfPath()));  // package://iiwa14_description/..., no such package near the copy
  const std::string advice =
      "add the folder that holds the package to --package-path (colon-separated) or to the ROS_PACKAGE_PATH "
      "environment variable";
  const std::string missing = "package 'iiwa14_description' not found in the package path (no folders given) nor "
                              "in a folder above the URDF";
  CliRun model = RunSrsplan(dir.path(), "model '" + urdf + "'");
  EXPECT_EQ(model.exit_code, 1);
  EXPECT_THAT(model.out, HasSubstr("package://iiwa14_description/meshes/visual/link_0.obj: " + missing + " (no candidate path)"));
  EXPECT_THAT(model.out, ::testing::Not(HasSubstr(": file not found")));
  EXPECT_THAT(model.err, HasSubstr("meshes are missing or cannot be read (listed above); " + advice));
  CliRun bench = RunSrsplan(dir.path(), "bench ik --urdf '" + urdf + "' --samples 1 --quiet");
  EXPECT_EQ(bench.exit_code, 1);
  EXPECT_THAT(bench.err, HasSubstr(missing));
  EXPECT_THAT(bench.err, HasSubstr(advice));
}

}  // namespace
}  // namespace srsplan
