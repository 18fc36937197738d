// `srsplan run` on the plan scenarios (the real CLI): each is solved by the srs projection and every
// interpolated state of its trajectory CSV is re-checked here by the DH model; bad plan scenarios are
// refused with the file and the field named.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace srsplan {
namespace {

using testing::IiwaDhForwardKinematics;
using testing::ReadText;
using testing::ReplaceOnce;
using testing::RunSrsplan;
using testing::ScopedTempDir;
using testing::WriteText;

std::string Scenario(const std::string& name) { return std::string(SRSPLAN_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

// Rows of trajectory_<p>.csv as joint vectors.
std::vector<Eigen::VectorXd> Trajectory(const std::filesystem::path& file) {
  std::istringstream in(ReadText(file));
  std::string line;
  std::getline(in, line);  // header
  std::vector<Eigen::VectorXd> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');  // index
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) {
      std::getline(ss, cell, ',');
      q[i] = std::stod(cell);
    }
    rows.push_back(q);
  }
  return rows;
}

struct Expectation {
  const char* scenario;
  double tool_offset_m;
  std::optional<double> plane_z;        // the tool point's height held
  std::optional<Eigen::Vector2d> line;  // the tool point's (x, y) held
};

TEST(PlanScenarios, EachIsSolvedAndEveryInterpolatedStateHoldsTheConstraint) {
  const std::vector<Expectation> cases = {
      {"plan_carry_upright", 0.1, std::nullopt, std::nullopt},
      {"plan_wipe_plane", 0.05, 0.2, std::nullopt},
      {"plan_insert_line", 0.05, std::nullopt, Eigen::Vector2d(0.55, 0.2)},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scenario);
    ScopedTempDir dir;
    const auto run = RunSrsplan(dir.path(), "run '" + Scenario(c.scenario) + "' --out '" + (dir / "out").string() +
                                                "' --set task.projections=[srs] --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto metrics = nlohmann::json::parse(ReadText(dir / "out/metrics.json"));
    ASSERT_TRUE(metrics["solvers"]["srs"]["solved"].get<bool>()) << metrics.dump(2);
    EXPECT_LE(metrics["solvers"]["srs"]["max_violation"].get<double>(), 1e-6);
    const auto path = Trajectory(dir / "out/trajectory_srs.csv");
    ASSERT_GE(path.size(), 2u);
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

TEST(PlanScenarios, BadPlanScenariosNameTheFileAndField) {
  ScopedTempDir dir;
  const std::string text = ReadText(Scenario("plan_wipe_plane"));
  const std::string urdf = std::string(SRSPLAN_SOURCE_DIR) + "/meshes/iiwa14/urdf/iiwa14.urdf";
  const std::string base = ReplaceOnce(text, "../meshes/iiwa14/urdf/iiwa14.urdf", urdf);
  struct Bad {
    const char* name;
    std::string text;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"planner", ReplaceOnce(base, "planner: RRTConnect", "planner: RRTStar"), "task.planner: expected one of"},
      {"projection", ReplaceOnce(base, "projections: [srs, newton]", "projections: [srs, gauss]"),
       "task.projections[1]: expected one of"},
      {"start", ReplaceOnce(base, "initial_joints: [-0.528074, 1.003003, 0.0, -1.120110, 0.0, 1.018479, 2.613518]",
                            "initial_joints: [-0.528074, 1.003003, 0.0, -1.120110, 0.0, 1.318479, 2.613518]"),
       "initial_joints: violates the constraint"},
      {"goal_collision", ReplaceOnce(base, "position_m: [0.6, 0.0, 0.15]", "position_m: [0.6, 0.35, 0.15]"),
       "task.goal_joints: in collision"},
      {"goal_reach", ReplaceOnce(ReplaceOnce(base, "  goal_joints: [0.528074, 1.003003, 0.0, -1.120110, 0.0, 1.018479, -2.613518]\n", ""),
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
