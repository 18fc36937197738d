#pragma once
// The first mapping h of the SRS IK (paper Section 2.1, Eqs. 6-7), in the canonical frame C of
// SrsStructure. Internal: used by SrsSolver, its tests and micro-benchmarks.

#include <Eigen/Geometry>

#include "ik/srs_structure.h"

namespace srsplan::internal {

enum class HStatus {
  kConverged,
  kOutOfReach,
  kNoConvergence,  ///< the iteration cap was reached
  kStalled,        ///< an iteration no longer moved the joint positions, short of the tolerance
};

struct HParams {
  double l1{0}, l2{0}, l3{0};
  /** Largest |theta| of joints 2, 4, 6 (rad). */
  double bend_max[3]{M_PI, M_PI, M_PI};
  double epsilon_tol{1e-6};
  /** Iterate until the elbow and wrist move less than this per iteration (inf = paper rule). */
  double fixed_point_tol{0};
  int max_iterations{2000};
  /** Jump to the limit point of the iteration once it runs free of limit corrections. */
  bool exact_fixed_point{false};
};

struct HResult {
  HStatus status{HStatus::kNoConvergence};
  Eigen::Vector3d P3{Eigen::Vector3d::Zero()}, P4{Eigen::Vector3d::Zero()};
  double error{0};
  int iterations{0};
  /** exact_fixed_point: the iteration's limit point was taken in closed form (false: the paper-rule
   *  iterate, because limit corrections were still acting when the rule stopped it). */
  bool limit_point{false};
};

/** The first mapping h (Eqs. 6-7) in the canonical frame C from the initial elbow and wrist. */
HResult MapH(const HParams& p, const Eigen::Vector3d& P_nt, const Eigen::Vector3d& l4_hat,
             const Eigen::Vector3d& P3_start, const Eigen::Vector3d& P4_start);

/**
 * Beyond the paper, for arms that are SRS only within a tolerance (SrsStructure::approximate): a wrist
 * target outside the range the idealised arm spans (WristDistanceRange) by at most `slack_m`
 * (WristReachSlack) can still be a pose of the URDF's arm; it is moved along the ray from the shoulder
 * into the range, kSrsReachMoveInside * slack_m inside its nearest end, so that the idealised answer is not
 * the stretched (or fully bent) arm, where the URDF's Jacobian is singular in the direction the
 * refinement must move. Every other target comes back unchanged (beyond the slack MapH reports it out of
 * reach).
 */
Eigen::Vector3d MoveIntoReach(const HParams& p, const Eigen::Vector3d& P_nt, double slack_m);

/** Elbow (frame 3 origin) and wrist (frame 5 origin) in C at paper angles theta. */
void ElbowAndWrist(const SrsStructure& srs, const Eigen::Matrix<double, 7, 1>& theta, Eigen::Vector3d* P3,
                   Eigen::Vector3d* P4);

/**
 * Iteration cap of h for the paper's stopping rule (||P4'' - P_nt|| <= eps_tol with the bends inside
 * their limits), derived from the arm. Two things make the rule slow:
 *  - Near a straight elbow the iteration contracts like cos^2(theta_4) per step while the error it must
 *    remove shrinks like the stretch deficit l2 l3 theta_4^2 / (2 (l2 + l3)); towards theta_4 = 0 the
 *    convergence becomes sublinear and the iterations the rule needs approach
 *    kHIterationsPerBound * l2 l3 / (2 (l2 + l3) eps_tol) (102,439 on the iiwa 14 at 1e-6; measured peak
 *    0.999 of it, tests/srs_map_h_test.cpp).
 *  - With a bend held on its limit by the corrections of Eqs. (6)-(7) the iterate can creep onto the
 *    limit from outside for many iterations whatever eps_tol is (measured on the iiwa 14: at most 603,975
 *    over 100,000 random targets, 353,690 over 20,000 near-straight ones).
 * The cap is kHCapMargin times the first plus kHLimitCrawlIterations.
 */
int DefaultHIterationCap(double l2, double l3, double epsilon_tol_m);

/** The peak of the iterations the paper's rule needs without limit corrections, in units of
 *  l2 l3 / (2 (l2 + l3) eps_tol). */
constexpr double kHIterationsPerBound = 1.0;
/** Margin of DefaultHIterationCap over that peak. */
constexpr double kHCapMargin = 4.0;
/** Allowance for a bend creeping onto its limit (about 3 times the most measured). */
constexpr double kHLimitCrawlIterations = 2.0e6;

}  // namespace srsplan::internal
