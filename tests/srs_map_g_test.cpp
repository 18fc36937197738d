// Unit tests of the second mapping g of the SRS IK (ik/srs_map_g.cpp), against a literal transcription
// of the paper's case-1 formulas (Eqs. 11-21 and 38-41) written here, hand-computed coupled sums with
// and without the 2 pi shifts, and Eq. (14) read off the candidates by a DH product written here.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "ik/srs_map_g_internal.h"
#include "ik/srs_solver.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec3 = Eigen::Vector3d;
using srsplan::testing::Iiwa;
using srsplan::testing::PoseGapOracle;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

// --- A literal transcription of the paper, written for this test ------------------------------------

// A_n = Rz(theta_n) Tz(d_n) Rx(alpha_n) with a_n = 0 (Table I), d = [l1, 0, l2, 0, l3, 0, l4].
Eigen::Matrix4d A(const SrsStructure& srs, int n, double theta) {
  const double d[7] = {srs.l1, 0.0, srs.l2, 0.0, srs.l3, 0.0, srs.l4};
  const double alpha[7] = {-M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, 0.0};
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha[n - 1]), sa = std::sin(alpha[n - 1]);
  Eigen::Matrix4d M;
  M << ct, -st * ca, st * sa, 0.0,
       st, ct * ca, -ct * sa, 0.0,
       0.0, sa, ca, d[n - 1],
       0.0, 0.0, 0.0, 1.0;
  return M;
}

// Product A_1 ... A_k at theta.
Eigen::Matrix4d Chain(const SrsStructure& srs, const Vec7& theta, int k) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int n = 1; n <= k; ++n) T = T * A(srs, n, theta[n - 1]);
  return T;
}

double AcosClamped(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }

struct PaperCase1 {
  bool found{false};
  Vec7 theta{Vec7::Zero()};
  int candidates{0};
};

// Case 1 of Section 2.2 (theta_2, theta_4, theta_6 all nonzero), step by step as the paper writes it.
PaperCase1 PaperCaseOne(const SrsStructure& srs, const Vec3& P3, const Vec3& P4, const Eigen::Matrix4d& T_des,
                        const Vec7& theta_init, const Vec7& lo, const Vec7& hi, double eps1, double eps_tol) {
  const Vec3 P1 = Vec3::Zero(), P2(0, 0, srs.l1);
  const Vec3 l4_hat = T_des.block<3, 1>(0, 2);
  const Vec3 P5 = P4 + l4_hat * srs.l4;  // Section 2.1: P5 = P4'' + l4_hat l4
  // Eq. (11): |theta_i| = |pi - arccos((l_j^2 + l_{j+1}^2 - |P_{j+2} - P_j|^2) / (2 l_j l_{j+1}))|, i = 2j.
  auto bend = [](double la, double lb, double span) {
    return std::abs(M_PI - AcosClamped((la * la + lb * lb - span * span) / (2 * la * lb)));
  };
  const double t2 = bend(srs.l1, srs.l2, (P3 - P1).norm());
  const double t4 = bend(srs.l2, srs.l3, (P4 - P2).norm());
  const double t6 = bend(srs.l3, srs.l4, (P5 - P3).norm());
  const Vec3 l2_hat = (P3 - P2).normalized(), l3_hat = (P4 - P3).normalized();
  auto in_limits = [&](int i, double v) { return v >= lo[i] && v <= hi[i]; };  // Eq. (13)
  auto eq14 = [&](const Vec7& theta, int i, const Vec3& link) {              // Eq. (14)
    const Vec3 z = Chain(srs, theta, i).block<3, 1>(0, 2);
    return std::abs(1.0 - z.dot(link)) <= eps1;
  };
  PaperCase1 out;
  double best = std::numeric_limits<double>::infinity();
  Vec7 th = Vec7::Zero();
  for (const double s2 : {1.0, -1.0}) {
    th[1] = s2 * t2;
    // Eq. (12): (A1 A2 A3 [0 0 0 1]^T)_{1,1} = P3_x, i.e. l2 cos(theta_1) sin(theta_2) = P3_x.
    const double c1 = P3.x() / (srs.l2 * std::sin(th[1]));
    for (const double s1 : {1.0, -1.0}) {
      th[0] = s1 * AcosClamped(c1);
      if (!in_limits(0, th[0]) || !in_limits(1, th[1]) || !eq14(th, 2, l2_hat)) continue;  // C_{1,2}, Eq. (15)
      for (const double s4 : {1.0, -1.0}) {
        th[3] = s4 * t4;
        // Eq. (16): (A3 A4 A5 [0 0 0 1]^T)_{1,1} = (A2^-1 A1^-1 [P4, 1]^T)_{1,1}: l3 cos(theta_3) sin(theta_4).
        const Eigen::Vector4d P4_in_2 =
            (Chain(srs, th, 2)).inverse() * Eigen::Vector4d(P4.x(), P4.y(), P4.z(), 1.0);
        const double c3 = P4_in_2.x() / (srs.l3 * std::sin(th[3]));
        for (const double s3 : {1.0, -1.0}) {
          th[2] = s3 * AcosClamped(c3);
          if (!in_limits(2, th[2]) || !in_limits(3, th[3]) || !eq14(th, 4, l3_hat)) continue;  // C_{3,4}, Eq. (17)
          for (const double s6 : {1.0, -1.0}) {
            th[5] = s6 * t6;
            // Eq. (18): (A5 A6 A7 [0 0 0 1]^T)_{1,1} = (A4^-1 ... A1^-1 T_des [0 0 0 1]^T)_{1,1}:
            // l4 cos(theta_5) sin(theta_6).
            const Eigen::Vector4d P7_in_4 = Chain(srs, th, 4).inverse() * T_des.col(3);
            const double c5 = P7_in_4.x() / (srs.l4 * std::sin(th[5]));
            for (const double s5 : {1.0, -1.0}) {
              th[4] = s5 * AcosClamped(c5);
              if (!in_limits(4, th[4]) || !in_limits(5, th[5]) || !eq14(th, 6, l4_hat)) continue;  // Eq. (19)
              // Eq. (20): |theta_7| = arccos(x6 . x7).
              const Vec3 x6 = Chain(srs, th, 6).block<3, 1>(0, 0);
              const double t7 = AcosClamped(x6.dot(T_des.block<3, 1>(0, 0)));
              for (const double s7 : {1.0, -1.0}) {
                th[6] = s7 * t7;
                if (!in_limits(6, th[6])) continue;
                ++out.candidates;  // C_1-7, Eq. (21)
                // E (Eqs. 38-40), Theta_des (Eq. 41).
                Eigen::Isometry3d T_temp, T_d;
                T_temp.matrix() = Chain(srs, th, 7);
                T_d.matrix() = T_des;
                const auto gap = PoseGapOracle(T_temp, T_d);
                if (!(gap.rotation_rad + gap.position_m <= eps_tol)) continue;
                const double distance = (th - theta_init).cwiseAbs().sum();
                if (distance < best) {
                  best = distance;
                  out.theta = th;
                  out.found = true;
                }
              }
            }
          }
        }
      }
    }
  }
  return out;
}

// --- Tests -------------------------------------------------------------------------------------------

struct Case1Target {
  Vec7 theta_true;
  Vec3 P3, P4;
  Eigen::Matrix4d T_des;
};

// A random configuration with every bend at least 0.2 rad from zero and from its limit (case 1), its
// target in C, and h's joint positions from the solver (exact fixed point, started at that elbow).
Case1Target MakeCase1Target(const SrsSolver& solver, std::mt19937_64& rng) {
  const SrsStructure& srs = solver.structure();
  Case1Target t;
  for (;;) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng, 0.2);
    t.theta_true = srs.ToPaper(q);
    if (std::abs(t.theta_true[1]) > 0.2 && std::abs(t.theta_true[3]) > 0.2 && std::abs(t.theta_true[5]) > 0.2) break;
  }
  const Eigen::VectorXd q = srs.FromPaper(t.theta_true);
  const Eigen::Isometry3d X_BT = ForwardKinematics(Iiwa(), q);
  auto ws = solver.MakeWorkspace();
  IkResult r;
  solver.SolveFrom(solver.InitialStateFromJoints(q), X_BT, q, IkOptions{}, *ws, &r);
  EXPECT_TRUE(r.solved()) << r.reason;
  t.P3 = srs.X_BC.inverse() * SrsSolver::JointPositions(*ws)[2];
  t.P4 = srs.X_BC.inverse() * SrsSolver::JointPositions(*ws)[3];
  t.T_des = (srs.X_BC.inverse() * X_BT * srs.X_7T.inverse()).matrix();
  return t;
}

internal::GParams Params(const SrsSolver& solver) {
  internal::GParams p;
  internal::SetGLimits(PaperLimits(solver.structure(), Iiwa()), &p);
  return p;
}

TEST(SrsMapG, CaseOneAgreesWithALiteralTranscriptionOfEqs11To21) {
  SrsSolverOptions options;
  options.exact_fixed_point = true;
  const SrsSolver solver(Iiwa(), options);
  const SrsStructure& srs = solver.structure();
  const PaperJointLimits limits = PaperLimits(srs, Iiwa());
  const internal::GParams p = Params(solver);
  std::mt19937_64 rng(1112);
  int both = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Case1Target t = MakeCase1Target(solver, rng);
    const Vec7 theta_init = trial % 2 ? Vec7::Zero() : Vec7(srs.ToPaper(RandomJoints(Iiwa(), rng)));
    SCOPED_TRACE(Reproducer("case-1 target (paper convention)", 1112, trial, t.theta_true));
    Vec7 candidates[64];
    const internal::GResult g = internal::MapG(srs, p, t.P3, t.P4, t.T_des.block<3, 3>(0, 0), t.T_des.block<3, 1>(0, 3),
                                               theta_init, nullptr, candidates, 64);
    EXPECT_EQ(g.case_number, 1);
    const PaperCase1 paper =
        PaperCaseOne(srs, t.P3, t.P4, t.T_des, theta_init, limits.lower, limits.upper, p.eps1, p.epsilon_tol);
    // The transcription's arccos is ill-conditioned near 0 and pi, so where its candidates miss E by a
    // rounding error g may still succeed; never the other way round.
    if (paper.found) {
      ASSERT_TRUE(g.found);
    }
    if (!(paper.found && g.found)) continue;
    ++both;
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(g.theta[i], paper.theta[i], 1e-7) << "theta_" << i + 1;
  }
  EXPECT_GE(both, 190);
}

TEST(SrsMapG, EveryCandidateFrameSatisfiesEq14ByConstruction) {
  // Eq. (14) filters the paper's arccos candidates whose frame's z axis does not follow the link; g
  // reads the angles with atan2, so its frames follow the links to round-off and the filter (eps_1 =
  // 1e-3) could never reject one. Checked with this file's DH product, on every candidate.
  SrsSolverOptions options;
  options.exact_fixed_point = true;
  const SrsSolver solver(Iiwa(), options);
  const SrsStructure& srs = solver.structure();
  internal::GParams p = Params(solver);
  for (int i = 0; i < 7; ++i) {
    p.lo[i] = -10.0;  // keep the candidates that the limits would drop: all of them are checked
    p.hi[i] = 10.0;
  }
  std::mt19937_64 rng(14);
  double worst = 0;
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Case1Target t = MakeCase1Target(solver, rng);
    Vec7 candidates[64];
    const internal::GResult g = internal::MapG(srs, p, t.P3, t.P4, t.T_des.block<3, 3>(0, 0), t.T_des.block<3, 1>(0, 3),
                                               Vec7::Zero(), nullptr, candidates, 64);
    const Vec3 P2(0, 0, srs.l1);
    const Vec3 links[3] = {(t.P3 - P2).normalized(), (t.P4 - t.P3).normalized(), t.T_des.block<3, 1>(0, 2)};
    for (int c = 0; c < g.candidates; ++c) {
      for (int k = 0; k < 3; ++k) {
        const Vec3 z = Chain(srs, candidates[c], 2 * k + 2).block<3, 1>(0, 2);
        worst = std::max(worst, std::abs(1.0 - z.dot(links[k])));
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 100 * 3 * 8);  // eight sign branches per case-1 target
  EXPECT_LE(worst, 1e-12);
}

TEST(SrsMapG, TwoPiShiftsOfTheCoupledSumAreAnOption) {
  // Theta_init = q = (0.2, 0.5, 2.5, 0, 2.5, 0, 2.5): case 2 (theta_4 = theta_6 = 0), theta_3 + theta_5 +
  // theta_7 = 7.5 rad. With the shifts (beyond the paper) the nearest solution is q itself; with the
  // paper's principal value the sum is 7.5 - 2 pi, shared equally from Theta_init: 0.406 each.
  Eigen::VectorXd q(7);
  q << 0.2, 0.5, 2.5, 0.0, 2.5, 0.0, 2.5;
  const Eigen::Isometry3d X = ForwardKinematics(Iiwa(), q);
  for (const bool shifts : {true, false}) {
    SCOPED_TRACE(shifts ? "with 2 pi shifts" : "principal value only");
    SrsSolverOptions options;
    options.coupled_sum_2pi_shifts = shifts;
    options.q0 = q;
    options.exact_fixed_point = true;
    const SrsSolver solver(Iiwa(), options);
    auto ws = solver.MakeWorkspace();
    IkResult r;
    solver.Solve(X, q, IkOptions{}, *ws, &r);
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(SrsSolver::Stats(*ws).g_case, 2);
    const double each = shifts ? 2.5 : (7.5 - 2 * M_PI) / 3;
    EXPECT_NEAR(r.q[0], 0.2, 1e-9);
    EXPECT_NEAR(r.q[1], 0.5, 1e-9);
    for (const int i : {2, 4, 6}) EXPECT_NEAR(r.q[i], each, 1e-6) << "joint " << i + 1;
    const auto gap = srsplan::testing::IiwaPoseGap(r.q, X);
    EXPECT_LE(gap.position_m, 1e-6);
    EXPECT_LE(gap.rotation_rad, 1e-9);
  }
}

}  // namespace
}  // namespace srsplan
