// FCL's narrowphase with guards against its known 0.7 faults. Internal: FCL types appear here, so only
// scene's .cpp files (and the scene tests that reproduce the faults, and the scene benchmark's plain-FCL
// baseline) include it.
#pragma once

#include <vector>

#include <Eigen/Geometry>
#include <fcl/fcl.h>

#include "scene/primitive_distance.h"

// FCL's fcl::distance with a solver argument is a template that instantiates FCL's whole distance
// table (every shape and BVH pair), and with it the collide table, where it is used: about 90 s of
// compile time per translation unit under the sanitizers. It is instantiated once, for libccd, in
// fcl_narrowphase.cpp (MPR's fcl::collide with that solver comes with it); FCL's own GJK (GST_INDEP)
// runs through the overload compiled into Debian's libfcl.
extern template double fcl::distance<fcl::detail::GJKSolver_libccd<double>>(
    const fcl::CollisionGeometryd* o1, const fcl::Transform3d& tf1, const fcl::CollisionGeometryd* o2,
    const fcl::Transform3d& tf2, const fcl::detail::GJKSolver_libccd<double>* nsolver,
    const fcl::DistanceRequestd& request, fcl::DistanceResultd& result);

namespace srsplan::internal {

/** An Eigen isometry as FCL's transform. */
inline fcl::Transform3d ToFcl(const Eigen::Isometry3d& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.linear();
  T.translation() = X.translation();
  return T;
}

/** One solid of a pair: FCL geometry, pose in the base frame and, for Convex, its face planes
 *  (n, d with n . p <= d inside, local frame) so witness points can be checked on its surface. */
struct FclSolid {
  const fcl::CollisionGeometryd* geometry{nullptr};
  fcl::Transform3d X{fcl::Transform3d::Identity()};
  const std::vector<Eigen::Vector4d>* planes{nullptr};
  /** For Convex: its distinct edge directions (local frame, up to sign), for the exact penetration
   *  depth of polytope pairs. */
  const std::vector<Eigen::Vector3d>* edges{nullptr};
  /** For a mesh (BVH): its convex hull, which gives the depth when the mesh overlaps a convex solid. */
  const fcl::CollisionGeometryd* hull{nullptr};
  const std::vector<Eigen::Vector4d>* hull_planes{nullptr};
  const std::vector<Eigen::Vector3d>* hull_edges{nullptr};
};

/** The solver and settings of one thread. `libccd` (GJK capped at gjk_max_iterations) answers first;
 *  FCL's own GJK (GST_INDEP, the second opinion) runs through libfcl's compiled overload, with FCL's
 *  default cap (128 iterations) and the same tolerance. */
struct FclNarrowphase {
  fcl::detail::GJKSolver_libccd<double> libccd;
  double gjk_tolerance_m;
  /** Witness points further than this from a surface, or a |p_a - p_b| differing from |distance| by
   *  more than this, reject FCL's answer (m). */
  double witness_tolerance_m{1e-6};

  FclNarrowphase(int gjk_max_iterations, double gjk_tolerance);
};

/** Signed distance of a to b (PairDistance convention, base frame) through FCL, guarded:
 *  - the unsigned query (GJK, libccd) first; its answer is kept only when its witness points lie on
 *    the two surfaces and |p_a - p_b| matches the distance (GJK stopped by its iteration cap reports
 *    "no intersection" with points inside a solid; BVH-sphere pairs report points in the solids' own
 *    frames, which are mapped to the base frame when that is what makes them consistent);
 *  - a second opinion from FCL's own GJK (GST_INDEP, unsigned: with signed distance it aborts on an
 *    assertion for penetrating capsule-box pairs) when the first is rejected;
 *  - overlapping convex solids: MPR (fcl::collide, libccd) detects the overlap; the depth is the
 *    minimum over directions of the overlap of the two support functions: for two polytopes (boxes,
 *    hulls) exactly, over their face normals and the cross products of their edge directions (the face
 *    normals of the Minkowski difference); with a curved solid from the best of MPR's normal and the
 *    face normals, refined by a compass search (an upper bound of the true depth). Witness points: a
 *    moved out by the depth touches b, and GJK gives the touching pair. Never EPA (FCL's signed
 *    distance): in FCL 0.7 it throws "origin is outside of the polytope" and, worse, aborts on
 *    assertions (touching boxes, some capsule-cylinder pairs), which no guard can catch;
 *  - an overlapping mesh against a convex solid: the depth of the mesh's convex hull (FCL's signed
 *    distance on meshes aborts on an assertion, and its contact points are not surface points);
 *    mesh against mesh: the deepest triangle contact of fcl::collide.
 *  `fallbacks` is incremented each time a check rejected FCL's answer. Never throws. */
PairDistance GuardedDistance(const FclSolid& a, const FclSolid& b, FclNarrowphase& np, int* fallbacks);

/** The closest pair of two convex solids apart (boxes, spheres, capsules, cylinders, Convex), by GJK on
 *  their support functions started from d's gap, with an exhaustive sub-algorithm; the fallback when
 *  both FCL GJKs give a pair that is not the closest. True (and d replaced) when the answer's witness
 *  points lie on the surfaces and the planes through them support both solids. */
bool RefineApart(const FclSolid& a, const FclSolid& b, double tol, PairDistance* d);

/** Distance from p (base frame) to the surface of `solid`, or NaN when it cannot be computed cheaply
 *  (meshes). */
double SurfaceResidual(const FclSolid& solid, const Eigen::Vector3d& p);

/** Face planes (n, d), n . p <= d inside, of a convex polyhedron given by outward triangles, one per
 *  distinct plane. */
std::vector<Eigen::Vector4d> FacePlanes(const std::vector<Eigen::Vector3d>& vertices,
                                        const std::vector<Eigen::Vector3i>& triangles);

/** Distinct edge directions (unit, up to sign) of a convex polyhedron given by triangles, leaving out
 *  the diagonals that split its planar faces. */
std::vector<Eigen::Vector3d> EdgeDirections(const std::vector<Eigen::Vector3d>& vertices,
                                            const std::vector<Eigen::Vector3i>& triangles);

}  // namespace srsplan::internal
