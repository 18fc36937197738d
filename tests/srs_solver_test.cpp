// Properties of the paper's SRS IK (issue 3, section 4), each a test, on the bundled LBR iiwa 14.
#include "ik/srs_solver.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/test_support.h"

#include "ik/kinematics.h"
#include "ik/srs_map_g_internal.h"
#include "ik/srs_map_h_internal.h"

namespace srsplan {
namespace {

using Vec7 = Eigen::Matrix<double, 7, 1>;

using srsplan::testing::Iiwa;

Eigen::VectorXd RandomInLimits(std::mt19937_64& rng) {
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) {
    std::uniform_real_distribution<double> d(Iiwa().lower_limits()[i], Iiwa().upper_limits()[i]);
    q[i] = d(rng);
  }
  return q;
}

std::string Reproducer(const Eigen::VectorXd& q) {
  std::ostringstream os;
  os.precision(17);
  os << "q_true = [" << q.transpose() << "]";
  return os.str();
}

IkOptions Tolerance(double tol) {
  IkOptions o;
  o.position_tolerance_m = tol;
  o.rotation_tolerance_rad = tol;
  return o;
}

class SrsSolverTest : public ::testing::TestWithParam<bool> {};  // param: exact fixed point

TEST_P(SrsSolverTest, RandomReachableTargetsMeetEq40AndLimits) {
  SrsSolverOptions options;
  options.exact_fixed_point = GetParam();
  const SrsSolver solver(Iiwa(), options);
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(2024);
  int solved = 0;
  const int kSamples = 1000;
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::VectorXd q_true = RandomInLimits(rng);
    SCOPED_TRACE(Reproducer(q_true));
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q_true);
    IkResult r;
    solver.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws, &r);
    ASSERT_TRUE(r.q.allFinite());
    ASSERT_TRUE(Iiwa().WithinLimits(r.q)) << r.q.transpose();
    if (!r.solved()) continue;
    ++solved;
    const PoseError e = ComputePoseError(ForwardKinematics(Iiwa(), r.q), X);
    EXPECT_LE(e.rotation_rad, 1e-9);
    EXPECT_LE(e.position_m, 1e-6);
    EXPECT_DOUBLE_EQ(e.position_m, r.position_error_m);
  }
  // The paper loses 0.07% (Section 3); 1000 samples may lose one or two.
  EXPECT_GE(solved, kSamples - 2);
}

TEST_P(SrsSolverTest, JointPositionsDependOnTargetAndQ0Only) {
  SrsSolverOptions options;
  options.exact_fixed_point = GetParam();
  const SrsSolver solver(Iiwa(), options);
  auto ws_a = solver.MakeWorkspace();
  auto ws_b = solver.MakeWorkspace();
  std::mt19937_64 rng(7);
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), RandomInLimits(rng));
  IkResult first;
  solver.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws_a, &first);
  ASSERT_TRUE(first.solved());
  const auto P_first = SrsSolver::JointPositions(*ws_a);
  const Eigen::VectorXd q_first = first.q;
  for (int k = 0; k < 20; ++k) {
    // Other targets in between (call history) and other initial joints.
    IkResult other;
    solver.Solve(ForwardKinematics(Iiwa(), RandomInLimits(rng)), RandomInLimits(rng), Tolerance(1e-6), *ws_a,
                 &other);
    const Eigen::VectorXd theta_init = RandomInLimits(rng);
    IkResult again;
    solver.Solve(X, theta_init, Tolerance(1e-6), *ws_a, &again);
    const auto P = SrsSolver::JointPositions(*ws_a);
    for (int j = 0; j < 5; ++j) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(P[j][c], P_first[j][c]) << "joint position " << j;
    }
  }
  // Same (target, q0, theta_init): the same bits, in another workspace too.
  IkResult fresh;
  solver.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws_b, &fresh);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(fresh.q[i], q_first[i]);
}

TEST_P(SrsSolverTest, ToolRollLeavesShoulderElbowWristStill) {
  SrsSolverOptions options;
  options.exact_fixed_point = GetParam();
  const SrsSolver solver(Iiwa(), options);
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(11);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q_true = RandomInLimits(rng);
    SCOPED_TRACE(Reproducer(q_true));
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q_true);
    IkResult r;
    solver.Solve(X, q_true, Tolerance(1e-6), *ws, &r);
    if (!r.solved()) continue;
    const auto P0 = SrsSolver::JointPositions(*ws);
    Eigen::VectorXd previous = r.q;
    for (int k = 1; k <= 12; ++k) {
      Eigen::Isometry3d X_roll = X;
      X_roll.linear() = X.linear() * Eigen::AngleAxisd(0.25 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      IkResult rr;
      solver.Solve(X_roll, previous, Tolerance(1e-6), *ws, &rr);
      const auto P = SrsSolver::JointPositions(*ws);
      for (int j = 1; j <= 3; ++j) EXPECT_LE((P[j] - P0[j]).norm(), 1e-12) << "P" << j + 1 << " roll " << k;
      if (rr.solved()) previous = rr.q;
    }
  }
}

TEST_P(SrsSolverTest, ContinuousAlongAStraightLineSampledEveryMillimetre) {
  SrsSolverOptions options;
  options.exact_fixed_point = GetParam();
  const SrsSolver solver(Iiwa(), options);
  auto ws = solver.MakeWorkspace();
  // A 0.3 m line in front of the arm with the flange pointing down, solved point after point with the
  // previous answer as theta_init (the paper's set-up).
  Eigen::VectorXd q_start(7);
  q_start << 0.3, 0.6, 0.0, -1.2, 0.0, 1.0, 0.0;
  const Eigen::Isometry3d X0 = ForwardKinematics(Iiwa(), q_start);
  Eigen::VectorXd previous = q_start;
  Eigen::Vector3d elbow_previous = Eigen::Vector3d::Zero();
  double largest_step = 0, largest_elbow_step = 0;
  for (int k = 0; k <= 300; ++k) {
    Eigen::Isometry3d X = X0;
    X.translation() += Eigen::Vector3d(0.0, 1e-3 * k, 0.0);
    IkResult r;
    solver.Solve(X, previous, Tolerance(1e-6), *ws, &r);
    ASSERT_TRUE(r.solved()) << "point " << k;
    const Eigen::Vector3d elbow = SrsSolver::JointPositions(*ws)[2];
    if (k > 0) {
      largest_step = std::max(largest_step, (r.q - previous).cwiseAbs().maxCoeff());
      largest_elbow_step = std::max(largest_elbow_step, (elbow - elbow_previous).norm());
    }
    previous = r.q;
    elbow_previous = elbow;
  }
  // Bound stated by this test: 1 mm of tool motion moves no joint more than 0.02 rad and the elbow no
  // more than 3 mm (Eq. 10: small moves of P4 give small moves of P3; measured 2.2 mm here).
  EXPECT_LE(largest_step, 0.02);
  EXPECT_LE(largest_elbow_step, 3e-3);
}

INSTANTIATE_TEST_SUITE_P(StopRules, SrsSolverTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "ExactFixedPoint" : "PaperRule"; });

// Each of the eight cases of Section 2.2, reached with constructed targets: a configuration with the
// chosen bends exactly zero (straight shoulder, elbow and/or wrist), its FK as the target and the same
// configuration as q0, so h starts at (and stays on) the straight links. Checked by FK.
TEST(SrsSolverCases, EachOfTheEightCasesIsReachedAndCheckedByFk) {
  struct CaseSpec {
    int expected_case;
    bool bend2, bend4, bend6;
  };
  const CaseSpec cases[] = {{1, true, true, true},   {2, true, false, false}, {3, false, true, false},
                            {4, false, false, true}, {5, true, true, false},  {6, false, true, true},
                            {7, true, false, true},  {8, false, false, false}};
  for (bool slsqp : {true, false}) {
    for (const auto& c : cases) {
      SCOPED_TRACE("case " + std::to_string(c.expected_case) + (slsqp ? " SLSQP" : " closed form"));
      Vec7 theta;  // paper convention
      theta << 0.4, c.bend2 ? 0.7 : 0.0, -0.3, c.bend4 ? -1.1 : 0.0, 0.5, c.bend6 ? 0.9 : 0.0, -0.6;
      SrsSolverOptions options;
      options.closed_form_degenerate = !slsqp;
      const SrsSolver probe(Iiwa(), options);
      const Eigen::VectorXd q_true = probe.structure().FromPaper(theta);
      options.q0 = q_true;
      const SrsSolver solver(Iiwa(), options);
      auto ws = solver.MakeWorkspace();
      const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q_true);
      Eigen::VectorXd theta_init = q_true;
      theta_init.array() += 0.05;  // not the answer itself
      IkResult r;
      solver.Solve(X, theta_init, Tolerance(1e-6), *ws, &r);
      ASSERT_TRUE(r.solved()) << r.reason;
      EXPECT_EQ(SrsSolver::Stats(*ws).g_case, c.expected_case);
      const PoseError e = ComputePoseError(ForwardKinematics(Iiwa(), r.q), X);
      EXPECT_LE(e.position_m, 1e-6);
      EXPECT_LE(e.rotation_rad, 1e-9);
      EXPECT_TRUE(Iiwa().WithinLimits(r.q));
      const bool coupled = c.expected_case != 1;
      if (slsqp && coupled) {
        EXPECT_GT(SrsSolver::Stats(*ws).slsqp_calls, 0);
      }
    }
  }
}

// Where a coupled case (Eqs. 22-37) has a closed form, it gives the same minimiser as SLSQP.
TEST(SrsSolverCases, ClosedFormOfTheCoupledProblemsAgreesWithSlsqp) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double lo[4] = {-2.967, -2.967, -2.967, -3.054};
  const double hi[4] = {2.967, 2.967, 2.967, 3.054};
  internal::CoupledSumSlsqp slsqp;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 3;
    double t[4], x_cf[4], x_sq[4];
    double range_lo = 0, range_hi = 0;
    for (int j = 0; j < n; ++j) {
      t[j] = 3.0 * u(rng);
      range_lo += lo[j];
      range_hi += hi[j];
    }
    const double sum = 0.5 * (range_lo + range_hi) + 0.95 * 0.5 * (range_hi - range_lo) * u(rng);
    const double r_cf = internal::SolveSumQpClosedForm(n, t, lo, hi, sum, x_cf);
    const double r_sq = slsqp.Solve(n, t, lo, hi, sum, x_sq);
    ASSERT_LE(r_cf, 1e-12);
    ASSERT_LE(r_sq, 1e-9);
    for (int j = 0; j < n; ++j) EXPECT_NEAR(x_cf[j], x_sq[j], 1e-6) << "trial " << trial << " joint " << j;
  }
}

TEST(SrsSolverCases, CaseEightMatchesThePaperProblemAtTheZeroConfiguration) {
  // q = 0: all bends zero, theta_1 + theta_3 + theta_5 + theta_7 = 0 (Eq. 37); from theta_init the
  // minimiser shifts every roll joint by the same amount.
  const SrsSolver solver(Iiwa());
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), Eigen::VectorXd::Zero(7));
  Eigen::VectorXd theta_init = Eigen::VectorXd::Zero(7);
  theta_init << 0.4, 0.0, 0.2, 0.0, 0.0, 0.0, -0.2;
  auto ws = solver.MakeWorkspace();
  IkResult r;
  solver.Solve(X, theta_init, Tolerance(1e-6), *ws, &r);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(SrsSolver::Stats(*ws).g_case, 8);
  const double shift = -(0.4 + 0.2 - 0.2) / 4;
  EXPECT_NEAR(r.q[0], 0.4 + shift, 1e-6);
  EXPECT_NEAR(r.q[2], 0.2 + shift, 1e-6);
  EXPECT_NEAR(r.q[4], 0.0 + shift, 1e-6);
  EXPECT_NEAR(r.q[6], -0.2 + shift, 1e-6);
}

TEST(SrsSolverCases, CoupledSumConsidersEveryTwoPiShift) {
  // Case 8 with Theta_init far from zero: theta_1 + theta_3 + theta_5 + theta_7 = 1 + 2 pi k; the
  // nearest solution uses k = 1 (each roll joint near 1.82), not k = 0 (each at 0.25).
  const SrsSolver solver(Iiwa());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[0] = 1.0;
  Eigen::VectorXd theta_init(7);
  theta_init << 2.5, 0, 2.5, 0, 2.5, 0, 2.5;
  auto ws = solver.MakeWorkspace();
  IkResult r;
  solver.Solve(ForwardKinematics(Iiwa(), q), theta_init, Tolerance(1e-6), *ws, &r);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(SrsSolver::Stats(*ws).g_case, 8);
  const double expected = (1.0 + 2 * M_PI) / 4;
  for (int i : {0, 2, 4, 6}) EXPECT_NEAR(r.q[i], expected, 1e-6) << "joint " << i + 1;
}

TEST(SrsSolverCases, CasesWithAStraightShoulderFromTheDefaultQ0) {
  // theta_2 = 0 puts the elbow where FK(q0 = 0) has it, so h runs from the paper's q0 and ends on the
  // straight shoulder by itself (cases 3, 6 and 8), checked by FK.
  const SrsSolver solver(Iiwa());
  struct Spec {
    int expected_case;
    double t4, t6;
  };
  for (const Spec& c : {Spec{3, -1.1, 0.0}, Spec{6, -1.1, 0.9}, Spec{8, 0.0, 0.0}}) {
    SCOPED_TRACE("case " + std::to_string(c.expected_case));
    Vec7 theta;
    theta << 0.0, 0.0, 0.4, c.t4, -0.3, c.t6, 0.2;
    const Eigen::VectorXd q_true = solver.structure().FromPaper(theta);
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q_true);
    auto ws = solver.MakeWorkspace();
    IkResult r;
    solver.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws, &r);
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(SrsSolver::Stats(*ws).g_case, c.expected_case);
    const PoseError e = ComputePoseError(ForwardKinematics(Iiwa(), r.q), X);
    EXPECT_LE(e.position_m, 1e-6);
    EXPECT_LE(e.rotation_rad, 1e-9);
  }
}

TEST(SrsSolverStatus, ElbowOnTheShoulderWristLineStallsQuicklyAndTheFallbackSolvesIt) {
  // A wrist target straight above the shoulder: from q0 = 0 every iterate stays on the z axis, where
  // h cannot reach a target closer than l2 + l3. It must stop early, not spin to the cap.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.0, 0.0, 1.1;
  const SrsSolver paper(Iiwa());
  auto ws = paper.MakeWorkspace();
  IkResult r;
  paper.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_NE(std::string(r.reason).find("stalled"), std::string::npos) << r.reason;
  EXPECT_LT(r.iterations, 100);
  SrsSolverOptions fallback;
  fallback.fallback_q0 = SrsSolver::DefaultFallbackQ0(Iiwa());
  const SrsSolver with_fallback(Iiwa(), fallback);
  auto ws_f = with_fallback.MakeWorkspace();
  with_fallback.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws_f, &r);
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_LE(ComputePoseError(ForwardKinematics(Iiwa(), r.q), X).position_m, 1e-6);
}

TEST(SrsSolverStatus, OutOfReachNanAndIterationCap) {
  const SrsSolver solver(Iiwa());
  auto ws = solver.MakeWorkspace();
  IkResult r;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0.0, 0.5;
  solver.Solve(far, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_GT(std::string(r.reason).size(), 10u);
  EXPECT_EQ(SrsSolver::Stats(*ws).h_iterations, 0);  // reported before iterating
  EXPECT_TRUE(r.q.allFinite());

  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = std::nan("");
  solver.Solve(nan_pose, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);

  Eigen::VectorXd q(7);
  q << 0.5, 0.8, 0.3, -1.0, 0.2, 0.7, 0.1;
  IkOptions capped = Tolerance(1e-6);
  capped.max_iterations = 1;
  solver.Solve(ForwardKinematics(Iiwa(), q), Eigen::VectorXd::Zero(7), capped, *ws, &r);
  EXPECT_EQ(r.status, IkStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_TRUE(r.q.allFinite());
}

TEST(SrsSolverStatus, NoCandidateInsideTheLimits) {
  // Joint 1 limited to a sliver around 0: a target straight to the side of the arm needs theta_1 near
  // +-90 deg on every branch, so g finds candidates but none inside the limits.
  std::string xml = Iiwa().urdf_xml();
  const std::string from = "<limit lower=\"-2.967060\" upper=\"2.967060\"";
  const auto at = xml.find(from);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, from.size(), "<limit lower=\"-0.1\" upper=\"0.1\"");
  const RobotModel narrow = RobotModel::FromUrdfString(xml, "narrow.urdf", SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf");
  const SrsSolver solver(narrow);
  Eigen::VectorXd q(7);
  q << 1.57, 0.8, 0.0, -1.0, 0.0, 0.7, 0.0;
  IkResult r = solver.Solve(ForwardKinematics(Iiwa(), q), Eigen::VectorXd::Zero(7), Tolerance(1e-6));
  EXPECT_EQ(r.status, IkStatus::kNoCandidateInLimits) << r.reason;
  EXPECT_TRUE(narrow.WithinLimits(r.q));
}

TEST(SrsSolverOptions, OmittedJointsLeaveTheDistanceOfEq41) {
  // g's chosen Theta_des is the argmin of the L1 distance over E, with omitted joints left out: check it
  // against every accepted candidate of the internal mapping.
  const SrsSolver solver(Iiwa());
  const SrsStructure& srs = solver.structure();
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q_true = RandomInLimits(rng);
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q_true);
    auto ws = solver.MakeWorkspace();
    IkResult r;
    solver.Solve(X, Eigen::VectorXd::Zero(7), Tolerance(1e-6), *ws, &r);
    if (!r.solved()) continue;
    const auto& P = SrsSolver::JointPositions(*ws);
    const Eigen::Isometry3d X_C7 = srs.X_BC.inverse() * X * srs.X_7T.inverse();
    internal::GParams gp;
    for (int i = 0; i < 7; ++i) {
      const double a = srs.sign[i] * Iiwa().lower_limits()[i], b = srs.sign[i] * Iiwa().upper_limits()[i];
      gp.lo[i] = std::min(a, b);
      gp.hi[i] = std::max(a, b);
    }
    gp.omit[6] = true;  // leave theta_7 out
    const Vec7 theta_init = srs.ToPaper(RandomInLimits(rng));
    Vec7 candidates[64];
    const Eigen::Vector3d P3 = srs.X_BC.inverse() * P[2], P4 = srs.X_BC.inverse() * P[3];
    const internal::GResult g =
        internal::MapG(srs, gp, P3, P4, X_C7.linear(), X_C7.translation(), theta_init, nullptr, candidates, 64);
    ASSERT_TRUE(g.found);
    double best = 1e300;
    for (int c = 0; c < g.candidates; ++c) {
      bool inside = true;
      for (int i = 0; i < 7; ++i) inside = inside && candidates[c][i] >= gp.lo[i] && candidates[c][i] <= gp.hi[i];
      if (!inside) continue;
      double d = 0;
      for (int i = 0; i < 6; ++i) d += std::abs(candidates[c][i] - theta_init[i]);
      best = std::min(best, d);
    }
    double chosen = 0;
    for (int i = 0; i < 6; ++i) chosen += std::abs(g.theta[i] - theta_init[i]);
    EXPECT_DOUBLE_EQ(chosen, best);
  }
}

TEST(SrsSolverCases, FactoredPaperFkEqualsTheDhProduct) {
  const SrsSolver solver(Iiwa());
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 100; ++trial) {
    Vec7 theta;
    for (int i = 0; i < 7; ++i) theta[i] = u(rng);
    const PoseError e = ComputePoseError(PaperForwardKinematics(solver.structure(), theta),
                                         PaperForwardKinematicsDh(solver.structure(), theta));
    EXPECT_LE(e.position_m, 1e-14);
    EXPECT_LE(e.rotation_rad, 1e-14);
  }
}

TEST(SrsSolverFixedPoint, ExactFixedPointIsTheLimitOfThePaperIteration) {
  // The closed-form limit taken by exact_fixed_point equals the paper's iteration run until it stops
  // moving (here: to 1e-13 m), wherever no limit correction acts near the end.
  const SrsSolver solver(Iiwa());
  const SrsStructure& srs = solver.structure();
  std::mt19937_64 rng(99);
  int compared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Eigen::VectorXd q_true = RandomInLimits(rng);
    const Eigen::Isometry3d X_C7 = srs.X_BC.inverse() * ForwardKinematics(Iiwa(), q_true) * srs.X_7T.inverse();
    const Eigen::Vector3d l4_hat = X_C7.linear().col(2);
    const Eigen::Vector3d P_nt = X_C7.translation() - srs.l4 * l4_hat;
    internal::HParams hp;
    hp.l1 = srs.l1;
    hp.l2 = srs.l2;
    hp.l3 = srs.l3;
    hp.bend_max[0] = hp.bend_max[1] = 120 * M_PI / 180;
    hp.bend_max[2] = 120 * M_PI / 180;
    hp.max_iterations = 400000;
    // Half the trials from the paper's q0 = 0, half from a random q0 (limits may act early on).
    const Vec7 q0 = trial % 2 == 0 ? Vec7::Zero() : Vec7(srs.ToPaper(RandomInLimits(rng)));
    Eigen::Vector3d P3_0, P4_0;
    internal::ElbowAndWrist(srs, q0, &P3_0, &P4_0);
    hp.exact_fixed_point = true;
    const internal::HResult exact = internal::MapH(hp, P_nt, l4_hat, P3_0, P4_0);
    hp.exact_fixed_point = false;
    hp.epsilon_tol = 1e-13;
    hp.fixed_point_tol = 1e-13;
    const internal::HResult iterated = internal::MapH(hp, P_nt, l4_hat, P3_0, P4_0);
    if (exact.status != internal::HStatus::kConverged || iterated.status != internal::HStatus::kConverged) continue;
    ++compared;
    EXPECT_LE((exact.P3 - iterated.P3).norm(), 1e-8) << Reproducer(q_true);
    EXPECT_LE(exact.error, 1e-12);
  }
  EXPECT_GE(compared, 450);
}

TEST(SrsSolverFixedPoint, ReviewReproducerWithLimitsActingEarly) {
  // A random q0 whose first iterate violates theta_6's limit: the exact mode must not jump before the
  // corrections are done, and lands where the iteration converges.
  Eigen::VectorXd q(7), q0(7);
  q << -2.74176, -0.015046, 1.32497, 1.79476, -1.94325, -1.85171, -1.28532;
  q0 << -1.14871, 1.43442, -0.55220, -2.08915, -0.26467, 0.11040, 1.07023;
  SrsSolverOptions paper_options, exact_options;
  paper_options.q0 = q0;
  paper_options.fixed_point_tol_m = 1e-13;
  exact_options.q0 = q0;
  exact_options.exact_fixed_point = true;
  const SrsSolver paper(Iiwa(), paper_options), exact(Iiwa(), exact_options);
  auto ws_p = paper.MakeWorkspace();
  auto ws_e = exact.MakeWorkspace();
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  IkOptions tight = Tolerance(1e-12);
  IkResult rp, re;
  paper.Solve(X, q, tight, *ws_p, &rp);
  exact.Solve(X, q, Tolerance(1e-6), *ws_e, &re);
  ASSERT_TRUE(rp.solved()) << rp.reason;
  ASSERT_TRUE(re.solved()) << re.reason;
  EXPECT_LE((SrsSolver::JointPositions(*ws_p)[2] - SrsSolver::JointPositions(*ws_e)[2]).norm(), 1e-8);
}

TEST(SrsSolverFallback, FallbackSolvesAtLeastWhatThePaperModeSolves) {
  SrsSolverOptions fallback;
  fallback.fallback_q0 = SrsSolver::DefaultFallbackQ0(Iiwa());
  const SrsSolver paper(Iiwa());
  const SrsSolver with_fallback(Iiwa(), fallback);
  EXPECT_EQ(paper.name(), "srs");
  EXPECT_EQ(with_fallback.name(), "srs_fallback");
  auto ws_p = paper.MakeWorkspace();
  auto ws_f = with_fallback.MakeWorkspace();
  std::mt19937_64 rng(42);
  IkOptions capped = Tolerance(1e-6);
  capped.max_iterations = 300;  // makes the paper rule fail on slow targets, which the fallback must catch
  int paper_solved = 0, fallback_solved = 0;
  for (int s = 0; s < 400; ++s) {
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), RandomInLimits(rng));
    IkResult rp, rf, rf2;
    paper.Solve(X, Eigen::VectorXd::Zero(7), capped, *ws_p, &rp);
    with_fallback.Solve(X, Eigen::VectorXd::Zero(7), capped, *ws_f, &rf);
    paper_solved += rp.solved();
    fallback_solved += rf.solved();
    if (rp.solved()) {
      // Where the paper mode succeeds the fallback returns exactly its answer.
      for (int i = 0; i < 7; ++i) EXPECT_EQ(rf.q[i], rp.q[i]);
    }
    with_fallback.Solve(X, Eigen::VectorXd::Zero(7), capped, *ws_f, &rf2);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(rf2.q[i], rf.q[i]);  // deterministic
  }
  EXPECT_LT(paper_solved, 400);
  EXPECT_GT(fallback_solved, paper_solved);
  EXPECT_EQ(fallback_solved, 400);
}

}  // namespace
}  // namespace srsplan
