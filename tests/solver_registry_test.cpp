// Unit tests of ik/solver_registry: the one table of solver names. Every name makes a solver whose name()
// is that name and which solves a reachable target (checked by the tests' independent DH model); the
// names of option combinations come back from the table; unknown names list the table.
#include "ik/solver_registry.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using srsplan::testing::Iiwa;

TEST(SolverRegistry, EveryRegisteredNameMakesThatSolver) {
  Eigen::VectorXd q(7);
  q << 0.4, 0.7, -0.2, -1.1, 0.3, 0.8, -0.5;
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  std::set<std::string> names;
  for (const SolverSpec& spec : RegisteredSolvers()) {
    SCOPED_TRACE(spec.name);
    EXPECT_TRUE(names.insert(spec.name).second) << "duplicate name";
    SolverConfig config;
    config.name = spec.name;
    config.tracik.workers = 1;  // deterministic; the work cap below ends the solve, not the clock
    const auto solver = MakeSolver(config, Iiwa());
    EXPECT_EQ(solver->name(), spec.name);
    EXPECT_EQ(FindSolver(spec.name), &spec);
    IkOptions options;
    options.position_tolerance_m = options.rotation_tolerance_rad = 1e-5;
    options.timeout_s = 30.0;
    if (spec.family == SolverFamily::kTracIk) options.max_iterations = 3000;
    const IkResult r = solver->Solve(X, q + Eigen::VectorXd::Constant(7, 0.05), options);
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_LE(srsplan::testing::IiwaPoseGap(r.q, X).position_m, 2e-5);
  }
  EXPECT_EQ(SolverNames().size(), RegisteredSolvers().size());
}

// A NaN, zero or negative tolerance is no tolerance: every solver refuses it instead of calling an answer
// "solved" (found by the IK fuzz target: SRS called a reachable target solved under a NaN rotation
// tolerance, an answer no FK check can confirm).
TEST(SolverRegistry, EverySolverRefusesTolerancesThatAreNotPositive) {
  Eigen::VectorXd q(7);
  q << 0.4, 0.7, -0.2, -1.1, 0.3, 0.8, -0.5;
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  for (const SolverSpec& spec : RegisteredSolvers()) {
    SolverConfig config;
    config.name = spec.name;
    config.tracik.workers = 1;
    const auto solver = MakeSolver(config, Iiwa());
    for (const double bad : {std::nan(""), 0.0, -1e-6}) {
      for (int which = 0; which < 2; ++which) {
        SCOPED_TRACE(std::string(spec.name) + (which ? ": rotation " : ": position ") + std::to_string(bad));
        IkOptions options;
        (which ? options.rotation_tolerance_rad : options.position_tolerance_m) = bad;
        const IkResult r = solver->Solve(X, q, options);
        EXPECT_EQ(r.status, IkStatus::kInvalidInput);
        EXPECT_STREQ(r.reason, "IkOptions tolerances must be positive");
      }
    }
  }
}

TEST(SolverRegistry, OptionCombinationsHaveTheirRegisteredNames) {
  EXPECT_EQ(KdlSolverName(), "kdl");
  EXPECT_EQ(SrsSolverName(false, false), "srs");
  EXPECT_EQ(SrsSolverName(true, false), "srs_exact");
  EXPECT_EQ(SrsSolverName(false, true), "srs_fallback");
  EXPECT_EQ(SrsSolverName(true, true), "srs_exact_fallback");
  EXPECT_EQ(TracIkSolverName(TracIkSolveType::kSpeed), "tracik");
  EXPECT_EQ(TracIkSolverName(TracIkSolveType::kDistance), "tracik_distance");
  EXPECT_EQ(TracIkSolverName(TracIkSolveType::kManip1), "tracik_manip1");
  EXPECT_EQ(TracIkSolverName(TracIkSolveType::kManip2), "tracik_manip2");
  // A solver made from options reports the name of what it is: "srs" with the exact fixed point on is
  // srs_exact, whatever it was called.
  SolverConfig config;
  config.name = "srs";
  config.srs.exact_fixed_point = true;
  EXPECT_EQ(MakeSolver(config, Iiwa())->name(), "srs_exact");
  config.srs.fallback_q0 = SrsSolver::DefaultFallbackQ0(Iiwa());
  EXPECT_EQ(MakeSolver(config, Iiwa())->name(), "srs_exact_fallback");
}

TEST(SolverRegistry, TheDefaultBenchmarkLeavesOutTheWholeBudgetTypes) {
  EXPECT_THAT(DefaultBenchmarkSolvers(),
              ::testing::ElementsAre("kdl", "srs", "srs_exact", "srs_fallback", "srs_exact_fallback", "tracik"));
}

TEST(SolverRegistry, UnknownNamesListTheTable) {
  try {
    MakeSolver("ikfast", Iiwa());
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown solver 'ikfast'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr(SolverNameList()));
  }
  EXPECT_THROW(ParseSolverList("kdl,,srs"), std::invalid_argument);
  EXPECT_THROW(ParseSolverList("kdl,nope"), std::invalid_argument);
  EXPECT_THAT(ParseSolverList("srs,kdl,srs"), ::testing::ElementsAre("srs", "kdl"));
}

}  // namespace
}  // namespace srsplan
