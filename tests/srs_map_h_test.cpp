// Unit tests of the first mapping h of the SRS IK (ik/srs_map_h.cpp): the iterations the paper's stopping
// rule needs near a straight elbow against the hand-derived bound l2 l3 / (2 (l2 + l3) eps_tol), the
// derived cap, and the exact fixed point against the plain iteration and against the two-sphere geometry
// of its limit point.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "ik/srs_map_h_internal.h"
#include "ik/srs_solver.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec3 = Eigen::Vector3d;
using srsplan::testing::Iiwa;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

// The iiwa 14's l2 and l3 (its datasheet figures, not read from the model).
constexpr double kL2 = 0.42, kL3 = 0.40;

struct Target {
  Vec3 P_nt, l4_hat;
};

Target TargetOf(const SrsStructure& srs, const Vec7& theta) {
  const Eigen::Isometry3d X = PaperForwardKinematics(srs, theta);
  return {X.translation() - srs.l4 * X.linear().col(2), X.linear().col(2)};
}

internal::HParams HParamsOf(const SrsStructure& srs, double eps, int max_iterations) {
  internal::HParams p;
  p.l1 = srs.l1;
  p.l2 = srs.l2;
  p.l3 = srs.l3;
  const PaperJointLimits limits = PaperLimits(srs, Iiwa());
  for (int b = 0; b < 3; ++b) p.bend_max[b] = limits.bend_max[static_cast<std::size_t>(b)];
  p.epsilon_tol = eps;
  p.fixed_point_tol = std::numeric_limits<double>::infinity();
  p.max_iterations = max_iterations;
  return p;
}

void StartAtZero(const SrsStructure& srs, Vec3* P3, Vec3* P4) { internal::ElbowAndWrist(srs, Vec7::Zero(), P3, P4); }

TEST(SrsMapH, NearAStraightElbowThePaperRuleNeedsAboutTheDerivedBound) {
  // At theta_4 = 0 the error after k iterations from q0 = 0 decays like l2 l3 / (2 (l2 + l3) k), so the
  // rule ||P4'' - P_nt|| <= eps needs bound = l2 l3 / (2 (l2 + l3) eps) iterations; a bent elbow needs
  // fewer (it converges linearly, like cos^2(theta_4)). No limit acts on this configuration.
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  Vec3 P3_0, P4_0;
  StartAtZero(srs, &P3_0, &P4_0);
  for (const double eps : {1e-5, 1e-6}) {
    const double bound = kL2 * kL3 / (2 * (kL2 + kL3) * eps);
    int previous = 0;
    for (const double t4 : {1e-1, 1e-2, 1e-3, 1e-5, 0.0}) {
      SCOPED_TRACE("eps " + std::to_string(eps) + ", theta_4 " + std::to_string(t4));
      Vec7 theta;
      theta << 0.3, 0.5, 0.2, t4, 0.1, 0.4, 0.0;
      const Target t = TargetOf(srs, theta);
      const internal::HResult h = internal::MapH(HParamsOf(srs, eps, 1 << 30), t.P_nt, t.l4_hat, P3_0, P4_0);
      ASSERT_EQ(h.status, internal::HStatus::kConverged);
      EXPECT_LE(h.iterations, internal::kHIterationsPerBound * bound + 1);
      EXPECT_GE(h.iterations, previous);  // the straighter, the slower
      previous = h.iterations;
      if (t4 == 0.0) {
        EXPECT_NEAR(h.iterations, bound, 2.0);
      }
    }
  }
}

TEST(SrsMapH, DefaultCapIsFourTimesTheBoundPlusTheLimitAllowance) {
  for (const double eps : {1e-3, 1e-6, 1e-8}) {
    const double bound = kL2 * kL3 / (2 * (kL2 + kL3) * eps);
    EXPECT_EQ(internal::DefaultHIterationCap(kL2, kL3, eps), static_cast<int>(std::ceil(4 * bound + 2e6)));
  }
  // And the solver uses it: a straight-elbow target that needs ~1.02e5 iterations at 1e-6 is solved by
  // the paper's rule with no cap given (the old fixed cap of 100,000 failed it).
  const SrsSolver solver(Iiwa());
  Vec7 theta;
  theta << 0.3, 0.5, 0.2, 0.0, 0.1, 0.4, 0.0;
  const Eigen::VectorXd q = solver.structure().FromPaper(theta);
  auto ws = solver.MakeWorkspace();
  IkResult r;
  solver.Solve(ForwardKinematics(Iiwa(), q), q, IkOptions{}, *ws, &r);
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_GT(r.iterations, 100000);
}

// Elbow positions of the exact fixed point must lie where the spheres |P3 - P2| = l2 and
// |P3 - P_nt| = l3 meet, with the wrist on the target.
void ExpectOnTheTwoSphereCircle(const SrsStructure& srs, const internal::HResult& h, const Vec3& P_nt) {
  const Vec3 P2(0, 0, srs.l1);
  EXPECT_NEAR((h.P3 - P2).norm(), kL2, 1e-12);
  EXPECT_NEAR((h.P4 - h.P3).norm(), kL3, 1e-12);
  EXPECT_LE((h.P4 - P_nt).norm(), 1e-12);
}

TEST(SrsMapH, ExactFixedPointIsTheLimitOfThePaperIteration) {
  // The closed-form limit taken by exact_fixed_point equals the paper's iteration run until it stops
  // moving (here: to 1e-13 m) wherever the closed form is taken; where limit corrections still act when
  // the rule stops, the exact mode returns the paper-rule iterate, bit for bit.
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  std::mt19937_64 rng(99);
  int limit_points = 0, rule_iterates = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Eigen::VectorXd q_true = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("target joints", 99, trial, q_true));
    const Target t = TargetOf(srs, srs.ToPaper(q_true));
    // Half the trials from the paper's q0 = 0, half from a random q0 (limits may act early on).
    const Vec7 q0 = trial % 2 == 0 ? Vec7::Zero() : Vec7(srs.ToPaper(RandomJoints(Iiwa(), rng)));
    Vec3 P3_0, P4_0;
    internal::ElbowAndWrist(srs, q0, &P3_0, &P4_0);
    internal::HParams exact_p = HParamsOf(srs, 1e-6, internal::DefaultHIterationCap(kL2, kL3, 1e-6));
    exact_p.exact_fixed_point = true;
    const internal::HResult exact = internal::MapH(exact_p, t.P_nt, t.l4_hat, P3_0, P4_0);
    if (exact.status == internal::HStatus::kOutOfReach) continue;
    if (exact.limit_point) {
      ++limit_points;
      ExpectOnTheTwoSphereCircle(srs, exact, t.P_nt);
      internal::HParams iterate_p = HParamsOf(srs, 1e-13, 200000);
      iterate_p.fixed_point_tol = 1e-13;
      const internal::HResult iterated = internal::MapH(iterate_p, t.P_nt, t.l4_hat, P3_0, P4_0);
      if (iterated.status == internal::HStatus::kConverged) {
        EXPECT_LE((exact.P3 - iterated.P3).norm(), 1e-8);
      }
    } else {
      ++rule_iterates;
      const internal::HResult rule =
          internal::MapH(HParamsOf(srs, 1e-6, internal::DefaultHIterationCap(kL2, kL3, 1e-6)), t.P_nt, t.l4_hat, P3_0, P4_0);
      EXPECT_EQ(exact.status, rule.status);
      EXPECT_EQ(exact.P3, rule.P3);
      EXPECT_EQ(exact.P4, rule.P4);
      EXPECT_EQ(exact.iterations, rule.iterations);
    }
  }
  EXPECT_GE(limit_points, 450);
  EXPECT_GE(rule_iterates, 1);  // random q0s do meet limits that act late
}

TEST(SrsMapH, ExactFixedPointOnTheHardestNearStraightTargets) {
  // Near a straight elbow the paper's rule needs up to ~1e5 iterations and stops eps_tol short of the
  // limit; the exact mode takes the limit itself, on the two-sphere circle, on the side of the rule's
  // iterate, within a few iterations.
  const SrsStructure srs = ExtractSrsStructure(Iiwa());
  Vec3 P3_0, P4_0;
  StartAtZero(srs, &P3_0, &P4_0);
  std::mt19937_64 rng(7);
  int hard = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q = RandomJoints(Iiwa(), rng, 0.3);
    Vec7 theta = srs.ToPaper(q);
    theta[3] = (trial % 2 ? 1.0 : -1.0) * std::pow(10.0, -1.0 - 0.2 * trial);  // 0.1 rad down to 1e-9
    SCOPED_TRACE(Reproducer("near-straight target (paper convention)", 7, trial, theta));
    const Target t = TargetOf(srs, theta);
    internal::HParams p = HParamsOf(srs, 1e-6, internal::DefaultHIterationCap(kL2, kL3, 1e-6));
    const internal::HResult rule = internal::MapH(p, t.P_nt, t.l4_hat, P3_0, P4_0);
    p.exact_fixed_point = true;
    const internal::HResult exact = internal::MapH(p, t.P_nt, t.l4_hat, P3_0, P4_0);
    ASSERT_EQ(rule.status, internal::HStatus::kConverged);
    ASSERT_EQ(exact.status, internal::HStatus::kConverged);
    if (!exact.limit_point) continue;  // a limit acts: checked by the test above
    hard += rule.iterations > 10000;
    ExpectOnTheTwoSphereCircle(srs, exact, t.P_nt);
    EXPECT_LE(exact.iterations, rule.iterations);
    // The rule's iterate lies within eps_tol of the target: its elbow is near the limit's elbow, at most
    // by the circle's sensitivity to a wrist error of eps_tol (sqrt(2 l eps) at full stretch).
    EXPECT_LE((rule.P3 - exact.P3).norm(), std::sqrt(2 * kL2 * 1e-6) + 1e-6);
  }
  EXPECT_GE(hard, 10);
}

TEST(SrsMapH, ReviewReproducerWithLimitsActingEarly) {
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
  IkOptions tight;
  tight.position_tolerance_m = tight.rotation_tolerance_rad = 1e-12;
  IkResult rp, re;
  paper.Solve(X, q, tight, *ws_p, &rp);
  exact.Solve(X, q, IkOptions{}, *ws_e, &re);
  ASSERT_TRUE(rp.solved()) << rp.reason;
  ASSERT_TRUE(re.solved()) << re.reason;
  EXPECT_LE((SrsSolver::JointPositions(*ws_p)[2] - SrsSolver::JointPositions(*ws_e)[2]).norm(), 1e-8);
}

}  // namespace
}  // namespace srsplan
