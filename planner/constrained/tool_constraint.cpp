#include "planner/constrained/tool_constraint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srsplan::planner {
namespace {

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Three rows of a Jacobian with fixed capacity, so products on them need no heap (chains of at most
// kMaxJoints joints; the arms here have 7).
constexpr int kMaxJoints = 16;
using Rows3 = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;

// Two unit vectors completing d (unit) to a right-handed orthonormal basis (e1, e2, d).
void Complement(const Eigen::Vector3d& d, Eigen::Vector3d* e1, Eigen::Vector3d* e2) {
  const Eigen::Vector3d seed = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *e1 = (seed - seed.dot(d) * d).normalized();
  *e2 = d.cross(*e1);
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Rotation vector phi = log(R) (rad), through the quaternion (accurate near 0 and pi).
Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Inverse of the right Jacobian of SO(3) at phi: phi_dot = Jr^-1(phi) omega_body (Sola, Deray and
// Atchuthan, "A micro Lie theory", Eq. 144).
Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d S = Skew(phi);
  double c;
  if (theta < 1e-4) {
    c = 1.0 / 12.0 + theta * theta / 720.0;
  } else {
    c = 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  }
  return Eigen::Matrix3d::Identity() + 0.5 * S + c * S * S;
}

}  // namespace

std::optional<std::string> ValidateToolConstraint(const ToolConstraintSpec& spec) {
  if (!spec.axis_B && !spec.orientation_B && !spec.plane && !spec.line) {
    return std::string("constraint: expected at least one of axis, orientation, plane, line");
  }
  if (spec.axis_B && spec.orientation_B) return std::string("orientation: cannot be combined with axis");
  if (spec.plane && spec.line) return std::string("line: cannot be combined with plane");
  if (spec.axis_B && (!Finite(*spec.axis_B) || spec.axis_B->norm() < 1e-9)) {
    return std::string("axis: expected a nonzero direction");
  }
  if (spec.orientation_B) {
    const Eigen::Matrix3d& R = *spec.orientation_B;
    if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0) {
      return std::string("orientation: expected a rotation");
    }
  }
  if (spec.plane && (!Finite(spec.plane->point_B) || !Finite(spec.plane->normal_B) ||
                     spec.plane->normal_B.norm() < 1e-9)) {
    return std::string("plane: expected a finite point and a nonzero normal");
  }
  if (spec.line && (!Finite(spec.line->point_B) || !Finite(spec.line->direction_B) ||
                    spec.line->direction_B.norm() < 1e-9)) {
    return std::string("line: expected a finite point and a nonzero direction");
  }
  if (!(spec.tolerance > 0) || !std::isfinite(spec.tolerance)) {
    return std::string("tolerance: expected a positive number");
  }
  return std::nullopt;
}

ToolConstraintFunction::ToolConstraintFunction(const RobotModel& model, const ToolConstraintSpec& spec)
    : model_(model), spec_(spec) {
  if (spec_.axis_B) {
    axis_ = spec_.axis_B->normalized();
    Complement(axis_, &axis_e1_, &axis_e2_);
    rows_ += 2;
  }
  if (spec_.orientation_B) rows_ += 3;
  if (spec_.plane) {
    plane_normal_ = spec_.plane->normal_B.normalized();
    rows_ += 1;
  }
  if (spec_.line) {
    line_dir_ = spec_.line->direction_B.normalized();
    Complement(line_dir_, &line_e1_, &line_e2_);
    rows_ += 2;
  }
}

Eigen::Isometry3d ToolConstraintFunction::ToolPose(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return ForwardKinematics(model_, q) * spec_.X_TE;
}

void ToolConstraintFunction::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> F) const {
  const Eigen::Isometry3d X_BE = ToolPose(q);
  const Eigen::Vector3d z = X_BE.linear().col(2);
  const Eigen::Vector3d p = X_BE.translation();
  int r = 0;
  if (spec_.axis_B) {
    F[r++] = axis_e1_.dot(z);
    F[r++] = axis_e2_.dot(z);
  }
  if (spec_.orientation_B) {
    F.segment<3>(r) = Log(spec_.orientation_B->transpose() * X_BE.linear());
    r += 3;
  }
  if (spec_.plane) F[r++] = plane_normal_.dot(p - spec_.plane->point_B);
  if (spec_.line) {
    const Eigen::Vector3d d = p - spec_.line->point_B;
    F[r++] = line_e1_.dot(d);
    F[r++] = line_e2_.dot(d);
  }
}

void ToolConstraintFunction::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                              Eigen::Ref<Eigen::MatrixXd> J, Jacobian* scratch) const {
  GeometricJacobian(model_, q, scratch);
  const Jacobian& G = *scratch;  // rows 0-2 v of the tip origin, rows 3-5 omega (base frame)
  const Eigen::Isometry3d X_BT = ForwardKinematics(model_, q);
  const Eigen::Isometry3d X_BE = X_BT * spec_.X_TE;
  const Eigen::Vector3d z = X_BE.linear().col(2);
  // v_E = v_T + omega x r with r = p_E - p_T.
  const Eigen::Vector3d r_TE = X_BE.translation() - X_BT.translation();
  const Rows3 Jw = G.bottomRows<3>();
  int r = 0;
  if (spec_.axis_B) {
    // d/dt (e . z) = e . (omega x z) = (z x e) . omega.
    J.row(r++) = z.cross(axis_e1_).transpose() * Jw;
    J.row(r++) = z.cross(axis_e2_).transpose() * Jw;
  }
  if (spec_.orientation_B) {
    const Eigen::Matrix3d R_BE = X_BE.linear();
    const Eigen::Vector3d phi = Log(spec_.orientation_B->transpose() * R_BE);
    // phi_dot = Jr^-1(phi) R_BE^T omega: the body angular velocity of R_held^T R_BE is R_BE^T omega.
    J.middleRows<3>(r) = RightJacobianInverse(phi) * R_BE.transpose() * Jw;
    r += 3;
  }
  if (spec_.plane || spec_.line) {
    const Rows3 Jv = G.topRows<3>() - Skew(r_TE) * Jw;
    if (spec_.plane) J.row(r++) = plane_normal_.transpose() * Jv;
    if (spec_.line) {
      J.row(r++) = line_e1_.transpose() * Jv;
      J.row(r++) = line_e2_.transpose() * Jv;
    }
  }
}

double ToolConstraintFunction::Violation(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> F(rows_);
  Evaluate(q, F);
  return F.norm();
}

Eigen::Isometry3d ToolConstraintFunction::NearestSatisfyingPose(const Eigen::Isometry3d& X_BE) const {
  Eigen::Isometry3d X = X_BE;
  if (spec_.axis_B) {
    const Eigen::Vector3d z = X_BE.linear().col(2);
    X.linear() = RotationBetween(z, axis_) * X_BE.linear();
  }
  if (spec_.orientation_B) X.linear() = *spec_.orientation_B;
  const Eigen::Vector3d p = X_BE.translation();
  if (spec_.plane) X.translation() = p - plane_normal_.dot(p - spec_.plane->point_B) * plane_normal_;
  if (spec_.line) {
    X.translation() = spec_.line->point_B + line_dir_.dot(p - spec_.line->point_B) * line_dir_;
  }
  return X;
}

Eigen::Isometry3d ToolConstraintFunction::SamplePose(const ToolRegion& region, std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (spec_.orientation_B) {
    X.linear() = *spec_.orientation_B;
  } else if (spec_.axis_B) {
    const double roll = -M_PI + 2.0 * M_PI * unit(rng);
    Eigen::Matrix3d R_align;  // columns e1, e2, d: maps the tool's z onto the held axis
    R_align.col(0) = axis_e1_;
    R_align.col(1) = axis_e2_;
    R_align.col(2) = axis_;
    X.linear() = R_align * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    // Uniform on SO(3): a unit quaternion from four normal draws (Marsaglia / Muller).
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Quaterniond qr;
    do {
      qr = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng));
    } while (qr.norm() < 1e-9);
    X.linear() = qr.normalized().toRotationMatrix();
  }
  const Eigen::Vector3d lo = region.min_B, hi = region.max_B;
  if (spec_.line) {
    // The chord of the line through the box (slab method); the box's projection when it misses.
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d& o = spec_.line->point_B;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(line_dir_[i]) < 1e-12) continue;
      double a = (lo[i] - o[i]) / line_dir_[i], b = (hi[i] - o[i]) / line_dir_[i];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (!(t0 < t1)) {
      t0 = line_dir_.dot(lo - o);
      t1 = line_dir_.dot(hi - o);
      if (t0 > t1) std::swap(t0, t1);
    }
    X.translation() = o + (t0 + (t1 - t0) * unit(rng)) * line_dir_;
  } else {
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) p[i] = lo[i] + (hi[i] - lo[i]) * unit(rng);
    if (spec_.plane) p -= plane_normal_.dot(p - spec_.plane->point_B) * plane_normal_;
    X.translation() = p;
  }
  return X;
}

bool ToolConstraintFunction::OnHeldBranch(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (!spec_.axis_B) return true;
  return ToolPose(q).linear().col(2).dot(axis_) > 0.0;
}

}  // namespace srsplan::planner
