#pragma once
// Small geometric helpers shared by the two mappings of the SRS IK (h and g). Internal.

#include <cmath>

#include <Eigen/Geometry>

namespace srsplan::internal {

/** Round-off allowed on a joint limit after a correction R_u(delta_phi) of h put the joint exactly on it;
 *  h stops within half of it, g clamps up to all of it back onto the limit. */
constexpr double kAngleSlack = 1e-10;

/** Angle between two vectors, exact near 0 and pi (unlike acos of the dot product). */
inline double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/** Rz(t). */
inline Eigen::Matrix3d Rz(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

/** Rx(-pi/2) Rz(bend) Rx(pi/2) = Ry(bend): the bend of joints 2, 4, 6 in the paper's DH
 *  (alpha = -pi/2, +pi/2). */
inline Eigen::Matrix3d Bend(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

/** The reference direction of the swivel angle, perpendicular to the unit shoulder-wrist axis u: joint 1's
 *  axis (C's z) made perpendicular to u, or C's x when u is (anti)parallel to joint 1's axis. */
inline Eigen::Vector3d SwivelReference(const Eigen::Vector3d& u) {
  Eigen::Vector3d ref = Eigen::Vector3d::UnitZ() - u.z() * u;
  if (ref.norm() < 1e-6) ref = Eigen::Vector3d::UnitX() - u.x() * u;
  return ref.normalized();
}

/** The swivel angle (rad, in (-pi, pi]) of the elbow P3 about the axis from the shoulder P2 to the wrist P4
 *  (all in C), measured from SwivelReference, positive by the right hand about that axis; `elbow_radius_m`
 *  receives the elbow's distance from the axis (0 when the elbow is straight and the angle undefined). */
inline double SwivelOf(const Eigen::Vector3d& P2, const Eigen::Vector3d& P3, const Eigen::Vector3d& P4,
                       double* elbow_radius_m) {
  const Eigen::Vector3d u = (P4 - P2).normalized();
  const Eigen::Vector3d ref = SwivelReference(u);
  const Eigen::Vector3d e = (P3 - P2) - (P3 - P2).dot(u) * u;
  if (elbow_radius_m) *elbow_radius_m = e.norm();
  return std::atan2(u.dot(ref.cross(e)), ref.dot(e));
}

}  // namespace srsplan::internal
