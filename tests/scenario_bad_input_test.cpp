// Input that used to crash, hang or lose its field (the real CLI and the loader): coordinates and sizes out
// of their physical range (FCL faulted on them), directions that overflow or vanish, budgets that overflow
// or ask for minutes of work, a missing section, text that is not UTF-8. Each is refused before any work
// with exit code 1 and one line naming the file and the field, the value echoed as written, and nothing
// left behind.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/scenario/scenario_loader.h"
#include "tests/test_support.h"

namespace srsplan::scenario {
namespace {

namespace fs = std::filesystem;
using srsplan::testing::ReadText;
using srsplan::testing::RunSrsplan;
using srsplan::testing::ScopedTempDir;

std::string BadInputScenario(const std::string& name) { return std::string(SRSPLAN_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

TEST(BadInput, EveryOneNamesTheFileAndTheFieldAndLeavesNothingBehind) {
  ScopedTempDir tmp("bad_input");
  struct Case {
    std::string scenario, set, message;
  };
  const std::vector<Case> cases = {
      {"plan_carry_upright", "scene.obstacles.1.box.size_m=[0.4,0.04,1e308]",
       "scene.obstacles[1].box.size_m[2]: expected at most 100 m, got 1e308"},
      {"plan_insert_line", "scene.obstacles.0.position_m=[-1e308,0.55,0.65]",
       "scene.obstacles[0].position_m[0]: expected at least -100 m, got -1e308"},
      {"plan_carry_upright", "task.constraint.axis=[0,1e308,-1]", "task.constraint.axis[1]: expected at most 1e+06, got 1e308"},
      {"plan_carry_upright", "task.constraint.axis=[0,0,-1e-12]",
       "task.constraint.axis: expected a nonzero direction (length at least 1e-9), got [0, 0, -1e-12]"},
      {"plan_wipe_plane", "task.constraint.plane.normal=[0,0,0]",
       "task.constraint.plane.normal: expected a nonzero direction (length at least 1e-9), got [0, 0, 0]"},
      {"circle", "solvers.tracik.timeout_ms=9223372036854775808",
       "solvers.tracik.timeout_ms: expected at most 600000 ms, got 9223372036854775808"},
      {"circle", "solvers.tracik.timeout_ms=1e9", "solvers.tracik.timeout_ms: expected at most 600000 ms, got 1e9"},
      {"circle_near_wall", "scene.self_collision.samples=10000000",
       "scene.self_collision.samples: expected at most 1000000, got 10000000"},
      {"circle_near_wall", "scene.motion_step_rad=1e-300", "scene.motion_step_rad: expected at least 0.0001 rad, got 1e-300"},
      {"circle", "task.radius_m=1e308", "task.radius_m: expected at most 100 m, got 1e308"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.set);
    const fs::path out = tmp / "out";
    const auto r = RunSrsplan(tmp.path(), "run '" + BadInputScenario(c.scenario) + "' --out '" + out.string() + "' --set '" + c.set + "'");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "srsplan: error: " + BadInputScenario(c.scenario) + ": " + c.message + "\n");
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(BadInput, AFileWithoutItsTaskOrWithBytesThatAreNotUtf8NamesTheField) {
  ScopedTempDir tmp("bad_input");
  const std::string circle = srsplan::testing::ReplaceOnce(ReadText(BadInputScenario("circle")), "../meshes",
                                                           std::string(SRSPLAN_SOURCE_DIR) + "/meshes");
  const fs::path no_task = tmp / "no_task.yaml";
  srsplan::testing::WriteText(no_task, circle.substr(0, circle.find("task:")));
  const fs::path latin1 = tmp / "latin1.yaml";
  srsplan::testing::WriteText(
      latin1, srsplan::testing::ReplaceOnce(circle, "description: \"Paper", "description: \"Caf\xe9 paper"));
  const struct {
    fs::path file;
    std::string message;
  } cases[] = {
      {no_task, "task: missing (expected a map with kind: circle, square, screw, joint_line, waypoints or plan)"},
      {latin1, "description: expected text in UTF-8, got bytes that are not UTF-8"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file.string());
    const fs::path out = tmp / "out";
    const auto r = RunSrsplan(tmp.path(), "run '" + c.file.string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "srsplan: error: " + c.file.string() + ": " + c.message + "\n");
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(BadInput, DirectionsAreNormalisedWithoutOverflow) {
  // [0, 1e6, -1] is the direction (0, 1, -1e-6) / |(0, 1, -1e-6)| (the plain norm of [0, 1e308, -1]
  // overflowed to infinity and the axis vanished).
  LoadOptions options;
  options.set = {"task.constraint.axis=[0,1e6,-1]"};
  const auto plan = LoadScenarioPlan(BadInputScenario("plan_carry_upright"), options);
  const Eigen::Vector3d axis = *plan.runs.front().spec.plan->request.constraint.axis_B;
  EXPECT_NEAR(axis.norm(), 1.0, 1e-15);
  EXPECT_NEAR(axis.y(), 1.0 / std::sqrt(1.0 + 1e-12), 1e-15);
  EXPECT_NEAR(axis.z(), -1e-6 / std::sqrt(1.0 + 1e-12), 1e-18);
}

}  // namespace
}  // namespace srsplan::scenario
