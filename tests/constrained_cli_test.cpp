// `srsplan run` on the plan scenarios (the real CLI): each is solved by the srs projection, and the
// trajectory CSV it writes is re-checked here: every state by the DH model (the constraint) and the
// limits, and every state and the straight joint motion between neighbours, at the scenario's motion
// step, against the scene: by the test's own capsule distances (tests/clearance_oracle.h) and by the
// scene library's collision world (obstacles and self-collision), beyond the scene's margin. Bad plan
// scenarios are refused with the file and the field named.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/scenario/scenario_loader.h"
#include "scene/collision_world.h"
#include "scene/motion_check.h"
#include "scene/robot_geometry.h"
#include "tests/clearance_oracle.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using testing::IiwaDhForwardKinematics;
using testing::ReadText;
using testing::ReplaceOnce;
using testing::RunSrsplan;
using testing::ScopedTempDir;
using testing::WriteText;

std::string CliScenario(const std::string& name) { return std::string(SRSPLAN_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

/** What the re-check of a written path found. */
struct SceneCheck {
  int configurations{0};                             ///< states and motion steps checked
  double min_clearance_m{std::numeric_limits<double>::infinity()};  ///< the oracle's, over all of them
};

// The scene of `scenario` (with the same --set overrides as the run), loaded from the file by the
// scenario loader; `path` (the CSV's states) checked at every state and, between neighbours, at steps
// of at most the scenario's motion_step_rad on every joint: the oracle's capsule clearance to every
// obstacle and between the checked self pairs above the margin `margin_m` (the one the overrides set),
// and the scene library's CheckMotion (resolution mode, the same step) free.
SceneCheck ExpectCollisionFree(const std::string& scenario, const std::vector<std::string>& set,
                               const std::vector<Eigen::VectorXd>& path, double margin_m) {
  SceneCheck out;
  scenario::LoadOptions load;
  load.set = set;
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(scenario, load);
  const scenario::Scenario& s = plan.runs.front();
  EXPECT_TRUE(s.spec.scene.has_value()) << scenario << ": the plan scenarios have obstacles";
  if (!s.spec.scene) return out;
  const planner::SceneSpec& scene = *s.spec.scene;
  // The oracle knows capsules only; the plan scenarios use them (a finer model would make it pessimistic).
  EXPECT_EQ(scene.world.model, CollisionModel::kCapsules);
  // The margin the test asked for (not only the one the loader read: a dropped margin is a failure too).
  EXPECT_EQ(scene.world.clearance_margin_m, margin_m);
  const double margin = std::max(margin_m, scene.world.clearance_margin_m), step = scene.check.motion.max_step_rad;
  const RobotGeometry geometry = RobotGeometry::FromModel(*s.model);
  const CollisionWorld world(*s.model, geometry, scene.obstacles, scene.world);
  auto ws = world.MakeWorkspace();
  const testing::PathClearance oracle = testing::CapsuleClearanceAlongPath(
      *s.model, geometry, scene.obstacles, scene.world.ignored_pairs,
      scene.world.self_collision.enabled ? &world.self_collision() : nullptr, path, step);
  out.configurations = oracle.configurations;
  out.min_clearance_m = oracle.min_clearance_m;
  EXPECT_GT(oracle.min_clearance_m, margin) << oracle.where << ": " << oracle.link << " to " << oracle.obstacle;
  EXPECT_GT(oracle.min_self_distance_m, margin) << oracle.self_where << ": self-collision";
  MotionCheckOptions motion;
  motion.mode = MotionCheckMode::kResolution;
  motion.max_step_rad = step;
  MotionCheckResult r;
  for (std::size_t i = 1; i < path.size(); ++i) {
    CheckMotion(world, path[i - 1], path[i], motion, *ws, &r);
    EXPECT_EQ(r.status, MotionStatus::kFree) << "motion " << i - 1 << " -> " << i << " (scene library)";
  }
  return out;
}

struct Expectation {
  const char* scenario;
  double tool_offset_m;
  std::optional<double> plane_z;        // the tool point's height held
  std::optional<Eigen::Vector2d> line;  // the tool point's (x, y) held
  std::vector<std::string> set{};       // --set overrides besides task.projections=[srs]
  double margin_m{0.0};                 // the scene margin they set
};

TEST(PlanScenarios, EachIsSolvedAndItsWrittenPathHoldsTheConstraintAndClearsTheScene) {
  const std::vector<Expectation> cases = {
      {"plan_carry_upright", 0.1, std::nullopt, std::nullopt},
      {"plan_wipe_plane", 0.05, 0.2, std::nullopt},
      {"plan_insert_line", 0.05, std::nullopt, Eigen::Vector2d(0.55, 0.2)},
      // Without a margin the wiping path passes the box at 22 mm (measured); a 30 mm margin keeps it off.
      {"plan_wipe_plane", 0.05, 0.2, std::nullopt, {"scene.margin_m=0.03"}, 0.03},
  };
  for (const auto& c : cases) {
    std::vector<std::string> set = c.set;
    set.insert(set.begin(), "task.projections=[srs]");
    std::string args;
    for (const std::string& s : set) args += " --set '" + s + "'";
    SCOPED_TRACE(c.scenario + args);
    ScopedTempDir dir;
    const auto run = RunSrsplan(dir.path(), "run '" + CliScenario(c.scenario) + "' --out '" + (dir / "out").string() + "'" +
                                                args + " --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto metrics = nlohmann::json::parse(ReadText(dir / "out/metrics.json"));
    const auto& srs = testing::PlanProjectionMetrics(metrics, "srs");
    ASSERT_TRUE(srs.at("solved").get<bool>()) << metrics.dump(2);
    EXPECT_LE(srs.at("max_violation").get<double>(), 1e-6);
    const auto path = testing::TrajectoryJoints(dir / "out/trajectory_srs.csv", 7);
    ASSERT_GE(path.size(), 2u);
    const SceneCheck scene = ExpectCollisionFree(CliScenario(c.scenario), set, path, c.margin_m);
    std::printf("%s%s: %d configurations re-checked, min clearance %.4f m\n", c.scenario, args.c_str(),
                scene.configurations, scene.min_clearance_m);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Eigen::Isometry3d X = IiwaDhForwardKinematics(path[i]) * Eigen::Translation3d(0, 0, c.tool_offset_m);
      // Pointing down: the tool's z along -z of the base (all three scenarios hold it).
      EXPECT_LT((X.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 2e-6) << "state " << i;
      if (c.plane_z) {
        EXPECT_NEAR(X.translation().z(), *c.plane_z, 2e-6) << "state " << i;
      }
      if (c.line) {
        EXPECT_LT((X.translation().head<2>() - *c.line).norm(), 2e-6) << "state " << i;
      }
      EXPECT_TRUE(testing::Iiwa().WithinLimits(path[i])) << "state " << i;
    }
  }
}

// What each plan scenario holds, written out here: the tool's z axis (or its whole rotation), the
// plane's height or the line's (x, y), the tool offset.
struct ChartExpectation {
  const char* scenario;
  double tool_offset_m;
  Eigen::Vector3d axis;
  std::optional<Eigen::Matrix3d> rotation;
  std::optional<double> plane_z;
  std::optional<Eigen::Vector2d> line;
};

TEST(PlanScenarios, EachIsSolvedInTheSrsChartAndEveryStateAndMotionIsValid) {
  const Eigen::Matrix3d down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d down_turned = Eigen::AngleAxisd(1.57, Eigen::Vector3d::UnitZ()).toRotationMatrix() * down;
  const Eigen::Vector3d z_down(0, 0, -1);
  const std::vector<ChartExpectation> cases = {
      {"plan_carry_upright", 0.1, z_down, std::nullopt, std::nullopt, std::nullopt},
      {"plan_wipe_plane", 0.05, z_down, std::nullopt, 0.2, std::nullopt},
      {"plan_insert_line", 0.05, z_down, down, std::nullopt, Eigen::Vector2d(0.55, 0.2)},
      {"plan_slot", 0.1, z_down, std::nullopt, std::nullopt, std::nullopt},
      {"plan_shelf", 0.1, Eigen::Vector3d(1, 0, 0), std::nullopt, std::nullopt, std::nullopt},
      {"plan_wipe_around_post", 0.05, z_down, std::nullopt, 0.15, std::nullopt},
      {"plan_insert_beside_plate", 0.05, z_down, down_turned, std::nullopt, Eigen::Vector2d(0.55, -0.16)},
      {"plan_long_reorient", 0.1, z_down, std::nullopt, std::nullopt, std::nullopt},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scenario);
    ScopedTempDir dir;
    const auto run = RunSrsplan(dir.path(), "run '" + CliScenario(c.scenario) + "' --out '" + (dir / "out").string() +
                                                "' --set task.projections=[srs_chart] --set task.max_iterations=200000 --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto metrics = nlohmann::json::parse(ReadText(dir / "out/metrics.json"));
    ASSERT_TRUE(metrics["solvers"]["srs_chart"]["solved"].get<bool>()) << metrics.dump(2);
    EXPECT_LE(metrics["solvers"]["srs_chart"]["max_violation"].get<double>(), 1e-9);
    const auto path = testing::TrajectoryJoints(dir / "out/trajectory_srs_chart.csv", 7);
    ASSERT_GE(path.size(), 2u);
    // The scene's own collision world, from the scenario file, and its motion check at the motion step.
    const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(CliScenario(c.scenario));
    const scenario::Scenario& s = plan.runs.front();
    const RobotGeometry geometry = RobotGeometry::FromModel(*s.model);
    const CollisionWorld world(*s.model, geometry, s.spec.scene->obstacles, s.spec.scene->world);
    auto ws = world.MakeWorkspace();
    MotionCheckOptions motion;
    motion.max_step_rad = s.spec.plan->request.motion_step_rad;
    MotionCheckResult checked;
    ClearanceResult clearance;
    EXPECT_LT((path.front() - s.spec.plan->request.start).cwiseAbs().maxCoeff(), 1e-12);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Eigen::Isometry3d X = IiwaDhForwardKinematics(path[i]) * Eigen::Translation3d(0, 0, c.tool_offset_m);
      EXPECT_LT((X.linear().col(2) - c.axis).norm(), 1e-9) << "state " << i;
      if (c.rotation) {
        EXPECT_LT((X.linear() - *c.rotation).norm(), 1e-9) << "state " << i;
      }
      if (c.plane_z) {
        EXPECT_NEAR(X.translation().z(), *c.plane_z, 1e-9) << "state " << i;
      }
      if (c.line) {
        EXPECT_LT((X.translation().head<2>() - *c.line).norm(), 1e-9) << "state " << i;
      }
      EXPECT_TRUE(testing::Iiwa().WithinLimits(path[i])) << "state " << i;
      if (i == 0) {
        world.Evaluate(path[0], *ws, &clearance);
        EXPECT_FALSE(clearance.collision);
        continue;
      }
      EXPECT_LE((path[i] - path[i - 1]).cwiseAbs().maxCoeff(), motion.max_step_rad + 1e-9) << "state " << i;
      CheckMotion(world, path[i - 1], path[i], motion, *ws, &checked);
      EXPECT_EQ(checked.status, MotionStatus::kFree) << "motion " << i - 1 << "-" << i;
    }
  }
}

TEST(PlanScenarios, BadPlanScenariosNameTheFileAndField) {
  ScopedTempDir dir;
  const std::string text = ReadText(CliScenario("plan_wipe_plane"));
  const std::string urdf = std::string(SRSPLAN_SOURCE_DIR) + "/meshes/iiwa14/urdf/iiwa14.urdf";
  const std::string base = ReplaceOnce(text, "../meshes/iiwa14/urdf/iiwa14.urdf", urdf);
  struct Bad {
    const char* name;
    std::string text;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"planner", ReplaceOnce(base, "planner: RRTConnect", "planner: RRTStar"), "task.planner: expected one of"},
      {"motion_step", ReplaceOnce(base, "  seed: 1\n", "  seed: 1\n  motion_step_rad: 0\n"), "task.motion_step_rad: expected at least 0.0001 rad, got 0"},
      {"projection", ReplaceOnce(base, "projections: [srs_chart, srs, newton]", "projections: [srs_chart, gauss]"),
       "task.projections[1]: expected one of"},
      {"start", ReplaceOnce(base, "1.0184791726161775, 2.6135182051634334]", "1.3184791726161775, 2.6135182051634334]"),
       "initial_joints: violates the constraint"},
      {"goal_collision", ReplaceOnce(base, "position_m: [0.6, 0.0, 0.15]", "position_m: [0.6, 0.35, 0.15]"),
       "task.goal_joints: in collision"},
      {"goal_reach", ReplaceOnce(ReplaceOnce(base, "  goal_joints: [0.52807444842635964, 1.0030033707039512, 0.0, -1.1201101102696644, 0.0, 1.0184791726161775, -2.6135182051634334]\n", ""),
                                 "  constraint:", "  goal_pose: {position_m: [2.0, 0.0, 0.2], rpy_rad: [3.141592653589793, 0, 0]}\n  constraint:"),
       "task.goal_pose: the SRS IK finds no answer"},
      {"constraint", ReplaceOnce(base, "    axis: [0, 0, -1]\n", "    axis: [0, 0, -1]\n    orientation: {rpy_rad: [0, 0, 0]}\n"),
       "task.constraint: orientation: cannot be combined with axis"},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.name);
    const auto file = dir / (std::string(b.name) + ".yaml");
    WriteText(file, b.text);
    const auto run = RunSrsplan(dir.path(), "run '" + file.string() + "' --out '" + (dir / "out").string() + "' --quiet");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find(file.string() + ": " + b.message), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace srsplan
