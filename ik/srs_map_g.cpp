// The second mapping g of the SRS IK: joint positions S_P to joint angles (Section 2.2, Eqs. 11-41), in
// the paper's convention and the canonical frame C of SrsStructure.
//
// How this differs from a transcription of the case formulas: g walks down the chain and reads each
// angle with atan2 in the frame of the joints before it, instead of the paper's arccos of one
// coordinate (Eqs. 12, 16, 18, 20) followed by the filters of Eq. (14). Both give the same solution
// sets (tests/srs_map_g_test.cpp compares them with a literal transcription of case 1): atan2 reads
// the sign that arccos leaves open, so the frames it builds satisfy Eq. (14) by construction (a test
// shows it) and no filter is needed.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ik/kinematics.h"
#include "ik/srs_geometry_internal.h"
#include "ik/srs_map_g_internal.h"

namespace srsplan::internal {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec7 = Eigen::Matrix<double, 7, 1>;

// 2 pi shifts of a group sum inside the group range: four roll joints of +-175 deg span 3.9 turns.
constexpr int kMaxVariants = 6;

struct Group {
  int size{0};
  int joints[kMaxGroup]{};  // 0-based roll joints (0, 2, 4, 6)
  double sum{0};            // the angle the group's joints add up to
};

}  // namespace

void SetGLimits(const PaperJointLimits& limits, GParams* p) {
  for (int i = 0; i < 7; ++i) {
    p->lo[i] = limits.lower[i];
    p->hi[i] = limits.upper[i];
  }
}

GResult MapG(const SrsStructure& srs, const GParams& p, const Vec3& P3, const Vec3& P4, const Mat3& R_des,
             const Vec3& P_des, const Vec7& theta_init, CoupledSumSlsqp* slsqp, Vec7* candidates,
             int max_candidates) {
  GResult g;
  if (!P3.allFinite() || !P4.allFinite() || !R_des.allFinite()) return g;
  const Vec3 z0 = Vec3::UnitZ();
  const Vec3 P2 = srs.l1 * z0;
  // Link directions l2, l3, l4 (Fig. 1).
  const Vec3 dir[3] = {(P3 - P2).normalized(), (P4 - P3).normalized(), R_des.col(2)};
  // |theta_2|, |theta_4|, |theta_6| (Eq. 11, as the angle between adjacent links).
  const double bend_abs[3] = {AngleBetween(z0, dir[0]), AngleBetween(dir[0], dir[1]), AngleBetween(dir[1], dir[2])};
  const bool nonzero[3] = {bend_abs[0] > p.zero_angle_rad, bend_abs[1] > p.zero_angle_rad,
                           bend_abs[2] > p.zero_angle_rad};
  // Case number of Section 2.2 from (theta2 != 0, theta4 != 0, theta6 != 0).
  static constexpr int kCase[2][2][2] = {{{8, 4}, {3, 6}}, {{2, 7}, {5, 1}}};
  g.case_number = kCase[nonzero[0]][nonzero[1]][nonzero[2]];

  // Walk the chain as a tree of sign branches: a nonzero bend fixes its own angle (two signs) and the
  // sum of the roll joints since the last nonzero bend (C_{1,2}, C_{3,4}, C_{5,6}: Eqs. 12-19, or the
  // coupled sums of Eqs. 22-37 when bends are zero); the last group's sum comes from R_des (Eq. 20 and
  // its coupled forms). Siblings share one evaluation of their parent's frame.
  struct Node {
    Mat3 F{Mat3::Identity()};  // frame after the last nonzero bend
    double bend[3]{0, 0, 0};
    Group groups[4];
    int n_groups{0};
    Group current;
  };
  int count = 0;
  auto emit_leaf = [&](Node& node) {
    const Mat3 M = node.F.transpose() * R_des;  // = Rz(sum of the last group) when consistent
    node.current.sum = std::atan2(M(1, 0), M(0, 0));
    node.groups[node.n_groups++] = node.current;
    // Each group: its joints' values for the principal sum and, beyond the paper, every 2 pi shift of it
    // inside the joints' range.
    double values[4][kMaxVariants][kMaxGroup];
    int n_values[4] = {0, 0, 0, 0};
    const int max_shift = p.sum_2pi_shifts ? 3 : 0;
    for (int k = 0; k < node.n_groups; ++k) {
      const Group& G = node.groups[k];
      double lo = 0, hi = 0, t[kMaxGroup], l[kMaxGroup], h[kMaxGroup];
      for (int j = 0; j < G.size; ++j) {
        const int joint = G.joints[j];
        l[j] = p.lo[joint];
        h[j] = p.hi[joint];
        // An omitted joint has no Theta_init to stay near: the coupled problem pulls it to mid-range.
        t[j] = p.omit[joint] ? 0.5 * (l[j] + h[j]) : theta_init[joint];
        lo += l[j];
        hi += h[j];
      }
      for (int shift = -max_shift; shift <= max_shift && n_values[k] < kMaxVariants; ++shift) {
        const double sum = G.sum + 2 * M_PI * shift;
        if (sum < lo - 1e-12 || sum > hi + 1e-12) continue;  // Eq. (13) for the group
        double* x = values[k][n_values[k]];
        if (G.size == 1) {
          x[0] = std::clamp(sum, l[0], h[0]);
        } else {
          ++g.slsqp_calls;
          const double residual = slsqp ? slsqp->Solve(G.size, t, l, h, sum, x)
                                        : SolveSumQpClosedForm(G.size, t, l, h, sum, x);
          if (slsqp) ++g.slsqp_runs;
          if (residual > 1e-9) continue;
        }
        ++n_values[k];
      }
      if (n_values[k] == 0) return;
    }
    // C_1-7: every combination of the groups' variants (Eq. 21).
    int idx[4] = {0, 0, 0, 0};
    while (count < max_candidates) {
      Vec7& theta = candidates[count++];
      theta[1] = node.bend[0];
      theta[3] = node.bend[1];
      theta[5] = node.bend[2];
      for (int k = 0; k < node.n_groups; ++k) {
        for (int j = 0; j < node.groups[k].size; ++j) theta[node.groups[k].joints[j]] = values[k][idx[k]][j];
      }
      int k = 0;
      while (k < node.n_groups && ++idx[k] >= n_values[k]) idx[k++] = 0;
      if (k == node.n_groups) break;
    }
  };
  auto descend = [&](auto& self, Node& node, int b) -> void {
    if (b == 3) {
      emit_leaf(node);
      return;
    }
    if (!nonzero[b]) {
      node.current.joints[node.current.size++] = 2 * b + 2;  // the next roll joint joins the group
      self(self, node, b + 1);
      return;
    }
    const Vec3 v = node.F.transpose() * dir[b];  // = (c_sum s_b, s_sum s_b, c_b)
    const double rho = std::sqrt(v.x() * v.x() + v.y() * v.y());
    const double bend_pos = std::atan2(rho, v.z());
    const double sum_pos = std::atan2(v.y(), v.x());
    for (const double s : {1.0, -1.0}) {
      if (p.branch[b] != 0 && s != p.branch[b]) continue;  // one branch only: the other sign is not tried
      Node child = node;
      double bend = s * bend_pos;
      // A joint that h put exactly on its limit may exceed it by round-off: clamp that much back.
      const double lo_b = p.lo[2 * b + 1], hi_b = p.hi[2 * b + 1];
      const bool clamped = (bend > hi_b && bend <= hi_b + kAngleSlack) || (bend < lo_b && bend >= lo_b - kAngleSlack);
      if (clamped) bend = std::clamp(bend, lo_b, hi_b);
      if (bend < lo_b || bend > hi_b) continue;  // Eq. (13) for the bend joint
      child.bend[b] = bend;
      child.current.sum = s > 0 ? sum_pos : (sum_pos > 0 ? sum_pos - M_PI : sum_pos + M_PI);
      // F <- F Rz(sum) Ry(bend), cosines and sines read off v (no trigonometry) unless clamped. The new
      // frame's z axis is dir[b] itself (up to the clamp's 1e-10 rad): Eq. (14) holds by construction.
      const double cs = s * v.x() / rho, ss = s * v.y() / rho;
      const double cb = clamped ? std::cos(bend) : v.z(), sb = clamped ? std::sin(bend) : s * rho;
      Mat3 RzRy;
      RzRy << cs * cb, -ss, cs * sb,
              ss * cb, cs, ss * sb,
              -sb, 0.0, cb;
      child.F = node.F * RzRy;
      child.groups[child.n_groups++] = child.current;
      child.current = Group{};
      child.current.joints[child.current.size++] = 2 * b + 2;
      self(self, child, b + 1);
    }
  };
  Node root;
  root.current.joints[root.current.size++] = 0;
  descend(descend, root, 0);
  g.candidates = count;

  // E (Eqs. 38-40) and Theta_des (Eq. 41).
  double best = std::numeric_limits<double>::infinity();
  Eigen::Isometry3d T_des = Eigen::Isometry3d::Identity();
  T_des.linear() = R_des;
  T_des.translation() = P_des;
  for (int c = 0; c < count; ++c) {
    const Vec7& theta = candidates[c];
    bool inside = true;
    for (int i = 0; i < 7; ++i) inside = inside && theta[i] >= p.lo[i] && theta[i] <= p.hi[i];
    if (!inside) continue;
    const PoseError e = ComputePoseError(PaperForwardKinematics(srs, theta), T_des);
    if (!(e.rotation_rad + e.position_m <= p.epsilon_tol)) continue;
    ++g.accepted;
    // Eq. (41) ranks by the L1 norm (the coupled problems above minimise squared distances, as the
    // paper's Eqs. 22-37 do).
    double distance = 0;
    for (int i = 0; i < 7; ++i) {
      if (!p.omit[i]) distance += std::abs(theta[i] - theta_init[i]);
    }
    if (distance < best) {
      best = distance;
      g.theta = theta;
      g.found = true;
      g.position_error = e.position_m;
      g.rotation_error = e.rotation_rad;
    }
  }
  return g;
}

}  // namespace srsplan::internal
