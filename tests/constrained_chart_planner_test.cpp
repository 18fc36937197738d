// Planning in the SRS chart (Projection::kSrsChart) on the wall case: every planner's path is
// re-checked here state by state by the test's own DH model (the tool held pointing down to 1e-9), the
// joint limits and the scene's collision world, with no joint moving more than the motion step between
// neighbours; the same seed gives the same bits; a goal on another branch is solved again on the start's
// branch or refused naming both; a start on a branch boundary is refused. The re-check every space's path
// goes through (ConstrainedPlanner::CheckPath) turns down a path that jumps, one through the wall, one off
// the constraint, one inside the clearance margin, one beyond a joint limit.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "plan_fixtures.h"
#include "ik/srs_solver.h"
#include "planner/constrained/constrained_planner.h"
#include "scene/collision_world.h"
#include "scene/robot_geometry.h"
#include "test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::IiwaDhForwardKinematics;

struct ChartWorld {
  srsplan::testing::PlanCase plan_case = srsplan::testing::WallCase(Iiwa());
  RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  CollisionWorld world{Iiwa(), geometry, plan_case.obstacles};
};
const ChartWorld& TheChartWorld() {
  static const ChartWorld w;
  return w;
}

PlanRequest ChartRequest(const std::string& planner, std::uint32_t seed) {
  const auto& c = TheChartWorld().plan_case;
  PlanRequest r;
  r.constraint = c.constraint;
  r.start = c.start;
  r.goal = c.goal;
  r.projection = Projection::kSrsChart;
  r.planner = planner;
  r.seed = seed;
  r.time_limit_s = 120.0;  // a generous end; the iteration cap decides
  r.max_iterations = IsOptimalPlanner(planner) ? 3000 : 200000;
  return r;
}

// The path checked here: pointing down by the DH model, limits, collision, steps, the ends.
void ExpectValidWallPath(const PlanRequest& request, const PlanResult& result) {
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), request.start);
  EXPECT_EQ(result.path.back(), request.goal);
  auto ws = TheChartWorld().world.MakeWorkspace();
  ClearanceResult clearance;
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    SCOPED_TRACE("state " + std::to_string(i));
    const Eigen::VectorXd& q = result.path[i];
    const Eigen::Isometry3d X = IiwaDhForwardKinematics(q);
    EXPECT_LT((X.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
    EXPECT_TRUE(Iiwa().WithinLimits(q));
    TheChartWorld().world.Evaluate(q, *ws, &clearance);
    EXPECT_FALSE(clearance.collision);
    if (i > 0) {
      EXPECT_LE((q - result.path[i - 1]).cwiseAbs().maxCoeff(), request.motion_step_rad + 1e-12);
    }
  }
  EXPECT_LE(result.max_violation, 1e-9);
}

TEST(SrsChartPlanner, EveryPlannerPlansAroundTheWallAndEveryStateIsValid) {
  const ConstrainedPlanner planner(Iiwa(), &TheChartWorld().world);
  for (const std::string& name : ConstrainedPlannerNames()) {
    SCOPED_TRACE(name);
    const PlanRequest request = ChartRequest(name, 1);
    const PlanResult result = planner.Plan(request);
    ExpectValidWallPath(request, result);
    EXPECT_GT(result.projection.checked_states, 0);
    EXPECT_GT(result.projection.calls, 0);
  }
}

TEST(SrsChartPlanner, TheRelaxationNeverLengthensThePath) {
  // The same seed with and without relaxation: the same raw path, then waypoints moved only when the
  // walked joint length gets shorter (the length measured here on the reported joints).
  const ConstrainedPlanner planner(Iiwa(), &TheChartWorld().world);
  auto length = [](const PlanResult& r) {
    double l = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i) l += (r.path[i] - r.path[i - 1]).norm();
    return l;
  };
  int shorter = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    PlanRequest request = ChartRequest("RRTConnect", seed);
    request.chart.relax_passes = 0;
    const PlanResult plain = planner.Plan(request);
    request.chart.relax_passes = 30;
    const PlanResult relaxed = planner.Plan(request);
    ASSERT_EQ(plain.status, PlanStatus::kSolved) << plain.message;
    ASSERT_EQ(relaxed.status, PlanStatus::kSolved) << relaxed.message;
    EXPECT_LE(length(relaxed), length(plain) + 1e-9) << "seed " << seed;
    shorter += length(relaxed) < length(plain) - 1e-3;
  }
  EXPECT_GE(shorter, 1);  // it does something
}

TEST(SrsChartPlanner, TheSameSeedGivesTheSamePathBits) {
  const ConstrainedPlanner planner(Iiwa(), &TheChartWorld().world);
  const PlanResult a = planner.Plan(ChartRequest("RRTConnect", 4));
  const PlanResult b = planner.Plan(ChartRequest("RRTConnect", 4));
  ASSERT_EQ(a.status, PlanStatus::kSolved) << a.message;
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << "state " << i;
  EXPECT_EQ(a.projection.calls, b.projection.calls);
}

TEST(SrsChartPlanner, AFreeDirectMotionIsThePlanAndEveryStateOfItIsChecked) {
  // No obstacles and a goal that turns joints 1 and 7 only (the tool keeps pointing down, the joint-1
  // axis being vertical): the direct motion start -> goal is valid, so a feasibility planner's answer is
  // that one motion (two waypoints), walked at the motion step, each state checked once (start, goal and
  // the states between: as many validity checks as reported states, plus the start and the goal checked
  // once more when the request is read).
  const ConstrainedPlanner planner(Iiwa(), nullptr);
  for (const std::string& name : FeasibilityPlannerNames()) {
    SCOPED_TRACE(name);
    PlanRequest request = ChartRequest(name, 1);
    request.goal = request.start;
    request.goal[0] += 0.3;
    request.goal[6] -= 0.4;
    const PlanResult result = planner.Plan(request);
    ASSERT_EQ(result.status, PlanStatus::kSolved) << result.message;
    EXPECT_EQ(result.raw_states, 2);
    EXPECT_EQ(result.simplified_states, 2);
    ASSERT_GE(result.path.size(), 9u);  // 0.4 rad on joint 7 at 0.05 rad a step
    EXPECT_EQ(result.projection.checked_states, static_cast<long>(result.path.size()) + 2);
    for (std::size_t i = 0; i < result.path.size(); ++i) {
      const Eigen::Isometry3d X = IiwaDhForwardKinematics(result.path[i]);
      EXPECT_LT((X.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9) << "state " << i;
      if (i > 0) {
        EXPECT_LE((result.path[i] - result.path[i - 1]).cwiseAbs().maxCoeff(), request.motion_step_rad + 1e-12);
      }
    }
  }
}

TEST(SrsChartPlanner, AShortRangeGivesARawPathOfMoreShorterMotions) {
  // RRTConnect adds motions no longer than its range in the chart's distance; a raw path of the wall
  // case with a short range has at least (its chart length) / range motions, so more waypoints than
  // with OMPL's default range (a fifth of the chart's extent, several times longer).
  const ConstrainedPlanner planner(Iiwa(), &TheChartWorld().world);
  PlanRequest request = ChartRequest("RRTConnect", 2);
  request.simplify = false;
  const PlanResult wide = planner.Plan(request);
  request.chart.range = 0.1;
  const PlanResult fine = planner.Plan(request);
  ASSERT_EQ(wide.status, PlanStatus::kSolved) << wide.message;
  ASSERT_EQ(fine.status, PlanStatus::kSolved) << fine.message;
  ExpectValidWallPath(request, fine);
  EXPECT_GT(fine.raw_states, 2 * wide.raw_states);
}

// Goals on another branch than the wall case's start, found by the SRS IK at poses pointing down (no
// obstacles): `start_has` says whether the start's branch has an answer inside the limits at the same
// pose and swivel.
struct OtherBranchGoal {
  Eigen::VectorXd q;
  Eigen::VectorXd on_start_branch;  // that answer, when there is one
};
std::vector<OtherBranchGoal> OtherBranchGoals(bool start_has) {
  const SrsSolver solver(Iiwa());
  auto ws = solver.MakeWorkspace();
  IkResult r, s;
  const SrsBranch start_branch = *solver.BranchOf(TheChartWorld().plan_case.start);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<OtherBranchGoal> out;
  const ToolConstraintFunction f(Iiwa(), TheChartWorld().plan_case.constraint);
  for (int k = 0; k < 20000 && out.size() < 3; ++k) {
    Eigen::Isometry3d X_BE = Eigen::Isometry3d::Identity();
    X_BE.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                    Eigen::AngleAxisd(-M_PI + 2 * M_PI * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_BE.translation() = Eigen::Vector3d(0.3 + 0.4 * unit(rng), -0.5 + unit(rng), 0.2 + 0.5 * unit(rng));
    const Eigen::Isometry3d X_BT = X_BE * TheChartWorld().plan_case.constraint.X_TE.inverse();
    const double swivel = -1.0 + 2.0 * unit(rng);
    SrsBranch b = start_branch;
    b.sign[static_cast<std::size_t>(k % 3)] *= -1;
    solver.SolveOnBranch(X_BT, swivel, b, TheChartWorld().plan_case.start, IkOptions{}, *ws, &r);
    if (!r.solved()) continue;
    if (!Iiwa().WithinLimits(r.q) || f.Violation(r.q) > 1e-9) continue;
    solver.SolveOnBranch(X_BT, swivel, start_branch, TheChartWorld().plan_case.start, IkOptions{}, *ws, &s);
    if (s.solved() != start_has) continue;
    out.push_back({r.q, s.solved() ? s.q : Eigen::VectorXd()});
  }
  return out;
}

TEST(SrsChartPlanner, AGoalOnAnotherBranchIsSolvedAgainOnTheStartsBranch) {
  const auto goals = OtherBranchGoals(true);
  ASSERT_EQ(goals.size(), 3u);
  const ConstrainedPlanner planner(Iiwa(), nullptr);
  for (const auto& g : goals) {
    PlanRequest request = ChartRequest("RRTConnect", 1);
    request.goal = g.q;
    const PlanResult result = planner.Plan(request);
    ASSERT_EQ(result.status, PlanStatus::kSolved) << result.message;
    EXPECT_NE(result.message.find("solved again on the start's branch"), std::string::npos) << result.message;
    // The path ends at the goal's tool pose and swivel on the start's branch: the IK's answer there.
    EXPECT_LT((result.path.back() - g.on_start_branch).cwiseAbs().maxCoeff(), 1e-9);
    const testing::PoseGap gap = testing::IiwaPoseGap(result.path.back(), IiwaDhForwardKinematics(g.q));
    EXPECT_LT(gap.position_m, 1e-9);
    EXPECT_LT(gap.rotation_rad, 1e-9);
  }
}

TEST(SrsChartPlanner, AGoalWhosePoseTheStartsBranchCannotReachIsRefusedNamingBothBranches) {
  const auto goals = OtherBranchGoals(false);
  ASSERT_EQ(goals.size(), 3u);
  const ConstrainedPlanner planner(Iiwa(), nullptr);
  const SrsSolver solver(Iiwa());
  for (const auto& g : goals) {
    PlanRequest request = ChartRequest("RRTConnect", 1);
    request.goal = g.q;
    const PlanResult result = planner.Plan(request);
    EXPECT_EQ(result.status, PlanStatus::kInvalidGoal);
    const std::string expected = "goal: the goal is on branch " + to_string(*solver.BranchOf(g.q)) + ", the start on " +
                                 to_string(*solver.BranchOf(request.start));
    EXPECT_EQ(result.message.rfind(expected, 0), 0u) << result.message;
    EXPECT_TRUE(result.path.empty());
  }
}

TEST(SrsChartPlanner, AStartOnABranchBoundaryIsRefused) {
  // The elbow straight (theta_4 = 0) and the tool pointing down: q4 = 0, q2 + q6 = pi (joints 2 and 6
  // turn about parallel axes when joints 3 and 5 are zero).
  Eigen::VectorXd start(7);
  start << 0.0, 1.2, 0.0, 0.0, 0.0, M_PI - 1.2, 0.0;
  ASSERT_LT((IiwaDhForwardKinematics(start).linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  const ConstrainedPlanner planner(Iiwa(), nullptr);
  PlanRequest request = ChartRequest("RRTConnect", 1);
  request.start = start;
  const PlanResult result = planner.Plan(request);
  EXPECT_EQ(result.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(result.message.rfind("start: a bend (theta_2, theta_4 or theta_6) is zero", 0), 0u) << result.message;
}

TEST(PlanPathCheck, APathThatJumpsThroughTheWallOrLeavesTheConstraintIsAnInvalidPath) {
  const ConstrainedPlanner planner(Iiwa(), &TheChartWorld().world);
  PlanRequest request = ChartRequest("RRTConnect", 1);
  const PlanResult good = planner.Plan(request);
  ASSERT_EQ(good.status, PlanStatus::kSolved) << good.message;
  // The planner's own path passes the re-check, for every space's tolerance.
  for (Projection p : {Projection::kSrsChart, Projection::kAtlas, Projection::kNewton}) {
    PlanRequest r = request;
    r.projection = p;
    EXPECT_EQ(planner.CheckPath(r, good.path).status, PlanStatus::kSolved) << to_string(p);
  }
  const auto& c = TheChartWorld().plan_case;
  // Start and goal alone: both on the constraint and valid, but the flange crosses the wall between them.
  PlanResult jump = planner.CheckPath(request, {c.start, c.goal});
  EXPECT_EQ(jump.status, PlanStatus::kInvalidPath);
  EXPECT_EQ(jump.message.rfind("the reported path fails the re-check at segment 0-1: joint step", 0), 0u) << jump.message;
  // The same move in small straight joint steps: start and goal differ in joints 1 and 7 alone (both
  // turn about the vertical), so every state points down, but the flange goes through the wall.
  std::vector<Eigen::VectorXd> straight;
  for (int k = 0; k <= 200; ++k) straight.push_back(c.start + (c.goal - c.start) * (k / 200.0));
  const PlanResult through = planner.CheckPath(request, straight);
  EXPECT_EQ(through.status, PlanStatus::kInvalidPath);
  EXPECT_NE(through.message.find(": in collision"), std::string::npos) << through.message;
  EXPECT_LE(through.max_violation, 1e-9);
  // One state of the good path tilted by 1e-3 rad.
  std::vector<Eigen::VectorXd> tilted = good.path;
  tilted[tilted.size() / 2][5] += 1e-3;
  const PlanResult off = planner.CheckPath(request, tilted);
  EXPECT_EQ(off.status, PlanStatus::kInvalidPath);
  EXPECT_NE(off.message.find("state " + std::to_string(tilted.size() / 2) + ": |F| ="), std::string::npos) << off.message;
  // A margin larger than the path's clearance.
  PlanRequest margin = request;
  margin.clearance_margin_m = good.min_clearance_m + 0.01;
  const PlanResult close = planner.CheckPath(margin, good.path);
  EXPECT_EQ(close.status, PlanStatus::kInvalidPath);
  EXPECT_NE(close.message.find("inside the clearance margin"), std::string::npos) << close.message;
  // A state beyond joint 4's limit.
  std::vector<Eigen::VectorXd> beyond = good.path;
  beyond[1][3] = 2.2;
  EXPECT_NE(planner.CheckPath(request, beyond).message.find("state 1: outside the joint limits"), std::string::npos);
}

}  // namespace
}  // namespace srsplan::planner
