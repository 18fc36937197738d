#include "scene/primitive_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace srsplan {
namespace {

double Clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }

// Any unit vector perpendicular to v (v != 0), or +z for v == 0.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v) {
  return v.squaredNorm() > 0.0 ? Eigen::Vector3d(v.unitOrthogonal()) : Eigen::Vector3d::UnitZ();
}

struct SegmentBoxClosest {
  double distance2{0.0};
  Eigen::Vector3d p_segment, p_box;  // in the box frame
};

// Minimum of the squared distance from the segment p0 + t (p1 - p0), t in [0, 1], to the box. Along the
// segment the squared distance is a sum over the axes of (x_i(t) - h_i)^2 outside a slab and 0 inside,
// a convex piecewise quadratic whose pieces end where the segment crosses a face plane.
SegmentBoxClosest ClosestSegmentBox(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& h) {
  const Eigen::Vector3d d = p1 - p0;
  std::array<double, 8> breaks{};
  int n = 0;
  breaks[static_cast<std::size_t>(n++)] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double face : {-h[i], h[i]}) {
      const double t = (face - p0[i]) / d[i];
      if (t > 0.0 && t < 1.0) breaks[static_cast<std::size_t>(n++)] = t;
    }
  }
  breaks[static_cast<std::size_t>(n++)] = 1.0;
  for (int i = 1; i < n; ++i) {  // insertion sort of at most 8 values
    for (int j = i; j > 0 && breaks[static_cast<std::size_t>(j)] < breaks[static_cast<std::size_t>(j - 1)]; --j) {
      std::swap(breaks[static_cast<std::size_t>(j)], breaks[static_cast<std::size_t>(j - 1)]);
    }
  }
  SegmentBoxClosest best;
  best.distance2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    const double lo = breaks[k], hi = breaks[k + 1];
    const double mid = 0.5 * (lo + hi);
    // On this piece each axis is either inside its slab or beyond one fixed face.
    double A = 0.0, B = 0.0;
    int active = 0;
    for (int i = 0; i < 3; ++i) {
      const double x = p0[i] + mid * d[i];
      double face;
      if (x > h[i]) face = h[i];
      else if (x < -h[i]) face = -h[i];
      else continue;
      A += d[i] * d[i];
      B += 2.0 * d[i] * (p0[i] - face);
      ++active;
    }
    if (active == 0) {
      // The piece lies inside the box (exactly, not up to the rounding of its end points).
      best.distance2 = 0.0;
      best.p_segment = p0 + mid * d;
      best.p_box = best.p_segment.cwiseMax(-h).cwiseMin(h);
      return best;
    }
    const double t = A > 0.0 ? std::min(hi, std::max(lo, -B / (2.0 * A))) : lo;
    const Eigen::Vector3d p = p0 + t * d;
    const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
    const double dist2 = (p - q).squaredNorm();
    if (dist2 < best.distance2) {
      best.distance2 = dist2;
      best.p_segment = p;
      best.p_box = q;
    }
  }
  return best;
}

// Signed-distance result from the closest points of two cores (segment or point) that are apart by
// `dist` > 0 along n = (pa - pb) / dist, after growing them by radius_a and radius_b.
PairDistance FromCores(const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, double radius_a, double radius_b,
                       const Eigen::Vector3d& n, double dist) {
  PairDistance r;
  r.distance_m = dist - radius_a - radius_b;
  r.p_a = pa - radius_a * n;
  r.p_b = pb + radius_b * n;
  return r;
}

}  // namespace

Eigen::Vector2d ClosestSegmentParameters(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a == 0.0 && e == 0.0) return {0.0, 0.0};
  if (a == 0.0) return {0.0, Clamp01(f / e)};
  const double c = d1.dot(r);
  if (e == 0.0) return {Clamp01(-c / a), 0.0};
  const double b = d1.dot(d2);
  const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
  double s = denom > 1e-14 * a * e ? Clamp01((b * f - c * e) / denom) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = Clamp01(-c / a);
  } else if (t > 1.0) {
    t = 1.0;
    s = Clamp01((b - c) / a);
  }
  return {s, t};
}

double PointBoxSignedDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : q.maxCoeff();
}

PairDistance CapsuleBoxDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& half) {
  const Eigen::Matrix3d& R = X_WO.linear();
  const Eigen::Vector3d p0 = R.transpose() * (a0 - X_WO.translation());
  const Eigen::Vector3d p1 = R.transpose() * (a1 - X_WO.translation());
  const SegmentBoxClosest c = ClosestSegmentBox(p0, p1, half);
  if (c.distance2 > 0.0) {
    const double dist = std::sqrt(c.distance2);
    const Eigen::Vector3d n = (c.p_segment - c.p_box) / dist;
    const PairDistance local = FromCores(c.p_segment, c.p_box, radius_a, 0.0, n, dist);
    return {local.distance_m, X_WO * local.p_a, X_WO * local.p_b};
  }
  // The segment touches or crosses the box: the smallest overlap over the separating axes.
  const Eigen::Vector3d d = p1 - p0;
  double depth = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  auto try_axis = [&](const Eigen::Vector3d& u) {
    const double rb = half.dot(u.cwiseAbs());
    const double s0 = u.dot(p0), s1 = u.dot(p1);
    const double up = rb - std::min(s0, s1);    // push the segment out along +u
    const double down = std::max(s0, s1) + rb;  // along -u
    if (up < depth) {
      depth = up;
      n = u;
    }
    if (down < depth) {
      depth = down;
      n = -u;
    }
  };
  for (int i = 0; i < 3; ++i) try_axis(Eigen::Vector3d::Unit(i));
  const double dn = d.norm();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d::Unit(i).cross(d);
    if (u.norm() > 1e-9 * dn) try_axis(u.normalized());
  }
  depth = std::max(depth, 0.0);
  // Witness points: the segment moved out by the depth touches the box; its contact, moved back.
  const SegmentBoxClosest touch = ClosestSegmentBox(p0 + depth * n, p1 + depth * n, half);
  const Eigen::Vector3d p_segment = touch.p_segment - depth * n;
  PairDistance r;
  r.distance_m = -depth - radius_a;
  r.p_a = X_WO * Eigen::Vector3d(p_segment - radius_a * n);
  r.p_b = X_WO * touch.p_box;
  return r;
}

PairDistance CapsuleSphereDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                   const Eigen::Vector3d& c, double radius_b) {
  const Eigen::Vector3d d = a1 - a0;
  const double dd = d.squaredNorm();
  const double s = dd > 0.0 ? Clamp01((c - a0).dot(d) / dd) : 0.0;
  const Eigen::Vector3d p = a0 + s * d;
  const double dist = (p - c).norm();
  const Eigen::Vector3d n = dist > 0.0 ? Eigen::Vector3d((p - c) / dist) : Perpendicular(d);
  return FromCores(p, c, radius_a, radius_b, n, dist);
}

PairDistance CapsuleCapsuleDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                    const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double radius_b) {
  const Eigen::Vector2d st = ClosestSegmentParameters(a0, a1, b0, b1);
  const Eigen::Vector3d pa = a0 + st[0] * (a1 - a0);
  const Eigen::Vector3d pb = b0 + st[1] * (b1 - b0);
  const double dist = (pa - pb).norm();
  Eigen::Vector3d n;
  if (dist > 0.0) {
    n = (pa - pb) / dist;
  } else {
    const Eigen::Vector3d cross = (a1 - a0).cross(b1 - b0);
    n = cross.norm() > 0.0 ? Eigen::Vector3d(cross.normalized()) : Perpendicular(a1 - a0);
  }
  return FromCores(pa, pb, radius_a, radius_b, n, dist);
}

PairDistance CapsuleHalfspaceDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double radius_a,
                                      const Eigen::Isometry3d& X_WO) {
  const Eigen::Vector3d n = X_WO.linear().col(2);
  const double c = n.dot(X_WO.translation());
  const double h0 = n.dot(a0) - c, h1 = n.dot(a1) - c;
  const Eigen::Vector3d e = h0 == h1 ? Eigen::Vector3d(0.5 * (a0 + a1)) : (h0 < h1 ? a0 : a1);
  const double h = std::min(h0, h1);
  PairDistance r;
  r.distance_m = h - radius_a;
  r.p_a = e - radius_a * n;
  r.p_b = e - h * n;
  return r;
}

PairDistance VerticesHalfspaceDistance(const std::vector<Eigen::Vector3d>& vertices_B, const Eigen::Isometry3d& X_WB,
                                       const Eigen::Isometry3d& X_WO) {
  // Heights in the body frame: n_B . v - c_B.
  const Eigen::Vector3d n_W = X_WO.linear().col(2);
  const Eigen::Vector3d n_B = X_WB.linear().transpose() * n_W;
  const double c_B = n_W.dot(X_WO.translation() - X_WB.translation());
  double lowest = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  for (std::size_t i = 0; i < vertices_B.size(); ++i) {
    const double h = n_B.dot(vertices_B[i]) - c_B;
    if (h < lowest) {
      lowest = h;
      best = i;
    }
  }
  PairDistance r;
  r.distance_m = lowest;
  r.p_a = X_WB * vertices_B[best];
  r.p_b = r.p_a - lowest * n_W;
  return r;
}

}  // namespace srsplan
