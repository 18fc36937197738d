// Scenario regression tests: the real `srsplan run` (SRSPLAN_BINARY) on the files in scenarios/,
// shortened with --set where a full run would be slow, the figures read back from metrics.json.
// These assert the paper's results as measured here (Tables III/IV, Sections 3.2 and 3.3), and that
// bad scenario files fail with their message, a non-zero exit and no results folder.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/scenario/scenario_loader.h"
#include "ik/solver_registry.h"
#include "scene/robot_geometry.h"
#include "tests/clearance_oracle.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

namespace fs = std::filesystem;
using srsplan::testing::ReadText;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

std::string RunScenario(const std::string& name) { return SRSPLAN_SOURCE_DIR "/scenarios/" + name; }

using Cli = srsplan::testing::CliRun;
using srsplan::testing::RunSrsplan;

nlohmann::json RunMetrics(const fs::path& dir) { return nlohmann::json::parse(ReadText(dir / "metrics.json")); }

std::size_t Lines(const fs::path& file) {
  const std::string text = ReadText(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The test's own clearance of solver `label`'s written path (trajectory_<label>.csv in `out`) in the
// scene of `scenario` (loaded here by the scenario loader): the capsule oracle of clearance_oracle.h at
// every point and, with `motions`, along the straight joint motion between points at the scenario's
// motion step.
srsplan::testing::PathClearance OracleClearance(const std::string& scenario, const fs::path& out,
                                                const std::string& label, bool motions) {
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(RunScenario(scenario));
  const scenario::Scenario& s = plan.runs.front();
  EXPECT_TRUE(s.spec.scene.has_value());
  EXPECT_EQ(s.spec.scene->world.model, CollisionModel::kCapsules) << "the oracle knows capsules only";
  const RobotGeometry geometry = RobotGeometry::FromModel(*s.model);
  const auto path = srsplan::testing::TrajectoryJoints(out / ("trajectory_" + label + ".csv"), s.model->num_joints());
  EXPECT_GE(path.size(), 2u);
  return srsplan::testing::CapsuleClearanceAlongPath(
      *s.model, geometry, s.spec.scene->obstacles, s.spec.scene->world.ignored_pairs, nullptr, path,
      motions ? s.spec.scene->check.motion.max_step_rad : std::numeric_limits<double>::infinity());
}

// Table III: SRS returns to its start after 20 cycles (both stopping rules of h), KDL and TRAC-IK drift.
void ExpectDriftResult(const std::string& scenario) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "out";
  // TRAC-IK on one thread with a work cap and a time budget it never reaches (Speed returns at its first
  // solution): the machine's load cannot change an answer, so the verdict cannot depend on it.
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario(scenario) + "' --out '" + out.string() +
                                           "' --set outputs.plots=false --set solvers.tracik.workers=1"
                                           " --set solvers.tracik.timeout_ms=600000 --set solvers.tracik.max_work=20000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "no progress or warnings when stderr is not a terminal";
  const nlohmann::json m = RunMetrics(out);
  const auto& solvers = m.at("solvers");
  for (const char* label : {"srs", "srs_exact"}) {
    SCOPED_TRACE(label);
    const auto& s = solvers.at(label);
    ASSERT_EQ(s.at("drift_per_cycle_rad").size(), 20u);
    for (const auto& d : s.at("drift_per_cycle_rad")) EXPECT_LE(d.get<double>(), 1e-9);
    EXPECT_LE(s.at("final_drift_rad").get<double>(), 1e-9);
    ASSERT_EQ(s.at("joint_drift_rad").size(), 7u);
    EXPECT_EQ(s.at("failures").get<int>(), 0);
    EXPECT_LE(s.at("max_position_error_m").get<double>(), 1e-6);
    EXPECT_LE(s.at("max_rotation_error_rad").get<double>(), 1e-9);
  }
  for (const char* label : {"kdl", "tracik"}) {
    SCOPED_TRACE(label);
    const auto& s = solvers.at(label);
    EXPECT_GE(s.at("final_drift_rad").get<double>(), 0.1);
    EXPECT_EQ(s.at("failures").get<int>(), 0);
  }
  std::printf("%s", r.out.c_str());
  for (const char* label : {"kdl", "tracik", "srs", "srs_exact"}) {
    EXPECT_NE(r.out.find(std::string("  ") + label + " "), std::string::npos) << "summary row of " << label;
    EXPECT_EQ(Lines(out / ("trajectory_" + std::string(label) + ".csv")), 2001u + 1u);
  }
  EXPECT_EQ(Lines(out / "drift.csv"), 21u);
  EXPECT_EQ(m.at("points").get<int>(), 2001);
}

TEST(ScenarioRun, CircleSrsReturnsToItsStartWhileKdlAndTracIkDrift) { ExpectDriftResult("circle.yaml"); }

TEST(ScenarioRun, SquareSrsReturnsToItsStartWhileKdlAndTracIkDrift) { ExpectDriftResult("square.yaml"); }

TEST(ScenarioRun, ToleranceSweepKeepsSrsDriftFreeAtEveryTolerance) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "sweep";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("tolerance_sweep.yaml") + "' --out '" + out.string() +
                                           "' --set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto sweep = nlohmann::json::parse(ReadText(out / "sweep.json"));
  ASSERT_EQ(sweep.at("runs").size(), 8u);
  for (const auto& run : sweep.at("runs")) {
    const std::string dir = run.at("dir");
    SCOPED_TRACE(dir);
    EXPECT_TRUE(fs::exists(out / dir / "metrics.json"));
    const double tol = run.at("position_tolerance_m");
    for (const char* label : {"srs", "srs_exact"}) {
      const auto& s = run.at("solvers").at(label);
      EXPECT_LE(s.at("final_drift_rad").get<double>(), 1e-9) << label;
      EXPECT_LE(s.at("max_position_error_m").get<double>(), tol) << label;
      EXPECT_EQ(s.at("failures").get<int>(), 0) << label;
    }
  }
}

// The screw tasks shortened to 80 + 50 + 80 points, without plots; TRAC-IK Distance on one thread capped by
// work (1500 Newton steps and SQP evaluations per point) instead of 15 ms of wall clock, so the answers do
// not depend on the load.
const std::string kShortScrew =
    " --set outputs.plots=false --set task.screw_points=80 --set task.reset_points=50"
    " --set 'solvers.tracik_distance={timeout_ms: 600000, max_work: 1500, workers: 1}'";

TEST(ScenarioRun, ScrewingMovesTheSrsElbowAtMostOneMillimetre) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "screw";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("screw.yaml") + "' --out '" + out.string() +
                                           "'" + kShortScrew);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto m = RunMetrics(out);
  EXPECT_EQ(m.at("points").get<int>(), 210);
  EXPECT_TRUE(m.at("solvers").at("srs").at("final_drift_rad").is_null()) << "an open path has no drift";
  const double srs = m.at("solvers").at("srs").at("elbow_max_displacement_mm");
  EXPECT_LE(srs, 1.0);
  EXPECT_EQ(m.at("solvers").at("srs").at("failures").get<int>(), 0);
  for (const char* label : {"kdl", "tracik_distance"}) {
    const double other = m.at("solvers").at(label).at("elbow_max_displacement_mm");
    EXPECT_GT(other, 1.0) << label;
    EXPECT_GT(other, srs) << label;
  }
}

TEST(ScenarioRun, ManipulabilitySrsAboveKdlWithPlots) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "manip";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("manipulability.yaml") + "' --out '" + out.string() +
                                           "' --solvers kdl,srs");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto m = RunMetrics(out);
  ASSERT_EQ(m.at("solvers").size(), 2u);
  const double srs = m.at("solvers").at("srs").at("w_avg"), kdl = m.at("solvers").at("kdl").at("w_avg");
  EXPECT_GT(srs, kdl);
  // The figures gnuplot drew (gnuplot-nox is a listed dependency), PNG and SVG.
  for (const char* figure : {"joints_kdl", "joints_srs", "elbow"}) {
    SCOPED_TRACE(figure);
    const std::string png = ReadText(out / (std::string(figure) + ".png"));
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_NE(ReadText(out / (std::string(figure) + ".svg")).find("<svg"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out / "drift.png")) << "no drift figure for an open path";
}

TEST(ScenarioRun, WithoutGnuplotTheRunSucceedsWithOneWarning) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "circle";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("circle.yaml") + "' --out '" + out.string() +
                                           "' --solvers kdl --set task.cycles=2",
                           "PATH='" + (tmp / "empty_bin").string() + "' ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "srsplan: warning: gnuplot not found on PATH: no plots (install the Debian package gnuplot-nox)\n");
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "plots.gp"));
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".png") << e.path();
}

TEST(ScenarioRun, AnExistingResultsFolderIsReplacedOnlyWithForceAndOnlyOnSuccess) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "out";
  const std::string base = "run '" + RunScenario("circle.yaml") + "' --out '" + out.string() +
                           "' --set task.cycles=1 --set outputs.plots=false";
  ASSERT_EQ(RunSrsplan(tmp.path(), base + " --solvers kdl").exit_code, 0);
  const std::string first = ReadText(out / "metrics.json");

  Cli r = RunSrsplan(tmp.path(), base + " --solvers srs");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("already exists (pass --force to replace it)"), std::string::npos) << r.err;
  EXPECT_EQ(ReadText(out / "metrics.json"), first);

  r = RunSrsplan(tmp.path(), base + " --solvers srs --force --set task.radius_m=-0.1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(ReadText(out / "metrics.json"), first) << "a failed run must not touch the old results";

  r = RunSrsplan(tmp.path(), base + " --solvers srs --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = RunMetrics(out);
  EXPECT_TRUE(m.at("solvers").contains("srs"));
  EXPECT_FALSE(m.at("solvers").contains("kdl"));
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(tmp.path())) entries.push_back(e.path().filename().string());
  EXPECT_EQ(entries, std::vector<std::string>{"out"}) << "no staging or old folder left beside the results";
}

struct BadFile {
  const char* what;
  std::string yaml;
  const char* message;
};

TEST(ScenarioRun, BadScenarioFilesFailWithTheirMessageAndLeaveNothingBehind) {
  const std::string robot = "robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + "}\n";
  const std::string init = "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n";
  const std::string solvers = "solvers: {kdl: {}}\n";
  const BadFile cases[] = {
      {"malformed YAML", robot + init + "task: [kind: circle\n", "circle.yaml:4:1: malformed YAML"},
      {"unknown key", robot + init + solvers + "task: {kind: circle, radius_m: 0.14, speed: 3}\n",
       "circle.yaml: task.speed: unknown key (expected one of: kind, radius_m,"},
      {"wrong type", robot + init + solvers + "task: {kind: circle, radius_m: 0.14, cycles: many}\n",
       "circle.yaml: task.cycles: expected a positive integer, got many"},
      {"negative radius", robot + init + solvers + "task: {kind: circle, radius_m: -0.1}\n",
       "circle.yaml: task.radius_m: expected a positive number, got -0.1"},
      {"unknown solver", robot + init + "solvers: {kdl: {}, ikfast: {}}\ntask: {kind: circle, radius_m: 0.14}\n",
       "circle.yaml: solvers.ikfast: unknown solver 'ikfast'"},
      {"missing URDF", "robot: {urdf: no_such_robot.urdf}\n" + init + solvers + "task: {kind: circle, radius_m: 0.14}\n",
       "no_such_robot.urdf: cannot open URDF file"},
      {"unreachable path", robot + init + solvers + "task: {kind: circle, radius_m: 0.5, center_direction: [-1, 0, 0]}\n",
       "circle.yaml: task: path point 18 at (-0.803392, 0.152683, 0.397622) m is out of the arm's reach"},
      {"out-of-limit start",
       robot + "initial_joints: [0.526, -0.609, 0, 1.431, 0, -2.2, 0.526]\n" + solvers + "task: {kind: circle, radius_m: 0.14}\n",
       "circle.yaml: initial_joints[5]: expected a value inside the limits of joint 6 'iiwa_joint_6' [-2.0944, 2.0944] "
       "rad, got -2.2"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    ScopedTempDir tmp("scenario_run_bad");
    WriteText(tmp / "circle.yaml", c.yaml);
    const fs::path out = tmp / "new_parent" / "out";
    const Cli r = RunSrsplan(tmp.path(), "run '" + (tmp / "circle.yaml").string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("srsplan: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(tmp.path())) entries.push_back(e.path().filename().string());
    EXPECT_EQ(entries, std::vector<std::string>{"circle.yaml"}) << "no results, staging or parent folder left behind";
  }
}

TEST(ScenarioRun, ScrewNearPillarSrsStaysClearWhileKdlAndTracIkHitThePillar) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "pillar";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("screw_near_pillar.yaml") + "' --out '" + out.string() +
                                           "'" + kShortScrew);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto m = RunMetrics(out);
  const auto& srs = m.at("solvers").at("srs");
  EXPECT_EQ(srs.at("collision_points").get<int>(), 0);
  EXPECT_TRUE(srs.at("first_collision").is_null());
  EXPECT_GT(srs.at("min_clearance_m").get<double>(), 0.02);
  EXPECT_GT(srs.at("mesh_min_clearance_m").get<double>(), 0.02);
  // The claims by the test's own distances, not only by the run's figures: SRS's written path (points
  // and the motion between them) clears the pillar by 20 mm; the swinging elbows enter it.
  const auto srs_oracle = OracleClearance("screw_near_pillar.yaml", out, "srs", true);
  EXPECT_GT(srs_oracle.min_clearance_m, 0.02) << srs_oracle.where << ": " << srs_oracle.link;
  EXPECT_NEAR(srs.at("min_clearance_m").get<double>(),
              OracleClearance("screw_near_pillar.yaml", out, "srs", false).min_clearance_m, 1e-9);
  for (const char* label : {"kdl", "tracik_distance"}) {
    SCOPED_TRACE(label);
    const auto& s = m.at("solvers").at(label);
    EXPECT_GT(s.at("collision_points").get<int>(), 0);
    EXPECT_LT(s.at("min_clearance_m").get<double>(), 0.0);
    EXPECT_EQ(s.at("first_collision").at("obstacle").get<std::string>(), "pillar");
    const auto oracle = OracleClearance("screw_near_pillar.yaml", out, label, false);
    EXPECT_LT(oracle.min_clearance_m, 0.0);
    EXPECT_EQ(oracle.obstacle, "pillar");
  }
  // The scene section and one clearance file per solver (a row per point, a column per link).
  const auto& scene = m.at("scene");
  EXPECT_EQ(scene.at("collision_model").get<std::string>(), "capsules");
  ASSERT_EQ(scene.at("obstacles").size(), 1u);
  EXPECT_EQ(scene["obstacles"][0].at("shape").get<std::string>(), "cylinder");
  EXPECT_EQ(scene.at("elbow_links"), nlohmann::json({"iiwa_link_3", "iiwa_link_4"}));
  const std::size_t links = scene.at("links").size();
  const std::string csv = ReadText(out / "clearance_srs.csv");
  EXPECT_EQ(Lines(out / "clearance_srs.csv"), 210u + 1u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.begin() + static_cast<long>(csv.find('\n')), ',')),
            5 + links);
}

TEST(ScenarioRun, CircleNearWallQ0AutoClearsTheWallWithoutDrift) {
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "wall";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("circle_near_wall.yaml") + "' --out '" + out.string() +
                                           "' --set outputs.plots=false --set task.cycles=3 --solvers srs,srs_auto,kdl,tracik"
                                           " --set 'solvers.tracik={timeout_ms: 600000, max_work: 300, workers: 1}'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const auto m = RunMetrics(out);
  const auto& srs = m.at("solvers").at("srs");
  const auto& automatic = m.at("solvers").at("srs_auto");
  // KDL's and TRAC-IK's arms reach the wall too (the upper arm, once per cycle), and drift.
  for (const char* name : {"kdl", "tracik"}) {
    SCOPED_TRACE(name);
    const auto& other = m.at("solvers").at(name);
    EXPECT_EQ(other.at("unsolved_points").get<int>(), 0);
    EXPECT_GT(other.at("collision_points").get<int>(), 0);
    EXPECT_LT(other.at("min_clearance_m").get<double>(), 0.0);
    EXPECT_GT(other.at("final_drift_rad").get<double>(), 1e-3);
  }
  // Every solver's first point is reached from the start without touching the wall.
  for (const auto& [name, solver] : m.at("solvers").items()) {
    EXPECT_FALSE(solver.at("start_motion").at("collision").get<bool>()) << name;
  }
  EXPECT_LT(srs.at("min_clearance_m").get<double>(), 0.0) << "q0 = 0 keeps the elbow above the tool, into the wall";
  EXPECT_GT(automatic.at("min_clearance_m").get<double>(), 0.0);
  EXPECT_EQ(automatic.at("collision_points").get<int>(), 0);
  // By the test's own distances: srs_auto's written path (points and motions) clears the wall, srs's
  // enters it.
  const auto auto_oracle = OracleClearance("circle_near_wall.yaml", out, "srs_auto", true);
  EXPECT_GT(auto_oracle.min_clearance_m, 0.0) << auto_oracle.where << ": " << auto_oracle.link;
  const auto srs_oracle = OracleClearance("circle_near_wall.yaml", out, "srs", false);
  EXPECT_LT(srs_oracle.min_clearance_m, 0.0);
  EXPECT_EQ(srs_oracle.obstacle, "wall");
  EXPECT_GE(automatic.at("min_clearance_m").get<double>(), automatic.at("q0_search").at("baseline_min_clearance_m").get<double>());
  EXPECT_NEAR(automatic.at("q0_search").at("baseline_min_clearance_m").get<double>(), srs.at("min_clearance_m").get<double>(),
              1e-9) << "the baseline is the q0 = 0 run";
  EXPECT_TRUE(automatic.at("q0_search").at("improved").get<bool>());
  EXPECT_LE(automatic.at("final_drift_rad").get<double>(), 1e-9);
  EXPECT_LE(srs.at("final_drift_rad").get<double>(), 1e-9);
  EXPECT_EQ(m.at("solver_names").at("srs_auto").get<std::string>(), "srs");
}

TEST(ScenarioRun, AnArmSrsOnlyWithinAToleranceIsRefinedDriftFreeAndItsElbowChecked) {
  // The offset test arm (tests/data/iiwa14_offset.urdf: axes 0.2 mm and 0.436 mm off) on the wall
  // scenario. Refined (the default on such an arm) the SRS IK meets the 1e-6 m tolerance on the URDF's own
  // FK at every point and returns to its start; unrefined it misses by up to the idealisation bound,
  // 2 sin(60 deg) (0.2 + 0.386) mm + 2 sin(87.5 deg) 0.406 mm = 1.826 mm, which the run prints and records.
  ScopedTempDir tmp("scenario_run");
  const fs::path out = tmp / "offset";
  const std::string urdf = SRSPLAN_SOURCE_DIR "/tests/data/iiwa14_offset.urdf";
  const Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("circle_near_wall.yaml") + "' --out '" + out.string() +
                                           "' --set outputs.plots=false --set task.cycles=2 --set task.points_per_cycle=40"
                                           " --set 'robot.urdf=" + urdf + "' --set robot.srs_tolerance_mm=0.5"
                                           " --set 'solvers.plain={solver: srs_exact, refine_on_model: false}'"
                                           " --solvers srs,plain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("SRS tolerance 0.500 mm; axis offsets measured: shoulder 0.200 mm, elbow 0.000 mm, wrist 0.436 mm"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("refined on the URDF's kinematics (srs): strict errors up to the tolerance (1e-06 m)"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not refined (plain): strict errors up to about 1.827 mm"), std::string::npos) << r.out;
  const auto m = RunMetrics(out);
  const auto& robot = m.at("robot");
  EXPECT_DOUBLE_EQ(robot.at("srs_tolerance_mm").get<double>(), 0.5);
  EXPECT_NEAR(robot.at("srs_offsets_mm").at("wrist").get<double>(), 0.436, 0.001);
  EXPECT_NEAR(robot.at("srs_idealisation_bound_mm").get<double>(),
              2 * std::sin(M_PI / 3) * (0.2 + 0.386) + 2 * std::sin(87.5 * M_PI / 180) * 0.406, 1e-5);
  EXPECT_EQ(robot.at("srs_refinement").at("srs"), true);
  EXPECT_EQ(robot.at("srs_refinement").at("plain"), false);
  const auto& refined = m.at("solvers").at("srs");
  EXPECT_EQ(refined.at("failures").get<int>(), 0);
  EXPECT_EQ(refined.at("strict_failures").get<int>(), 0);
  EXPECT_LE(refined.at("max_position_error_m").get<double>(), 1e-6);
  EXPECT_LE(refined.at("final_drift_rad").get<double>(), 1e-9);
  const auto& plain = m.at("solvers").at("plain");
  EXPECT_EQ(plain.at("failures").get<int>(), 0);
  EXPECT_EQ(plain.at("strict_failures").get<int>(), 81);
  EXPECT_GT(plain.at("max_position_error_m").get<double>(), 1e-4);
  EXPECT_LE(plain.at("max_position_error_m").get<double>(), 1.8273e-3);
  // The elbow links are found at the run's tolerance: the elbow's clearance to the wall is measured.
  EXPECT_TRUE(refined.at("min_elbow_clearance_m").is_number()) << refined.dump();
}

TEST(ScenarioRun, BadScenesNameTheFileAndTheField) {
  const std::string robot = "robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + "}\n";
  const std::string body =
      "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n"
      "solvers: {kdl: {}}\ntask: {kind: circle, radius_m: 0.05, points_per_cycle: 8}\n";
  const BadFile cases[] = {
      {"unknown shape", robot + body + "scene: {obstacles: [{name: a, cube: {size_m: [1, 1, 1]}}]}\n",
       "circle.yaml: scene.obstacles[0].cube: unknown key (expected one of: name, position_m, rpy_rad, quaternion_wxyz, box,"},
      {"no shape", robot + body + "scene: {obstacles: [{name: a, position_m: [1, 0, 0]}]}\n",
       "circle.yaml: scene.obstacles[0]: expected a shape: one of box, sphere, cylinder, capsule, plane, mesh"},
      {"two shapes", robot + body + "scene: {obstacles: [{name: a, sphere: {radius_m: 0.1}, box: {size_m: [1, 1, 1]}}]}\n",
       "circle.yaml: scene.obstacles[0].sphere: expected one shape per obstacle, but scene.obstacles[0].box was given too"},
      {"non-positive size", robot + body + "scene: {obstacles: [{name: a, box: {size_m: [0.1, 0, 0.1]}, position_m: [1, 0, 0]}]}\n",
       "circle.yaml: scene.obstacles[0].box.size_m[1]: expected a positive number, got 0"},
      {"negative radius", robot + body + "scene: {obstacles: [{name: a, cylinder: {radius_m: -1, length_m: 1}}]}\n",
       "circle.yaml: scene.obstacles[0].cylinder.radius_m: expected a positive number, got -1"},
      {"missing mesh", robot + body + "scene: {obstacles: [{name: a, mesh: {file: nowhere.stl}}]}\n",
       "circle.yaml: scene.obstacles[0].mesh.file: "},
      {"duplicate names", robot + body +
                              "scene: {obstacles: [{name: a, sphere: {radius_m: 0.1}, position_m: [1, 0, 0]},"
                              " {name: a, sphere: {radius_m: 0.1}, position_m: [-1, 0, 0]}]}\n",
       "circle.yaml: scene.obstacles[1].name: duplicate obstacle name 'a'"},
      {"obstacle overlapping the start", robot + body +
                                             "scene: {obstacles: [{name: post, cylinder: {radius_m: 0.05, length_m: 2}, "
                                             "position_m: [-0.208, -0.121, 0.7]}]}\n",
       "circle.yaml: initial_joints: the start configuration is in collision: link 'iiwa_link_"},
      {"q0: auto without a scene", robot +
                                       "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n"
                                       "solvers: {srs: {q0: auto}}\ntask: {kind: circle, radius_m: 0.05}\n",
       "circle.yaml: solvers.srs.q0: auto needs a scene"},
      {"unknown link in ignore", robot + body +
                                     "scene: {obstacles: [{name: t, plane: {}}], ignore: [{link: arm, obstacle: t}]}\n",
       "circle.yaml: scene: "},
      {"bad collision model", "robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + ", collision: spheres}\n" + body,
       "circle.yaml: robot.collision: expected one of capsules, convex, mesh, got spheres"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    ScopedTempDir tmp("scenario_run_bad_scene");
    WriteText(tmp / "circle.yaml", c.yaml);
    const fs::path out = tmp / "out";
    const Cli r = RunSrsplan(tmp.path(), "run '" + (tmp / "circle.yaml").string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(ScenarioRun, ASceneFileIsSharedAndItsMeshesResolveAgainstIt) {
  ScopedTempDir tmp("scenario_run");
  // A table top and a mesh obstacle (a COLLADA triangle written in millimetres) in a shared scene file.
  WriteText(tmp / "shared/parts/tri.dae", srsplan::testing::TriangleDaeMillimetres(100, 100));
  WriteText(tmp / "shared/scene.yaml",
            "obstacles:\n"
            "  - {name: table, plane: {}, position_m: [0, 0, -0.01]}\n"
            "  - {name: tri, mesh: {file: parts/tri.dae, scale: [1, 1, 1]}, position_m: [0.6, 0.6, 0.2]}\n"
            "ignore: [{link: iiwa_link_0, obstacle: table}]\n");
  WriteText(tmp / "run.yaml", "robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + "}\n"
                              "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n"
                              "solvers: {srs: {}}\ntask: {kind: circle, radius_m: 0.05, points_per_cycle: 8}\n"
                              "scene_file: shared/scene.yaml\noutputs: {plots: false}\n");
  const fs::path out = tmp / "out";
  const Cli r = RunSrsplan(tmp.path(), "run '" + (tmp / "run.yaml").string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = RunMetrics(out);
  ASSERT_EQ(m.at("scene").at("obstacles").size(), 2u);
  EXPECT_EQ(m["scene"]["obstacles"][1].at("mesh_file").get<std::string>(), (tmp / "shared/parts/tri.dae").string());
  EXPECT_EQ(m.at("solvers").at("srs").at("collision_points").get<int>(), 0);
}

TEST(ScenarioRun, EveryRegisteredSolverNameRoundTripsIntoMetrics) {
  // metrics.json's solver_names says which registered solver ran under each label: every name under its
  // own label, and options that turn a name into another configuration say so.
  ScopedTempDir tmp("scenario_run");
  const std::string robot = "robot: {urdf: " + srsplan::testing::IiwaUrdfPath() + "}\n";
  std::string solvers = "solvers:\n";
  for (const std::string name : {"kdl", "srs", "srs_exact", "srs_fallback", "srs_exact_fallback", "tracik",
                                  "tracik_distance", "tracik_manip1", "tracik_manip2"}) {
    solvers += "  " + name + ": " +
               (name.rfind("tracik", 0) == 0 ? "{workers: 1, max_work: 300, timeout_ms: 600000}" : "{}") + "\n";
  }
  solvers += "  both: {solver: srs_exact, fallback: true}\n  plain: {solver: srs_exact_fallback, exact_fixed_point: false, "
             "fallback: false}\n";
  WriteText(tmp / "names.yaml", robot +
                                    "initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}\n" +
                                    solvers + "task: {kind: circle, radius_m: 0.05, points_per_cycle: 4}\n"
                                              "outputs: {plots: false}\n");
  const fs::path out = tmp / "out";
  const Cli r = RunSrsplan(tmp.path(), "run '" + (tmp / "names.yaml").string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto names = RunMetrics(out).at("solver_names");
  for (const std::string& name : SolverNames()) EXPECT_EQ(names.at(name).get<std::string>(), name);
  EXPECT_EQ(names.at("both").get<std::string>(), "srs_exact_fallback");
  EXPECT_EQ(names.at("plain").get<std::string>(), "srs");
}

TEST(ScenarioRun, CommandLineMistakes) {
  ScopedTempDir tmp("scenario_run");
  Cli r = RunSrsplan(tmp.path(), "run '" + RunScenario("circle.yaml") + "' --out '" + (tmp / "o").string() + "' --solvers fancy");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--solvers: 'fancy' is neither a solver of"), std::string::npos) << r.err;
  r = RunSrsplan(tmp.path(), "run '" + (tmp / "nothing.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nothing.yaml: cannot read the scenario file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "o"));
}

}  // namespace
}  // namespace srsplan
