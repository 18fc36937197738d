// Arms that are SRS only within a tolerance: the test arm tests/data/iiwa14_offset.urdf (our iiwa with four
// joint origins moved 0.2-0.406 mm sideways, tools/make_offset_iiwa.py), loaded at a 0.5 mm tolerance.
// Oracles, all written here: the URDF's chain transcribed joint by joint (the true arm's FK), the iiwa's
// datasheet DH (the idealised arm), the closed-form offset geometry of the recipe, and the swivel angle's
// definition.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "ik/kdl_solver.h"
#include "ik/srs_solver.h"
#include "ik/trac_ik_solver.h"
#include "planner/cartesian_task.h"
#include "planner/path_runner.h"
#include "planner/reach_check.h"
#include "scene/robot_geometry.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using srsplan::testing::PoseGapOracle;
using srsplan::testing::Reproducer;

constexpr double kTolerance_m = 5e-4;  // the test arm is loaded with srs_tolerance_mm 0.5
constexpr double kMm = 1e-3;
// The recipe's offsets (tools/make_offset_iiwa.py).
constexpr double kShoulderDx = 0.200 * kMm;  // joint 2 +x, joint 3 -x
constexpr double kWristDx = 0.386 * kMm;     // joint 6 +x, joint 7 -x
constexpr double kWristDy = 0.406 * kMm;     // joint 7 +y

std::string OffsetUrdfPath() { return SRSPLAN_SOURCE_DIR "/tests/data/iiwa14_offset.urdf"; }

const RobotModel& OffsetIiwa() {
  static const RobotModel model = RobotModel::FromUrdfFile(OffsetUrdfPath());
  return model;
}

// The true arm: the offset URDF's chain written out (origins in the parent frame, no rpy, axes z, y, z,
// -y, z, y, z), independently of ik's URDF reader and FK.
Eigen::Isometry3d OffsetIiwaFk(const Eigen::VectorXd& q) {
  const Eigen::Vector3d origin[7] = {{0, 0, 0.1575},          {kShoulderDx, 0, 0.2025},   {-kShoulderDx, 0, 0.2045},
                                     {0, 0, 0.2155},          {0, 0, 0.1845},             {kWristDx, 0, 0.2155},
                                     {-kWristDx, kWristDy, 0.081}};
  const Eigen::Vector3d axis[7] = {Eigen::Vector3d::UnitZ(),  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                   -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ()};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) X = X * Eigen::Translation3d(origin[i]) * Eigen::AngleAxisd(q[i], axis[i]);
  return X * Eigen::Translation3d(0, 0, 0.045);
}

// The idealised arm: the iiwa's datasheet DH, with the flange where the true arm has it at q = 0 (beside
// axis 7 by the joint-7 offset).
Eigen::Isometry3d IdealFk(const Eigen::VectorXd& q) {
  return srsplan::testing::IiwaDhForwardKinematics(q) * Eigen::Translation3d(0, kWristDy, 0);
}

// The idealisation bound of the recipe in closed form: a joint turning by q about an axis delta off the
// idealised one moves points by 2 sin(q / 2) delta more; joints 2 and 6 turn up to 120 deg, joint 7 175 deg.
double HandBound() {
  return 2 * std::sin(0.5 * 120 * M_PI / 180) * (kShoulderDx + kWristDx) + 2 * std::sin(0.5 * 175 * M_PI / 180) * kWristDy;
}

// The swivel angle by its definition, on the idealised arm (datasheet DH): the elbow's angle about the
// shoulder-wrist axis from the plane of that axis and the base z axis.
double IdealSwivel(const Eigen::VectorXd& q, double* elbow_radius_m) {
  const double d[7] = {0.36, 0.0, 0.42, 0.0, 0.40, 0.0, 0.126};
  const double alpha[7] = {-M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, M_PI / 2, 0.0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  Eigen::Vector3d points[7];
  for (int i = 0; i < 7; ++i) {
    const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, 0, st, ct * ca, -ct * sa, 0, 0, sa, ca, d[i], 0, 0, 0, 1;
    T = T * A;
    points[i] = T.block<3, 1>(0, 3);
  }
  const Eigen::Vector3d S = points[0], E = points[2], W = points[4];  // after d1, d3, d5
  const Eigen::Vector3d u = (W - S).normalized();
  const Eigen::Vector3d ref = (Eigen::Vector3d::UnitZ() - u.z() * u).normalized();
  const Eigen::Vector3d e = (E - S) - (E - S).dot(u) * u;
  *elbow_radius_m = e.norm();
  return std::atan2(u.dot(ref.cross(e)), ref.dot(e));
}

IkOptions ApproxTolerance(double tol) {
  IkOptions o;
  o.position_tolerance_m = tol;
  o.rotation_tolerance_rad = tol;
  return o;
}

SrsSolverOptions ApproxOptions(bool exact, bool fallback, std::optional<bool> refine) {
  SrsSolverOptions o;
  o.structure_tolerance_m = kTolerance_m;
  o.exact_fixed_point = exact;
  if (fallback) o.fallback_q0 = SrsSolver::DefaultFallbackQ0(OffsetIiwa());
  o.refine_on_model = refine;
  return o;
}

// The wrist point's distance from the shoulder that the idealised arm reads off a pose (m).
double IdealWristDistance(const Eigen::Isometry3d& X_BT) {
  const Eigen::Isometry3d X_B7 = X_BT * Eigen::Translation3d(0, -kWristDy, 0);
  const Eigen::Vector3d wrist = X_B7.translation() - 0.126 * X_B7.linear().col(2);
  return (wrist - Eigen::Vector3d(0, 0, 0.36)).norm();
}

TEST(OffsetArm, TheTestArmIsOurIiwaWithTheRecipesOffsets) {
  for (const double q : {0.0, 0.7, -1.9}) {
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(7, q);
    EXPECT_LE(PoseGapOracle(ForwardKinematics(OffsetIiwa(), v), OffsetIiwaFk(v)).position_m, 1e-12) << q;
  }
  const SrsStructure srs = ExtractSrsStructure(OffsetIiwa(), kTolerance_m);
  // The axes miss their common points by what the recipe built in: axis 2 misses axes 1 and 3 (one line)
  // by 0.2 mm; of the wrist axes, 5 and 6 pass closest to their meeting point sqrt(0.386^2 + 0.203^2) mm
  // apart (the least-squares point lies a third of the way to axis 6 in x and half way to axis 7 in y).
  EXPECT_NEAR(srs.shoulder_offset_m, kShoulderDx, 1e-9);
  EXPECT_NEAR(srs.wrist_offset_m, std::hypot(kWristDx, 0.5 * kWristDy), 1e-9);
  EXPECT_NEAR(srs.wrist_offset_m, 0.436 * kMm, 0.001 * kMm);
  const double expected[7] = {0, kShoulderDx, 0, 0, 0, kWristDx, kWristDy};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(srs.axis_offset_m[static_cast<std::size_t>(i)], expected[i], 1e-8) << i;
  EXPECT_NEAR(srs.idealisation_position_bound_m, HandBound(), 1e-8);
  EXPECT_NEAR(srs.idealisation_position_bound_m, 1.826 * kMm, 0.001 * kMm);
  EXPECT_EQ(srs.idealisation_rotation_bound_rad, 0.0);  // the axes are only moved, not tilted
  EXPECT_TRUE(srs.approximate());
  // Rejected at the default 0.1 mm.
  EXPECT_THROW(ExtractSrsStructure(OffsetIiwa()), ModelError);
  // The exact iiwa is not approximate.
  EXPECT_FALSE(ExtractSrsStructure(srsplan::testing::Iiwa()).approximate());
  EXPECT_LE(ExtractSrsStructure(srsplan::testing::Iiwa()).idealisation_position_bound_m, 1e-12);
}

TEST(OffsetArm, TheUrdfAndTheIdealisedArmDifferByAtMostTheBound) {
  // Each joint alone: only its own term, 2 sin(q / 2) delta (the recipe moved joint 7's axis by 0.406 mm,
  // joint 6's by 0.386 mm); then random joints, all within the bound, which the samples approach.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[6] = 3.0;
  EXPECT_NEAR((OffsetIiwaFk(q).translation() - IdealFk(q).translation()).norm(), 2 * std::sin(1.5) * kWristDy, 2e-7);
  q.setZero();
  q[5] = 2.0;
  EXPECT_NEAR((OffsetIiwaFk(q).translation() - IdealFk(q).translation()).norm(), 2 * std::sin(1.0) * kWristDx, 2e-7);
  std::mt19937_64 rng(17);
  double largest = 0;
  for (int s = 0; s < 20000; ++s) {
    q = srsplan::testing::RandomJoints(OffsetIiwa(), rng);
    const srsplan::testing::PoseGap gap = PoseGapOracle(OffsetIiwaFk(q), IdealFk(q));
    ASSERT_LE(gap.position_m, HandBound() + 2e-7) << Reproducer("q", 17, s, q);
    EXPECT_LE(gap.rotation_rad, 1e-12);
    largest = std::max(largest, gap.position_m);
  }
  EXPECT_GE(largest, 0.7 * HandBound());
}

TEST(OffsetArm, ReachableTargetsAreSolvedNotOutOfReachAndMissByAtMostTheBound) {
  // Unrefined, the answers are the idealised arm's: within its reach they miss the true arm's FK by at
  // most the bound; a target only the true arm reaches is moved into the idealised arm's reach by at most
  // 1.05 times the bound, and misses by at most the sum.
  const SrsSolver solver(OffsetIiwa(), ApproxOptions(true, true, false));
  EXPECT_FALSE(solver.refines_on_model());
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(42);
  int beyond = 0;
  for (int s = 0; s < 2000; ++s) {
    const Eigen::VectorXd q_true = srsplan::testing::RandomJoints(OffsetIiwa(), rng);
    const Eigen::Isometry3d X = OffsetIiwaFk(q_true);
    IkResult r;
    solver.Solve(X, Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws, &r);
    ASSERT_TRUE(r.solved()) << to_string(r.status) << " " << Reproducer("q_true", 42, s, q_true);
    const bool outside = IdealWristDistance(X) > 0.82;
    beyond += outside;
    const double bound = outside ? 2.05 * HandBound() + 2e-6 : HandBound() + 2e-6;
    EXPECT_LE(PoseGapOracle(OffsetIiwaFk(r.q), X).position_m, bound) << Reproducer("q_true", 42, s, q_true);
    EXPECT_LE(PoseGapOracle(OffsetIiwaFk(r.q), X).rotation_rad, 1e-6);
  }
  EXPECT_GE(beyond, 10);  // the set holds targets beyond the idealised arm's reach (1.3% of uniform samples)
}

class Refinement : public ::testing::TestWithParam<bool> {};  // param: exact fixed point

TEST_P(Refinement, ReachesTheStrictToleranceOnTheUrdfAndKeepsTheSwivel) {
  const SrsSolver refined(OffsetIiwa(), ApproxOptions(GetParam(), true, std::nullopt));  // on by default here
  const SrsSolver plain(OffsetIiwa(), ApproxOptions(GetParam(), true, false));
  ASSERT_TRUE(refined.refines_on_model());
  auto ws_r = refined.MakeWorkspace();
  auto ws_p = plain.MakeWorkspace();
  std::mt19937_64 rng(7);
  const int kSamples = 1000;
  int solved = 0, held = 0;
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::VectorXd q_true = srsplan::testing::RandomJoints(OffsetIiwa(), rng);
    SCOPED_TRACE(Reproducer("q_true", 7, s, q_true));
    const Eigen::Isometry3d X = OffsetIiwaFk(q_true);
    IkResult r, p;
    refined.Solve(X, Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws_r, &r);
    plain.Solve(X, Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws_p, &p);
    ASSERT_TRUE(p.solved());
    ASSERT_TRUE(OffsetIiwa().WithinLimits(r.q));
    EXPECT_TRUE(SrsSolver::Stats(*ws_r).refined);
    if (!r.solved()) continue;
    ++solved;
    const srsplan::testing::PoseGap gap = PoseGapOracle(OffsetIiwaFk(r.q), X);
    EXPECT_LE(gap.position_m, 1e-6);
    EXPECT_LE(gap.rotation_rad, 1e-6);
    // The elbow stays where the SRS answer put it: the same swivel on the idealised arm, wherever the
    // answer's elbow is well off the shoulder-wrist line, the target inside the idealised reach and no
    // joint of the refined answer on a limit (a joint held there takes the freedom the swivel had).
    double radius_p = 0, radius_r = 0;
    const double swivel_p = IdealSwivel(p.q, &radius_p), swivel_r = IdealSwivel(r.q, &radius_r);
    bool on_limit = false;
    for (int i = 0; i < 7; ++i) {
      on_limit = on_limit || r.q[i] == OffsetIiwa().lower_limits()[i] || r.q[i] == OffsetIiwa().upper_limits()[i];
    }
    if (radius_p > 0.01 && IdealWristDistance(X) < 0.82 && !on_limit) {
      ++held;
      EXPECT_NEAR(std::remainder(swivel_r - swivel_p, 2 * M_PI), 0.0, 1e-6 / radius_p);
    }
    // Same target, same bits.
    IkResult again;
    refined.Solve(X, Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws_r, &again);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(again.q[i], r.q[i]);
  }
  EXPECT_GE(solved, kSamples - 3);  // bench ik: 99.93% of 10,000 (docs/solvers.md)
  EXPECT_GE(held, kSamples * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(PaperAndExactFixedPoint, Refinement, ::testing::Bool());

TEST(Refinement, IsOffOnAnExactArmAndOnByDefaultOnlyOnAnApproximateOne) {
  const SrsSolver exact(srsplan::testing::Iiwa());
  EXPECT_FALSE(exact.refines_on_model());
  auto ws = exact.MakeWorkspace();
  Eigen::VectorXd q(7);
  q << 0.5, 0.8, 0.3, -1.0, 0.2, 0.7, 0.1;
  IkResult r;
  exact.Solve(ForwardKinematics(srsplan::testing::Iiwa(), q), Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws, &r);
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(SrsSolver::Stats(*ws).refined);
  EXPECT_TRUE(SrsSolver(OffsetIiwa(), ApproxOptions(false, false, std::nullopt)).refines_on_model());
  EXPECT_FALSE(SrsSolver(OffsetIiwa(), ApproxOptions(false, false, false)).refines_on_model());
  SrsSolverOptions forced;
  forced.refine_on_model = true;
  EXPECT_TRUE(SrsSolver(srsplan::testing::Iiwa(), forced).refines_on_model());
}

TEST(Refinement, ClosedPathsDoNotDrift) {
  // The refined answer depends on the target alone: after every cycle of a closed circle the joints are
  // those of the first point (the paper's joint drift, Table III), to 1e-9 rad.
  const SrsSolver solver(OffsetIiwa(), ApproxOptions(true, false, std::nullopt));
  Eigen::VectorXd q_init(7);
  q_init << 0.526, -0.609, 0, 1.431, 0, -1.102, 0.526;
  planner::CircleTask circle;
  circle.radius_m = 0.14;
  circle.points_per_cycle = 50;
  circle.cycles = 3;
  const planner::CartesianPath path = planner::GeneratePath(OffsetIiwa(), circle, q_init);
  planner::PathRunOptions options;
  options.ik = ApproxTolerance(1e-6);
  const planner::PathSolution solution = planner::SolvePath(solver, path, q_init, options);
  for (const auto& p : solution.points) ASSERT_TRUE(p.solved()) << p.reason;
  for (std::size_t i = 0; i < path.X_BT.size(); ++i) {
    EXPECT_LE(PoseGapOracle(OffsetIiwaFk(solution.points[i].q), path.X_BT[i]).position_m, 1e-6) << i;
  }
  const Eigen::VectorXd& q0 = solution.points.front().q;
  for (int k = 1; k <= path.cycles; ++k) {
    EXPECT_LE((solution.points[static_cast<std::size_t>(path.CycleStart(k))].q - q0).norm(), 1e-9) << "cycle " << k;
  }
}

// A target of the offset arm on which h creeps along a joint limit from q0 and from the exact start
// (joint 2 at -119.86 deg): found among 100,000 uniform samples (seed 7, sample 11802).
Eigen::VectorXd CapRunner() {
  Eigen::VectorXd q(7);
  q << -2.9331783257596244, -2.0919137985110918, 0.53483501781424669, 0.082087993069631437, -2.5166549007796775,
      1.789149516826027, -2.379587303630097;
  return q;
}

// The derived cap of h per initial state, from the paper frame's lengths (srs_map_h_internal.h's formula).
int HandCapPerStart(const SrsStructure& srs, double eps_tol) {
  return static_cast<int>(std::ceil(4.0 * srs.l2 * srs.l3 / (2.0 * (srs.l2 + srs.l3) * eps_tol) + 2.0e6));
}

TEST(WorkBound, AFallbackSolverStopsAfterTwoCapsOfHInAll) {
  // srs_exact_fallback has nine initial states; on this target h runs to its cap from every one. The
  // solve stops after twice the cap per initial state, 2 x 2,409,757 iterations.
  const SrsSolver solver(OffsetIiwa(), ApproxOptions(true, true, std::nullopt));
  auto ws = solver.MakeWorkspace();
  IkResult r;
  solver.Solve(ForwardKinematics(OffsetIiwa(), CapRunner()), Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws, &r);
  const int cap = HandCapPerStart(solver.structure(), 1e-6);
  EXPECT_EQ(cap, 2409757);
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 2 * cap);
  EXPECT_LT(SrsSolver::Stats(*ws).q0_attempts, 9);  // the last initial states are never tried
  EXPECT_TRUE(r.q.allFinite());
}

TEST(WorkBound, AnExplicitTotalCapIsSpentExactly) {
  SrsSolverOptions options = ApproxOptions(true, true, std::nullopt);
  options.max_total_iterations = 5000;
  const SrsSolver solver(OffsetIiwa(), options);
  auto ws = solver.MakeWorkspace();
  IkResult r;
  solver.Solve(ForwardKinematics(OffsetIiwa(), CapRunner()), Eigen::VectorXd::Zero(7), ApproxTolerance(1e-6), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 5000);
  EXPECT_EQ(SrsSolver::Stats(*ws).q0_attempts, 1);
  // A cap per initial state of 1,000 shares it out: five initial states, the fifth cut at 1,000.
  IkOptions per_start = ApproxTolerance(1e-6);
  per_start.max_iterations = 1000;
  solver.Solve(ForwardKinematics(OffsetIiwa(), CapRunner()), Eigen::VectorXd::Zero(7), per_start, *ws, &r);
  EXPECT_EQ(r.iterations, 5000);
  EXPECT_EQ(SrsSolver::Stats(*ws).q0_attempts, 5);
}

TEST(WorkBound, KdlStopsAfterItsHundredIterations) {
  const KdlSolver solver(OffsetIiwa());
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0.0, 0.5;  // beyond the 1.306 m reach: KDL never meets eps
  const IkResult r = solver.Solve(far, Eigen::VectorXd::Zero(7));
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 100);
}

TEST(WorkBound, TracIkStopsAfterItsDefaultWorkCap) {
  // One worker, a budget far longer than the work takes: the default cap of 50,000 FK evaluations ends
  // the solve, not the clock.
  TracIkOptions options;
  options.workers = 1;
  options.timeout_s = 60.0;
  const TracIkSolver solver(OffsetIiwa(), options);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0.0, 0.5;
  const IkResult r = solver.Solve(far, Eigen::VectorXd::Zero(7));
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 50000);
}

TEST(OffsetArm, TheReachCheckPassesWhatTheUrdfsArmReachesAndStopsBeyondTheBound) {
  const SrsStructure srs = ExtractSrsStructure(OffsetIiwa(), kTolerance_m);
  // The arm stretched along x with joint 7 turned: its wrist reads beyond l2 + l3 on the idealised arm.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << 0.0, M_PI / 2, 0.0, 0.0, 0.0, 0.0, 3.0;
  planner::CartesianPath path;
  path.X_BT = {OffsetIiwaFk(q)};
  ASSERT_GT(IdealWristDistance(path.X_BT[0]), 0.82 + 1e-5);
  EXPECT_FALSE(planner::FindPointOutOfReach(OffsetIiwa(), srs, path).has_value());
  // 2 mm further out (past l2 + l3 + the bound) is out of reach of the true arm too.
  path.X_BT[0].translation() += 2e-3 * Eigen::Vector3d::UnitX();
  ASSERT_GT(IdealWristDistance(path.X_BT[0]), 0.82 + HandBound());
  const auto v = planner::FindPointOutOfReach(OffsetIiwa(), srs, path);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(v->max_m, 0.82 + HandBound(), 1e-6);
}

TEST(OffsetArm, ElbowLinksAreFoundAtTheRunsTolerance) {
  RobotGeometryOptions options;
  options.srs_tolerance_m = kTolerance_m;
  const RobotGeometry geometry = RobotGeometry::FromModel(OffsetIiwa(), options);
  ASSERT_TRUE(geometry.elbow_bodies().has_value());
  // Joint 4 (the elbow) joins the bodies of joints 3 and 4: iiwa_link_3 and iiwa_link_4.
  ASSERT_EQ(geometry.elbow_links().size(), 2u);
  EXPECT_EQ(geometry.link(geometry.elbow_links()[0]).name, "iiwa_link_3");
  EXPECT_EQ(geometry.link(geometry.elbow_links()[1]).name, "iiwa_link_4");
  // At the default 0.1 mm the arm is not SRS and has no elbow.
  EXPECT_FALSE(RobotGeometry::FromModel(OffsetIiwa()).elbow_bodies().has_value());
}

}  // namespace
}  // namespace srsplan
