// Unit tests of ik/kdl_solver (the KDL baseline) and of the shared IK interface in ik/ik_solver:
// round trips re-checked by FK, invalid input, several threads sharing one solver, status names.
#include "ik/kdl_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using ::testing::HasSubstr;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

using srsplan::testing::Iiwa;

struct Problem {
  Eigen::VectorXd q_true;
  Eigen::VectorXd seed;
  Eigen::Isometry3d X_BT;
};

// Targets = FK of random joints in the limits; seeds = those joints perturbed by up to 0.1 rad and
// clamped to the limits.
std::vector<Problem> MakeProblems(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> perturb(-0.1, 0.1);
  std::vector<Problem> problems;
  for (int s = 0; s < count; ++s) {
    Problem p;
    p.q_true = RandomJoints(Iiwa(), rng);
    p.seed = p.q_true;
    for (int i = 0; i < 7; ++i) {
      p.seed[i] = std::clamp(p.seed[i] + perturb(rng), Iiwa().lower_limits()[i], Iiwa().upper_limits()[i]);
    }
    p.X_BT = ForwardKinematics(Iiwa(), p.q_true);
    problems.push_back(p);
  }
  return problems;
}

TEST(KdlSolver, RoundTripsOnRandomReachablePoses) {
  const KdlSolver solver(Iiwa());
  EXPECT_EQ(solver.name(), "kdl");
  EXPECT_EQ(&solver.model(), &Iiwa());
  auto workspace = solver.MakeWorkspace();
  constexpr std::uint64_t kSeed = 1234;
  const std::vector<Problem> problems = MakeProblems(kSeed, 200);
  IkResult result;
  int solved = 0;
  for (int s = 0; s < static_cast<int>(problems.size()); ++s) {
    const Problem& p = problems[static_cast<std::size_t>(s)];
    SCOPED_TRACE(Reproducer("KDL round trip (q_true)", kSeed, s, p.q_true));
    solver.Solve(p.X_BT, p.seed, IkOptions{}, *workspace, &result);
    ASSERT_EQ(result.q.size(), 7);
    EXPECT_GT(result.iterations, 0);
    // The reported errors are Eq. (40) at the returned q, here by the tests' independent DH model.
    const auto e = srsplan::testing::IiwaPoseGap(result.q, p.X_BT);
    EXPECT_NEAR(result.position_error_m, e.position_m, 1e-12);
    EXPECT_NEAR(result.rotation_error_rad, e.rotation_rad, 1e-9);
    if (!result.solved()) {
      EXPECT_EQ(result.status, IkStatus::kNoConvergence);
      EXPECT_STRNE(result.reason, "");
      continue;
    }
    ++solved;
    EXPECT_STREQ(result.reason, "");
    EXPECT_LE(e.position_m, 1e-5);
    EXPECT_LE(e.rotation_rad, 1e-5);
    EXPECT_TRUE(Iiwa().WithinLimits(result.q)) << result.q.transpose();
  }
  EXPECT_GE(solved, 180) << "KDL solved " << solved << " of 200";
  RecordProperty("kdl_solved_of_200", solved);
}

TEST(KdlSolver, ConvenienceSolveMatchesWorkspaceSolve) {
  const KdlSolver solver(Iiwa());
  const std::vector<Problem> problems = MakeProblems(5, 10);
  auto workspace = solver.MakeWorkspace();
  IkResult with_workspace;
  for (const Problem& p : problems) {
    solver.Solve(p.X_BT, p.seed, IkOptions{}, *workspace, &with_workspace);
    const IkResult fresh = solver.Solve(p.X_BT, p.seed);
    EXPECT_EQ(fresh.status, with_workspace.status);
    EXPECT_EQ(fresh.q, with_workspace.q);
    EXPECT_EQ(fresh.iterations, with_workspace.iterations);
  }
}

TEST(KdlSolver, SeedAtTheAnswerSolvesImmediately) {
  const KdlSolver solver(Iiwa());
  Eigen::VectorXd q(7);
  q << 0.4, -0.3, 0.2, 1.1, -0.5, 0.7, 0.1;
  const IkResult result = solver.Solve(ForwardKinematics(Iiwa(), q), q);
  ASSERT_TRUE(result.solved());
  EXPECT_LE((result.q - q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GE(result.iterations, 1);
  EXPECT_LE(result.iterations, 2);
}

// Found by the IK fuzz target: a seed outside the limits that already meets eps came back "solved" as it
// was. kSolved promises joints inside the limits.
TEST(KdlSolver, ASeedOutsideTheLimitsIsNotASolution) {
  const KdlSolver solver(Iiwa());
  Eigen::VectorXd q(7);
  q << 0.4, -0.3, 0.2, 1.1, -0.5, -2.6, 0.1;  // joint 6 beyond its -2.0944 rad limit
  ASSERT_FALSE(Iiwa().WithinLimits(q));
  const IkResult result = solver.Solve(ForwardKinematics(Iiwa(), q), q);
  EXPECT_EQ(result.status, IkStatus::kNoCandidateInLimits);
  EXPECT_THAT(result.reason, HasSubstr("outside the joint limits"));
  // The same target from a seed inside the limits: KDL does not reach it there (measured: not solved), and
  // whatever it returns must not be a "solved" answer outside the limits.
  Eigen::VectorXd inside = q;
  inside[5] = -2.0;
  const IkResult from_inside = solver.Solve(ForwardKinematics(Iiwa(), q), inside);
  EXPECT_TRUE(!from_inside.solved() || Iiwa().WithinLimits(from_inside.q)) << to_string(from_inside.status);
}

TEST(KdlSolver, IterationCapGivesNoConvergence) {
  const KdlSolver solver(Iiwa());
  Eigen::VectorXd q(7);
  q << 1.2, 0.9, -1.0, 1.5, 0.8, -1.1, 0.6;
  IkOptions options;
  options.max_iterations = 1;
  const IkResult result = solver.Solve(ForwardKinematics(Iiwa(), q), Eigen::VectorXd::Zero(7), options);
  EXPECT_EQ(result.status, IkStatus::kNoConvergence);
  EXPECT_THAT(result.reason, HasSubstr("iteration limit"));
  EXPECT_EQ(result.q.size(), 7);
  EXPECT_GT(result.position_error_m, 1e-3);
  // The same problem with the default cap is solved.
  EXPECT_EQ(solver.Solve(ForwardKinematics(Iiwa(), q), q * 0.9).status, IkStatus::kSolved);
}

TEST(KdlSolver, UnreachableTargetIsNotSolved) {
  const KdlSolver solver(Iiwa());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 2.0, 0.0, 0.5;  // beyond the 1.306 m reach
  const IkResult result = solver.Solve(X, Eigen::VectorXd::Zero(7));
  EXPECT_FALSE(result.solved());
  EXPECT_GT(result.position_error_m, 0.5);
  EXPECT_TRUE(result.q.allFinite());
}

TEST(KdlSolver, InvalidInputGivesAReason) {
  const KdlSolver solver(Iiwa());
  const Eigen::Isometry3d X_ok = ForwardKinematics(Iiwa(), Eigen::VectorXd::Constant(7, 0.3));

  Eigen::Isometry3d X_nan = X_ok;
  X_nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  IkResult r = solver.Solve(X_nan, Eigen::VectorXd::Zero(7));
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_THAT(r.reason, HasSubstr("target pose"));
  EXPECT_THAT(r.reason, HasSubstr("NaN"));
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.q.size(), 7);
  EXPECT_TRUE(std::isinf(r.position_error_m));
  EXPECT_FALSE(r.solved());

  Eigen::Isometry3d X_skew = X_ok;
  X_skew.linear()(0, 1) += 0.1;  // no longer a rotation
  r = solver.Solve(X_skew, Eigen::VectorXd::Zero(7));
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_THAT(r.reason, HasSubstr("orthonormal"));

  r = solver.Solve(X_ok, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_THAT(r.reason, HasSubstr("wrong number of joints"));

  Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  seed[2] = std::numeric_limits<double>::infinity();
  r = solver.Solve(X_ok, seed);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_THAT(r.reason, HasSubstr("initial joint vector contains NaN or inf"));
}

TEST(KdlSolver, ThreadsSharingOneSolverAgreeWithOneThread) {
  const KdlSolver solver(Iiwa());
  const std::vector<Problem> problems = MakeProblems(77, 60);
  std::vector<IkResult> reference(problems.size());
  {
    auto workspace = solver.MakeWorkspace();
    for (std::size_t s = 0; s < problems.size(); ++s) {
      solver.Solve(problems[s].X_BT, problems[s].seed, IkOptions{}, *workspace, &reference[s]);
    }
  }
  constexpr int kThreads = 4;
  std::vector<std::vector<IkResult>> results(kThreads, std::vector<IkResult>(problems.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      auto workspace = solver.MakeWorkspace();
      // Each thread walks the problems in its own order, so they interleave differently.
      const std::size_t stride[kThreads] = {1, 7, 11, 13};  // coprime with the problem count
      for (std::size_t k = 0; k < problems.size(); ++k) {
        const std::size_t s = (k * stride[t] + static_cast<std::size_t>(5 * t)) % problems.size();
        IkResult* out = &results[static_cast<std::size_t>(t)][s];
        solver.Solve(problems[s].X_BT, problems[s].seed, IkOptions{}, *workspace, out);
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    for (std::size_t s = 0; s < problems.size(); ++s) {
      const IkResult& r = results[static_cast<std::size_t>(t)][s];
      SCOPED_TRACE("thread " + std::to_string(t) + ", problem " + std::to_string(s));
      ASSERT_EQ(r.q.size(), 7);
      EXPECT_EQ(r.status, reference[s].status);
      EXPECT_EQ(r.q, reference[s].q);
      EXPECT_EQ(r.iterations, reference[s].iterations);
      EXPECT_EQ(r.position_error_m, reference[s].position_error_m);
    }
  }
}

TEST(KdlSolver, ModelWithoutUrdfIsRejected) {
  Joint j;
  j.name = "j";
  j.lower_rad = -1;
  j.upper_rad = 1;
  const RobotModel model("constructed", "base", "tip", {j}, Eigen::Isometry3d::Identity(), {}, "", "constructed");
  try {
    const KdlSolver solver(model);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("constructed"));
    EXPECT_THAT(e.what(), HasSubstr("needs a model loaded from a URDF"));
  }
}

TEST(KdlSolver, ShorterChainByTipName) {
  RobotModelOptions options;
  options.tip_link = "iiwa_link_7";
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
  const KdlSolver solver(model);
  Eigen::VectorXd q(7);
  q << -0.4, 0.5, 0.3, -1.2, 0.2, 0.9, -0.3;
  const IkResult result = solver.Solve(ForwardKinematics(model, q), q * 0.95);
  ASSERT_TRUE(result.solved());
  EXPECT_LE(result.position_error_m, 1e-5);
  EXPECT_LE(result.rotation_error_rad, 1e-5);
}

TEST(KdlSolver, ContinuousJointIsUnbounded) {
  srsplan::testing::ScopedTempDir dir("kdl");
  const std::string text = srsplan::testing::ReplaceOnce(srsplan::testing::ReadText(IiwaUrdfPath()),
                                                         R"(<joint name="iiwa_joint_7" type="revolute">)",
                                                         R"(<joint name="iiwa_joint_7" type="continuous">)");
  srsplan::testing::WriteText(dir / "continuous.urdf", text);
  const RobotModel model =
      RobotModel::FromUrdfFile((dir / "continuous.urdf").string(), srsplan::testing::IiwaMeshOptions());
  const KdlSolver solver(model);
  Eigen::VectorXd q(7);
  q << 0.3, 0.6, -0.2, 1.0, 0.4, -0.8, 5.0;  // joint 7 beyond the revolute joint's +-175 deg
  Eigen::VectorXd seed = q;
  seed.array() -= 0.05;
  const IkResult result = solver.Solve(ForwardKinematics(model, q), seed);
  ASSERT_TRUE(result.solved()) << result.reason;
  EXPECT_LE(result.position_error_m, 1e-5);
  EXPECT_LE(result.rotation_error_rad, 1e-5);
  EXPECT_TRUE(model.WithinLimits(result.q));
}

TEST(IkStatus, EveryStatusHasAStableName) {
  EXPECT_STREQ(to_string(IkStatus::kSolved), "solved");
  EXPECT_STREQ(to_string(IkStatus::kOutOfReach), "out_of_reach");
  EXPECT_STREQ(to_string(IkStatus::kNoConvergence), "no_convergence");
  EXPECT_STREQ(to_string(IkStatus::kNoCandidateInLimits), "no_candidate_in_limits");
  EXPECT_STREQ(to_string(IkStatus::kTimeout), "timeout");
  EXPECT_STREQ(to_string(IkStatus::kInvalidInput), "invalid_input");
}

TEST(IkSolverHelpers, IsValidPose) {
  EXPECT_TRUE(IsValidPose(Eigen::Isometry3d::Identity()));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = -Eigen::Matrix3d::Identity();  // orthogonal but a reflection
  EXPECT_FALSE(IsValidPose(X));
  X = Eigen::Isometry3d::Identity();
  X.translation().z() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(IsValidPose(X));
}

}  // namespace
}  // namespace srsplan
