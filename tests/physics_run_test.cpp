// Regression tests of `srsplan run --simulate` (the real binary): the screw task played in the Bullet
// world drives the bolt to the depth the thread's closed form gives (pitch x turns) without slipping,
// the same bits twice; near the pillar the swinging KDL elbow is reported in contact; bad simulate input
// fails naming the field and leaves nothing behind. Figures read back from metrics.json.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using srsplan::testing::ReadText;
using srsplan::testing::ReplaceOnce;
using srsplan::testing::RunProgram;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

std::string PhysicsScenario(const std::string& name) { return SRSPLAN_SOURCE_DIR "/scenarios/" + name; }
nlohmann::json PhysicsMetrics(const fs::path& dir) { return nlohmann::json::parse(ReadText(dir / "metrics.json")); }

TEST(PhysicsRun, ShortScrewRunDrivesTheBoltToPitchTimesTurnsWithoutSlipAndRepeatsBitForBit) {
  ScopedTempDir tmp("physics_run");
  // Shortened: 80 + 50 + 80 points (the roll per stroke is the scenario's, so is the depth).
  const std::string args = " --simulate --solvers srs --set outputs.plots=false --set task.screw_points=80"
                           " --set task.reset_points=50";
  const fs::path a = tmp / "a", b = tmp / "b";
  auto r = RunSrsplan(tmp.path(), "run '" + PhysicsScenario("screw.yaml") + "' --out '" + a.string() + "'" + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto m = PhysicsMetrics(a);
  const auto& sim = m.at("simulation").at("srs");
  EXPECT_EQ(sim.at("status"), "ok");
  // The thread's closed form: 2 strokes of (1.714 - (-3.0)) rad at 1 mm per turn.
  const double commanded = 0.001 * 2.0 * (1.714 + 3.0) / (2.0 * M_PI);
  EXPECT_NEAR(sim.at("commanded_depth_m").get<double>(), commanded, 1e-12);
  EXPECT_NEAR(sim.at("depth_m").get<double>(), commanded, 0.05 * commanded);
  EXPECT_LT(sim.at("max_slip_deg_per_stroke").get<double>(), 2.0);
  EXPECT_EQ(sim.at("slip_deg_per_stroke").size(), 2u);
  EXPECT_LT(sim.at("max_penetration_m").get<double>(), 5e-4);
  EXPECT_TRUE(sim.at("robot_scene_contacts").empty());
  EXPECT_GT(sim.at("real_time_factor").get<double>(), 0.0);
  EXPECT_EQ(m.at("simulation_settings").at("solver"), "sequential_impulse");
  EXPECT_EQ(m.at("simulation_settings").at("time_step_s").get<double>(), 0.001);
  const std::string csv = ReadText(a / "simulation_srs.csv");
  EXPECT_EQ(csv.rfind("time_s,phase,stroke,depth_m", 0), 0u);
  const std::string row = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1);
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 10) << row;  // ... pad_force_n, finger_m, bolt_state
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "threaded") << row;
  EXPECT_EQ(row.rfind("0.01,approach,0,", 0), 0u) << row;
  // Determinism: the same scenario gives the same bits (single-threaded, fixed step).
  r = RunSrsplan(tmp.path(), "run '" + PhysicsScenario("screw.yaml") + "' --out '" + b.string() + "'" + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadText(b / "simulation_srs.csv"), csv);
}

TEST(PhysicsRun, NearThePillarTheKdlElbowHitsItAndTheSrsArmStaysClear) {
  ScopedTempDir tmp("physics_run");
  const fs::path out = tmp / "out";
  const auto r = RunSrsplan(tmp.path(), "run '" + PhysicsScenario("screw_near_pillar_sim.yaml") + "' --out '" + out.string() +
                                            "' --solvers kdl,tracik_distance,srs --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto m = PhysicsMetrics(out);
  EXPECT_TRUE(m.at("simulation").at("srs").at("robot_scene_contacts").empty());
  const auto& kdl = m.at("simulation").at("kdl").at("robot_scene_contacts");
  ASSERT_FALSE(kdl.empty());
  for (const auto& c : kdl) {
    EXPECT_EQ(c.at("obstacle"), "pillar");
    EXPECT_GE(c.at("end_s").get<double>(), c.at("begin_s").get<double>());
  }
  EXPECT_EQ(kdl.front().at("link"), "iiwa_link_3");
  // Whatever an arm does to the bolt (TRAC-IK's jumping joints knock the head against the pads), the
  // grip reported is the fingers' drive, at most the 40 N of their motors; what the pads feel beyond it
  // is reported as the pads' overload.
  for (const char* label : {"kdl", "tracik_distance", "srs"}) {
    const auto& sim = m.at("simulation").at(label);
    EXPECT_LE(sim.at("max_grip_force_n").get<double>(), 40.0 * (1.0 + 1e-12)) << label;
    const double pad = sim.at("max_pad_force_n").get<double>();
    EXPECT_NEAR(sim.at("max_pad_overload_n").get<double>(), std::max(0.0, pad - 40.0), 1e-9) << label;
  }
}

TEST(PhysicsRun, BadSimulateInputFailsNamingTheFieldAndLeavesNothingBehind) {
  ScopedTempDir tmp("physics_run_bad");
  const std::string screw = ReadText(PhysicsScenario("screw_sim.yaml"));
  // A gripper whose open fingers are 8 mm apart: narrower than the 10 mm head.
  std::string gripper = ReadText(SRSPLAN_SOURCE_DIR "/meshes/gripper_2f85/urdf/gripper_2f85.urdf");
  gripper = ReplaceOnce(gripper, "<origin xyz=\"0.0425 0 0\"", "<origin xyz=\"0.004 0 0\"");
  gripper = ReplaceOnce(gripper, "<origin xyz=\"-0.0425 0 0\"", "<origin xyz=\"-0.004 0 0\"");
  WriteText(tmp / "narrow.urdf", gripper);
  struct Case {
    std::string name, yaml, expected;
  };
  const std::string robot = "../meshes/iiwa14/urdf/iiwa14.urdf";
  const std::string abs_robot = SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf";
  const std::vector<Case> cases = {
      {"step", ReplaceOnce(screw, "time_step_s: 0.001", "time_step_s: 0.01"), "simulate.time_step_s"},
      {"narrow", ReplaceOnce(screw, "  enabled: true\n", "  enabled: true\n  gripper_urdf: narrow.urdf\n"),
       "too narrow for the bolt head"},
      {"grip", ReplaceOnce(screw, "grip_force_n: 40", "grip_force_n: -1"), "simulate.grip_force_n"},
      // Above the finger joints' effort in the gripper's URDF (235 N): refused at load, with that range.
      {"grip_effort", ReplaceOnce(screw, "grip_force_n: 40", "grip_force_n: 300"),
       "simulate.grip_force_n: expected a force in (0, 235] N (the finger joint's effort in gripper_2f85.urdf), got 300"},
      {"unknown", ReplaceOnce(screw, "  enabled: true\n", "  enabled: true\n  gravity: 1\n"), "simulate"},
      {"circle", ReplaceOnce(ReadText(PhysicsScenario("circle.yaml")), "name: circle", "name: circle\nsimulate: {enabled: true}"),
       "screw tasks only"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = tmp / (c.name + ".yaml");
    WriteText(file, ReplaceOnce(c.yaml, robot, abs_robot));
    const fs::path out = tmp / ("out_" + c.name);
    const auto r = RunSrsplan(tmp.path(), "run '" + file.string() + "' --out '" + out.string() + "' --solvers srs");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(PhysicsRun, ThePhysicsBenchmarkReadsTheScenariosSimulateSection) {
  // The benchmark plays the file's own physics settings: a bad simulate: value there is refused by it
  // as by `srsplan run`, naming the file and the field, before anything is simulated.
  ScopedTempDir tmp("physics_benchmark_simulate");
  const std::string robot = "../meshes/iiwa14/urdf/iiwa14.urdf";
  const std::string abs_robot = SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf";
  const std::string screw = ReplaceOnce(ReadText(PhysicsScenario("screw_sim.yaml")), robot, abs_robot);
  WriteText(tmp / "grip.yaml", ReplaceOnce(screw, "grip_force_n: 40", "grip_force_n: 300"));
  WriteText(tmp / "step.yaml", ReplaceOnce(screw, "time_step_s: 0.001", "time_step_s: 0.01"));
  const auto grip = RunProgram(tmp.path(), SRSPLAN_PHYSICS_BENCHMARK, "'" + (tmp / "grip.yaml").string() + "'");
  EXPECT_EQ(grip.exit_code, 1);
  EXPECT_NE(grip.err.find("grip.yaml: simulate.grip_force_n: expected a force in (0, 235] N"), std::string::npos)
      << grip.err;
  const auto step = RunProgram(tmp.path(), SRSPLAN_PHYSICS_BENCHMARK, "'" + (tmp / "step.yaml").string() + "'");
  EXPECT_EQ(step.exit_code, 1);
  EXPECT_NE(step.err.find("step.yaml: simulate.time_step_s"), std::string::npos) << step.err;
}

}  // namespace
}  // namespace srsplan
