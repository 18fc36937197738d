#include "planner/constrained/srs_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srsplan::planner {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

double Wrap(double a) {
  const double w = std::remainder(a, 2.0 * M_PI);
  return w >= M_PI ? w - 2.0 * M_PI : w;
}

Mat3 Rz(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

// Two unit vectors completing d (unit) to a right-handed orthonormal basis (e1, e2, d).
void Complement(const Vec3& d, Vec3* e1, Vec3* e2) {
  const Vec3 seed = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  *e1 = (seed - seed.dot(d) * d).normalized();
  *e2 = d.cross(*e1);
}

// Radius and azimuth bounds of an axis-aligned rectangle [lo, hi] of the plane about its origin: the
// radius from the nearest to the farthest point; the azimuth a whole turn when the rectangle holds the
// origin, else the interval its corners span (shorter than half a turn), centred on its centre's azimuth.
struct PolarBounds {
  double r_lo{0}, r_hi{0};
  bool full_turn{true};
  double a_lo{-M_PI}, a_hi{M_PI};
};
PolarBounds PolarOfRectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  PolarBounds b;
  const Eigen::Vector2d nearest(std::clamp(0.0, lo.x(), hi.x()), std::clamp(0.0, lo.y(), hi.y()));
  b.r_lo = nearest.norm();
  for (double x : {lo.x(), hi.x()}) {
    for (double y : {lo.y(), hi.y()}) b.r_hi = std::max(b.r_hi, std::hypot(x, y));
  }
  if (b.r_lo <= 0.0) return b;
  b.full_turn = false;
  const Eigen::Vector2d c = 0.5 * (lo + hi);
  const double centre = std::atan2(c.y(), c.x());
  double rel_lo = 0, rel_hi = 0;
  for (double x : {lo.x(), hi.x()}) {
    for (double y : {lo.y(), hi.y()}) {
      const double rel = Wrap(std::atan2(y, x) - centre);
      rel_lo = std::min(rel_lo, rel);
      rel_hi = std::max(rel_hi, rel);
    }
  }
  b.a_lo = centre + rel_lo;
  b.a_hi = centre + rel_hi;
  return b;
}

}  // namespace

SrsChart::SrsChart(const SrsSolver& solver, const ToolConstraintFunction& f, const SrsBranch& branch,
                   const Eigen::VectorXd& theta_init, const std::optional<ToolRegion>& region,
                   const std::vector<Eigen::VectorXd>& ends, const SrsChartOptions& options)
    : solver_(solver), f_(f), branch_(branch), theta_init_(theta_init), options_(options) {
  ik_options_.position_tolerance_m = options_.ik_tolerance;
  ik_options_.rotation_tolerance_rad = options_.ik_tolerance;
  const SrsStructure& s = solver_.structure();
  X_BC_ = s.X_BC;
  X_CB_ = X_BC_.inverse();
  const ToolConstraintSpec& spec = f_.spec();
  X_ET_ = spec.X_TE.inverse();
  reach_m_ = s.l2 + s.l3 + s.l4 + (s.X_7T * spec.X_TE).translation().norm();
  const Mat3 R_CB = X_CB_.linear();
  const Vec3 z = Vec3::UnitZ();
  const double w_len = options_.length_weight_rad_per_m;
  auto add = [&](const char* name, ChartCoordinateKind kind, double weight) {
    coordinates_.push_back({name, kind, 0.0, 0.0, weight});
    slots_.push_back(size_);
    size_ += kind == ChartCoordinateKind::kQuaternion ? 4 : 1;
    return static_cast<int>(coordinates_.size()) - 1;
  };

  if (spec.line) {
    position_ = PositionChart::kLine;
    origin_C_ = X_CB_ * spec.line->point_B;
    e1_C_ = (R_CB * spec.line->direction_B).normalized();
    i_t_ = add("t_m", ChartCoordinateKind::kLength, w_len);
  } else if (spec.plane) {
    Vec3 n = (R_CB * spec.plane->normal_B).normalized();
    const Vec3 p0 = X_CB_ * spec.plane->point_B;
    if (std::abs(n.z()) >= std::cos(M_PI / 4)) {
      position_ = PositionChart::kPolarInPlane;
      if (n.z() < 0) n = -n;
      origin_C_ = Vec3(0, 0, n.dot(p0) / n.z());  // where joint 1's axis meets the plane
      e1_C_ = (Vec3::UnitX() - Vec3::UnitX().dot(n) * n).normalized();
      e2_C_ = n.cross(e1_C_);
      has_azimuth_ = true;
      i_radius_ = add("radius_m", ChartCoordinateKind::kLength, w_len);
      coordinates_.back().radial = true;
      i_azimuth_ = add("azimuth_rad", ChartCoordinateKind::kAngle, 1.0);
    } else {
      position_ = PositionChart::kCartesianInPlane;
      const Vec3 P2(0, 0, s.l1);
      origin_C_ = P2 - n.dot(P2 - p0) * n;  // the shoulder's foot on the plane
      e2_C_ = (z - z.dot(n) * n).normalized();
      e1_C_ = e2_C_.cross(n);
      i_u_ = add("u_m", ChartCoordinateKind::kLength, w_len);
      i_v_ = add("v_m", ChartCoordinateKind::kLength, w_len);
    }
  } else {
    position_ = PositionChart::kCylindrical;
    has_azimuth_ = true;
    i_radius_ = add("radius_m", ChartCoordinateKind::kLength, w_len);
      coordinates_.back().radial = true;
    i_azimuth_ = add("azimuth_rad", ChartCoordinateKind::kAngle, 1.0);
    i_height_ = add("height_m", ChartCoordinateKind::kLength, w_len);
  }

  if (spec.orientation_B) {
    rotation_ = RotationChart::kFixed;
    R_held_C_ = R_CB * *spec.orientation_B;
  } else if (spec.axis_B) {
    rotation_ = RotationChart::kRoll;
    const Vec3 a = (R_CB * *spec.axis_B).normalized();
    Vec3 e1, e2;
    Complement(a, &e1, &e2);
    R_align_C_.col(0) = e1;
    R_align_C_.col(1) = e2;
    R_align_C_.col(2) = a;
    // Turning joint 1 by d turns the tool about C's z by d: about the held axis +-z that is a roll of +-d.
    if (has_azimuth_ && std::abs(a.z()) >= 0.5) roll_azimuth_factor_ = a.z() > 0 ? 1 : -1;
    i_roll_ = add("roll_rad", ChartCoordinateKind::kAngle, 1.0);
  } else {
    rotation_ = RotationChart::kFree;
    i_rot_ = add("rotation", ChartCoordinateKind::kQuaternion, 1.0);
  }
  i_swivel_ = add("swivel_rad", ChartCoordinateKind::kAngle, 1.0);
  ComputeBounds(region, ends);
}

SrsChart::Workspace SrsChart::MakeWorkspace() const {
  Workspace ws;
  ws.ik = solver_.MakeWorkspace();
  ws.result.q = Eigen::VectorXd::Zero(7);
  return ws;
}

int SrsChart::dimension() const {
  int d = 0;
  for (const auto& c : coordinates_) d += c.kind == ChartCoordinateKind::kQuaternion ? 3 : 1;
  return d;
}

const char* SrsChart::position_chart() const {
  switch (position_) {
    case PositionChart::kCylindrical: return "cylindrical";
    case PositionChart::kPolarInPlane: return "polar in plane";
    case PositionChart::kCartesianInPlane: return "cartesian in plane";
    case PositionChart::kLine: return "line";
  }
  return "unknown";
}

void SrsChart::ComputeBounds(const std::optional<ToolRegion>& region, const std::vector<Eigen::VectorXd>& ends) {
  const SrsStructure& s = solver_.structure();
  const Vec3 P2(0, 0, s.l1);
  const double R = reach_m_;
  auto set = [&](int i, double lo, double hi) {
    if (i < 0) return;
    auto& c = coordinates_[static_cast<std::size_t>(i)];
    c.lower = lo;
    c.upper = std::max(lo, hi);
  };
  // The region's corners in C.
  std::vector<Vec3> corners;
  if (region) {
    for (int k = 0; k < 8; ++k) {
      const Vec3 p((k & 1) ? region->max_B.x() : region->min_B.x(), (k & 2) ? region->max_B.y() : region->min_B.y(),
                   (k & 4) ? region->max_B.z() : region->min_B.z());
      corners.push_back(X_CB_ * p);
    }
  }
  auto polar = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    const PolarBounds b = PolarOfRectangle(lo, hi);
    set(i_radius_, b.r_lo, b.r_hi);
    if (!b.full_turn) {
      auto& a = coordinates_[static_cast<std::size_t>(i_azimuth_)];
      a.kind = ChartCoordinateKind::kBoundedAngle;
      set(i_azimuth_, b.a_lo, b.a_hi);
    }
  };
  auto plane_rectangle = [&](Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
    *lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    *hi = -*lo;
    for (const Vec3& p : corners) {
      const Eigen::Vector2d uv((p - origin_C_).dot(e1_C_), (p - origin_C_).dot(e2_C_));
      *lo = lo->cwiseMin(uv);
      *hi = hi->cwiseMax(uv);
    }
  };
  switch (position_) {
    case PositionChart::kCylindrical:
      if (region) {
        Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Vec3& p : corners) {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        polar(lo.head<2>(), hi.head<2>());
        set(i_height_, std::max(lo.z(), P2.z() - R), std::min(hi.z(), P2.z() + R));
      } else {
        set(i_radius_, 0.0, R);
        set(i_height_, P2.z() - R, P2.z() + R);
      }
      break;
    case PositionChart::kPolarInPlane:
      if (region) {
        Eigen::Vector2d lo, hi;
        plane_rectangle(&lo, &hi);
        polar(lo, hi);
      } else {
        set(i_radius_, 0.0, (P2 - origin_C_).norm() + R);
      }
      break;
    case PositionChart::kCartesianInPlane:
      if (region) {
        Eigen::Vector2d lo, hi;
        plane_rectangle(&lo, &hi);
        set(i_u_, lo.x(), hi.x());
        set(i_v_, lo.y(), hi.y());
      } else {
        set(i_u_, -R, R);
        set(i_v_, -R, R);
      }
      break;
    case PositionChart::kLine: {
      const double t_shoulder = (P2 - origin_C_).dot(e1_C_);
      double lo = t_shoulder - R, hi = t_shoulder + R;
      if (region) {
        // The chord of the line through the box (slab method in B), as ToolConstraintFunction::SamplePose.
        const Vec3 o = X_BC_ * origin_C_, d = X_BC_.linear() * e1_C_;
        double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3; ++i) {
          if (std::abs(d[i]) < 1e-12) continue;
          double a = (region->min_B[i] - o[i]) / d[i], b = (region->max_B[i] - o[i]) / d[i];
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        }
        if (t0 < t1) {
          lo = std::max(lo, t0);
          hi = std::min(hi, t1);
        }
      }
      set(i_t_, lo, hi);
      break;
    }
  }
  // Widened to hold the ends.
  std::vector<double> x(static_cast<std::size_t>(size_));
  for (const Eigen::VectorXd& q : ends) {
    CoordinatesOf(q, x.data());
    for (std::size_t i = 0; i < coordinates_.size(); ++i) {
      auto& c = coordinates_[i];
      if (c.kind != ChartCoordinateKind::kLength && c.kind != ChartCoordinateKind::kBoundedAngle) continue;
      const double v = x[static_cast<std::size_t>(slots_[i])];
      c.lower = std::min(c.lower, v);
      c.upper = std::max(c.upper, v);
    }
  }
  if (i_radius_ >= 0) coordinates_[static_cast<std::size_t>(i_radius_)].lower =
      std::max(0.0, coordinates_[static_cast<std::size_t>(i_radius_)].lower);
  // The swivel band: the shorter arc holding the ends' swivels, widened.
  if (!ends.empty()) {
    const double s0 = solver_.SwivelAngle(ends.front());
    double lo = 0.0, hi = 0.0;
    for (const Eigen::VectorXd& q : ends) {
      const double d = Wrap(solver_.SwivelAngle(q) - s0);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    swivel_centre_ = Wrap(s0 + 0.5 * (lo + hi));
    swivel_half_width_ = std::min(M_PI, 0.5 * (hi - lo) + options_.swivel_band_margin_rad);
  }
}

Eigen::Isometry3d SrsChart::ToolPose(const double* x) const {
  Vec3 p = Vec3::Zero();
  double azimuth = 0.0;
  switch (position_) {
    case PositionChart::kCylindrical: {
      const double r = x[slot(i_radius_)];
      azimuth = x[slot(i_azimuth_)];
      p = Vec3(r * std::cos(azimuth), r * std::sin(azimuth), x[slot(i_height_)]);
      break;
    }
    case PositionChart::kPolarInPlane: {
      const double r = x[slot(i_radius_)];
      azimuth = x[slot(i_azimuth_)];
      p = origin_C_ + r * (std::cos(azimuth) * e1_C_ + std::sin(azimuth) * e2_C_);
      break;
    }
    case PositionChart::kCartesianInPlane:
      p = origin_C_ + x[slot(i_u_)] * e1_C_ + x[slot(i_v_)] * e2_C_;
      break;
    case PositionChart::kLine:
      p = origin_C_ + x[slot(i_t_)] * e1_C_;
      break;
  }
  Mat3 R = Mat3::Identity();
  switch (rotation_) {
    case RotationChart::kFixed: R = R_held_C_; break;
    case RotationChart::kRoll: R = R_align_C_ * Rz(x[slot(i_roll_)] + roll_azimuth_factor_ * azimuth); break;
    case RotationChart::kFree: {
      const double* w = x + slot(i_rot_);
      const Mat3 R_rel = Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized().toRotationMatrix();
      R = has_azimuth_ ? Mat3(Rz(azimuth) * R_rel) : R_rel;
      break;
    }
  }
  Eigen::Isometry3d X_CE = Eigen::Isometry3d::Identity();
  X_CE.linear() = R;
  X_CE.translation() = p;
  return X_BC_ * X_CE;
}

void SrsChart::CoordinatesOf(const Eigen::Ref<const Eigen::VectorXd>& q, double* x) const {
  const Eigen::Isometry3d X_CE = X_CB_ * f_.ToolPose(q);
  const Vec3 p = X_CE.translation();
  const Mat3 R = X_CE.linear();
  double azimuth = 0.0;
  auto set_azimuth = [&](double a) {
    const auto& c = coordinates_[static_cast<std::size_t>(i_azimuth_)];
    if (c.kind == ChartCoordinateKind::kBoundedAngle) {
      const double centre = 0.5 * (c.lower + c.upper);
      a = centre + Wrap(a - centre);
    } else {
      a = Wrap(a);
    }
    x[slot(i_azimuth_)] = a;
    azimuth = a;
  };
  switch (position_) {
    case PositionChart::kCylindrical:
      x[slot(i_radius_)] = std::hypot(p.x(), p.y());
      set_azimuth(std::atan2(p.y(), p.x()));
      x[slot(i_height_)] = p.z();
      break;
    case PositionChart::kPolarInPlane: {
      const Vec3 d = p - origin_C_;
      x[slot(i_radius_)] = std::hypot(d.dot(e1_C_), d.dot(e2_C_));
      set_azimuth(std::atan2(d.dot(e2_C_), d.dot(e1_C_)));
      break;
    }
    case PositionChart::kCartesianInPlane:
      x[slot(i_u_)] = (p - origin_C_).dot(e1_C_);
      x[slot(i_v_)] = (p - origin_C_).dot(e2_C_);
      break;
    case PositionChart::kLine:
      x[slot(i_t_)] = (p - origin_C_).dot(e1_C_);
      break;
  }
  switch (rotation_) {
    case RotationChart::kFixed: break;
    case RotationChart::kRoll: {
      const Mat3 M = R_align_C_.transpose() * R;  // = Rz(roll + k azimuth) on the constraint
      x[slot(i_roll_)] = Wrap(std::atan2(M(1, 0), M(0, 0)) - roll_azimuth_factor_ * azimuth);
      break;
    }
    case RotationChart::kFree: {
      const Mat3 R_rel = has_azimuth_ ? Mat3(Rz(-azimuth) * R) : R;
      Eigen::Quaterniond w(R_rel);
      if (w.w() < 0) w.coeffs() = -w.coeffs();
      double* o = x + slot(i_rot_);
      o[0] = w.w();
      o[1] = w.x();
      o[2] = w.y();
      o[3] = w.z();
      break;
    }
  }
  x[slot(i_swivel_)] = Wrap(solver_.SwivelAngle(q));
}

bool SrsChart::Solve(const double* x, Workspace& workspace, Eigen::Ref<Eigen::VectorXd> q) const {
  const Eigen::Isometry3d X_BT = ToolPose(x) * X_ET_;
  solver_.SolveOnBranch(X_BT, x[slot(i_swivel_)], branch_, theta_init_, ik_options_, *workspace.ik, &workspace.result);
  if (!workspace.result.solved() || !solver_.model().WithinLimits(workspace.result.q)) return false;
  q = workspace.result.q;
  return true;
}

double SrsChart::Distance(const double* a, const double* b) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const ChartCoordinate& c = coordinates_[i];
    const int k = slots_[i];
    double d = 0.0;
    switch (c.kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle: d = b[k] - a[k]; break;
      case ChartCoordinateKind::kAngle: d = Wrap(b[k] - a[k]); break;
      case ChartCoordinateKind::kQuaternion: {
        const double dot = std::abs(a[k] * b[k] + a[k + 1] * b[k + 1] + a[k + 2] * b[k + 2] + a[k + 3] * b[k + 3]);
        d = 2.0 * std::acos(std::min(1.0, dot));
        break;
      }
    }
    sum += c.weight * c.weight * d * d;
  }
  return std::sqrt(sum);
}

void SrsChart::Interpolate(const double* a, const double* b, double t, double* out) const {
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const ChartCoordinate& c = coordinates_[i];
    const int k = slots_[i];
    switch (c.kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle: out[k] = a[k] + t * (b[k] - a[k]); break;
      case ChartCoordinateKind::kAngle: out[k] = Wrap(a[k] + t * Wrap(b[k] - a[k])); break;
      case ChartCoordinateKind::kQuaternion: {
        const Eigen::Quaterniond qa(a[k], a[k + 1], a[k + 2], a[k + 3]), qb(b[k], b[k + 1], b[k + 2], b[k + 3]);
        const Eigen::Quaterniond w = qa.slerp(t, qb);
        out[k] = w.w();
        out[k + 1] = w.x();
        out[k + 2] = w.y();
        out[k + 3] = w.z();
        break;
      }
    }
  }
}

void SrsChart::EnforceBounds(double* x) const {
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const ChartCoordinate& c = coordinates_[i];
    const int k = slots_[i];
    switch (c.kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle: x[k] = std::clamp(x[k], c.lower, c.upper); break;
      case ChartCoordinateKind::kAngle: x[k] = Wrap(x[k]); break;
      case ChartCoordinateKind::kQuaternion: {
        const double n = std::sqrt(x[k] * x[k] + x[k + 1] * x[k + 1] + x[k + 2] * x[k + 2] + x[k + 3] * x[k + 3]);
        if (!(n > 1e-12)) {
          x[k] = 1.0;
          x[k + 1] = x[k + 2] = x[k + 3] = 0.0;
        } else {
          for (int j = 0; j < 4; ++j) x[k + j] /= n;
        }
        break;
      }
    }
  }
}

bool SrsChart::SatisfiesBounds(const double* x) const {
  constexpr double kEps = 1e-12;
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const ChartCoordinate& c = coordinates_[i];
    const int k = slots_[i];
    switch (c.kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle:
        if (!(x[k] >= c.lower - kEps && x[k] <= c.upper + kEps)) return false;
        break;
      case ChartCoordinateKind::kAngle:
        if (!(x[k] >= -M_PI - kEps && x[k] <= M_PI + kEps)) return false;
        break;
      case ChartCoordinateKind::kQuaternion: {
        const double n2 = x[k] * x[k] + x[k + 1] * x[k + 1] + x[k + 2] * x[k + 2] + x[k + 3] * x[k + 3];
        if (!(std::abs(n2 - 1.0) < 1e-9)) return false;
        break;
      }
    }
  }
  return true;
}

double SrsChart::MaximumExtent() const {
  double sum = 0.0;
  for (const ChartCoordinate& c : coordinates_) {
    double e = 0.0;
    switch (c.kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle: e = c.upper - c.lower; break;
      case ChartCoordinateKind::kAngle:
      case ChartCoordinateKind::kQuaternion: e = M_PI; break;
    }
    sum += c.weight * c.weight * e * e;
  }
  return std::sqrt(sum);
}

double SrsChart::Measure() const {
  double m = 1.0;
  for (const ChartCoordinate& c : coordinates_) {
    switch (c.kind) {
      case ChartCoordinateKind::kLength:
      case ChartCoordinateKind::kBoundedAngle: m *= c.weight * (c.upper - c.lower); break;
      case ChartCoordinateKind::kAngle: m *= c.weight * 2.0 * M_PI; break;
      case ChartCoordinateKind::kQuaternion: m *= c.weight * c.weight * c.weight * M_PI * M_PI; break;
    }
  }
  return m;
}

ChartWalk WalkChartMotion(const SrsChart& chart, const double* a, const double* b, double step_rad, bool check,
                          ChartMotionStates& states, double* scratch, std::vector<Eigen::VectorXd>* out,
                          double max_length_rad) {
  using Joints = Eigen::Matrix<double, 7, 1>;
  ChartWalk walk;
  Joints previous, q, q_b;
  if (!states.Solve(a, 0, previous) || (check && !states.Valid(a, 0, previous))) return walk;
  const bool b_solved = states.Solve(b, 1, q_b);
  const double span = b_solved ? (q_b - previous).cwiseAbs().maxCoeff() : chart.Distance(a, b);
  double dt = span > 0.0 ? std::min(1.0, 0.9 * step_rad / span) : 1.0;
  double t = 0.0;
  while (t < 1.0) {
    const double t1 = std::min(1.0, t + dt);
    const bool end = t1 >= 1.0;
    const double* x = b;
    if (end) {
      if (!b_solved) break;
      q = q_b;
    } else {
      chart.Interpolate(a, b, t1, scratch);
      x = scratch;
      if (!states.Solve(x, -1, q)) break;
    }
    const double ratio = (q - previous).cwiseAbs().maxCoeff() / step_rad;
    if (ratio > 1.0) {
      dt *= std::max(0.1, 0.9 / ratio);
      if (dt < 1e-9) {
        walk.continuous = false;
        break;
      }
      continue;
    }
    const double length = walk.joint_length_rad + (q - previous).norm();
    if (length > max_length_rad) break;
    if (check && !states.Valid(x, end ? 1 : -1, q)) break;
    t = t1;
    walk.joint_length_rad = length;
    ++walk.states;
    previous = q;
    if (out) out->push_back(q);
    dt = std::min(1.0, dt * std::min(2.0, 0.9 / std::max(ratio, 1e-3)));
  }
  walk.t_valid = t;
  walk.valid = t >= 1.0;
  return walk;
}

}  // namespace srsplan::planner
