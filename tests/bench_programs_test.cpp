// The bench/ programs answer --help with their usage and refuse bad arguments with a message and a
// non-zero exit, never a crash (they read scenario files through the validated spec).
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace srsplan {
namespace {

using testing::RunProgram;
using testing::ScopedTempDir;

TEST(BenchPrograms, HelpPrintsTheUsageAndBadArgumentsAreRefused) {
  ScopedTempDir tmp("bench_programs");
  for (const std::string& program : {std::string(SRSPLAN_PHYSICS_BENCHMARK), std::string(SRSPLAN_PLAN_BENCHMARK)
#ifdef SRSPLAN_SCENE_BENCHMARK
                                    , std::string(SRSPLAN_SCENE_BENCHMARK)
#endif
       }) {
    SCOPED_TRACE(program);
    const auto help = RunProgram(tmp.path(), program, "--help");
    EXPECT_EQ(help.exit_code, 0) << help.err;
    EXPECT_EQ(help.out.rfind("usage: ", 0), 0u) << help.out;
  }
#ifdef SRSPLAN_SCENE_BENCHMARK
  const auto scene = RunProgram(tmp.path(), SRSPLAN_SCENE_BENCHMARK, "--configurations");
  EXPECT_EQ(scene.exit_code, 2);
  EXPECT_NE(scene.err.find("expected a whole number in [1, 10000000], got --configurations"), std::string::npos) << scene.err;
#endif
  const auto physics = RunProgram(tmp.path(), SRSPLAN_PHYSICS_BENCHMARK, "'" + (tmp / "none.yaml").string() + "'");
  EXPECT_EQ(physics.exit_code, 1);
  EXPECT_NE(physics.err.find("none.yaml: cannot read the scenario file"), std::string::npos) << physics.err;
  const auto circle = RunProgram(tmp.path(), SRSPLAN_PHYSICS_BENCHMARK, SRSPLAN_SOURCE_DIR "/scenarios/circle.yaml");
  EXPECT_EQ(circle.exit_code, 1);
  EXPECT_NE(circle.err.find("circle.yaml: task.kind: the physics world plays screw tasks only"), std::string::npos)
      << circle.err;
  const auto plan = RunProgram(tmp.path(), SRSPLAN_PLAN_BENCHMARK, "--runs 0");
  EXPECT_EQ(plan.exit_code, 2);
  EXPECT_NE(plan.err.find("--runs: expected a positive integer, got 0"), std::string::npos) << plan.err;
}

}  // namespace
}  // namespace srsplan
