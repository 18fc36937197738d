// Beyond the paper: refinement of an SRS answer on the model's own kinematics (srs_refine_internal.h).
// The paper's IK never uses the Jacobian (Section 2.1, remark (4)); this step does, but only from the
// SRS answer and with the elbow's swivel held, in the manner of the augmented-Jacobian methods the paper
// cites for keeping the arm's pose (its ref. [15]): the swivel angle is the seventh task coordinate, so
// the 7 x 7 system has a unique solution and the refined joints are a function of the SRS answer alone.
#include "ik/srs_refine_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "ik/srs_geometry_internal.h"
#include "ik/srs_map_h_internal.h"

namespace srsplan::internal {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

// The swivel angle of paper-convention joints (SrsSolver::SwivelAngle) and the elbow's distance from the
// shoulder-wrist line.
double Swivel(const SrsStructure& srs, const Vec7& theta_paper, double* elbow_radius_m) {
  Vec3 P3, P4;
  ElbowAndWrist(srs, theta_paper, &P3, &P4);
  return SwivelOf(Vec3(0, 0, srs.l1), P3, P4, elbow_radius_m);
}

double Wrap(double angle) { return std::remainder(angle, 2.0 * M_PI); }

}  // namespace

RefineResult RefineOnModel(const RobotModel& model, const SrsStructure& srs, const Eigen::Isometry3d& X_BT,
                           double position_tolerance_m, double rotation_tolerance_rad, bool hold_swivel,
                           int max_steps, RefineWorkspace* ws, Eigen::VectorXd* q_io) {
  RefineResult result;
  Eigen::VectorXd& q = *q_io;
  const Eigen::VectorXd& lo = model.lower_limits();
  const Eigen::VectorXd& hi = model.upper_limits();
  double radius = 0.0;
  const double swivel_target = Swivel(srs, srs.ToPaper(q), &radius);
  bool hold = hold_swivel && radius > kRefineMinElbowRadiusM;
  result.swivel_held = hold;

  bool frozen[7] = {false, false, false, false, false, false, false};  // held on a limit from here on
  Vec7 best = q;
  double best_score = std::numeric_limits<double>::infinity();
  double last_score = std::numeric_limits<double>::infinity();
  for (int step = 0;; ++step) {
    const Eigen::Isometry3d X = ForwardKinematics(model, q);
    const PoseError e = ComputePoseError(X, X_BT);
    const Vec7 theta = srs.ToPaper(q);
    const double swivel = Swivel(srs, theta, &radius);
    const double swivel_gap_m = hold ? radius * std::abs(Wrap(swivel_target - swivel)) : 0.0;
    const double score = std::max({e.position_m / position_tolerance_m, e.rotation_rad / rotation_tolerance_rad,
                                   swivel_gap_m / position_tolerance_m});
    if (score < best_score) {
      best_score = score;
      best = q;
    }
    if (e.position_m <= position_tolerance_m && e.rotation_rad <= rotation_tolerance_rad &&
        swivel_gap_m <= position_tolerance_m) {
      result.converged = true;
      break;
    }
    if (step == max_steps || !std::isfinite(score) || score > kRefineStallRatio * last_score) break;
    last_score = score;
    ++result.steps;

    // The task: the pose error (position, rotation vector in the base frame) and the swivel.
    Vec7 b;
    b.head<3>() = X_BT.translation() - X.translation();
    const Eigen::AngleAxisd rotation(Eigen::Matrix3d(X_BT.linear() * X.linear().transpose()));
    b.segment<3>(3) = rotation.angle() * rotation.axis();
    b[6] = hold ? radius * Wrap(swivel_target - swivel) : 0.0;
    GeometricJacobian(model, q, &ws->J);
    Mat7 A;
    A.topRows<6>() = ws->J;
    A.row(6).setZero();
    if (hold) {
      // d(psi)/dq by central differences: psi depends on joints 1-4 only (the elbow and the wrist point).
      constexpr double kH = 1e-6;
      for (int i = 0; i < 4; ++i) {
        Vec7 plus = theta, minus = theta;
        const double s = srs.sign[static_cast<std::size_t>(i)];
        plus[i] += s * kH;
        minus[i] -= s * kH;
        A(6, i) = radius * Wrap(Swivel(srs, plus, nullptr) - Swivel(srs, minus, nullptr)) / (2 * kH);
      }
    }
    for (int i = 0; i < 7; ++i) {
      if (frozen[i]) A.col(i).setZero();
    }
    // Damped least squares; a step that leaves the limits is solved again with those joints held on their
    // limit, there for the rest of the refinement, and without the swivel row from then on.
    Vec7 dq = Vec7::Zero();
    for (int pass = 0; pass < 2; ++pass) {
      Mat7 M = A.transpose() * A;
      M.diagonal().array() += kRefineDamping * kRefineDamping;
      dq = M.ldlt().solve(A.transpose() * b);
      if (pass == 1) break;
      bool any = false;
      for (int i = 0; i < 7; ++i) {
        if (!frozen[i] && (q[i] + dq[i] > hi[i] || q[i] + dq[i] < lo[i])) {
          frozen[i] = any = true;
          q[i] = q[i] + dq[i] > hi[i] ? hi[i] : lo[i];
        }
      }
      if (!any) break;
      for (int i = 0; i < 7; ++i) {
        if (frozen[i]) A.col(i).setZero();
      }
      A.row(6).setZero();
      b[6] = 0.0;
      hold = result.swivel_held = false;  // from here on the pose alone decides
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > kRefineMaxStepRad) dq *= kRefineMaxStepRad / largest;
    for (int i = 0; i < 7; ++i) {
      if (!frozen[i]) q[i] = std::clamp(q[i] + dq[i], lo[i], hi[i]);
    }
  }
  if (!result.converged) q = best;
  return result;
}

RefineResult RefineSrsAnswer(const RobotModel& model, const SrsStructure& srs, const GParams& g_params,
                             const Eigen::Matrix3d& R_des, const Eigen::Vector3d& P_des, const Vec7* candidates,
                             int count, const Vec7& chosen, const Vec7& theta_init, const Eigen::Isometry3d& X_BT,
                             double position_tolerance_m, double rotation_tolerance_rad, bool hold_swivel,
                             int max_steps, RefineWorkspace* ws, Eigen::VectorXd* q) {
  *q = srs.FromPaper(chosen);
  RefineResult total = RefineOnModel(model, srs, X_BT, position_tolerance_m, rotation_tolerance_rad, hold_swivel,
                                     std::min(max_steps, kRefineStepsPerCandidate), ws, q);
  total.candidates = 1;
  if (total.converged) return total;
  const Vec7 best_of_chosen = *q;

  // The rest of E, nearest Theta_init first (Eq. 41's L1 distance; ties in C_1-7's order).
  Eigen::Isometry3d T_des = Eigen::Isometry3d::Identity();
  T_des.linear() = R_des;
  T_des.translation() = P_des;
  int n = 0;
  for (int c = 0; c < std::min(count, kRefineMaxCandidates); ++c) {
    const Vec7& theta = candidates[c];
    if (theta == chosen) continue;
    bool inside = true;
    for (int i = 0; i < 7; ++i) inside = inside && theta[i] >= g_params.lo[i] && theta[i] <= g_params.hi[i];
    if (!inside) continue;
    const PoseError e = ComputePoseError(PaperForwardKinematics(srs, theta), T_des);
    if (!(e.rotation_rad + e.position_m <= g_params.epsilon_tol)) continue;
    double distance = 0;
    for (int i = 0; i < 7; ++i) {
      if (!g_params.omit[i]) distance += std::abs(theta[i] - theta_init[i]);
    }
    ws->order[static_cast<std::size_t>(n)] = c;
    ws->distance[static_cast<std::size_t>(c)] = distance;
    ++n;
  }
  // A stable insertion sort (std::stable_sort may allocate a buffer; n is at most kRefineMaxCandidates).
  for (int k = 1; k < n; ++k) {
    const int c = ws->order[static_cast<std::size_t>(k)];
    int j = k;
    for (; j > 0 && ws->distance[static_cast<std::size_t>(c)] <
                        ws->distance[static_cast<std::size_t>(ws->order[static_cast<std::size_t>(j - 1)])];
         --j) {
      ws->order[static_cast<std::size_t>(j)] = ws->order[static_cast<std::size_t>(j - 1)];
    }
    ws->order[static_cast<std::size_t>(j)] = c;
  }
  for (int k = 0; k < n && total.steps < max_steps; ++k) {
    *q = srs.FromPaper(candidates[ws->order[static_cast<std::size_t>(k)]]);
    const RefineResult r = RefineOnModel(model, srs, X_BT, position_tolerance_m, rotation_tolerance_rad, hold_swivel,
                                         std::min(max_steps - total.steps, kRefineStepsPerCandidate), ws, q);
    total.steps += r.steps;
    ++total.candidates;
    if (r.converged) {
      total.converged = true;
      total.swivel_held = r.swivel_held;
      return total;
    }
  }
  *q = best_of_chosen;
  return total;
}

}  // namespace srsplan::internal
