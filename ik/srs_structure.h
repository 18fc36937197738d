#pragma once

#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "ik/robot_model.h"

namespace srsplan {

/**
 * The paper's view of a 7-DOF SRS arm (Fig. 1), extracted from a RobotModel.
 *
 * The paper's convention ("paper frame", used by the SRS IK): DH frames with a_i = 0,
 * d = [l1, 0, l2, 0, l3, 0, l4] and alpha = [-pi/2, pi/2, -pi/2, pi/2, -pi/2, pi/2, 0]. At theta = 0 the
 * arm is straight along +z of the canonical base frame C, joints 1, 3, 5, 7 turn about +z and joints
 * 2, 4, 6 about +y, all in the same sense. A URDF joint angle maps onto the paper's by
 * theta_paper_i = sign_i * q_i, where sign_i = +-1 says whether the URDF axis at q = 0 points along the
 * paper's axis. For the LBR iiwa 14 the URDF's joint 4 turns about -y, so sign = [1, 1, 1, -1, 1, 1, 1]:
 * the paper's Section 3.1 theta4 = -1.431 is the real arm's +1.431 (Section 4.1).
 */
struct SrsStructure {
  /** Link lengths of Fig. 1: base P1 to shoulder P2, shoulder to elbow P3, elbow to wrist P4, wrist to
   *  the paper's end point P5 on axis 7 (m). */
  double l1{0}, l2{0}, l3{0}, l4{0};
  /** theta_paper_i = sign[i] * q_urdf_i. */
  std::array<double, 7> sign{{1, 1, 1, 1, 1, 1, 1}};
  /** Pose of the canonical frame C (origin P1, z along the arm at q = 0, y along joint 2's axis) in
   *  the model's base frame. */
  Eigen::Isometry3d X_BC{Eigen::Isometry3d::Identity()};
  /** Pose of the model's tip in the paper's frame 7 (constant; identity rotation when the tip frame is
   *  aligned with the base at q = 0 and sits on axis 7). */
  Eigen::Isometry3d X_7T{Eigen::Isometry3d::Identity()};
  /** By how much axes that should meet miss each other (m), for reports: axes 1-3 the shoulder point,
   *  axes 5-7 the wrist point, joint 4's axis the arm line of joints 3 and 5, and the elbow and wrist off
   *  joint 1's axis at q = 0 (the arm must be straight there); the largest of them. */
  double shoulder_offset_m{0}, elbow_offset_m{0}, wrist_offset_m{0}, straight_offset_m{0};
  double max_offset_m{0};

  /** Beyond the paper, for arms that are SRS only within a tolerance. The idealised arm (the paper's DH
   *  with l1..l4, placed by X_BC and X_7T) has every axis through the ideal shoulder, elbow or wrist
   *  point or on the arm line. Per joint i: how far the URDF's axis passes from the idealised axis, the
   *  distance between the two (parallel) lines at q = 0 (m), and the angle between them (rad). All zero
   *  on an exact SRS arm. */
  std::array<double, 7> axis_offset_m{};
  std::array<double, 7> axis_tilt_rad{};
  /** Bound on how far the URDF's FK and the idealised arm's FK can differ at the same joint angles
   *  inside the limits: position (m) and rotation angle (rad). Both arms agree at q = 0, and joint i
   *  turning by q_i moves a point of its offset axis by 2 |sin(q_i / 2)| axis_offset_m[i] more than the
   *  idealised joint does (a rotation about a parallel axis), so the position differs by at most
   *  sum_i 2 sin(r_i / 2) axis_offset_m[i], r_i = min(pi, the joint's largest |q|), plus, for tilted
   *  axes, 4 axis_tilt_rad[i] times the arm's length (l1 + l2 + l3 + l4 + |p_7T|); the rotation by at
   *  most sum_i 4 axis_tilt_rad[i] (a rotation by q about two axes at angle e apart differs by less than
   *  (pi / 2)(1 + sqrt 2) e < 4 e). An IK answer exact on the idealised arm therefore misses a target on
   *  the URDF's FK by up to idealisation_position_bound_m. */
  double idealisation_position_bound_m{0};
  double idealisation_rotation_bound_rad{0};
  /** True when the arm is SRS only within a tolerance: its idealisation bound exceeds 1 nm. */
  bool approximate() const { return idealisation_position_bound_m > 1e-9; }

  /** Maps URDF joint angles onto the paper's convention and back (the map is its own inverse). */
  Eigen::Matrix<double, 7, 1> ToPaper(const Eigen::Ref<const Eigen::VectorXd>& q_urdf) const;
  Eigen::Matrix<double, 7, 1> FromPaper(const Eigen::Ref<const Eigen::VectorXd>& theta_paper) const;
};

/**
 * Detects the SRS structure: axes 1-3 meet in a shoulder point, axes 5-7 in a wrist point, joint 4's
 * axis crosses the arm between them, and the arm is straight at q = 0. Throws ModelError naming the
 * joints and the offset in mm when an axis misses by more than `tolerance_m`, or when the chain does not
 * have seven revolute joints.
 */
SrsStructure ExtractSrsStructure(const RobotModel& model, double tolerance_m = 1e-4);

/** Joint limits in the paper's convention (theta_i = sign_i q_i swaps and negates the URDF limits where
 *  sign_i = -1) and the largest |theta| each bend joint 2, 4, 6 allows (at most pi). */
struct PaperJointLimits {
  Eigen::Matrix<double, 7, 1> lower{Eigen::Matrix<double, 7, 1>::Zero()};
  Eigen::Matrix<double, 7, 1> upper{Eigen::Matrix<double, 7, 1>::Zero()};
  std::array<double, 3> bend_max{{M_PI, M_PI, M_PI}};
};
PaperJointLimits PaperLimits(const SrsStructure& srs, const RobotModel& model);

/** Range of the shoulder-wrist distance |P4 - P2| an SRS arm spans (m): l2 + l3 with the elbow straight,
 *  down to sqrt(l2^2 + l3^2 + 2 l2 l3 cos(elbow_bend_max_rad)) with the elbow bent to its limit (law of
 *  cosines). A wrist point outside it is out of reach whatever the other joints do. */
struct WristRange {
  double min_m{0.0};
  double max_m{0.0};
};
WristRange WristDistanceRange(double l2, double l3, double elbow_bend_max_rad);

/** The same for a model: the largest |theta_4| its elbow joint allows (PaperLimits). */
WristRange WristDistanceRange(const SrsStructure& srs, const RobotModel& model);

/** How far the wrist point the idealised arm reads from a pose of the URDF's arm (P4 = p_7 - l4 z_7, with
 *  frame 7 from X_7T) can lie outside WristDistanceRange: the idealisation bounds, the position one plus
 *  the rotation one times the tool's reach from the wrist (m). Zero on an exact SRS arm. */
double WristReachSlack(const SrsStructure& srs);

/** The range of |P4 - P2| of every pose the URDF's arm reaches inside its limits: WristDistanceRange
 *  widened by WristReachSlack on both sides. A target outside it is out of the URDF arm's reach too;
 *  one inside it but outside WristDistanceRange is reachable only by the URDF's arm. */
WristRange ReachableWristRange(const SrsStructure& srs, const RobotModel& model);

/** How far inside the idealised arm's range the SRS IK moves a wrist target that only the URDF's arm
 *  reaches (one outside WristDistanceRange but inside ReachableWristRange), in units of WristReachSlack;
 *  the idealised answer is then not the stretched or fully bent arm. */
constexpr double kSrsReachMoveInside = 0.05;

/** The strict errors (position m, rotation rad; the URDF's FK against the target) an SRS answer that is not
 *  refined on the URDF's kinematics can have on this arm when h and g meet eps_tol: within the idealised
 *  arm's reach the idealisation bounds plus eps_tol; for a target only the URDF's arm reaches, moved into
 *  the idealised arm's reach, also the distance it was moved (at most (1 + kSrsReachMoveInside) times
 *  WristReachSlack). Both are eps_tol on an exact SRS arm. */
struct SrsErrorBounds {
  double position_m{0.0};
  double rotation_rad{0.0};
  double beyond_reach_position_m{0.0};
};
SrsErrorBounds UnrefinedErrorBounds(const SrsStructure& srs, double epsilon_tol_m);

/** Pose of frame 7 in C from the paper's DH (Table I, A_1 ... A_7, Eq. 38) at paper angles theta, in the
 *  factored form Rz Ry Rz Ry Rz Ry Rz that the DH parameters reduce to. */
Eigen::Isometry3d PaperForwardKinematics(const SrsStructure& srs, const Eigen::Matrix<double, 7, 1>& theta);

/** The same pose as the literal product of the seven DH matrices (for tests of the factored form). */
Eigen::Isometry3d PaperForwardKinematicsDh(const SrsStructure& srs, const Eigen::Matrix<double, 7, 1>& theta);

}  // namespace srsplan
