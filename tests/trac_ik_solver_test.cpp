// Unit tests of ik/trac_ik_solver: round trips for every solve type checked by an independent DH model and
// the limits, the found set behind Distance / Manip1 / Manip2 against scores computed here, the time
// budget, reproducibility with one worker, concurrent solvers and the error paths.
//
// No verdict here depends on the machine's speed: the correctness tests run one worker (deterministic)
// with a cap on the work of a solve (IkOptions::max_iterations) and a timeout far beyond it; the one
// timeout test only checks that a tiny budget ends (with `timeout` or a solution) and never hangs.
#include "ik/trac_ik_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

constexpr double kTracTol = 1e-5;
// The work cap of a correctness test (Newton steps plus SQP evaluations; about 10-20 ms of work) and a
// timeout that never cuts it.
constexpr int kWorkCap = 8000;
constexpr double kNeverTimesOut_s = 30.0;

using srsplan::testing::Iiwa;

IkOptions Tolerances(double tol = kTracTol) {
  IkOptions options;
  options.position_tolerance_m = tol;
  options.rotation_tolerance_rad = tol;
  return options;
}

// Tolerances plus the work cap: the solve ends by the cap (or a Speed solution), never by the clock.
IkOptions Capped(int cap = kWorkCap) {
  IkOptions options = Tolerances();
  options.max_iterations = cap;
  options.timeout_s = kNeverTimesOut_s;
  return options;
}

TracIkOptions WithType(TracIkSolveType type, int workers = 1) {
  TracIkOptions options;
  options.solve_type = type;
  options.workers = workers;
  return options;
}

// Scores computed here, not by the solver's code: det(J J^T) directly and Eigen's SVD (the solver
// uses Manipulability() and an eigen-decomposition of J J^T). J itself is tested in kinematics_test.
// TRAC-IK's own criterion (the default) bounds each twist component by the tolerance, so the position
// norm and the rotation angle of Eq. (40) stay within sqrt(3) times it.
const double kPerAxisNormBound = std::sqrt(3.0) * kTracTol * (1 + 1e-9);

double Manip1Oracle(const Eigen::VectorXd& q) {
  Jacobian J(6, Iiwa().num_joints());
  GeometricJacobian(Iiwa(), q, &J);
  return std::sqrt(std::max(0.0, (J * J.transpose()).determinant()));
}

double Manip2Oracle(const Eigen::VectorXd& q) {
  Jacobian J(6, Iiwa().num_joints());
  GeometricJacobian(Iiwa(), q, &J);
  const Eigen::VectorXd s = srsplan::testing::SingularValues(J);
  return s[s.size() - 1] / s[0];
}

// Every answer of a solve that says kSolved: the independent DH model matches the target within `tol` on
// the Eq. (40) norms and q respects the limits.
void ExpectValidSolution(const Eigen::Isometry3d& X_BT, const Eigen::VectorXd& q, double tol) {
  const auto e = srsplan::testing::IiwaPoseGap(q, X_BT);
  EXPECT_LE(e.position_m, tol);
  EXPECT_LE(e.rotation_rad, tol);
  EXPECT_TRUE(Iiwa().WithinLimits(q)) << q.transpose();
}

std::string SolveTypeName(const ::testing::TestParamInfo<TracIkSolveType>& info) {
  return to_string(info.param);
}

class TracIkSolveTypeTest : public ::testing::TestWithParam<TracIkSolveType> {};

TEST_P(TracIkSolveTypeTest, RoundTripsOnRandomReachablePoses) {
  const TracIkSolver solver(Iiwa(), WithType(GetParam()));
  auto ws = solver.MakeWorkspace();
  const std::uint64_t seed = 2015;
  std::mt19937_64 rng(seed);
  const int samples = 12;
  int solved = 0;
  IkResult result;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q_target = RandomJoints(Iiwa(), rng);
    const Eigen::VectorXd theta_init = s % 2 ? Eigen::VectorXd::Zero(7) : RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("target joints", seed, s, q_target));
    const Eigen::Isometry3d X_BT = ForwardKinematics(Iiwa(), q_target);
    solver.Solve(X_BT, theta_init, Capped(), *ws, &result);
    EXPECT_TRUE(Iiwa().WithinLimits(result.q)) << "limits must hold even without a solution";
    ASSERT_TRUE(result.solved()) << to_string(result.status);
    ++solved;
    ExpectValidSolution(X_BT, result.q, kPerAxisNormBound);
    // The reported errors are those of Eq. (40) at the returned q (by the independent model).
    const auto e = srsplan::testing::IiwaPoseGap(result.q, X_BT);
    EXPECT_NEAR(result.position_error_m, e.position_m, 1e-12);
    EXPECT_NEAR(result.rotation_error_rad, e.rotation_rad, 1e-9);
    EXPECT_GT(result.iterations, 0);
    EXPECT_LE(result.iterations, kWorkCap);
  }
  EXPECT_EQ(solved, samples);
}

INSTANTIATE_TEST_SUITE_P(AllSolveTypes, TracIkSolveTypeTest,
                         ::testing::Values(TracIkSolveType::kSpeed, TracIkSolveType::kDistance,
                                           TracIkSolveType::kManip1, TracIkSolveType::kManip2),
                         SolveTypeName);

// Runs one solve of `type` and returns the answer with the found set it was chosen from.
struct FoundSetRun {
  IkResult result;
  std::vector<Eigen::VectorXd> found;
  Eigen::Isometry3d X_BT;
  Eigen::VectorXd theta_init;
};

FoundSetRun SolveAndReadFoundSet(TracIkSolveType type, std::uint64_t seed) {
  const TracIkSolver solver(Iiwa(), WithType(type));
  auto ws = solver.MakeTracIkWorkspace();
  std::mt19937_64 rng(seed);
  FoundSetRun run;
  run.X_BT = ForwardKinematics(Iiwa(), RandomJoints(Iiwa(), rng));
  run.theta_init = RandomJoints(Iiwa(), rng);
  solver.Solve(run.X_BT, run.theta_init, Capped(), *ws, &run.result);
  run.found = ws->found_solutions();
  return run;
}

void ExpectFoundSetIsValidAndDistinct(const FoundSetRun& run) {
  for (std::size_t i = 0; i < run.found.size(); ++i) {
    ExpectValidSolution(run.X_BT, run.found[i], kPerAxisNormBound);
    for (std::size_t k = 0; k < i; ++k) {
      EXPECT_GE((run.found[i] - run.found[k]).cwiseAbs().maxCoeff(), 1e-4) << "duplicates " << i << ", " << k;
    }
  }
}

TEST(TracIkSolverTest, DistanceReturnsTheFoundSolutionClosestToTheSeed) {
  const FoundSetRun run = SolveAndReadFoundSet(TracIkSolveType::kDistance, 11);
  ASSERT_TRUE(run.result.solved()) << to_string(run.result.status);
  ASSERT_GE(run.found.size(), 2u) << kWorkCap << " evaluations of random restarts find several solutions";
  ExpectFoundSetIsValidAndDistinct(run);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& q : run.found) best = std::min(best, (q - run.theta_init).squaredNorm());
  EXPECT_DOUBLE_EQ((run.result.q - run.theta_init).squaredNorm(), best);
}

TEST(TracIkSolverTest, Manip1ReturnsTheFoundSolutionWithTheLargestManipulability) {
  const FoundSetRun run = SolveAndReadFoundSet(TracIkSolveType::kManip1, 12);
  ASSERT_TRUE(run.result.solved()) << to_string(run.result.status);
  ASSERT_GE(run.found.size(), 2u);
  ExpectFoundSetIsValidAndDistinct(run);
  double best = 0.0;
  for (const auto& q : run.found) best = std::max(best, Manip1Oracle(q));
  EXPECT_NEAR(Manip1Oracle(run.result.q), best, 1e-12 * best);
}

TEST(TracIkSolverTest, Manip2ReturnsTheFoundSolutionWithTheLargestSingularValueRatio) {
  const FoundSetRun run = SolveAndReadFoundSet(TracIkSolveType::kManip2, 13);
  ASSERT_TRUE(run.result.solved()) << to_string(run.result.status);
  ASSERT_GE(run.found.size(), 2u);
  ExpectFoundSetIsValidAndDistinct(run);
  double best = 0.0;
  for (const auto& q : run.found) best = std::max(best, Manip2Oracle(q));
  EXPECT_NEAR(Manip2Oracle(run.result.q), best, 1e-9);
}

TEST(TracIkSolverTest, SpeedStopsAtTheFirstSolution) {
  const FoundSetRun run = SolveAndReadFoundSet(TracIkSolveType::kSpeed, 14);
  ASSERT_TRUE(run.result.solved()) << to_string(run.result.status);
  ASSERT_EQ(run.found.size(), 1u);  // one worker: the sides take turns, the first solution ends the solve
  EXPECT_EQ(run.result.q, run.found.front());
  EXPECT_LT(run.result.iterations, kWorkCap);
}

TEST(TracIkSolverTest, ATinyTimeBudgetEndsTheSolve) {
  // The only test of the wall-clock budget, and its verdict does not depend on the machine's speed: an
  // unreachable target (2 m beyond the reach of 1.3 m) keeps Speed searching until its 1 ms budget ends
  // (a lower bound on the time it took, whatever the load), and Distance on a reachable target ends with
  // a solution or `timeout`. Neither may hang: 10 s is a bound for a hang, not for speed.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0.0, 1.0;
  const Eigen::Isometry3d reachable = ForwardKinematics(Iiwa(), Eigen::VectorXd::Constant(7, 0.3));
  for (const int workers : {1, 2}) {
    for (const auto type : {TracIkSolveType::kSpeed, TracIkSolveType::kDistance}) {
      SCOPED_TRACE(std::string(to_string(type)) + ", workers " + std::to_string(workers));
      const TracIkSolver solver(Iiwa(), WithType(type, workers));
      auto ws = solver.MakeWorkspace();
      IkOptions options = Tolerances();
      options.timeout_s = 0.001;
      IkResult result;
      const auto start = std::chrono::steady_clock::now();
      solver.Solve(type == TracIkSolveType::kSpeed ? far : reachable, Eigen::VectorXd::Zero(7), options, *ws, &result);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_LE(elapsed, 10.0);
      EXPECT_TRUE(Iiwa().WithinLimits(result.q));
      if (type == TracIkSolveType::kSpeed) {
        EXPECT_EQ(result.status, IkStatus::kTimeout);
        EXPECT_STREQ(result.reason, "the timeout ran out before either side found a solution");
        EXPECT_GE(result.solve_time_s, *options.timeout_s);
      } else {
        EXPECT_TRUE(result.solved() || result.status == IkStatus::kTimeout) << to_string(result.status);
      }
    }
  }
}

TEST(TracIkSolverTest, OneWorkerWithTheSameSeedGivesBitIdenticalAnswers) {
  std::mt19937_64 rng(21);
  std::vector<Eigen::Isometry3d> targets;
  for (int s = 0; s < 5; ++s) targets.push_back(ForwardKinematics(Iiwa(), RandomJoints(Iiwa(), rng)));
  // Speed ends at its first solution and Distance at an iteration cap, both long before the timeout.
  for (const auto type : {TracIkSolveType::kSpeed, TracIkSolveType::kDistance}) {
    SCOPED_TRACE(to_string(type));
    const TracIkSolver a(Iiwa(), WithType(type, 1));
    const TracIkSolver b(Iiwa(), WithType(type, 1));
    auto ws_a = a.MakeWorkspace();
    auto ws_b = b.MakeWorkspace();
    IkOptions options = Tolerances();
    options.timeout_s = 10.0;
    if (type == TracIkSolveType::kDistance) options.max_iterations = 600;
    for (std::size_t s = 0; s < targets.size(); ++s) {
      IkResult first, again, other;
      a.Solve(targets[s], Eigen::VectorXd::Zero(7), options, *ws_a, &first);
      a.Solve(targets[s], Eigen::VectorXd::Zero(7), options, *ws_a, &again);
      b.Solve(targets[s], Eigen::VectorXd::Zero(7), options, *ws_b, &other);
      ASSERT_TRUE(first.solved()) << "sample " << s << ": " << to_string(first.status);
      EXPECT_EQ(first.q, again.q) << "sample " << s;  // bit for bit
      EXPECT_EQ(first.q, other.q) << "sample " << s;
      EXPECT_EQ(first.iterations, again.iterations);
      if (type == TracIkSolveType::kDistance) {
        EXPECT_EQ(first.iterations, 600);
      }
    }
  }
}

TEST(TracIkSolverTest, AnotherSeedTakesAnotherPath) {
  TracIkOptions options = WithType(TracIkSolveType::kDistance, 1);
  const TracIkSolver a(Iiwa(), options);
  options.seed += 1;
  const TracIkSolver b(Iiwa(), options);
  const Eigen::Isometry3d X_BT = ForwardKinematics(Iiwa(), Eigen::VectorXd::Constant(7, 0.4));
  IkOptions ik = Tolerances();
  ik.timeout_s = 10.0;
  ik.max_iterations = 600;
  auto ws_a = a.MakeTracIkWorkspace();
  auto ws_b = b.MakeTracIkWorkspace();
  IkResult ra, rb;
  a.Solve(X_BT, Eigen::VectorXd::Zero(7), ik, *ws_a, &ra);
  b.Solve(X_BT, Eigen::VectorXd::Zero(7), ik, *ws_b, &rb);
  ASSERT_TRUE(ra.solved() && rb.solved());
  EXPECT_NE(ws_a->found_solutions(), ws_b->found_solutions());
}

TEST(TracIkSolverTest, TwoSolversSolveAtOnceInOneProcess) {
  // Two solvers in two threads at once, each deterministic (one worker, capped): each answers as it does
  // alone, so sharing the process changes nothing.
  const TracIkSolver speed(Iiwa(), WithType(TracIkSolveType::kSpeed));
  const TracIkSolver manip(Iiwa(), WithType(TracIkSolveType::kManip1));
  std::vector<Eigen::Isometry3d> targets;
  std::mt19937_64 rng(31);
  for (int s = 0; s < 6; ++s) targets.push_back(ForwardKinematics(Iiwa(), RandomJoints(Iiwa(), rng)));
  const IkOptions ik = Capped(3000);
  auto run = [&](const TracIkSolver& solver, std::vector<IkResult>* results) {
    auto ws = solver.MakeWorkspace();
    for (const auto& X : targets) {
      results->emplace_back();
      solver.Solve(X, Eigen::VectorXd::Zero(7), ik, *ws, &results->back());
    }
  };
  std::vector<IkResult> speed_results, manip_results;
  std::thread other([&] { run(manip, &manip_results); });
  run(speed, &speed_results);
  other.join();
  for (std::size_t s = 0; s < targets.size(); ++s) {
    SCOPED_TRACE("sample " + std::to_string(s));
    for (const auto* results : {&speed_results, &manip_results}) {
      const IkResult& r = (*results)[s];
      if (r.solved()) ExpectValidSolution(targets[s], r.q, kPerAxisNormBound);
    }
  }
  std::vector<IkResult> speed_alone, manip_alone;
  run(speed, &speed_alone);
  run(manip, &manip_alone);
  for (std::size_t s = 0; s < targets.size(); ++s) {
    EXPECT_TRUE(speed_results[s].solved()) << "sample " << s;
    EXPECT_TRUE(manip_results[s].solved()) << "sample " << s;
    EXPECT_EQ(speed_results[s].q, speed_alone[s].q) << "sample " << s;
    EXPECT_EQ(manip_results[s].q, manip_alone[s].q) << "sample " << s;
  }
}

TEST(TracIkSolverTest, BoundsFreeTheToolRoll) {
  // Rotation about the target's z axis is free: answers keep the position and the tool axis, and
  // (the dead zone at work) do not all bother to match the roll.
  TracIkOptions options = WithType(TracIkSolveType::kSpeed);
  options.bounds = {0.0, 0.0, 0.0, 0.0, 0.0, M_PI};
  const TracIkSolver solver(Iiwa(), options);
  auto ws = solver.MakeWorkspace();
  const IkOptions ik = Capped();
  std::mt19937_64 rng(41);
  int roll_left_free = 0;
  for (int s = 0; s < 6; ++s) {
    const Eigen::VectorXd q_target = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("target joints", 41, s, q_target));
    const Eigen::Isometry3d X_BT = ForwardKinematics(Iiwa(), q_target);
    IkResult result;
    solver.Solve(X_BT, Eigen::VectorXd::Zero(7), ik, *ws, &result);
    ASSERT_TRUE(result.solved()) << to_string(result.status);
    EXPECT_TRUE(Iiwa().WithinLimits(result.q));
    const Eigen::Isometry3d X = srsplan::testing::IiwaDhForwardKinematics(result.q);
    EXPECT_LE(srsplan::testing::IiwaPoseGap(result.q, X_BT).position_m, kPerAxisNormBound);
    const double tool_axis_angle = std::acos(std::clamp(X.linear().col(2).dot(X_BT.linear().col(2)), -1.0, 1.0));
    EXPECT_LE(tool_axis_angle, 1e-4);
    roll_left_free += result.rotation_error_rad > 1e-3 ? 1 : 0;
  }
  EXPECT_GE(roll_left_free, 1);
}

TEST(TracIkSolverTest, OwnCriterionIsPerAxisAndImpliesTheStrictCheck) {
  // With fit_eps_to_norms a kSolved answer passes the Eq. (40) check at the requested
  // tolerances; without it only each twist component is bounded, which the test reads back.
  std::mt19937_64 rng(51);
  for (const bool fit : {true, false}) {
    TracIkOptions options = WithType(TracIkSolveType::kSpeed);
    options.fit_eps_to_norms = fit;
    const TracIkSolver solver(Iiwa(), options);
    auto ws = solver.MakeWorkspace();
    for (int s = 0; s < 6; ++s) {
      const Eigen::VectorXd q_target = RandomJoints(Iiwa(), rng);
      SCOPED_TRACE(Reproducer(fit ? "fit" : "per-axis", 51, s, q_target));
      const Eigen::Isometry3d X_BT = ForwardKinematics(Iiwa(), q_target);
      IkResult r;
      solver.Solve(X_BT, Eigen::VectorXd::Zero(7), Capped(), *ws, &r);
      ASSERT_TRUE(r.solved()) << to_string(r.status);
      const Eigen::Isometry3d X = srsplan::testing::IiwaDhForwardKinematics(r.q);
      const Eigen::Vector3d dp = X_BT.linear().transpose() * (X_BT.translation() - X.translation());
      const Eigen::AngleAxisd aa(X.linear().transpose() * X_BT.linear());  // rotation vector, target frame
      const Eigen::Vector3d dw = aa.angle() * aa.axis();
      const double axis_eps = fit ? kTracTol / std::sqrt(3.0) : kTracTol;
      EXPECT_LE(dp.cwiseAbs().maxCoeff(), axis_eps * (1 + 1e-9));
      EXPECT_LE(dw.cwiseAbs().maxCoeff(), axis_eps * (1 + 1e-9));
      if (fit) ExpectValidSolution(X_BT, r.q, kTracTol);
      EXPECT_LE(r.position_error_m, std::sqrt(3.0) * kTracTol);
    }
  }
}

TEST(TracIkSolverTest, InvalidInputIsReportedNotThrown) {
  const TracIkSolver solver(Iiwa(), WithType(TracIkSolveType::kSpeed));
  auto ws = solver.MakeWorkspace();
  const Eigen::Isometry3d X_BT = ForwardKinematics(Iiwa(), Eigen::VectorXd::Zero(7));
  IkResult r;

  solver.Solve(X_BT, Eigen::VectorXd::Zero(6), Tolerances(), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_STREQ(r.reason, "initial joint vector has the wrong number of joints");

  Eigen::VectorXd nan = Eigen::VectorXd::Zero(7);
  nan[3] = std::numeric_limits<double>::quiet_NaN();
  solver.Solve(X_BT, nan, Tolerances(), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_STREQ(r.reason, "initial joint vector contains NaN or inf");

  Eigen::Isometry3d bad = X_BT;
  bad.translation().x() = std::numeric_limits<double>::infinity();
  solver.Solve(bad, Eigen::VectorXd::Zero(7), Tolerances(), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_STREQ(r.reason, "target pose contains NaN/inf or its rotation is not orthonormal");

  IkOptions no_time = Tolerances();
  no_time.timeout_s = 0.0;
  solver.Solve(X_BT, Eigen::VectorXd::Zero(7), no_time, *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_STREQ(r.reason, "IkOptions.timeout_s must be a positive number of seconds");

  const TracIkSolver other(Iiwa());
  auto other_ws = other.MakeWorkspace();
  solver.Solve(X_BT, Eigen::VectorXd::Zero(7), Tolerances(), *other_ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_STREQ(r.reason, "the workspace was made by another solver");
}

TEST(TracIkSolverTest, InvalidOptionsThrowNamingTheField) {
  auto expect_throw = [](TracIkOptions options, const std::string& message) {
    try {
      const TracIkSolver solver(Iiwa(), options);
      ADD_FAILURE() << "expected std::invalid_argument: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(e.what(), message);
    }
  };
  TracIkOptions o;
  o.timeout_s = -1.0;
  expect_throw(o, "TracIkOptions.timeout_s: expected a positive number of seconds, got -1");
  o = {};
  o.eps = 0.0;
  expect_throw(o, "TracIkOptions.eps: expected a positive number, got 0");
  o = {};
  o.bounds[4] = -0.1;
  expect_throw(o, "TracIkOptions.bounds[4]: expected a number >= 0, got -0.1");
  o = {};
  o.workers = 3;
  expect_throw(o, "TracIkOptions.workers: expected 1 or 2, got 3");
}

TEST(TracIkSolverTest, NamesFollowTheSolveType) {
  EXPECT_EQ(TracIkSolver(Iiwa(), WithType(TracIkSolveType::kSpeed)).name(), "tracik");
  EXPECT_EQ(TracIkSolver(Iiwa(), WithType(TracIkSolveType::kDistance)).name(), "tracik_distance");
  EXPECT_EQ(TracIkSolver(Iiwa(), WithType(TracIkSolveType::kManip1)).name(), "tracik_manip1");
  EXPECT_EQ(TracIkSolver(Iiwa(), WithType(TracIkSolveType::kManip2)).name(), "tracik_manip2");
}

}  // namespace
}  // namespace srsplan
