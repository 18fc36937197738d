// FCL narrowphase with guards (see fcl_narrowphase_internal.h). FCL types stay in scene's .cpp files.
#include "scene/fcl_narrowphase_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/capsule.h"

template double fcl::distance<fcl::detail::GJKSolver_libccd<double>>(
    const fcl::CollisionGeometryd* o1, const fcl::Transform3d& tf1, const fcl::CollisionGeometryd* o2,
    const fcl::Transform3d& tf2, const fcl::detail::GJKSolver_libccd<double>* nsolver,
    const fcl::DistanceRequestd& request, fcl::DistanceResultd& result);

namespace srsplan::internal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool IsBvh(const FclSolid& s) { return s.geometry->getObjectType() == fcl::OT_BVH; }

Eigen::Vector3d ToLocal(const fcl::Transform3d& X, const Eigen::Vector3d& p) {
  return X.linear().transpose() * (p - X.translation());
}

double Residual(const FclSolid& s, const Eigen::Vector3d& p) {
  const double r = SurfaceResidual(s, p);
  return std::isnan(r) ? 0.0 : r;
}

// Is `d` a believable answer for (a, b)? Finite, |p_a - p_b| = |distance|, points on the surfaces.
bool Consistent(const FclSolid& a, const FclSolid& b, const PairDistance& d, double tol) {
  if (!std::isfinite(d.distance_m) || !d.p_a.allFinite() || !d.p_b.allFinite()) return false;
  if (std::abs((d.p_a - d.p_b).norm() - std::abs(d.distance_m)) > tol) return false;
  return Residual(a, d.p_a) <= tol && Residual(b, d.p_b) <= tol;
}

// An unsigned distance query: libccd through our capped solver, or FCL's own GJK through libfcl.
double RunDistance(const FclSolid& a, const FclSolid& b, const FclNarrowphase& np, fcl::GJKSolverType type,
                   PairDistance* out) {
  fcl::DistanceRequestd request(true, false, 0.0, 0.0, np.gjk_tolerance_m, type);
  fcl::DistanceResultd result;
  if (type == fcl::GST_LIBCCD) {
    fcl::distance(a.geometry, a.X, b.geometry, b.X, &np.libccd, request, result);
  } else {
    fcl::distance(a.geometry, a.X, b.geometry, b.X, request, result);
  }
  // fcl::distance swaps a shape-mesh pair to mesh-shape; the result names which geometry comes first.
  const bool swapped = result.o1 != a.geometry;
  out->distance_m = result.min_distance;
  out->p_a = result.nearest_points[swapped ? 1 : 0];
  out->p_b = result.nearest_points[swapped ? 0 : 1];
  return result.min_distance;
}

// An unsigned answer, accepted when consistent. BVH-sphere pairs return their witness points in the
// two solids' own frames (FCL 0.7, sphere-triangle closed form): that reading is tried when the
// base-frame one does not fit.
bool AcceptApart(const FclSolid& a, const FclSolid& b, double tol, PairDistance* d) {
  if (!(d->distance_m > 0.0)) return false;
  if (Consistent(a, b, *d, tol)) return true;
  if (IsBvh(a) || IsBvh(b)) {
    PairDistance local = *d;
    local.p_a = a.X * d->p_a;
    local.p_b = b.X * d->p_b;
    if (Consistent(a, b, local, tol)) {
      *d = local;
      return true;
    }
  }
  return false;
}

bool ApartQuery(const FclSolid& a, const FclSolid& b, const FclNarrowphase& np, fcl::GJKSolverType type, double tol,
                PairDistance* out) {
  RunDistance(a, b, np, type, out);
  return AcceptApart(a, b, tol, out);
}

struct MprContact {
  bool colliding{false};
  double depth{0.0};
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};  // from a towards b
  Eigen::Vector3d pos{Eigen::Vector3d::Zero()};
};

// MPR through our libccd solver (collision settings left at the solver's defaults). Its collide table
// costs nothing more here: the instantiated libccd distance instantiates it for its signed branch.
MprContact Collide(const FclSolid& a, const FclSolid& b, const fcl::detail::GJKSolver_libccd<double>& solver,
                   std::size_t max_contacts) {
  fcl::CollisionRequestd request(max_contacts, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result;
  fcl::collide(a.geometry, a.X, b.geometry, b.X, &solver, request, result);
  MprContact c;
  if (!result.isCollision()) return c;
  c.colliding = true;
  double deepest = -1.0;
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& k = result.getContact(i);
    if (k.penetration_depth > deepest) {
      deepest = k.penetration_depth;
      c.depth = std::max(0.0, k.penetration_depth);
      c.normal = k.o1 == a.geometry ? k.normal : Eigen::Vector3d(-k.normal);
      c.pos = k.pos;
    }
  }
  return c;
}

PairDistance FromContact(const MprContact& c) {
  // The normal points from a to b: a leaves b by moving -normal * depth.
  PairDistance d;
  d.distance_m = -c.depth;
  d.p_a = c.pos + 0.5 * c.depth * c.normal;
  d.p_b = c.pos - 0.5 * c.depth * c.normal;
  return d;
}

// Support point of a convex solid in direction u (base frame), or false for solids without one here.
bool Support(const FclSolid& s, const Eigen::Vector3d& u, Eigen::Vector3d* p) {
  const Eigen::Matrix3d& R = s.X.linear();
  const Eigen::Vector3d v = R.transpose() * u;
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  switch (s.geometry->getNodeType()) {
    case fcl::GEOM_BOX: {
      const Eigen::Vector3d h = 0.5 * static_cast<const fcl::Boxd&>(*s.geometry).side;
      local = Eigen::Vector3d(v.x() >= 0 ? h.x() : -h.x(), v.y() >= 0 ? h.y() : -h.y(), v.z() >= 0 ? h.z() : -h.z());
      break;
    }
    case fcl::GEOM_SPHERE: local = static_cast<const fcl::Sphered&>(*s.geometry).radius * v.normalized(); break;
    case fcl::GEOM_CAPSULE: {
      const auto& c = static_cast<const fcl::Capsuled&>(*s.geometry);
      local = Eigen::Vector3d(0, 0, v.z() >= 0 ? 0.5 * c.lz : -0.5 * c.lz) + c.radius * v.normalized();
      break;
    }
    case fcl::GEOM_CYLINDER: {
      const auto& c = static_cast<const fcl::Cylinderd&>(*s.geometry);
      const double rho = std::hypot(v.x(), v.y());
      local = Eigen::Vector3d(rho > 0 ? c.radius * v.x() / rho : 0.0, rho > 0 ? c.radius * v.y() / rho : 0.0,
                              v.z() >= 0 ? 0.5 * c.lz : -0.5 * c.lz);
      break;
    }
    case fcl::GEOM_CONVEX: {
      const auto& vertices = static_cast<const fcl::Convexd&>(*s.geometry).getVertices();
      double best = -std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& w : vertices) {
        if (v.dot(w) > best) {
          best = v.dot(w);
          local = w;
        }
      }
      break;
    }
    default: return false;
  }
  *p = s.X * local;
  return true;
}

// Overlap of a and b along unit u: h_a(u) + h_b(-u), the support function of the Minkowski difference.
// Its minimum over directions is the penetration depth; every value is an upper bound of it.
double Overlap(const FclSolid& a, const FclSolid& b, const Eigen::Vector3d& u) {
  Eigen::Vector3d pa, pb;
  Support(a, u, &pa);
  Support(b, -u, &pb);
  return u.dot(pa - pb);
}

// Are d's witness points the closest pair of convex a and b? With n = (p_b - p_a) / |p_b - p_a|, the planes
// through p_a and p_b normal to n must support a and b: min over b of n.x minus max over a of n.x is a lower
// bound of the distance for every unit n, equal to it at the closest pair only. libccd's GJK (FCL 0.7) can stop
// on a degenerate simplex with both points on the surfaces but not the closest (two boxes' faces parallel
// to the line between their corners: 18.7 mm too far at 45 degrees, 60 mm at 90, tests/scene_collision_world_test.cpp).
// Solids without a support function here (meshes) pass unchecked.
bool SupportedAtWitnesses(const FclSolid& a, const FclSolid& b, const PairDistance& d, double tol) {
  const Eigen::Vector3d gap = d.p_b - d.p_a;
  const double length = gap.norm();
  if (!(length > 0.0)) return true;
  const Eigen::Vector3d n = gap / length;
  Eigen::Vector3d sa, sb;
  if (!Support(a, n, &sa) || !Support(b, -n, &sb)) return true;
  return n.dot(sb - sa) >= length - tol;
}

// The closest pair of two convex solids apart, by Gilbert, Johnson and Keerthi's iteration on the Minkowski
// difference C = a - b, with an exhaustive sub-algorithm: the point of the simplex (at most 4 points of C)
// nearest the origin is the smallest of the affine minimisers of its faces that lie inside them, so
// degenerate simplices (a corner exactly facing a face) cannot stop it early. Started from d's gap, at
// most 64 iterations; true when the answer is consistent and supported at its witness points.
}  // namespace

bool RefineApart(const FclSolid& a, const FclSolid& b, double tol, PairDistance* d) {
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 5>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>;
  Eigen::Vector3d pa[4], pb[4], w[4];
  int count = 0;
  Eigen::Vector3d v = d->p_a - d->p_b;
  double lambda[4] = {1.0, 0.0, 0.0, 0.0};
  for (int iteration = 0; iteration < 64; ++iteration) {
    Eigen::Vector3d sa, sb;
    if (!Support(a, -v, &sa) || !Support(b, v, &sb)) return false;
    const Eigen::Vector3d next = sa - sb;
    // Stop when the new support point brings the origin no nearer (the lower bound |v| - v.w/|v| meets |v|).
    if (count > 0 && v.squaredNorm() - v.dot(next) <= tol * v.norm()) break;
    if (count == 4) return false;  // cannot happen for solids apart; refuse rather than guess
    pa[count] = sa;
    pb[count] = sb;
    w[count] = next;
    ++count;
    // The nearest point of the simplex: every non-empty subset, its affine minimiser if inside it.
    double best = std::numeric_limits<double>::infinity();
    int best_mask = 0;
    double best_lambda[4] = {0.0, 0.0, 0.0, 0.0};
    for (int mask = 1; mask < (1 << count); ++mask) {
      int idx[4];
      int k = 0;
      for (int i = 0; i < count; ++i) {
        if (mask & (1 << i)) idx[k++] = i;
      }
      Mat M(k + 1, k + 1);
      Vec rhs(k + 1);
      for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) M(i, j) = w[idx[i]].dot(w[idx[j]]);
        M(i, k) = 1.0;
        M(k, i) = 1.0;
        rhs[i] = 0.0;
      }
      M(k, k) = 0.0;
      rhs[k] = 1.0;
      const Eigen::FullPivLU<Mat> lu(M);
      if (!lu.isInvertible()) continue;
      const Vec x = lu.solve(rhs);
      bool inside = true;
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      for (int i = 0; i < k; ++i) {
        if (!(x[i] >= -1e-12)) inside = false;
        point += x[i] * w[idx[i]];
      }
      if (!inside || !(point.squaredNorm() < best)) continue;
      best = point.squaredNorm();
      best_mask = mask;
      for (int i = 0; i < 4; ++i) best_lambda[i] = 0.0;
      for (int i = 0; i < k; ++i) best_lambda[idx[i]] = x[i];
    }
    if (best_mask == 0) return false;
    // Keep the points that carry the nearest point.
    int kept = 0;
    for (int i = 0; i < count; ++i) {
      if (!(best_mask & (1 << i))) continue;
      pa[kept] = pa[i];
      pb[kept] = pb[i];
      w[kept] = w[i];
      lambda[kept] = best_lambda[i];
      ++kept;
    }
    count = kept;
    v = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i) v += lambda[i] * w[i];
    if (!(v.norm() > tol)) return false;  // touching or overlapping: not an apart answer
  }
  if (count == 0) return false;
  PairDistance out;
  out.p_a = Eigen::Vector3d::Zero();
  out.p_b = Eigen::Vector3d::Zero();
  for (int i = 0; i < count; ++i) {
    out.p_a += lambda[i] * pa[i];
    out.p_b += lambda[i] * pb[i];
  }
  out.distance_m = (out.p_a - out.p_b).norm();
  if (!Consistent(a, b, out, tol) || !SupportedAtWitnesses(a, b, out, tol)) return false;
  *d = out;
  return true;
}

namespace {

// Face normals of a polytope solid as directions from a to b: a's outward normals, or b's inward ones.
template <typename F>
void ForEachFaceDirection(const FclSolid& s, double sign, F&& f) {
  const Eigen::Matrix3d& R = s.X.linear();
  if (s.geometry->getNodeType() == fcl::GEOM_BOX) {
    for (int i = 0; i < 3; ++i) {
      f(Eigen::Vector3d(sign * R.col(i)));
      f(Eigen::Vector3d(-sign * R.col(i)));
    }
  } else if (s.geometry->getNodeType() == fcl::GEOM_CONVEX && s.planes) {
    for (const Eigen::Vector4d& h : *s.planes) f(Eigen::Vector3d(sign * (R * h.head<3>())));
  }
}

bool IsPolytope(const FclSolid& s) {
  return s.geometry->getNodeType() == fcl::GEOM_BOX || (s.geometry->getNodeType() == fcl::GEOM_CONVEX && s.edges);
}

template <typename F>
void ForEachEdgeDirection(const FclSolid& s, F&& f) {
  const Eigen::Matrix3d& R = s.X.linear();
  if (s.geometry->getNodeType() == fcl::GEOM_BOX) {
    for (int i = 0; i < 3; ++i) f(Eigen::Vector3d(R.col(i)));
  } else if (s.edges) {
    for (const Eigen::Vector3d& e : *s.edges) f(Eigen::Vector3d(R * e));
  }
}

// The penetration depth is the minimum over directions u of the overlap. For two polytopes the
// minimum lies on a face normal of their Minkowski difference: a face normal of either, or the cross
// product of an edge direction of each; all are tried (both signs of the cross products). Otherwise:
// the best of MPR's normal and every face normal, refined by a compass search over directions (8
// around the current one, step halved when none improves). The depth only goes down from MPR's and is
// never below the true depth.
void RefineDepth(const FclSolid& a, const FclSolid& b, Eigen::Vector3d* u, double* depth) {
  Eigen::Vector3d pa, pb;
  if (!Support(a, *u, &pa) || !Support(b, -*u, &pb)) return;
  double best = Overlap(a, b, *u);
  auto consider = [&](const Eigen::Vector3d& c) {
    const double value = Overlap(a, b, c);
    if (value < best) {
      best = value;
      *u = c;
    }
  };
  ForEachFaceDirection(a, 1.0, consider);
  ForEachFaceDirection(b, -1.0, consider);
  if (IsPolytope(a) && IsPolytope(b)) {
    ForEachEdgeDirection(a, [&](const Eigen::Vector3d& ea) {
      ForEachEdgeDirection(b, [&](const Eigen::Vector3d& eb) {
        const Eigen::Vector3d c = ea.cross(eb);
        const double n = c.norm();
        if (n < 1e-9) return;
        consider(c / n);
        consider(-c / n);
      });
    });
    *depth = std::min(*depth, std::max(0.0, best));
    return;
  }
  double step = 0.05;
  for (int evaluations = 0; evaluations < 400 && step > 1e-9;) {
    const Eigen::Vector3d t1 = u->unitOrthogonal(), t2 = u->cross(t1);
    bool improved = false;
    for (int k = 0; k < 8; ++k) {
      const double angle = k * M_PI / 4;
      const Eigen::Vector3d c = (*u + step * (std::cos(angle) * t1 + std::sin(angle) * t2)).normalized();
      const double value = Overlap(a, b, c);
      ++evaluations;
      if (value < best) {
        best = value;
        *u = c;
        improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  *depth = std::min(*depth, std::max(0.0, best));
}

// Overlapping (or nearly touching) convex solids.
PairDistance ConvexOverlap(const FclSolid& a, const FclSolid& b, FclNarrowphase& np, int* fallbacks) {
  const MprContact mpr = Collide(a, b, np.libccd, 1);
  if (!mpr.colliding) {
    // GJK found the origin inside the Minkowski difference, MPR does not: they touch within rounding.
    // FCL's own GJK may still give a clean positive answer.
    PairDistance apart;
    if (ApartQuery(a, b, np, fcl::GST_INDEP, np.witness_tolerance_m, &apart)) return apart;
    ++*fallbacks;
    PairDistance touch;
    touch.distance_m = 0.0;
    touch.p_a = touch.p_b = 0.5 * (a.X.translation() + b.X.translation());
    return touch;
  }
  // MPR's depth and normal, refined towards the minimum overlap. Not EPA (FCL's signed distance): in
  // FCL 0.7 it aborts on an assertion (ComputeVisiblePatch: isOutsidePolytopeFace) for touching boxes
  // and for some penetrating capsule-cylinder pairs, and throws for others; an abort cannot be caught.
  Eigen::Vector3d u = mpr.normal;
  double depth = mpr.depth;
  RefineDepth(a, b, &u, &depth);
  // Witness points: a moved out by the depth (plus a hair) touches b; GJK gives the touching pair.
  constexpr double kHair = 1e-7;
  FclSolid moved = a;
  moved.X.translation() -= (depth + kHair) * u;
  PairDistance touch;
  if (ApartQuery(moved, b, np, fcl::GST_LIBCCD, np.witness_tolerance_m + kHair, &touch) && touch.distance_m < 10 * kHair + np.witness_tolerance_m) {
    PairDistance d;
    d.distance_m = -depth;
    d.p_a = touch.p_a + (depth + kHair) * u;
    d.p_b = touch.p_b;
    return d;
  }
  MprContact refined = mpr;
  refined.depth = depth;
  refined.normal = u;
  return FromContact(refined);
}

}  // namespace

FclNarrowphase::FclNarrowphase(int gjk_max_iterations, double gjk_tolerance) : gjk_tolerance_m(gjk_tolerance) {
  libccd.max_distance_iterations = static_cast<unsigned int>(std::max(1, gjk_max_iterations));
  libccd.distance_tolerance = gjk_tolerance;
}

std::vector<Eigen::Vector4d> FacePlanes(const std::vector<Eigen::Vector3d>& vertices,
                                        const std::vector<Eigen::Vector3i>& triangles) {
  std::vector<Eigen::Vector4d> planes;
  planes.reserve(triangles.size());
  for (const Eigen::Vector3i& t : triangles) {
    const Eigen::Vector3d& v0 = vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (vertices[static_cast<std::size_t>(t[1])] - v0).cross(vertices[static_cast<std::size_t>(t[2])] - v0);
    if (n.norm() == 0.0) continue;
    const Eigen::Vector3d u = n.normalized();
    const Eigen::Vector4d plane(u.x(), u.y(), u.z(), u.dot(v0));
    const bool seen = std::any_of(planes.begin(), planes.end(), [&](const Eigen::Vector4d& p) {
      return (p.head<3>() - u).norm() < 1e-9 && std::abs(p[3] - plane[3]) < 1e-9;
    });
    if (!seen) planes.push_back(plane);
  }
  return planes;
}

std::vector<Eigen::Vector3d> EdgeDirections(const std::vector<Eigen::Vector3d>& vertices,
                                            const std::vector<Eigen::Vector3i>& triangles) {
  // An edge between two triangles of one plane is a diagonal, not an edge of the polyhedron.
  std::vector<std::pair<std::pair<int, int>, Eigen::Vector3d>> half;  // (edge, normal of its triangle)
  for (const Eigen::Vector3i& t : triangles) {
    const Eigen::Vector3d& v0 = vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (vertices[static_cast<std::size_t>(t[1])] - v0).cross(vertices[static_cast<std::size_t>(t[2])] - v0);
    if (n.norm() == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      half.push_back({{std::min(a, b), std::max(a, b)}, n.normalized()});
    }
  }
  std::sort(half.begin(), half.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<Eigen::Vector3d> directions;
  for (std::size_t i = 0; i < half.size(); ++i) {
    const bool paired = i + 1 < half.size() && half[i + 1].first == half[i].first;
    if (paired && (half[i].second - half[i + 1].second).norm() < 1e-9) {
      ++i;  // coplanar neighbours: a diagonal
      continue;
    }
    const Eigen::Vector3d d = (vertices[static_cast<std::size_t>(half[i].first.second)] -
                               vertices[static_cast<std::size_t>(half[i].first.first)]).normalized();
    const bool seen = std::any_of(directions.begin(), directions.end(),
                                  [&](const Eigen::Vector3d& e) { return e.cross(d).norm() < 1e-9; });
    if (!seen) directions.push_back(d);
    if (paired) ++i;
  }
  return directions;
}

double SurfaceResidual(const FclSolid& s, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = ToLocal(s.X, p_W);
  switch (s.geometry->getNodeType()) {
    case fcl::GEOM_BOX: {
      const auto& box = static_cast<const fcl::Boxd&>(*s.geometry);
      return std::abs(PointBoxSignedDistance(p, 0.5 * box.side));
    }
    case fcl::GEOM_SPHERE: return std::abs(p.norm() - static_cast<const fcl::Sphered&>(*s.geometry).radius);
    case fcl::GEOM_CAPSULE: {
      const auto& c = static_cast<const fcl::Capsuled&>(*s.geometry);
      return std::abs(CapsuleSignedDistance(Capsule{{0, 0, -0.5 * c.lz}, {0, 0, 0.5 * c.lz}, c.radius}, p));
    }
    case fcl::GEOM_CYLINDER: {
      const auto& c = static_cast<const fcl::Cylinderd&>(*s.geometry);
      const double radial = std::hypot(p.x(), p.y()) - c.radius, axial = std::abs(p.z()) - 0.5 * c.lz;
      const double outside = std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
      return std::abs(outside > 0.0 ? outside : std::max(radial, axial));
    }
    case fcl::GEOM_CONVEX: {
      if (!s.planes || s.planes->empty()) return kNaN;
      double worst = -std::numeric_limits<double>::infinity();
      for (const Eigen::Vector4d& h : *s.planes) worst = std::max(worst, h.head<3>().dot(p) - h[3]);
      return std::abs(worst);
    }
    default: return kNaN;
  }
}

PairDistance GuardedDistance(const FclSolid& a, const FclSolid& b, FclNarrowphase& np, int* fallbacks) {
  const double tol = np.witness_tolerance_m;
  PairDistance first;
  RunDistance(a, b, np, fcl::GST_LIBCCD, &first);
  if (first.distance_m > 0.0) {
    const bool consistent = AcceptApart(a, b, tol, &first);
    if (consistent && SupportedAtWitnesses(a, b, first, tol)) return first;
    // "Apart" with points off the surfaces (e.g. GJK stopped by its iteration cap), or on them but not the
    // closest pair: ask FCL's own GJK.
    ++*fallbacks;
    PairDistance second;
    const bool second_consistent = ApartQuery(a, b, np, fcl::GST_INDEP, tol, &second);
    if (second_consistent && SupportedAtWitnesses(a, b, second, tol)) return second;
    if (consistent || second_consistent) {
      // Both GJKs stopped short of the closest pair (a polytope corner exactly facing a face): refine the
      // better answer by our own support-point descent.
      PairDistance best = consistent && (!second_consistent || first.distance_m <= second.distance_m) ? first : second;
      if (RefineApart(a, b, tol, &best)) return best;
    }
  }
  if (!IsBvh(a) && !IsBvh(b)) return ConvexOverlap(a, b, np, fallbacks);
  if (IsBvh(a) && a.hull && !IsBvh(b)) {
    FclSolid hull{a.hull, a.X, a.hull_planes, a.hull_edges, nullptr, nullptr, nullptr};
    const PairDistance by_hull = ConvexOverlap(hull, b, np, fallbacks);
    // The hull contains the mesh: apart by its measure means the mesh is at least as far; touching
    // then is the honest figure when the mesh's own query found contact.
    if (by_hull.distance_m > 0.0) {
      PairDistance touch = by_hull;
      touch.distance_m = 0.0;
      return touch;
    }
    return by_hull;
  }
  // A mesh against a mesh (or a shape against a mesh obstacle): the deepest triangle contact.
  const MprContact contact = Collide(a, b, np.libccd, 64);
  if (contact.colliding) return FromContact(contact);
  PairDistance touch;
  touch.distance_m = 0.0;
  touch.p_a = first.p_a;
  touch.p_b = first.p_b;
  return touch;
}

}  // namespace srsplan::internal
