#pragma once
// The second mapping g of the SRS IK (paper Section 2.2, Eqs. 11-41): joint positions S_P and the
// target's orientation to joint angles, in the paper's convention and the canonical frame C. Internal.

#include <Eigen/Geometry>

#include "ik/srs_coupled_sum_internal.h"
#include "ik/srs_structure.h"

namespace srsplan::internal {

struct GParams {
  double eps1{1e-3};
  double zero_angle_rad{1e-9};
  double epsilon_tol{1e-6};
  /** Beyond the paper: also try every 2 pi shift of a coupled sum that fits the joints' range (the paper
   *  takes the principal value, |sum| <= pi). */
  bool sum_2pi_shifts{true};
  /** Beyond the paper: the sign each nonzero bend theta_2, theta_4, theta_6 must have (+1 or -1), or 0
   *  for both (the paper's enumeration of every branch). */
  int branch[3]{0, 0, 0};
  /** Limits in the paper's convention. */
  double lo[7]{}, hi[7]{};
  bool omit[7]{};
};

struct GResult {
  bool found{false};
  Eigen::Matrix<double, 7, 1> theta{Eigen::Matrix<double, 7, 1>::Zero()};
  int case_number{0};
  int candidates{0};
  int accepted{0};
  int slsqp_calls{0};  ///< coupled problems solved
  int slsqp_runs{0};   ///< of which by NLopt's SLSQP
  /** Errors of Eq. (40) of the chosen candidate against T_des (PaperForwardKinematics). */
  double position_error{0.0};
  double rotation_error{0.0};
};

/** Fills the limits of `p` from the model (paper convention) and `omit` from the options. */
void SetGLimits(const PaperJointLimits& limits, GParams* p);

/** The second mapping g (Eqs. 11-41): joint positions and R_des to Theta_des (paper convention). The
 *  coupled problems of Eqs. (22)-(37) go to `slsqp` (the paper's SLSQP) or, when it is null, to their
 *  closed form. `candidates` receives C_1-7 (at most max_candidates). */
GResult MapG(const SrsStructure& srs, const GParams& p, const Eigen::Vector3d& P3, const Eigen::Vector3d& P4,
             const Eigen::Matrix3d& R_des, const Eigen::Vector3d& P_des,
             const Eigen::Matrix<double, 7, 1>& theta_init, CoupledSumSlsqp* slsqp,
             Eigen::Matrix<double, 7, 1>* candidates, int max_candidates);

}  // namespace srsplan::internal
