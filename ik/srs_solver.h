#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ik/ik_solver.h"
#include "ik/srs_structure.h"

namespace srsplan {

/** Options of the paper's SRS IK (Section 2). Angles in the URDF convention, lengths in m. */
struct SrsSolverOptions {
  /** Initial state q0 of the first mapping h (Section 2.1); unset = zeros, as in the paper. */
  std::optional<Eigen::VectorXd> q0;
  /** How far axes that must meet may miss each other for the arm to count as SRS (m;
   *  ExtractSrsStructure). A vendor description whose axes miss by a fraction of a millimetre can be
   *  accepted with a larger value; h and g then work on the idealised arm, whose answers miss the URDF's
   *  FK by up to SrsStructure::idealisation_position_bound_m (up to twice that for a target that only
   *  the URDF's arm reaches, just outside the idealised arm's reach, which h moves onto it:
   *  internal::MoveIntoReach) unless refine_on_model removes the miss. */
  double structure_tolerance_m{1e-4};
  /** Beyond the paper: refine every solved answer on the model's own FK and Jacobian (damped Newton steps
   *  from the SRS answer that hold its swivel angle; ik/srs_refine_internal.h) until it meets the request's
   *  position and rotation tolerances on the URDF's arm itself. Solved then means solved on the URDF's
   *  arm; an answer the steps cannot bring inside the tolerances is reported kNoConvergence (q the best
   *  iterate). Unset = on for an arm that is SRS only within a tolerance (SrsStructure::approximate), off
   *  for an exact SRS arm, where the SRS answer already meets the tolerances and the steps would be a
   *  no-op. */
  std::optional<bool> refine_on_model;
  /** Newton steps of the refinement at most, per solve, over all the candidates it tries (at most 8 from
   *  each; each step one FK, one Jacobian and eight evaluations of the swivel angle). */
  int refine_max_steps{32};
  /** Tolerance eps_1 of the filters of Eq. (14). */
  double eps1{1e-3};
  /** Stopping tolerance eps_tol of h, ||P4'' - P_nt|| (m), also the bound of E (Eq. 39); unset = the
   *  request's IkOptions::position_tolerance_m (default 1e-6, the paper's). */
  std::optional<double> epsilon_tol_m;
  /** Fixed-point tolerance of h (m); after ||P4'' - P_nt|| <= eps_tol, h keeps iterating until the
   *  elbow moves less than this per iteration (0 = the paper's stopping rule, stop at eps_tol). */
  double fixed_point_tol_m{0.0};
  /** Beyond the paper: run h to the limit point of its iteration instead of stopping at eps_tol. Once an
   *  iteration applies no limit correction the rest of the path stays in one plane and its limit is
   *  taken in closed form (the same point the iteration converges to, with no eps_tol-sized residue,
   *  so repeated paths do not drift by the stopping error). */
  bool exact_fixed_point{false};
  /** Iteration cap of h per initial state (IkOptions::max_iterations overrides it); unset = derived from
   *  the arm and eps_tol (internal::DefaultHIterationCap: 4 times the iterations the paper's rule needs
   *  near a straight elbow, plus 2,000,000 for a bend creeping onto its limit; 2,409,757 on the iiwa 14 at
   *  eps_tol = 1e-6). */
  std::optional<int> max_iterations;
  /** Cap on the iterations of h in one solve, over q0 and every fallback initial state together: once
   *  spent, no further initial state is tried (kNoConvergence). Unset = kSrsTotalCapStarts times the
   *  derived cap per initial state (4,819,514 on the iiwa 14 at eps_tol = 1e-6), or the cap per initial
   *  state in use if that is larger: a fallback solver works at most as long as two initial states that
   *  run to the derived cap. With refine_on_model, at most refine_max_steps Newton steps follow. */
  std::optional<int> max_total_iterations;
  /** Threshold below which |theta_i| (i = 2, 4, 6) counts as zero in the case split of Section 2.2. */
  double zero_angle_rad{1e-9};
  /** Beyond the paper: g also tries every 2 pi shift of a coupled sum of roll joints (Eqs. 22-37) that
   *  fits the joints' range, not only the principal value |sum| <= pi the paper uses. The nearest
   *  candidate to Theta_init (Eq. 41) may then be a shifted one: from Theta_init = q = (0.2, 0.5, 2.5, 0,
   *  2.5, 0, 2.5) it returns q itself, where the principal value gives theta_3 = theta_5 = theta_7 =
   *  0.406. */
  bool coupled_sum_2pi_shifts{true};
  /** Use the closed-form solution of the coupled problems of Eqs. (22)-(37) (a projection onto
   *  sum(theta) = s inside the box of limits, the same minimiser as SLSQP) instead of NLopt's SLSQP. */
  bool closed_form_degenerate{false};
  /** Joints left out of the distance of Eq. (41) (the paper's remark below Eq. 41); 0-based. */
  std::array<bool, 7> omit_from_distance{{false, false, false, false, false, false, false}};
  /** Beyond the paper: when h or g fails from q0, retry in a fixed order, first with h taken to its exact
   *  fixed point from q0, then from each of these initial states (exact fixed point too). The answer still
   *  depends on the target alone. Empty = no fallback. */
  std::vector<Eigen::VectorXd> fallback_q0;
};

/** The default cap on h's iterations in one solve, in caps per initial state (SrsSolverOptions). */
constexpr int kSrsTotalCapStarts = 2;

/** Where the first mapping h starts (Section 2.1, remark (1)): the elbow P3 and the wrist P4 in the model's
 *  base frame. The paper takes them from FK(q0). */
struct SrsInitialState {
  Eigen::Vector3d elbow_B{Eigen::Vector3d::Zero()};
  Eigen::Vector3d wrist_B{Eigen::Vector3d::Zero()};
};

/** One branch of an SRS arm: the signs of the bends theta_2, theta_4, theta_6 in the paper's convention
 *  (shoulder, elbow, wrist), each +1 or -1. */
struct SrsBranch {
  std::array<int, 3> sign{{1, 1, 1}};
  bool operator==(const SrsBranch& o) const { return sign == o.sign; }
  bool operator!=(const SrsBranch& o) const { return sign != o.sign; }
};
/** "(+, -, +)": the signs of theta_2, theta_4, theta_6. */
std::string to_string(const SrsBranch& branch);

/** Counters of the last solve, for profiling (where the time goes). */
struct SrsSolveStats {
  int h_iterations{0};     ///< iterations of Eqs. (6)-(7)
  int g_case{0};           ///< case 1..8 of Section 2.2
  int candidates{0};       ///< size of C_1-7
  int accepted{0};         ///< size of E (Eq. 39)
  int slsqp_calls{0};      ///< NLopt SLSQP runs
  int q0_attempts{0};      ///< 1 + fallback initial states tried
  bool refined{false};     ///< the refinement on the model's kinematics ran (refine_on_model)
  int refine_steps{0};     ///< its Newton steps
};

/**
 * The two-mapping IK of the paper: h maps the target pose to the joint positions S_P by spatial
 * iteration (Eqs. 6-7), g maps S_P to joint angles (Eqs. 11-41). With a fixed q0 the joint positions
 * depend on the target alone. The model must outlive the solver. Throws ModelError at construction when
 * the model is not an SRS arm.
 */
class SrsSolver final : public IkSolver {
 public:
  explicit SrsSolver(const RobotModel& model, SrsSolverOptions options = {});
  ~SrsSolver() override;

  /** The registered name of this configuration (ik/solver_registry.h): "srs" (the paper's stopping
   *  rule), "srs_exact" (exact fixed point), "srs_fallback", "srs_exact_fallback". */
  std::string name() const override;
  const RobotModel& model() const override { return model_; }
  const SrsStructure& structure() const { return srs_; }
  const SrsSolverOptions& options() const { return options_; }
  /** Whether solved answers are refined on the model's kinematics (refine_on_model, its default resolved
   *  for this arm). */
  bool refines_on_model() const { return refine_; }
  std::unique_ptr<IkWorkspace> MakeWorkspace() const override;
  using IkSolver::Solve;
  void Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
             const IkOptions& options, IkWorkspace& workspace, IkResult* result) const override;

  /**
   * Solves from this call's initial state instead of the configured q0 and without the fallback (for a
   * projection that must stay near its input: pass the input's own state, InitialStateFromJoints(x), and
   * theta_init = x, and h keeps x's elbow swivel while g keeps x's branch). Allocation-free.
   */
  void SolveFrom(const SrsInitialState& start, const Eigen::Isometry3d& X_BT,
                 const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options,
                 IkWorkspace& workspace, IkResult* result) const;

  /**
   * Beyond the paper: one bounded IK step on one branch at a given swivel, for planning in the SRS chart.
   * The wrist point comes from X_BT (Eq. 6, first line), the elbow lies on its circle at `swivel_rad` (as
   * SwivelAngle measures it; the point InitialStateFromSwivel gives, which is h's limit point when no
   * joint limit acts), and g (Eqs. 11-41) tries only the signs of `branch`, so C_1-7 holds one candidate
   * per 2 pi shift of a roll joint; Theta_init picks among those (Eq. 41). No iteration: the cost is
   * bounded (a few microseconds). Status kOutOfReach when the wrist point lies outside the triangle's
   * range (or on the shoulder, where the swivel is undefined); kNoCandidateInLimits when the branch's
   * answer is outside the limits (a bend of the wrong sign or beyond its limit, a roll joint beyond
   * its). The errors of a solved result are those g accepted its candidate with (the paper's FK of the
   * SRS structure, which matches the URDF's to SrsSolverOptions::structure_tolerance_m; one FK less per
   * call). Allocation-free once result->q has 7 entries.
   */
  void SolveOnBranch(const Eigen::Isometry3d& X_BT, double swivel_rad, const SrsBranch& branch,
                     const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options,
                     IkWorkspace& workspace, IkResult* result) const;

  /** The branch of q (URDF convention), or nullopt when a bend theta_2, theta_4 or theta_6 is within
   *  SrsSolverOptions::zero_angle_rad of zero (on the boundary between two branches). */
  std::optional<SrsBranch> BranchOf(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /** h's initial state of q0 (URDF convention): its elbow and wrist by FK. Allocation-free. */
  SrsInitialState InitialStateFromJoints(const Eigen::Ref<const Eigen::VectorXd>& q0) const;

  /**
   * The swivel angle of configuration q (rad, in (-pi, pi]): the angle of its elbow about the axis from
   * the shoulder P2 to the wrist P4, measured from the plane that holds that axis and the arm's base axis
   * (joint 1's axis; from the plane with the canonical x axis when the shoulder-wrist axis is within
   * 1e-6 rad of joint 1's), positive by the right hand about the shoulder-wrist axis.
   */
  double SwivelAngle(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /**
   * The initial state for target X_BT whose elbow lies at `swivel_rad` (as SwivelAngle measures it)
   * on the circle the elbow can reach with the wrist on the target's wrist point: from it h starts at
   * its own limit point when no joint limit acts. A target out of reach gives the nearest state on the
   * shoulder-wrist line.
   */
  SrsInitialState InitialStateFromSwivel(const Eigen::Isometry3d& X_BT, double swivel_rad) const;

  /** The joint positions of the last solve in the base frame: P1 (base), P2 (shoulder), P3 (elbow),
   *  P4 (wrist), P5 (end point on axis 7). */
  static const std::array<Eigen::Vector3d, 5>& JointPositions(const IkWorkspace& workspace);
  static const SrsSolveStats& Stats(const IkWorkspace& workspace);

  /** The fallback initial states srsplan uses by default (documented in the README). */
  static std::vector<Eigen::VectorXd> DefaultFallbackQ0(const RobotModel& model);

 private:
  struct Start {
    Eigen::Vector3d P3, P4;  // initial elbow and wrist in C
    bool exact{false};       // take h to its exact fixed point
  };
  void SolveStarts(const Start* starts, int n_starts, const Eigen::Isometry3d& X_BT,
                   const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options,
                   IkWorkspace& workspace, IkResult* result) const;
  const RobotModel& model_;
  SrsSolverOptions options_;
  SrsStructure srs_;
  PaperJointLimits limits_;
  Eigen::Isometry3d X_CB_, X_T7_;
  std::vector<Start> starts_;
  double reach_slack_m_{0.0};  // WristReachSlack
  bool refine_{false};
};

}  // namespace srsplan
