// Unit tests of planner/q0_search (`q0: auto`): the chosen q0 never lowers the path's minimum clearance
// below the configured q0's, the closed path it gives stays drift-free, the search is deterministic, and
// its figures agree with an independent re-check of the path it chose (solved again with that q0 and
// checked point by point).
#include "planner/q0_search.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "ik/srs_solver.h"
#include "planner/path_metrics.h"
#include "planner/path_runner.h"
#include "scene/trajectory_clearance.h"
#include "tests/test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;

// The paper's circle start and a wall beside the elbow (as scenarios/circle_near_wall.yaml), 2 short
// cycles.
struct Q0WallCase {
  Eigen::VectorXd q_init{Eigen::VectorXd(7)};
  CartesianPath path;
  RobotGeometry geometry;
  std::unique_ptr<CollisionWorld> world;
  IkOptions ik;
  SolverConfig config;

  explicit Q0WallCase(double wall_y) : geometry(RobotGeometry::FromModel(Iiwa())) {
    q_init << 0.526, -0.609, 0, 1.431, 0, -1.102, 0.526;
    CircleTask circle;
    circle.radius_m = 0.14;
    circle.points_per_cycle = 24;
    circle.cycles = 2;
    circle.center_direction = Eigen::Vector3d::UnitY();
    path = GeneratePath(Iiwa(), circle, q_init);
    Obstacle wall;
    wall.name = "wall";
    wall.shape = ObstacleShape::kBox;
    wall.size_m = Eigen::Vector3d(1.0, 0.02, 0.7);
    wall.X_BO.translation() = Eigen::Vector3d(-0.2, wall_y, 0.8);
    CollisionWorldOptions options;
    options.self_collision.enabled = false;
    world = std::make_unique<CollisionWorld>(Iiwa(), geometry, std::vector<Obstacle>{wall}, options);
    config.name = "srs";
  }

  // The path solved with q0, and its minimum clearance over the points (capsules), recomputed here.
  double MinClearanceWith(const Eigen::VectorXd& q0, PathSolution* solution = nullptr) const {
    SolverConfig c = config;
    c.srs.q0 = q0;
    const auto solver = MakeSolver(c, Iiwa());
    PathRunOptions run;
    run.ik = ik;
    const PathSolution s = SolvePath(*solver, path, q_init, run);
    std::vector<Eigen::VectorXd> qs;
    for (const auto& p : s.points) {
      EXPECT_TRUE(p.solved()) << p.reason;
      qs.push_back(p.q);
    }
    auto ws = world->MakeWorkspace();
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& q : qs) {
      ClearanceResult r;
      world->Evaluate(q, *ws, &r);
      lowest = std::min(lowest, r.min_clearance_m);
    }
    if (solution) *solution = s;
    return lowest;
  }
};

TEST(Q0Search, NeverLowersTheMinimumClearanceAndKeepsThePathDriftFree) {
  for (const double wall_y : {0.07, 0.1, 0.4}) {
    SCOPED_TRACE("wall at y = " + std::to_string(wall_y));
    const Q0WallCase setup(wall_y);
    Q0SearchOptions options;
    options.coarse_samples = 12;
    options.refine_steps = 6;
    const Q0SearchResult found =
        SearchQ0ForClearance(setup.config, Iiwa(), setup.path, setup.q_init, setup.ik, *setup.world, options);
    const double baseline = setup.MinClearanceWith(Eigen::VectorXd::Zero(7));
    PathSolution solution;
    const double chosen = setup.MinClearanceWith(found.q0, &solution);
    EXPECT_NEAR(found.baseline_min_clearance_m, baseline, 1e-12);
    EXPECT_NEAR(found.min_clearance_m, chosen, 1e-12);
    EXPECT_GE(chosen, baseline);
    EXPECT_EQ(found.improved, chosen > baseline);
    EXPECT_GT(found.evaluations, options.coarse_samples);
    // One q0 for the whole closed path: the joints at every cycle start are those of the first.
    const PathMetrics m = ComputePathMetrics(Iiwa(), setup.path, solution, setup.ik);
    ASSERT_TRUE(m.final_drift_rad);
    EXPECT_LE(*m.final_drift_rad, 1e-9);
  }
}

TEST(Q0Search, TurnsTheElbowAwayFromAWallItWouldHit) {
  const Q0WallCase setup(0.07);
  const Q0SearchResult found = SearchQ0ForClearance(setup.config, Iiwa(), setup.path, setup.q_init, setup.ik, *setup.world);
  EXPECT_LT(found.baseline_min_clearance_m, 0.0) << "q0 = 0 keeps the elbow above the tool, into the wall";
  EXPECT_TRUE(found.improved);
  EXPECT_GT(found.min_clearance_m, 0.0);
  // The chosen q0's elbow is at the reported swivel (the swivel is measured on q0 itself).
  const SrsSolver solver(Iiwa());
  EXPECT_NEAR(std::remainder(solver.SwivelAngle(found.q0) - found.swivel_rad, 2 * M_PI), 0.0, 1e-6);
  // Deterministic: the same inputs, the same q0 to the bit.
  const Q0SearchResult again = SearchQ0ForClearance(setup.config, Iiwa(), setup.path, setup.q_init, setup.ik, *setup.world);
  EXPECT_EQ(again.q0, found.q0);
}

}  // namespace
}  // namespace srsplan::planner
