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

Eigen::VectorXd RandomInLimits(std::mt19937_64& rng) { return srsplan::testing::RandomJoints(Iiwa(), rng); }

std::string Reproducer(const Eigen::VectorXd& q) { return srsplan::testing::Reproducer("q_true", 0, 0, q); }

// Errors of Eq. (40) by the independent DH model of the tests, not by ik's FK.
srsplan::testing::PoseGap Gap(const Eigen::VectorXd& q, const Eigen::Isometry3d& X) {
  return srsplan::testing::IiwaPoseGap(q, X);
}

IkOptions Tolerance(double tol) {
  IkOptions o;
  o.position_tolerance_m = tol;
  o.rotation_tolerance_rad = tol;
  return o;
}

// The exact-fixed-point solver the projection-style tests below use.
SrsSolver ExactSolver() {
  SrsSolverOptions options;
  options.exact_fixed_point = true;
  return SrsSolver(Iiwa(), options);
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
    const auto e = Gap(r.q, X);
    EXPECT_LE(e.rotation_rad, 1e-9);
    EXPECT_LE(e.position_m, 1e-6);
    EXPECT_NEAR(r.position_error_m, e.position_m, 1e-12);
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
      const auto e = Gap(r.q, X);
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
    const auto e = Gap(r.q, X);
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
  EXPECT_LE(Gap(r.q, X).position_m, 1e-6);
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
  // Two answers for one target and one S_P: configuration A and its wrist flip B (theta_5 + pi,
  // -theta_6, theta_7 + pi), the same pose (checked by the DH model). Theta_init sits a little nearer A
  // in theta_5, equidistant in theta_6 and on B's theta_7: the L1 distance of Eq. (41) picks B, and
  // picks A once theta_7 is omitted (the paper's remark below Eq. 41), through the public option.
  Vec7 a_paper, b_paper;
  a_paper << 0.4, 0.9, -0.3, -1.2, -1.0, 0.8, -1.2;
  b_paper = a_paper;
  b_paper[4] += M_PI;
  b_paper[5] = -b_paper[5];
  b_paper[6] += M_PI;
  SrsSolverOptions options;
  options.exact_fixed_point = true;
  const SrsSolver probe(Iiwa(), options);
  const Eigen::VectorXd qa = probe.structure().FromPaper(a_paper), qb = probe.structure().FromPaper(b_paper);
  ASSERT_TRUE(Iiwa().WithinLimits(qa) && Iiwa().WithinLimits(qb));
  const Eigen::Isometry3d X = srsplan::testing::IiwaDhForwardKinematics(qa);
  ASSERT_LE(Gap(qb, X).position_m, 1e-12);
  ASSERT_LE(Gap(qb, X).rotation_rad, 1e-12);
  Vec7 init_paper = a_paper;
  init_paper[4] = 0.5 * (a_paper[4] + b_paper[4]) - 0.1;  // nearer A by 0.2 rad
  init_paper[5] = 0.0;
  init_paper[6] = b_paper[6];
  const Eigen::VectorXd theta_init = probe.structure().FromPaper(init_paper);
  options.q0 = qa;  // h starts, and ends, at A's elbow: both answers share its S_P
  for (const bool omit_theta7 : {false, true}) {
    SCOPED_TRACE(omit_theta7 ? "theta_7 omitted" : "all joints");
    options.omit_from_distance = {false, false, false, false, false, false, omit_theta7};
    const SrsSolver solver(Iiwa(), options);
    const IkResult r = solver.Solve(X, theta_init, Tolerance(1e-6));
    ASSERT_TRUE(r.solved()) << r.reason;
    const Eigen::VectorXd& expected = omit_theta7 ? qa : qb;
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(r.q[i], expected[i], 1e-9) << "joint " << i + 1;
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

// The swivel angle as SrsSolver documents it, computed here from the model's joint frames: the elbow
// (joint 4's origin) about the axis from the shoulder (joint 2's origin) to the wrist (joint 6's), from
// the plane holding that axis and joint 1's axis.
double SwivelOracle(const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> X;
  JointFrames(Iiwa(), q, &X);
  const Eigen::Vector3d S = X[1].translation(), E = X[3].translation(), W = X[5].translation();
  const Eigen::Vector3d z1 = X[0].linear() * Iiwa().joint(0).axis;
  const Eigen::Vector3d u = (W - S).normalized();
  const Eigen::Vector3d ref = (z1 - z1.dot(u) * u).normalized();
  const Eigen::Vector3d e = (E - S) - (E - S).dot(u) * u;
  return std::atan2(u.dot(ref.cross(e)), ref.dot(e));
}

double AngleGap(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

TEST(SrsSolverInitialState, SwivelAngleAgreesWithTheJointFrames) {
  const SrsSolver solver(Iiwa());
  std::mt19937_64 rng(61);
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd q = RandomInLimits(rng);
    SCOPED_TRACE(Reproducer(q));
    EXPECT_LE(AngleGap(solver.SwivelAngle(q), SwivelOracle(q)), 1e-9);
  }
}

TEST(SrsSolverInitialState, SolveFromItsOwnStateReturnsTheConfiguration) {
  // On the manifold, SolveFrom(InitialStateFromJoints(q), FK(q), theta_init = q) keeps q's elbow (h starts
  // at its own limit point) and q's branch (g's nearest candidate): the answer is q.
  const SrsSolver solver = ExactSolver();
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(62);
  int solved = 0;
  for (int s = 0; s < 300; ++s) {
    const Eigen::VectorXd q = srsplan::testing::RandomJoints(Iiwa(), rng, 0.05);
    SCOPED_TRACE(Reproducer(q));
    IkResult r;
    solver.SolveFrom(solver.InitialStateFromJoints(q), ForwardKinematics(Iiwa(), q), q, Tolerance(1e-6), *ws, &r);
    if (!r.solved()) continue;
    ++solved;
    EXPECT_LE((r.q - q).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_EQ(SrsSolver::Stats(*ws).q0_attempts, 1);
  }
  EXPECT_GE(solved, 295);
}

TEST(SrsSolverInitialState, InitialStateFromSwivelPutsTheElbowAtThatSwivel) {
  const SrsSolver solver = ExactSolver();
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> swivel(-M_PI, M_PI);
  int solved = 0;
  for (int s = 0; s < 300; ++s) {
    const Eigen::VectorXd q = RandomInLimits(rng);
    const double phi = swivel(rng);
    SCOPED_TRACE(Reproducer(q) + ", swivel " + std::to_string(phi));
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
    IkResult r;
    solver.SolveFrom(solver.InitialStateFromSwivel(X, phi), X, q, Tolerance(1e-6), *ws, &r);
    if (!r.solved()) continue;  // that swivel may need joints outside the limits
    const auto e = Gap(r.q, X);
    EXPECT_LE(e.position_m, 1e-6);
    EXPECT_LE(e.rotation_rad, 1e-9);
    if (SrsSolver::Stats(*ws).h_iterations > 1) continue;  // a limit correction moved the elbow
    ++solved;
    EXPECT_LE(AngleGap(SwivelOracle(r.q), phi), 1e-7);
  }
  EXPECT_GE(solved, 60);
}

TEST(SrsSolverInitialState, SolveFromANearbyStateStaysNearby) {
  // A projection's use: the input x a little off the manifold of target X (x = q + 1e-3 rad per joint):
  // starting from x's own state the answer stays near q (no jump of branch or swivel). Away from the
  // singular bends only: with theta_2, theta_4 or theta_6 near zero the roll joints around it (and the
  // swivel, at a straight elbow) are ill-conditioned, and a 1e-3 rad nudge may turn them by 0.2 rad.
  const SrsSolver solver = ExactSolver();
  auto ws = solver.MakeWorkspace();
  std::mt19937_64 rng(64);
  std::uniform_real_distribution<double> nudge(-1e-3, 1e-3);
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd q = srsplan::testing::RandomJoints(Iiwa(), rng, 0.1);
    if (std::abs(q[1]) < 0.2 || std::abs(q[3]) < 0.2 || std::abs(q[5]) < 0.2) continue;
    Eigen::VectorXd x = q;
    for (int i = 0; i < 7; ++i) x[i] += nudge(rng);
    SCOPED_TRACE(Reproducer(q));
    const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
    IkResult r;
    solver.SolveFrom(solver.InitialStateFromJoints(x), X, x, Tolerance(1e-6), *ws, &r);
    if (!r.solved()) continue;
    EXPECT_LE(AngleGap(solver.SwivelAngle(r.q), solver.SwivelAngle(x)), 0.02);
    EXPECT_LE((r.q - q).cwiseAbs().maxCoeff(), 0.02);
  }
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
