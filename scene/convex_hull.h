#pragma once

#include <vector>

#include <Eigen/Core>

namespace srsplan {

/** A convex polyhedron: its vertices and triangles, each wound counter-clockwise seen from outside
 *  (so (v1 - v0) x (v2 - v0) points outwards). */
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/** Convex hull of `points`, computed by Qhull in double precision (option Qt: coplanar facets merged, then
 *  triangulated); its vertices are input points, taken exactly. Points inside the hull or on a face do
 *  not appear among its vertices. Throws std::invalid_argument when fewer than four points are given
 *  or all points lie in one plane (the hull has no volume). */
ConvexHull ComputeConvexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace srsplan
