// Unit tests of planner/path_runner: how each point is seeded (the paper's set-up: the previous
// solution as Θ_init), what is recorded, and that errors are re-computed by FK rather than trusted.
#include "planner/path_runner.h"

#include <vector>

#include <gtest/gtest.h>

#include "ik/kdl_solver.h"
#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan::planner {
namespace {

using srsplan::testing::Iiwa;

// A solver that records the Θ_init of every call and answers from a script: point i returns
// theta_init + (i + 1) * 0.01 on every joint, with the status given for i, and claims zero errors.
class ScriptedSolver final : public IkSolver {
 public:
  explicit ScriptedSolver(std::vector<IkStatus> statuses) : statuses_(std::move(statuses)) {}
  std::string name() const override { return "scripted"; }
  const RobotModel& model() const override { return Iiwa(); }
  std::unique_ptr<IkWorkspace> MakeWorkspace() const override { return std::make_unique<IkWorkspace>(); }
  using IkSolver::Solve;
  void Solve(const Eigen::Isometry3d&, const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions&,
             IkWorkspace&, IkResult* result) const override {
    const std::size_t i = seeds.size();
    seeds.push_back(theta_init);
    result->q = theta_init.array() + 0.01 * static_cast<double>(i + 1);
    result->status = statuses_[i];
    result->position_error_m = 0.0;
    result->rotation_error_rad = 0.0;
    result->iterations = static_cast<int>(i);
    result->solve_time_s = 1e-6 * static_cast<double>(i + 1);
  }
  mutable std::vector<Eigen::VectorXd> seeds;

 private:
  std::vector<IkStatus> statuses_;
};

CartesianPath FivePoints() {
  CartesianPath path;
  path.points_per_cycle = 5;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  for (int i = 0; i < 5; ++i) {
    q[1] = 0.1 * i;
    path.X_BT.push_back(ForwardKinematics(Iiwa(), q));
  }
  return path;
}

TEST(SolvePath, SeedsEachPointWithThePreviousSolution) {
  ScriptedSolver solver(std::vector<IkStatus>(5, IkStatus::kSolved));
  const Eigen::VectorXd theta_init = Eigen::VectorXd::Constant(7, 0.2);
  const PathSolution s = SolvePath(solver, FivePoints(), theta_init);
  ASSERT_EQ(s.points.size(), 5u);
  ASSERT_EQ(solver.seeds.size(), 5u);
  EXPECT_EQ(solver.seeds[0], theta_init);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_EQ(solver.seeds[i], s.points[i - 1].q) << "point " << i;
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(s.points[i].iterations, static_cast<int>(i));
    EXPECT_DOUBLE_EQ(s.points[i].solve_time_s, 1e-6 * static_cast<double>(i + 1));
  }
  EXPECT_EQ(s.solver, "scripted");
}

TEST(SolvePath, AfterAFailureTheLastSolvedJointsArePassedOn) {
  ScriptedSolver solver({IkStatus::kSolved, IkStatus::kNoConvergence, IkStatus::kTimeout, IkStatus::kSolved,
                         IkStatus::kSolved});
  const PathSolution s = SolvePath(solver, FivePoints(), Eigen::VectorXd::Zero(7));
  EXPECT_EQ(solver.seeds[1], s.points[0].q);
  EXPECT_EQ(solver.seeds[2], s.points[0].q);
  EXPECT_EQ(solver.seeds[3], s.points[0].q);
  EXPECT_EQ(solver.seeds[4], s.points[3].q);
  EXPECT_EQ(s.points[1].status, IkStatus::kNoConvergence);
  EXPECT_EQ(s.points[2].status, IkStatus::kTimeout);
}

TEST(SolvePath, ErrorsAreRecomputedByForwardKinematics) {
  ScriptedSolver solver(std::vector<IkStatus>(5, IkStatus::kSolved));
  const CartesianPath path = FivePoints();
  const PathSolution s = SolvePath(solver, path, Eigen::VectorXd::Zero(7));
  for (std::size_t i = 0; i < 5; ++i) {
    const auto e = srsplan::testing::IiwaPoseGap(s.points[i].q, path.X_BT[i]);
    EXPECT_GT(s.points[i].position_error_m, 1e-4) << "the scripted solver's answers are off the targets";
    EXPECT_NEAR(s.points[i].position_error_m, e.position_m, 1e-12);
    EXPECT_NEAR(s.points[i].rotation_error_rad, e.rotation_rad, 1e-9);
  }
}

TEST(SolvePath, KdlFollowsAPathAndReportsProgress) {
  KdlSolver kdl(Iiwa());
  const CartesianPath path = FivePoints();
  PathRunOptions options;
  std::vector<int> done;
  options.progress = [&done](int d, int total) {
    EXPECT_EQ(total, 5);
    done.push_back(d);
  };
  const PathSolution s = SolvePath(kdl, path, Eigen::VectorXd::Zero(7), options);
  EXPECT_EQ(done, (std::vector<int>{1, 2, 3, 4, 5}));
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(s.points[i].status, IkStatus::kSolved);
    EXPECT_LE(s.points[i].position_error_m, 2e-6);
    EXPECT_TRUE(Iiwa().WithinLimits(s.points[i].q));
  }
}

}  // namespace
}  // namespace srsplan::planner
