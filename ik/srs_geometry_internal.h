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

}  // namespace srsplan::internal
