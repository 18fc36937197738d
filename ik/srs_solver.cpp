// The paper's SRS IK: h (Section 2.1, Eqs. 6-7, srs_map_h.cpp) then g (Section 2.2, Eqs. 11-41,
// srs_map_g.cpp), with the initial states, the fallback and the frames around them. Everything inside
// is computed in the canonical frame C of SrsStructure, in the paper's joint convention.
#include "ik/srs_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "ik/kinematics.h"
#include "ik/solver_registry.h"
#include "ik/srs_geometry_internal.h"
#include "ik/srs_map_g_internal.h"
#include "ik/srs_map_h_internal.h"
#include "ik/srs_refine_internal.h"

namespace srsplan {
namespace {

using internal::HParams;
using internal::HResult;
using internal::HStatus;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr int kMaxCandidates = internal::kRefineMaxCandidates;

class SrsWorkspace final : public IkWorkspace {
 public:
  std::array<Vec3, 5> P_B{};
  SrsSolveStats stats;
  Vec7 candidates[kMaxCandidates];
  internal::CoupledSumSlsqp slsqp;  // the paper's SLSQP, its NLopt objects made once
  internal::RefineWorkspace refine;
};

// g's parameters for the solver's options and limits at stopping tolerance eps_tol.
internal::GParams GParamsFor(const SrsSolverOptions& o, const PaperJointLimits& limits, double epsilon_tol) {
  internal::GParams gp;
  gp.eps1 = o.eps1;
  gp.zero_angle_rad = o.zero_angle_rad;
  gp.epsilon_tol = epsilon_tol;
  gp.sum_2pi_shifts = o.coupled_sum_2pi_shifts;
  internal::SetGLimits(limits, &gp);
  for (int i = 0; i < 7; ++i) gp.omit[i] = o.omit_from_distance[static_cast<std::size_t>(i)];
  return gp;
}

}  // namespace

std::string to_string(const SrsBranch& branch) {
  std::string out = "(";
  for (int i = 0; i < 3; ++i) out += std::string(i ? ", " : "") + (branch.sign[static_cast<std::size_t>(i)] > 0 ? "+" : "-");
  return out + ")";
}

SrsSolver::SrsSolver(const RobotModel& model, SrsSolverOptions options)
    : model_(model), options_(std::move(options)), srs_(ExtractSrsStructure(model, options_.structure_tolerance_m)) {
  auto check_q = [&](const Eigen::VectorXd& q, const char* what) {
    if (q.size() != 7 || !q.allFinite()) {
      throw ModelError(std::string("SRS solver option ") + what + ": expected 7 finite joint angles");
    }
  };
  if (options_.q0) check_q(*options_.q0, "q0");
  for (const auto& q : options_.fallback_q0) check_q(q, "fallback_q0");
  if (options_.max_iterations && *options_.max_iterations <= 0) {
    throw ModelError("SRS solver option max_iterations: expected a positive number");
  }
  if (options_.max_total_iterations && *options_.max_total_iterations <= 0) {
    throw ModelError("SRS solver option max_total_iterations: expected a positive number");
  }
  if (options_.refine_max_steps < 0) {
    throw ModelError("SRS solver option refine_max_steps: expected a number >= 0");
  }
  reach_slack_m_ = WristReachSlack(srs_);
  refine_ = options_.refine_on_model.value_or(srs_.approximate());
  limits_ = PaperLimits(srs_, model_);
  X_CB_ = srs_.X_BC.inverse();
  X_T7_ = srs_.X_7T.inverse();
  // Initial joint positions 0P_3, 0P_4 from FK(q0) (Section 2.1, remark (1)), computed once.
  auto add_start = [&](const Eigen::VectorXd& q0, bool exact) {
    Start st;
    internal::ElbowAndWrist(srs_, srs_.ToPaper(q0), &st.P3, &st.P4);
    st.exact = exact;
    starts_.push_back(st);
  };
  const Eigen::VectorXd q0 = options_.q0.value_or(Eigen::VectorXd::Zero(7));
  add_start(q0, options_.exact_fixed_point);
  if (!options_.fallback_q0.empty()) {
    // Fallback, in a fixed order: the limit of the same iteration from q0, then the other initial states.
    if (!options_.exact_fixed_point) add_start(q0, true);
    for (const auto& q : options_.fallback_q0) add_start(q, true);
  }
}

SrsSolver::~SrsSolver() = default;

std::string SrsSolver::name() const {
  return SrsSolverName(options_.exact_fixed_point, !options_.fallback_q0.empty());
}

std::unique_ptr<IkWorkspace> SrsSolver::MakeWorkspace() const { return std::make_unique<SrsWorkspace>(); }

const std::array<Eigen::Vector3d, 5>& SrsSolver::JointPositions(const IkWorkspace& workspace) {
  return static_cast<const SrsWorkspace&>(workspace).P_B;
}

const SrsSolveStats& SrsSolver::Stats(const IkWorkspace& workspace) {
  return static_cast<const SrsWorkspace&>(workspace).stats;
}

std::vector<Eigen::VectorXd> SrsSolver::DefaultFallbackQ0(const RobotModel& model) {
  // Elbow starts spread around the arm: joint 1 at 0, +-90 and 180 deg with the shoulder and elbow bent,
  // in a fixed order. Each is clamped into the limits.
  const double j1[] = {0.0, M_PI_2, -M_PI_2, M_PI};
  const double j2[] = {0.6, -0.6};
  std::vector<Eigen::VectorXd> out;
  for (double b : j2) {
    for (double a : j1) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
      q << a, b, 0.0, 1.2 * (b > 0 ? 1 : -1), 0.0, 0.0, 0.0;
      for (int i = 0; i < 7 && i < model.num_joints(); ++i) {
        q[i] = std::clamp(q[i], model.lower_limits()[i], model.upper_limits()[i]);
      }
      out.push_back(q);
    }
  }
  return out;
}

SrsInitialState SrsSolver::InitialStateFromJoints(const Eigen::Ref<const Eigen::VectorXd>& q0) const {
  Vec3 P3, P4;
  internal::ElbowAndWrist(srs_, srs_.ToPaper(q0), &P3, &P4);
  return {srs_.X_BC * P3, srs_.X_BC * P4};
}

double SrsSolver::SwivelAngle(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Vec3 P3, P4;
  internal::ElbowAndWrist(srs_, srs_.ToPaper(q), &P3, &P4);
  return internal::SwivelOf(Vec3(0, 0, srs_.l1), P3, P4, nullptr);
}

SrsInitialState SrsSolver::InitialStateFromSwivel(const Eigen::Isometry3d& X_BT, double swivel_rad) const {
  const Eigen::Isometry3d X_C7 = X_CB_ * X_BT * X_T7_;
  const Vec3 P_nt = X_C7.translation() - srs_.l4 * X_C7.linear().col(2);  // Eq. (6), first line
  const Vec3 P2(0, 0, srs_.l1);
  const Vec3 w = P_nt - P2;
  const double d = std::clamp(w.norm(), std::abs(srs_.l2 - srs_.l3), srs_.l2 + srs_.l3);
  const Vec3 u = w.norm() > 1e-12 ? Vec3(w.normalized()) : Vec3::UnitZ();
  // The elbow circle: centre at distance a from the shoulder along u, radius r (law of cosines).
  const double a = (srs_.l2 * srs_.l2 - srs_.l3 * srs_.l3 + d * d) / (2 * d);
  const double r = std::sqrt(std::max(0.0, srs_.l2 * srs_.l2 - a * a));
  const Vec3 ref = internal::SwivelReference(u);
  const Vec3 P3 = P2 + a * u + r * (std::cos(swivel_rad) * ref + std::sin(swivel_rad) * u.cross(ref));
  const Vec3 P4 = P3 + srs_.l3 * (P2 + d * u - P3).normalized();
  return {srs_.X_BC * P3, srs_.X_BC * P4};
}

void SrsSolver::Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                      const IkOptions& options, IkWorkspace& workspace, IkResult* result) const {
  SolveStarts(starts_.data(), static_cast<int>(starts_.size()), X_BT, theta_init, options, workspace, result);
}

void SrsSolver::SolveFrom(const SrsInitialState& start, const Eigen::Isometry3d& X_BT,
                          const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options,
                          IkWorkspace& workspace, IkResult* result) const {
  const Start s{X_CB_ * start.elbow_B, X_CB_ * start.wrist_B, options_.exact_fixed_point};
  SolveStarts(&s, 1, X_BT, theta_init, options, workspace, result);
}

std::optional<SrsBranch> SrsSolver::BranchOf(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const Vec7 theta = srs_.ToPaper(q);
  SrsBranch b;
  for (int i = 0; i < 3; ++i) {
    const double bend = theta[2 * i + 1];
    if (!(std::abs(bend) > options_.zero_angle_rad)) return std::nullopt;
    b.sign[static_cast<std::size_t>(i)] = bend > 0 ? 1 : -1;
  }
  return b;
}

void SrsSolver::SolveOnBranch(const Eigen::Isometry3d& X_BT, double swivel_rad, const SrsBranch& branch,
                              const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options,
                              IkWorkspace& workspace, IkResult* result) const {
  const auto start = std::chrono::steady_clock::now();
  auto& ws = static_cast<SrsWorkspace&>(workspace);
  ws.stats = SrsSolveStats{};
  auto finish = [&]() {
    result->solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (!ValidateIkInput(model_, X_BT, theta_init, options, result)) {
    finish();
    return;
  }
  const Eigen::Isometry3d X_C7 = X_CB_ * X_BT * X_T7_;
  const Mat3 R_des = X_C7.linear();
  const Vec3 P_des = X_C7.translation();
  const Vec3 l4_hat = R_des.col(2);
  const Vec3 P_nt = P_des - srs_.l4 * l4_hat;  // Eq. (6), first line
  const Vec3 P2(0, 0, srs_.l1);
  const Vec3 w = P_nt - P2;
  const double d = w.norm();
  const WristRange range = WristDistanceRange(srs_.l2, srs_.l3, limits_.bend_max[1]);
  IkStatus status = IkStatus::kNoCandidateInLimits;
  const char* reason = "g finds no joint angles inside the limits on this branch at this swivel";
  internal::GResult g;
  Vec3 P3 = P2, P4 = P_nt;
  if (!(d >= range.min_m && d <= range.max_m) || d < 1e-9) {
    status = IkStatus::kOutOfReach;
    reason = "the wrist target is outside the reach of the shoulder-elbow-wrist triangle";
  } else {
    // The elbow circle (law of cosines) and the point at swivel_rad on it, as InitialStateFromSwivel.
    const Vec3 u = w / d;
    const double a = (srs_.l2 * srs_.l2 - srs_.l3 * srs_.l3 + d * d) / (2 * d);
    const double r = std::sqrt(std::max(0.0, srs_.l2 * srs_.l2 - a * a));
    const Vec3 ref = internal::SwivelReference(u);
    P3 = P2 + a * u + r * (std::cos(swivel_rad) * ref + std::sin(swivel_rad) * u.cross(ref));
    internal::GParams gp = GParamsFor(options_, limits_, options.position_tolerance_m);
    for (int i = 0; i < 3; ++i) gp.branch[i] = branch.sign[static_cast<std::size_t>(i)];
    g = internal::MapG(srs_, gp, P3, P4, R_des, P_des, srs_.ToPaper(theta_init), nullptr, ws.candidates,
                       kMaxCandidates);
    ws.stats.g_case = g.case_number;
    ws.stats.candidates = g.candidates;
    ws.stats.accepted = g.accepted;
    if (g.found) {
      status = IkStatus::kSolved;
      reason = "";
    }
  }
  ws.P_B[0] = srs_.X_BC * Vec3::Zero();
  ws.P_B[1] = srs_.X_BC * P2;
  ws.P_B[2] = srs_.X_BC * P3;
  ws.P_B[3] = srs_.X_BC * P4;
  ws.P_B[4] = srs_.X_BC * Vec3(P4 + srs_.l4 * l4_hat);
  result->status = status;
  result->reason = reason;
  result->iterations = 0;
  if (status == IkStatus::kSolved) {
    result->q = srs_.FromPaper(g.theta);
    result->position_error_m = g.position_error;
    result->rotation_error_rad = g.rotation_error;
  } else {
    result->q = theta_init;
    FillPoseError(model_, X_BT, result);
  }
  finish();
}

void SrsSolver::SolveStarts(const Start* starts, int n_starts, const Eigen::Isometry3d& X_BT,
                            const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options,
                            IkWorkspace& workspace, IkResult* result) const {
  const auto start = std::chrono::steady_clock::now();
  auto& ws = static_cast<SrsWorkspace&>(workspace);
  ws.stats = SrsSolveStats{};
  auto finish = [&]() {
    result->solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (!ValidateIkInput(model_, X_BT, theta_init, options, result)) {
    finish();
    return;
  }

  // The target in C, for the paper's frame 7: T_des.
  const Eigen::Isometry3d X_C7 = X_CB_ * X_BT * X_T7_;
  const Mat3 R_des = X_C7.linear();
  const Vec3 P_des = X_C7.translation();
  const Vec3 l4_hat = R_des.col(2);
  // P_nt: the wrist target (Eq. 6, first line).
  const Vec3 P_nt = P_des - srs_.l4 * l4_hat;

  HParams hp;
  hp.l1 = srs_.l1;
  hp.l2 = srs_.l2;
  hp.l3 = srs_.l3;
  hp.epsilon_tol = options_.epsilon_tol_m.value_or(options.position_tolerance_m);
  hp.fixed_point_tol = options_.fixed_point_tol_m > 0 ? options_.fixed_point_tol_m
                                                      : std::numeric_limits<double>::infinity();
  const int derived_cap = internal::DefaultHIterationCap(srs_.l2, srs_.l3, hp.epsilon_tol);
  const int per_start_cap = options.max_iterations.value_or(options_.max_iterations.value_or(derived_cap));
  const long total_cap = options_.max_total_iterations
                             ? *options_.max_total_iterations
                             : std::max<long>(static_cast<long>(kSrsTotalCapStarts) * derived_cap, per_start_cap);
  for (int b = 0; b < 3; ++b) hp.bend_max[b] = limits_.bend_max[static_cast<std::size_t>(b)];
  const internal::GParams gp = GParamsFor(options_, limits_, hp.epsilon_tol);
  internal::CoupledSumSlsqp* slsqp = options_.closed_form_degenerate ? nullptr : &ws.slsqp;
  const Vec7 theta_init_paper = srs_.ToPaper(theta_init);
  // Beyond the paper: on an arm that is SRS only within a tolerance, a target just outside the idealised
  // arm's reach is moved onto it (h and g solve the moved target, the refinement the real one).
  const Vec3 P_nt_h = internal::MoveIntoReach(hp, P_nt, reach_slack_m_);
  const Vec3 P_des_g = P_des + (P_nt_h - P_nt);

  HResult h;
  internal::GResult g;
  IkStatus status = IkStatus::kNoConvergence;
  const char* reason = "";
  long used = 0;
  for (int k = 0; k < n_starts; ++k) {
    if (used >= total_cap) {
      status = IkStatus::kNoConvergence;
      reason = "the iterations of h reached the solve's total cap (max_total_iterations) before every initial "
               "state was tried";
      break;
    }
    const Start& start_state = starts[k];
    ++ws.stats.q0_attempts;
    hp.exact_fixed_point = start_state.exact;
    hp.max_iterations = static_cast<int>(std::min<long>(per_start_cap, total_cap - used));
    h = internal::MapH(hp, P_nt_h, l4_hat, start_state.P3, start_state.P4);
    used += h.iterations;
    ws.stats.h_iterations += h.iterations;
    if (h.status == HStatus::kOutOfReach) {
      status = IkStatus::kOutOfReach;
      reason = "the wrist target is outside the reach of the shoulder-elbow-wrist triangle";
      break;  // no initial state changes reachability
    }
    if (h.status != HStatus::kConverged) {
      status = IkStatus::kNoConvergence;
      reason = h.status == HStatus::kStalled
                   ? "the spatial iteration h (Eqs. 6-7) stalled short of eps_tol (elbow on the shoulder-wrist line)"
                   : "the spatial iteration h (Eqs. 6-7) reached its iteration cap";
      continue;
    }
    g = internal::MapG(srs_, gp, h.P3, h.P4, R_des, P_des_g, theta_init_paper, slsqp, ws.candidates, kMaxCandidates);
    ws.stats.g_case = g.case_number;
    ws.stats.candidates += g.candidates;
    ws.stats.accepted += g.accepted;
    ws.stats.slsqp_calls += g.slsqp_runs;
    if (g.found) {
      status = IkStatus::kSolved;
      reason = "";
      break;
    }
    status = IkStatus::kNoCandidateInLimits;
    reason = "no joint-angle candidate of g lies inside the joint limits within eps_tol (Eqs. 13, 39); "
             "other initial states (srs_fallback) may find one";
  }

  // Joint positions S_P in the base frame.
  const Vec3 P4_C = h.P4, P3_C = h.P3;
  ws.P_B[0] = srs_.X_BC * Vec3::Zero();
  ws.P_B[1] = srs_.X_BC * Vec3(0, 0, srs_.l1);
  ws.P_B[2] = srs_.X_BC * P3_C;
  ws.P_B[3] = srs_.X_BC * P4_C;
  ws.P_B[4] = srs_.X_BC * Vec3(P4_C + srs_.l4 * l4_hat);  // P5 = P4'' + l4_hat l4

  if (status == IkStatus::kSolved) {
    result->q = srs_.FromPaper(g.theta);
    if (refine_) {
      const internal::RefineResult refined = internal::RefineSrsAnswer(
          model_, srs_, gp, R_des, P_des_g, ws.candidates, g.candidates, g.theta, theta_init_paper, X_BT,
          options.position_tolerance_m, options.rotation_tolerance_rad, /*hold_swivel=*/P_nt_h == P_nt,
          options_.refine_max_steps, &ws.refine, &result->q);
      ws.stats.refined = true;
      ws.stats.refine_steps = refined.steps;
      if (!refined.converged) {
        status = IkStatus::kNoConvergence;
        reason = "the refinement on the model's kinematics (refine_on_model) did not reach the tolerances "
                 "within refine_max_steps Newton steps";
      }
    }
  } else {
    result->q = theta_init;
  }
  result->status = status;
  result->reason = reason;
  result->iterations = ws.stats.h_iterations;
  FillPoseError(model_, X_BT, result);
  finish();
}

}  // namespace srsplan
