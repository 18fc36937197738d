#pragma once

#include <vector>

#include <Eigen/Core>

namespace srsplan {

/** The points within radius_m of the segment [a_m, b_m] (a sphere when a_m == b_m). */
struct Capsule {
  Eigen::Vector3d a_m{Eigen::Vector3d::Zero()};
  Eigen::Vector3d b_m{Eigen::Vector3d::Zero()};
  double radius_m{0.0};
};

/** Distance from p to the segment of `capsule` minus its radius: < 0 inside, 0 on the surface. */
double CapsuleSignedDistance(const Capsule& capsule, const Eigen::Vector3d& p);

/**
 * The capsule of smallest volume pi r^2 L + 4/3 pi r^3 whose segment is parallel to `axis` and which
 * contains every point of `points`.
 *
 * The axis direction is given (for a robot link: the chain direction from its joint to the next joint).
 * The segment's line passes through the centre of the smallest circle enclosing the points projected
 * onto the plane normal to `axis` (so r is at least that circle's radius rho). For each r >= rho the
 * shortest segment containing every point is found in closed form (its ends are set by the points that
 * stick out furthest along the axis once the radius is taken into account), which leaves the volume a
 * function of r alone; it is minimised by a scan of [rho, radius of a bounding sphere] followed by a
 * golden-section refinement. Some point always lies on the surface (the fit is tight).
 * Throws std::invalid_argument for no points, non-finite points or a zero axis.
 */
Capsule FitCapsule(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& axis);

}  // namespace srsplan
