#pragma once
// Beyond the paper: refinement of an SRS answer on the model's own kinematics, for arms that are SRS only
// within a tolerance (SrsStructure::approximate). The paper's two mappings solve the idealised arm, whose
// answers miss a target of the URDF's arm by up to the idealisation bound; a few damped Newton steps on the
// URDF's FK and Jacobian, started from the SRS answer, remove that miss while the elbow stays at the swivel
// angle the SRS answer put it at. Internal: used by SrsSolver and its tests.

#include <array>

#include <Eigen/Geometry>

#include "ik/kinematics.h"
#include "ik/robot_model.h"
#include "ik/srs_map_g_internal.h"
#include "ik/srs_structure.h"

namespace srsplan::internal {

/** Newton steps from one candidate at most. From an SRS answer a few tenths of a millimetre off, one or two
 *  steps reach 1e-6 m (bench ik on the offset test arm: 1.49 steps per solve on average, docs/solvers.md). */
constexpr int kRefineStepsPerCandidate = 8;
/** A candidate is given up when a step does not shrink its error to this fraction of the last one. */
constexpr double kRefineStallRatio = 0.9;
/** Candidates RefineSrsAnswer can rank (g's C_1-7 holds at most this many). */
constexpr int kRefineMaxCandidates = 64;
/** Largest change of any joint in one step (rad); a longer step is shortened to it. */
constexpr double kRefineMaxStepRad = 0.05;
/** Damping of the least-squares step (m and rad per rad): (A^T A + lambda^2 I) dq = A^T b. */
constexpr double kRefineDamping = 1e-5;
/** Below this distance of the elbow from the shoulder-wrist line (m) the swivel angle is not held: the
 *  elbow is then within that distance of where any swivel puts it. */
constexpr double kRefineMinElbowRadiusM = 1e-4;

/** Scratch space of the refinement (the Jacobian, the candidates' order), made once per solver workspace. */
struct RefineWorkspace {
  Jacobian J = Jacobian(6, 7);
  std::array<int, kRefineMaxCandidates> order{};
  std::array<double, kRefineMaxCandidates> distance{};
};

struct RefineResult {
  /** The answer meets the tolerances on the model's FK, with the swivel held (when it was). */
  bool converged{false};
  /** Newton steps taken (0 when the input already met the tolerances). */
  int steps{0};
  /** Candidates refined (RefineSrsAnswer; 1 when the SRS answer itself converged). */
  int candidates{0};
  /** False when the swivel angle was not held: a straight elbow, or a step with a joint on its limit. */
  bool swivel_held{true};
};

/**
 * Damped Newton steps on the model's FK from `q` (URDF convention, inside the limits) towards X_BT: each
 * step solves the 7 x 7 least-squares system [J; r dpsi/dq] dq = [e; r (psi* - psi)], where J is the
 * model's geometric Jacobian, e the position error and the rotation vector of the orientation error in the
 * base frame, psi the swivel angle (SrsSolver::SwivelAngle) of the current joints and psi* that of the input
 * (so the elbow stays where the SRS answer put it and the answer still depends on the target alone), and r
 * the elbow's distance from the shoulder-wrist line (the swivel row in metres, like the position rows).
 * Without `hold_swivel` (a target that only the URDF's arm reaches, moved into the idealised arm's reach:
 * MoveIntoReach; there the URDF's arm reaches it only with its elbow at particular swivel angles) and
 * when the elbow is within kRefineMinElbowRadiusM of the line, the swivel row is left out.
 * A step that would take joints past their limits is taken again with them held on the limit and without
 * the swivel row (the freed joint of redundancy goes to the pose). Stops when the position error is at most
 * position_tolerance_m, the rotation error at most rotation_tolerance_rad and the elbow within
 * position_tolerance_m of its swivel circle point, after max_steps steps, or when a step does not halve the
 * error (kRefineStallRatio); when not converged `q` is the best iterate (the input if none was better).
 * Deterministic and allocation-free.
 */
RefineResult RefineOnModel(const RobotModel& model, const SrsStructure& srs, const Eigen::Isometry3d& X_BT,
                           double position_tolerance_m, double rotation_tolerance_rad, bool hold_swivel,
                           int max_steps, RefineWorkspace* ws, Eigen::VectorXd* q);

/**
 * The refinement of an SRS solve: RefineOnModel from g's answer Theta_des; if it does not converge, from the
 * other candidates of E (C_1-7 inside the limits and within eps_tol on the idealised arm, Eqs. 13, 39) in
 * the order of Eq. (41), nearest Theta_init first, until one converges or `max_steps` Newton steps are
 * spent in all. The candidates share h's joint positions (the same elbow and wrist points; they differ in
 * the signs of the bends and the roll joints), and near full stretch the URDF's reach depends on that
 * branch through its offsets: the branch g prefers may fall short where another reaches. `candidates`
 * (paper convention) and `count` are g's C_1-7, `chosen` its Theta_des; R_des and P_des (in C) the target
 * g matched. `q` (URDF convention) receives the refined answer, or g's answer's best iterate when none
 * converged; `hold_swivel` as for RefineOnModel.
 */
RefineResult RefineSrsAnswer(const RobotModel& model, const SrsStructure& srs, const GParams& g_params,
                             const Eigen::Matrix3d& R_des, const Eigen::Vector3d& P_des,
                             const Eigen::Matrix<double, 7, 1>* candidates, int count,
                             const Eigen::Matrix<double, 7, 1>& chosen, const Eigen::Matrix<double, 7, 1>& theta_init,
                             const Eigen::Isometry3d& X_BT, double position_tolerance_m, double rotation_tolerance_rad,
                             bool hold_swivel, int max_steps, RefineWorkspace* ws, Eigen::VectorXd* q);

}  // namespace srsplan::internal
