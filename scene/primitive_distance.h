#pragma once

#include <vector>

#include <Eigen/Geometry>

namespace srsplan {

/**
 * Signed distance between two solids a and b with a witness point on each surface, all in one frame.
 *
 * distance_m > 0: the solids are apart and p_a, p_b are a closest pair (|p_a - p_b| = distance_m).
 * distance_m <= 0: they touch or overlap and -distance_m is the penetration depth, the length of the
 * shortest translation of a that separates them; that translation is p_b - p_a (p_a is a's deepest
 * point inside b, p_b on b's surface).
 */
struct PairDistance {
  double distance_m{0.0};
  Eigen::Vector3d p_a{Eigen::Vector3d::Zero()};
  Eigen::Vector3d p_b{Eigen::Vector3d::Zero()};
};

/** Closed-form signed distances of a capsule (the points within radius_a of the segment [a0, a1])
 *  to simple solids, exact up to rounding and allocation-free. FCL 0.7 has closed forms only for the
 *  unsigned capsule-capsule and sphere-capsule distances; the rest goes through GJK/EPA there. */

/** Capsule to the box of half extents `half` whose frame is X_WO. Apart: the minimum of the squared
 *  point-box distance along the segment, a convex piecewise quadratic minimised exactly on each piece
 *  between the points where the segment crosses a face plane. Overlapping: the separating-axis depth
 *  over the box's face normals and their cross products with the segment (the face normals of the
 *  Minkowski difference), witness points from the touching pose. */
PairDistance CapsuleBoxDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& half);

/** Capsule to the sphere of `radius_b` centred at c. */
PairDistance CapsuleSphereDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                   const Eigen::Vector3d& c, double radius_b);

/** Capsule to the capsule of segment [b0, b1] and `radius_b`. */
PairDistance CapsuleCapsuleDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                    const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double radius_b);

/** Capsule to the half-space below the x-y plane of frame X_WO (normal = its +z axis). */
PairDistance CapsuleHalfspaceDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                      const Eigen::Isometry3d& X_WO);

/** The convex hull of `vertices_B` (posed by X_WB) to the half-space below the x-y plane of X_WO: the
 *  lowest vertex decides (a linear function's minimum over a polytope is at a vertex). */
PairDistance VerticesHalfspaceDistance(const std::vector<Eigen::Vector3d>& vertices_B, const Eigen::Isometry3d& X_WB,
                                       const Eigen::Isometry3d& X_WO);

/** Signed distance from a point to a box of half extents `half` centred at the origin of its frame
 *  (negative inside: minus the distance to the nearest face). */
double PointBoxSignedDistance(const Eigen::Vector3d& p_O, const Eigen::Vector3d& half);

/** Closest points of the segments [p0, p1] and [q0, q1]: returns the parameters (s, t) in [0, 1]. */
Eigen::Vector2d ClosestSegmentParameters(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

}  // namespace srsplan
