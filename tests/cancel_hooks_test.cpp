// Unit tests of the libraries' cancellation hooks (planner/cancel.h): a caller's flag stops SolvePath,
// the run pipeline, the constrained planner and the benchmarks at their next safe point, and what they
// return says so. The flag is set from the libraries' own progress callbacks at a known point, so the
// oracle is that point (the count of work done before it), not a clock.
#include <atomic>
#include <string>

#include <gtest/gtest.h>

#include "bench/ik_benchmark.h"
#include "bench/plan_benchmark.h"
#include "ik/kdl_solver.h"
#include "ik/kinematics.h"
#include "ik/srs_solver.h"
#include "planner/constrained/constrained_planner.h"
#include "planner/path_runner.h"
#include "planner/plan_step.h"
#include "planner/run_pipeline.h"
#include "planner/scenario/scenario_loader.h"
#include "tests/test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;

// A start inside the limits, away from singularities (elbow and wrist bent).
Eigen::VectorXd CancelStart() {
  Eigen::VectorXd q(7);
  q << 0.3, 0.5, 0.0, -1.3, 0.0, 0.9, 0.0;
  return q;
}

RunSpec CircleSpec(int points) {
  RunSpec spec;
  spec.name = "circle";
  spec.model = &Iiwa();
  CircleTask circle;
  circle.radius_m = 0.05;
  circle.points_per_cycle = points;
  spec.task = circle;
  spec.initial_joints = CancelStart();
  for (const char* name : {"kdl", "srs"}) {
    SolverRunSpec s;
    s.label = name;
    s.config.name = name;
    spec.solvers.push_back(s);
  }
  return spec;
}

TEST(CancelHooks, SolvePathStopsBeforeThePointAfterTheFlagIsSet) {
  const KdlSolver kdl(Iiwa());
  const CartesianPath path = GeneratePath(Iiwa(), CircleTask{0.05, Plane::kXY, std::nullopt, Turn::kCounterClockwise, 20, 1},
                                          CancelStart());
  ASSERT_GT(path.size(), 10);
  std::atomic<bool> cancel{false};
  PathRunOptions options;
  options.cancel = &cancel;
  options.progress = [&cancel](int done, int) {
    if (done == 7) cancel = true;
  };
  const PathSolution s = SolvePath(kdl, path, CancelStart(), options);
  EXPECT_EQ(s.points.size(), 7u) << "seven points solved, then the flag";
  options.cancel = nullptr;
  EXPECT_EQ(SolvePath(kdl, path, CancelStart(), options).points.size(), static_cast<std::size_t>(path.size()));
}

TEST(CancelHooks, ThePipelineStopsAndSaysItWasCancelled) {
  std::atomic<bool> cancel{false};
  RunSpec spec = CircleSpec(40);
  spec.cancel = &cancel;
  // Set during the first solver's path: nothing partial comes back as a finished solver.
  int calls = 0;
  const RunResults mid = RunPipeline(spec, StepsFor(spec), [&](const std::string& step, const std::string&, int done, int) {
    ++calls;
    if (step == "solve" && done == 3) cancel = true;
  });
  EXPECT_TRUE(mid.cancelled);
  EXPECT_EQ(calls, 3) << "no point after the flag";
  EXPECT_TRUE(mid.solvers.empty()) << "a partial solution has no figures and is not returned";
  // Set before the run: no step runs.
  const RunResults before = RunPipeline(spec, StepsFor(spec));
  EXPECT_TRUE(before.cancelled);
  EXPECT_EQ(before.path.size(), 0);
  // Not set: the run completes (the oracle of the two above).
  cancel = false;
  const RunResults full = RunPipeline(spec, StepsFor(spec));
  EXPECT_FALSE(full.cancelled);
  ASSERT_EQ(full.solvers.size(), 2u);
  EXPECT_EQ(full.solvers[1].solution.points.size(), static_cast<std::size_t>(full.path.size()));
}

// The planner's termination condition reads the flag: a set flag ends the search at its first check, so
// it does no more work than a plan capped at one iteration (and far less than a solved plan).
TEST(CancelHooks, TheConstrainedPlannerStopsAtItsFirstCheck) {
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(SRSPLAN_SOURCE_DIR "/scenarios/plan_wall.yaml");
  const RunSpec& spec = plan.runs.front().spec;
  RunResults scene;
  MakeSceneStep()->Run(spec, &scene, {});
  const ConstrainedPlanner planner(*spec.model, scene.world.get());
  PlanRequest r = PlanRequestFor(spec, Projection::kSrs);
  r.time_limit_s = 600.0;  // a generous end only
  PlanRequest one = r;
  one.max_iterations = 1;
  const PlanResult capped = planner.Plan(one);
  std::atomic<bool> cancel{true};
  r.cancel = &cancel;
  const PlanResult cancelled = planner.Plan(r);
  EXPECT_EQ(cancelled.status, PlanStatus::kCancelled);
  EXPECT_STREQ(to_string(cancelled.status), "cancelled");
  EXPECT_TRUE(cancelled.path.empty());
  EXPECT_LE(cancelled.projection.calls, capped.projection.calls);
  r.cancel = nullptr;
  const PlanResult solved = planner.Plan(r);
  ASSERT_EQ(solved.status, PlanStatus::kSolved) << solved.message;
  EXPECT_GT(solved.projection.calls, capped.projection.calls);
}

TEST(CancelHooks, TheIkBenchmarkStopsAndSaysItWasCancelled) {
  const KdlSolver kdl(Iiwa());
  std::atomic<bool> cancel{false};
  IkBenchmarkConfig config;
  config.samples = 50;
  config.cancel = &cancel;
  int solves = 0;
  config.progress = [&](const std::string&, int done, int) {
    ++solves;
    if (done == 4) cancel = true;
  };
  const IkBenchmarkReport report = RunIkBenchmark(Iiwa(), {&kdl}, config);
  EXPECT_TRUE(report.cancelled);
  EXPECT_EQ(solves, 4);
  cancel = false;
  solves = 0;
  config.progress = [&](const std::string&, int, int) { ++solves; };
  EXPECT_FALSE(RunIkBenchmark(Iiwa(), {&kdl}, config).cancelled);
  EXPECT_EQ(solves, 50);
}

// The plan benchmark hands the spec's flag to every plan and returns no cells once it is set; a plan run
// of the pipeline stops the same way (no projection's outcome).
TEST(CancelHooks, ThePlanBenchmarkAndAPlanRunStopAtTheFirstPlan) {
  scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(SRSPLAN_SOURCE_DIR "/scenarios/plan_wall.yaml");
  RunSpec& spec = plan.runs.front().spec;
  std::atomic<bool> cancel{false};
  spec.cancel = &cancel;
  bench::PlanBenchmarkOptions o;
  o.runs = 3;
  o.projections = {Projection::kSrs};
  o.planners = {"RRTConnect"};
  cancel = true;
  EXPECT_TRUE(bench::RunPlanBenchmark(spec, o, nullptr).empty());
  const RunResults before = RunPipeline(spec, StepsFor(spec));
  EXPECT_TRUE(before.cancelled);
  EXPECT_TRUE(before.solvers.empty());
  cancel = false;
  const auto cells = bench::RunPlanBenchmark(spec, o, nullptr);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].runs, 3);
  EXPECT_EQ(static_cast<int>(cells[0].times_s.size()), 3);
}

}  // namespace
}  // namespace srsplan::planner
