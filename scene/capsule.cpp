#include "scene/capsule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace srsplan {
namespace {

struct Circle {
  Eigen::Vector2d c{Eigen::Vector2d::Zero()};
  double r{0.0};
  bool Contains(const Eigen::Vector2d& p) const { return (p - c).norm() <= r * (1.0 + 1e-12) + 1e-15; }
};

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the corners of the 2-D convex hull (collinear points dropped).
std::vector<Eigen::Vector2d> Hull2d(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

Circle FromTwo(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return {0.5 * (a + b), 0.5 * (a - b).norm()}; }

Circle FromThree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-300) {
    // Collinear: the circle on the two furthest apart.
    Circle best = FromTwo(a, b);
    for (const Circle& x : {FromTwo(a, c), FromTwo(b, c)}) {
      if (x.r > best.r) best = x;
    }
    return best;
  }
  const Eigen::Vector2d u((ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm()) / d,
                          (ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / d);
  return {a + u, u.norm()};
}

// Smallest enclosing circle by the incremental algorithm (Welzl's recursion unrolled), deterministic:
// the points are taken in the order given (the 2-D hull's corners, usually few).
Circle SmallestEnclosingCircle(const std::vector<Eigen::Vector2d>& p) {
  Circle c{p.front(), 0.0};
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (c.Contains(p[i])) continue;
    c = {p[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (c.Contains(p[j])) continue;
      c = FromTwo(p[i], p[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (!c.Contains(p[k])) c = FromThree(p[i], p[j], p[k]);
      }
    }
  }
  return c;
}

struct Ends {
  double t_a{0.0}, t_b{0.0};
};

// Shortest segment [t_a, t_b] on the axis so that every (rho_i, t_i) is within r of it.
Ends EndsFor(double r, const std::vector<double>& rho, const std::vector<double>& t) {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double h = std::sqrt(std::max(0.0, r * r - rho[i] * rho[i]));
    lo = std::min(lo, t[i] + h);
    hi = std::max(hi, t[i] - h);
  }
  if (lo <= hi) return {lo, hi};
  const double mid = 0.5 * (lo + hi);
  return {mid, mid};
}

double Volume(double r, const std::vector<double>& rho, const std::vector<double>& t) {
  const Ends e = EndsFor(r, rho, t);
  return M_PI * r * r * (e.t_b - e.t_a) + 4.0 / 3.0 * M_PI * r * r * r;
}

}  // namespace

double CapsuleSignedDistance(const Capsule& capsule, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = capsule.b_m - capsule.a_m;
  const double dd = d.squaredNorm();
  const double s = dd > 0.0 ? std::clamp((p - capsule.a_m).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (capsule.a_m + s * d)).norm() - capsule.radius_m;
}

Capsule FitCapsule(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& axis) {
  if (points.empty()) throw std::invalid_argument("capsule fit: no points");
  if (!(axis.allFinite() && axis.norm() > 1e-12)) throw std::invalid_argument("capsule fit: zero axis");
  const Eigen::Vector3d u = axis.normalized();
  const Eigen::Vector3d e1 = u.unitOrthogonal();
  const Eigen::Vector3d e2 = u.cross(e1);
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("capsule fit: a point is not finite");
    xy.emplace_back(p.dot(e1), p.dot(e2));
  }
  const Circle circle = SmallestEnclosingCircle(Hull2d(xy));

  std::vector<double> rho(points.size()), t(points.size());
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min, rho_max = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    rho[i] = (xy[i] - circle.c).norm();
    t[i] = points[i].dot(u);
    rho_max = std::max(rho_max, rho[i]);
    t_min = std::min(t_min, t[i]);
    t_max = std::max(t_max, t[i]);
  }
  // Beyond the radius of the sphere about the middle of the axial extent that holds every point, the
  // segment has shrunk to a point and the volume only grows.
  const double r_max = std::max(rho_max, std::hypot(rho_max, 0.5 * (t_max - t_min)));
  constexpr int kScan = 256;
  double best_r = rho_max, best_v = Volume(rho_max, rho, t);
  int best_k = 0;
  for (int k = 1; k <= kScan; ++k) {
    const double r = rho_max + (r_max - rho_max) * k / kScan;
    const double v = Volume(r, rho, t);
    if (v < best_v) {
      best_v = v;
      best_r = r;
      best_k = k;
    }
  }
  double lo = rho_max + (r_max - rho_max) * std::max(0, best_k - 1) / kScan;
  double hi = rho_max + (r_max - rho_max) * std::min(kScan, best_k + 1) / kScan;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = Volume(x1, rho, t), f2 = Volume(x2, rho, t);
  for (int it = 0; it < 100 && hi - lo > 1e-15 * (1.0 + r_max); ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = Volume(x1, rho, t);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = Volume(x2, rho, t);
    }
  }
  for (double r : {x1, x2}) {
    const double v = Volume(r, rho, t);
    if (v < best_v) {
      best_v = v;
      best_r = r;
    }
  }
  const Ends ends = EndsFor(best_r, rho, t);
  const Eigen::Vector3d offset = circle.c.x() * e1 + circle.c.y() * e2;
  return {offset + ends.t_a * u, offset + ends.t_b * u, best_r};
}

}  // namespace srsplan
