// The constrained planner on the case (tool held pointing down, a wall between start and goal):
// a seeded plan is found and every interpolated state is re-checked here by an independent DH model and
// the scene's collision world; the same seed gives the same bits; bad requests are refused by name.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "planner/constrained/constrained_planner.h"
#include "planner/scenario/scenario_loader.h"
#include "scene/collision_world.h"
#include "scene/robot_geometry.h"
#include "test_support.h"
#include "tests/plan_fixtures.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;
using srsplan::testing::IiwaDhForwardKinematics;

struct World {
  srsplan::testing::PlanCase plan_case = srsplan::testing::WallCase(Iiwa());
  RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  CollisionWorld world{Iiwa(), geometry, plan_case.obstacles};
};
const World& TheWorld() {
  static const World w;
  return w;
}

PlanRequest Request(Projection projection, std::uint32_t seed) {
  const auto& c = TheWorld().plan_case;
  PlanRequest r;
  r.constraint = c.constraint;
  r.start = c.start;
  r.goal = c.goal;
  r.projection = projection;
  r.seed = seed;
  r.time_limit_s = 120.0;  // a generous end only; the verdicts below do not depend on speed
  return r;
}

TEST(ConstrainedPlanner, TheWallCaseStartsAndEndsOnTheManifoldOnBothSidesOfTheWall) {
  const auto& c = TheWorld().plan_case;
  for (const Eigen::VectorXd* q : {&c.start, &c.goal}) {
    const Eigen::Isometry3d X = IiwaDhForwardKinematics(*q);
    EXPECT_NEAR(X.linear().col(2).z(), -1.0, 1e-9);
  }
  EXPECT_LT(IiwaDhForwardKinematics(c.start).translation().y(), -0.4);
  EXPECT_GT(IiwaDhForwardKinematics(c.goal).translation().y(), 0.4);
  // The straight joint-space segment between them runs into the wall (the direct route is blocked).
  const ConstrainedPlanner planner(Iiwa(), &TheWorld().world);
  bool blocked = false;
  for (int k = 0; k <= 100; ++k) blocked |= !planner.IsValid(c.start + (c.goal - c.start) * (k / 100.0), 0.0);
  EXPECT_TRUE(blocked);
}

TEST(ConstrainedPlanner, SrsPlanAroundTheWallIsValidAtEveryInterpolatedState) {
  const ConstrainedPlanner planner(Iiwa(), &TheWorld().world);
  const PlanResult result = planner.Plan(Request(Projection::kSrs, 1));
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), TheWorld().plan_case.start);
  EXPECT_EQ(result.path.back(), TheWorld().plan_case.goal);
  auto ws = TheWorld().world.MakeWorkspace();
  ClearanceResult clearance;
  double crossed_wall_top = 0.0;
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    const Eigen::VectorXd& q = result.path[i];
    SCOPED_TRACE("state " + std::to_string(i));
    // Held pointing down (the DH model, not the planner's FK), within the joint limits, collision-free.
    const Eigen::Isometry3d X = IiwaDhForwardKinematics(q);
    EXPECT_LT((X.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-6);
    EXPECT_TRUE(Iiwa().WithinLimits(q));
    TheWorld().world.Evaluate(q, *ws, &clearance);
    EXPECT_FALSE(clearance.collision);
    if (std::abs(X.translation().y()) < 0.05) crossed_wall_top = std::max(crossed_wall_top, X.translation().z());
    if (i > 0) {
      EXPECT_LT((q - result.path[i - 1]).cwiseAbs().maxCoeff(), 0.2);
    }
  }
  EXPECT_LE(result.max_violation, 1e-6);
  EXPECT_GT(result.min_clearance_m, 0.0);
  // The tool passes the wall's plane above its top (0.6 m).
  EXPECT_GT(crossed_wall_top, 0.6);
}

TEST(ConstrainedPlanner, TheSameSeedGivesTheSamePathBits) {
  // srs around the wall, simplified. newton on the free case without simplification (around the wall it
  // costs about 60 s per plan under the sanitizers): there the straight joint line from start to goal holds
  // the constraint, and simplification would shorten every seed's path to it, so the raw paths, which run
  // through the planner's random states, are compared, and another seed must give another one.
  const ConstrainedPlanner planner(Iiwa(), &TheWorld().world);
  const ConstrainedPlanner free_planner(Iiwa(), nullptr);
  for (Projection p : {Projection::kSrs, Projection::kNewton}) {
    const bool free = p == Projection::kNewton;
    PlanRequest r = Request(p, 2);
    r.simplify = !free;
    const ConstrainedPlanner& which = free ? free_planner : planner;
    const PlanResult a = which.Plan(r);
    const PlanResult b = which.Plan(r);
    ASSERT_EQ(a.status, PlanStatus::kSolved) << to_string(p) << ": " << a.message;
    ASSERT_EQ(b.status, PlanStatus::kSolved) << to_string(p) << ": " << b.message;
    ASSERT_EQ(a.path.size(), b.path.size()) << to_string(p);
    for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << to_string(p) << " state " << i;
    EXPECT_EQ(a.projection.calls, b.projection.calls) << to_string(p);
    EXPECT_GT(a.raw_states, 2) << to_string(p);  // the raw path runs through states the planner drew
    if (free) {
      r.seed = 3;
      const PlanResult c = which.Plan(r);
      ASSERT_EQ(c.status, PlanStatus::kSolved) << c.message;
      bool differs = c.path.size() != a.path.size();
      for (std::size_t i = 0; !differs && i < a.path.size(); ++i) differs = c.path[i] != a.path[i];
      EXPECT_TRUE(differs) << "seeds 2 and 3 gave the same raw newton path";
    }
  }
}

TEST(ConstrainedPlanner, BadRequestsAreRefusedByName) {
  const ConstrainedPlanner planner(Iiwa(), &TheWorld().world);
  PlanRequest r = Request(Projection::kSrs, 1);
  r.planner = "RRTStar";
  PlanResult res = planner.Plan(r);
  EXPECT_EQ(res.status, PlanStatus::kInvalidInput);
  EXPECT_EQ(res.message, "planner: unknown planner 'RRTStar'");

  r = Request(Projection::kSrs, 1);
  r.start[5] += 0.2;  // tilts the tool off vertical
  res = planner.Plan(r);
  EXPECT_EQ(res.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(res.message.rfind("start: violates the constraint", 0), 0u) << res.message;

  r = Request(Projection::kSrs, 1);
  r.goal[3] = 3.0;  // beyond joint 4's limit
  res = planner.Plan(r);
  EXPECT_EQ(res.status, PlanStatus::kInvalidGoal);

  r = Request(Projection::kSrs, 1);
  r.constraint.axis_B.reset();
  res = planner.Plan(r);
  EXPECT_EQ(res.status, PlanStatus::kInvalidInput);
  EXPECT_EQ(res.message, "constraint: expected at least one of axis, orientation, plane, line");
}

TEST(ConstrainedPlanner, EveryProjectionAndPlannerSolvesTheFreeCase) {
  // Without the wall every combination is a short query (measured: each solved within 200 planner
  // iterations); each must solve it within 500, and each returned path is re-checked by the DH model:
  // ends at the start and the goal, the tool held pointing down, the joint limits.
  const srsplan::testing::PlanCase free_case = srsplan::testing::WallCase(Iiwa(), false);
  const ConstrainedPlanner planner(Iiwa(), nullptr);
  int solved = 0, refused = 0;
  for (Projection p : AllProjections()) {
    for (const std::string& name : FeasibilityPlannerNames()) {
      PlanRequest r;
      r.constraint = free_case.constraint;
      r.start = free_case.start;
      r.goal = free_case.goal;
      r.projection = p;
      r.planner = name;
      r.seed = 3;
      r.max_iterations = 500;  // the verdict's budget
      r.time_limit_s = 120.0;  // a generous end only
      const PlanResult res = planner.Plan(r);
      SCOPED_TRACE(std::string(to_string(p)) + " " + name + ": " + to_string(res.status) + " " + res.message);
      if (p == Projection::kTangentBundle && name == "BiTRRT") {
        // Refused: OMPL 1.5.2's BiTRRT never returns on this space once a geodesic fails (the wall case).
        EXPECT_EQ(res.status, PlanStatus::kInvalidInput);
        EXPECT_NE(res.message.find("BiTRRT on the tangent_bundle space"), std::string::npos);
        ++refused;
        continue;
      }
      ASSERT_EQ(res.status, PlanStatus::kSolved);
      ++solved;
      ASSERT_GE(res.path.size(), 2u);
      EXPECT_LT((res.path.front() - r.start).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((res.path.back() - r.goal).cwiseAbs().maxCoeff(), 1e-12);
      const double tol = p == Projection::kNewton ? OmplDefaultProjectionTolerance() : r.constraint.tolerance;
      for (const auto& q : res.path) {
        EXPECT_LT((IiwaDhForwardKinematics(q).linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1.5 * tol);
        EXPECT_TRUE(Iiwa().WithinLimits(q));
      }
    }
  }
  EXPECT_EQ(solved + refused, static_cast<int>(AllProjections().size() * FeasibilityPlannerNames().size()));
  EXPECT_EQ(refused, 1);
}

// scenarios/plan_wall.yaml (srsplan_plan_benchmark's default) is the wall case: the same start, goal,
// constraint and wall as the fixture solves here by the SRS IK.
TEST(ConstrainedPlanner, ThePlanWallScenarioIsTheWallCase) {
  const auto plan = scenario::LoadScenarioPlan(SRSPLAN_SOURCE_DIR "/scenarios/plan_wall.yaml");
  const RunSpec& spec = plan.runs.front().spec;
  ASSERT_TRUE(spec.plan.has_value());
  const auto& c = TheWorld().plan_case;
  char buf[64];
  std::string start, goal;
  for (int i = 0; i < 7; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", c.start[i]);
    start += buf;
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", c.goal[i]);
    goal += buf;
  }
  EXPECT_LT((spec.initial_joints - c.start).cwiseAbs().maxCoeff(), 1e-12) << "initial_joints: [" << start << "]";
  EXPECT_LT((spec.plan->request.goal - c.goal).cwiseAbs().maxCoeff(), 1e-12) << "goal_joints: [" << goal << "]";
  ASSERT_TRUE(spec.plan->request.constraint.axis_B.has_value());
  EXPECT_EQ(*spec.plan->request.constraint.axis_B, *c.constraint.axis_B);
  EXPECT_EQ(spec.plan->request.constraint.tolerance, c.constraint.tolerance);
  ASSERT_TRUE(spec.scene.has_value());
  ASSERT_EQ(spec.scene->obstacles.size(), c.obstacles.size());
  EXPECT_EQ(spec.scene->obstacles[0].size_m, c.obstacles[0].size_m);
  EXPECT_EQ(spec.scene->obstacles[0].X_BO.translation(), c.obstacles[0].X_BO.translation());
}

}  // namespace
}  // namespace srsplan::planner
