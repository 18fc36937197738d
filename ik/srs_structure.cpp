#include "ik/srs_structure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ik/kinematics.h"

namespace srsplan {
namespace {

struct Line {
  Eigen::Vector3d point;
  Eigen::Vector3d direction;  // unit
};

double DistanceToLine(const Eigen::Vector3d& x, const Line& line) {
  const Eigen::Vector3d d = x - line.point;
  return (d - d.dot(line.direction) * line.direction).norm();
}

Eigen::Vector3d Foot(const Eigen::Vector3d& x, const Line& line) {
  return line.point + (x - line.point).dot(line.direction) * line.direction;
}

// Least-squares meeting point x of three lines and by how much they miss it: the largest distance
// between the points where two of the lines pass closest to x (so a joint shifted 30 mm sideways
// reports 30 mm), or from x to a line if that is larger. Zero exactly when the lines meet in a point.
Eigen::Vector3d MeetingPoint(const Line& a, const Line& b, const Line& c, double* miss) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Line* l : {&a, &b, &c}) {
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - l->direction * l->direction.transpose();
    A += P;
    rhs += P * l->point;
  }
  const Eigen::Vector3d x = A.completeOrthogonalDecomposition().solve(rhs);
  const Eigen::Vector3d fa = Foot(x, a), fb = Foot(x, b), fc = Foot(x, c);
  *miss = std::max({(fa - fb).norm(), (fb - fc).norm(), (fa - fc).norm(), DistanceToLine(x, a),
                    DistanceToLine(x, b), DistanceToLine(x, c)});
  return x;
}

std::string Mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f mm", metres * 1e3);
  return buf;
}

std::string Deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f deg", rad * 180.0 / M_PI);
  return buf;
}

Eigen::Isometry3d DhTransform(double theta, double d, double alpha) {
  // A_n = Rz(theta) Tz(d) Rx(alpha), a_n = 0 (Table I).
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
  A.linear() << ct, -st * ca, st * sa,
                st, ct * ca, -ct * sa,
                0, sa, ca;
  A.translation() << 0, 0, d;
  return A;
}

constexpr double kAlpha[7] = {-M_PI_2, M_PI_2, -M_PI_2, M_PI_2, -M_PI_2, M_PI_2, 0.0};

// Beyond the paper: how far the URDF's arm is from the idealised one (SrsStructure's idealisation
// bounds). Both arms put the tip at the same pose at q = 0 (X_7T is read there), so each is the
// product of its joints' rotations applied to that pose (product of exponentials), and the difference
// telescopes into one term per joint: the joint's rotation about its URDF axis against the same
// rotation about the idealised axis, applied to a point of the idealised arm. For parallel axes a
// distance delta apart that term is (I - R(q_i)) delta, of length 2 |sin(q_i / 2)| delta; a tilt e
// between the axes adds at most 4 e times the point's distance from the axis.
void SetIdealisationBounds(const RobotModel& model, const Line axis[7], SrsStructure* srs) {
  constexpr double kTiltFactor = 4.0;  // > (pi / 2)(1 + sqrt 2), see SrsStructure
  const Eigen::Vector3d P1 = srs->X_BC.translation();
  const Eigen::Vector3d z_c = srs->X_BC.linear().col(2);
  const double bend_height[3] = {srs->l1, srs->l1 + srs->l2, srs->l1 + srs->l2 + srs->l3};
  const double arm_length = srs->l1 + srs->l2 + srs->l3 + srs->l4 + srs->X_7T.translation().norm();
  double position = 0.0, rotation = 0.0;
  for (int i = 0; i < 7; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // A point of the idealised axis: joints 1, 3, 5, 7 turn about the arm line, 2, 4, 6 about lines
    // through the ideal shoulder, elbow and wrist points at q = 0.
    const Eigen::Vector3d c = i % 2 == 0 ? Eigen::Vector3d(P1 + (axis[i].point - P1).dot(z_c) * z_c)
                                         : Eigen::Vector3d(P1 + bend_height[i / 2] * z_c);
    Eigen::Vector3d delta = axis[i].point - c;
    delta -= delta.dot(axis[i].direction) * axis[i].direction;
    srs->axis_offset_m[k] = delta.norm();
    const double range = std::min(M_PI, std::max(std::abs(model.lower_limits()[i]), std::abs(model.upper_limits()[i])));
    const double tilt = srs->axis_tilt_rad[k];
    position += 2.0 * std::sin(0.5 * range) * srs->axis_offset_m[k] + kTiltFactor * tilt * arm_length;
    rotation += kTiltFactor * tilt;
  }
  srs->idealisation_position_bound_m = position;
  srs->idealisation_rotation_bound_rad = rotation;
}

}  // namespace

Eigen::Matrix<double, 7, 1> SrsStructure::ToPaper(const Eigen::Ref<const Eigen::VectorXd>& q_urdf) const {
  Eigen::Matrix<double, 7, 1> t;
  for (int i = 0; i < 7; ++i) t[i] = sign[static_cast<std::size_t>(i)] * q_urdf[i];
  return t;
}

Eigen::Matrix<double, 7, 1> SrsStructure::FromPaper(const Eigen::Ref<const Eigen::VectorXd>& theta_paper) const {
  return ToPaper(theta_paper);
}

Eigen::Isometry3d PaperForwardKinematics(const SrsStructure& srs, const Eigen::Matrix<double, 7, 1>& theta) {
  // A_1 ... A_7 with a_n = 0 and alpha = [-pi/2, pi/2, ...]: each pair Rx(-pi/2) Rz(t) Rx(pi/2) is a
  // rotation Ry(t), so T = Rz(t1) Ry(t2) Rz(t3) Ry(t4) Rz(t5) Ry(t6) Rz(t7) with the links along z.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p(0, 0, srs.l1);
  const double length_after[7] = {0.0, srs.l2, 0.0, srs.l3, 0.0, srs.l4, 0.0};
  for (int i = 0; i < 7; ++i) {
    const double c = std::cos(theta[i]), s = std::sin(theta[i]);
    Eigen::Matrix3d J;
    if (i % 2 == 0) {
      J << c, -s, 0, s, c, 0, 0, 0, 1;
    } else {
      J << c, 0, s, 0, 1, 0, -s, 0, c;
    }
    R = R * J;
    if (length_after[i] != 0.0) p += length_after[i] * R.col(2);
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Eigen::Isometry3d PaperForwardKinematicsDh(const SrsStructure& srs, const Eigen::Matrix<double, 7, 1>& theta) {
  const double d[7] = {srs.l1, 0.0, srs.l2, 0.0, srs.l3, 0.0, srs.l4};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) X = X * DhTransform(theta[i], d[i], kAlpha[i]);
  return X;
}

WristRange WristDistanceRange(double l2, double l3, double elbow_bend_max_rad) {
  WristRange r;
  r.max_m = l2 + l3;
  r.min_m = std::sqrt(std::max(0.0, l2 * l2 + l3 * l3 + 2 * l2 * l3 * std::cos(elbow_bend_max_rad)));
  return r;
}

PaperJointLimits PaperLimits(const SrsStructure& srs, const RobotModel& model) {
  PaperJointLimits limits;
  for (int i = 0; i < 7; ++i) {
    const double a = srs.sign[static_cast<std::size_t>(i)] * model.lower_limits()[i];
    const double b = srs.sign[static_cast<std::size_t>(i)] * model.upper_limits()[i];
    limits.lower[i] = std::min(a, b);
    limits.upper[i] = std::max(a, b);
  }
  for (int b = 0; b < 3; ++b) {
    limits.bend_max[static_cast<std::size_t>(b)] =
        std::min(M_PI, std::max(-limits.lower[2 * b + 1], limits.upper[2 * b + 1]));
  }
  return limits;
}

WristRange WristDistanceRange(const SrsStructure& srs, const RobotModel& model) {
  return WristDistanceRange(srs.l2, srs.l3, PaperLimits(srs, model).bend_max[1]);
}

double WristReachSlack(const SrsStructure& srs) {
  // The wrist point read from a pose moves with the tip's position and, through the tool's lever
  // l4 + |p_7T|, with its rotation.
  return srs.idealisation_position_bound_m +
         srs.idealisation_rotation_bound_rad * (srs.l4 + srs.X_7T.translation().norm());
}

SrsErrorBounds UnrefinedErrorBounds(const SrsStructure& srs, double epsilon_tol_m) {
  SrsErrorBounds b;
  b.position_m = srs.idealisation_position_bound_m + epsilon_tol_m;
  b.rotation_rad = srs.idealisation_rotation_bound_rad + epsilon_tol_m;
  b.beyond_reach_position_m = b.position_m + (1.0 + kSrsReachMoveInside) * WristReachSlack(srs);
  return b;
}

WristRange ReachableWristRange(const SrsStructure& srs, const RobotModel& model) {
  WristRange r = WristDistanceRange(srs, model);
  const double slack = WristReachSlack(srs);
  r.min_m = std::max(0.0, r.min_m - slack);
  r.max_m += slack;
  return r;
}

SrsStructure ExtractSrsStructure(const RobotModel& model, double tolerance_m) {
  const std::string& src = model.source_name().empty() ? model.name() : model.source_name();
  if (model.num_joints() != 7) {
    throw ModelError(src + ": not an SRS arm: the chain from '" + model.base_link() + "' to '" +
                     model.tip_link() + "' has " + std::to_string(model.num_joints()) +
                     " movable joints, an SRS arm has 7");
  }
  for (int i = 0; i < 7; ++i) {
    if (model.joint(i).type != JointType::kRevolute) {
      throw ModelError(src + ": not an SRS arm: joint '" + model.joint(i).name +
                       "' is continuous; the SRS IK needs joint limits on all 7 joints");
    }
  }
  std::vector<Eigen::Isometry3d> X;
  JointFrames(model, Eigen::VectorXd::Zero(7), &X);
  Line axis[7];
  for (int i = 0; i < 7; ++i) {
    axis[i].point = X[static_cast<std::size_t>(i)].translation();
    axis[i].direction = (X[static_cast<std::size_t>(i)].linear() * model.joint(i).axis).normalized();
  }
  auto joint_names = [&](int a, int b, int c) {
    return "'" + model.joint(a).name + "', '" + model.joint(b).name + "' and '" + model.joint(c).name + "'";
  };

  SrsStructure srs;
  double r_shoulder = 0, r_elbow = 0, r_wrist = 0;
  const Eigen::Vector3d S = MeetingPoint(axis[0], axis[1], axis[2], &r_shoulder);
  if (r_shoulder > tolerance_m) {
    throw ModelError(src + ": not an SRS arm: the axes of joints " + joint_names(0, 1, 2) +
                     " miss a common shoulder point by " + Mm(r_shoulder) + " (tolerance " + Mm(tolerance_m) + ")",
                     ModelErrorKind::kSrsOffset);
  }
  const Eigen::Vector3d W = MeetingPoint(axis[4], axis[5], axis[6], &r_wrist);
  if (r_wrist > tolerance_m) {
    throw ModelError(src + ": not an SRS arm: the axes of joints " + joint_names(4, 5, 6) +
                     " miss a common wrist point by " + Mm(r_wrist) + " (tolerance " + Mm(tolerance_m) + ")",
                     ModelErrorKind::kSrsOffset);
  }
  const Eigen::Vector3d E = MeetingPoint(axis[2], axis[3], axis[4], &r_elbow);
  if (r_elbow > tolerance_m) {
    throw ModelError(src + ": not an SRS arm: the axis of joint '" + model.joint(3).name +
                     "' misses the arm line of joints '" + model.joint(2).name + "' and '" +
                     model.joint(4).name + "' by " + Mm(r_elbow) + " (tolerance " + Mm(tolerance_m) +
                     "); the elbow must lie on both",
                     ModelErrorKind::kSrsOffset);
  }
  // The paper's zero configuration is the straight arm (Section 3: 0P_i = [0, 0, sum l_n]).
  const double off_e = DistanceToLine(E, axis[0]);
  const double off_w = DistanceToLine(W, axis[0]);
  if (std::max(off_e, off_w) > tolerance_m) {
    throw ModelError(src + ": not an SRS arm in the paper's zero configuration: at q = 0 the elbow and "
                     "wrist are " + Mm(std::max(off_e, off_w)) + " off the axis of joint '" +
                     model.joint(0).name + "'; srsplan needs the arm straight at q = 0",
                     ModelErrorKind::kSrsOffset);
  }
  if ((W - S).norm() < 10 * tolerance_m || (E - S).norm() < tolerance_m || (W - E).norm() < tolerance_m) {
    throw ModelError(src + ": not an SRS arm: shoulder, elbow and wrist points coincide");
  }
  // The arm's direction is axis 1's, not the line from S to W: those points carry any sub-tolerance
  // offsets, which must not turn into an angular misalignment of the exactly parallel axes.
  const Eigen::Vector3d z_c =
      axis[0].direction.dot(W - S) >= 0 ? axis[0].direction : Eigen::Vector3d(-axis[0].direction);
  Eigen::Vector3d y_c = axis[1].direction - axis[1].direction.dot(z_c) * z_c;
  const double tilt2 = std::asin(std::min(1.0, std::abs(axis[1].direction.dot(z_c))));
  constexpr double kAngleTol = 1e-6;
  if (tilt2 > kAngleTol || y_c.norm() < 0.5) {
    throw ModelError(src + ": not an SRS arm: the axis of joint '" + model.joint(1).name +
                     "' is not perpendicular to the arm at q = 0 (off by " + Deg(tilt2) + ")");
  }
  y_c.normalize();
  const Eigen::Vector3d x_c = y_c.cross(z_c);
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d& ref = (i % 2 == 0) ? z_c : y_c;
    const double c = axis[i].direction.dot(ref);
    const double angle = std::atan2(axis[i].direction.cross(ref).norm(), std::abs(c));  // exact near 0
    srs.axis_tilt_rad[static_cast<std::size_t>(i)] = angle;
    if (angle > kAngleTol) {
      throw ModelError(src + ": not an SRS arm: at q = 0 the axis of joint '" + model.joint(i).name + "' is " +
                       Deg(angle) + (i % 2 == 0 ? " off the arm line" : " off parallel to joint 2's axis"));
    }
    srs.sign[static_cast<std::size_t>(i)] = c > 0 ? 1.0 : -1.0;
  }

  // Canonical frame C: origin P1 (foot of the base origin on axis 1), z along the arm, y along joint 2.
  const Eigen::Vector3d& d1 = axis[0].direction;
  const Eigen::Vector3d P1 = axis[0].point - axis[0].point.dot(d1) * d1;
  srs.X_BC.linear().col(0) = x_c;
  srs.X_BC.linear().col(1) = y_c;
  srs.X_BC.linear().col(2) = z_c;
  srs.X_BC.translation() = P1;
  srs.l1 = (S - P1).dot(z_c);
  srs.l2 = (E - S).norm();
  srs.l3 = (W - E).norm();
  const Eigen::Isometry3d X_CT0 = srs.X_BC.inverse() * X[7];
  srs.l4 = X_CT0.translation().z() - (srs.l1 + srs.l2 + srs.l3);
  if (srs.l1 < 0 || srs.l4 <= 0) {
    throw ModelError(src + ": not an SRS arm: the shoulder must lie above the base and the tip beyond the "
                     "wrist along the arm (l1 = " + Mm(srs.l1) + ", l4 = " + Mm(srs.l4) + ")");
  }
  srs.shoulder_offset_m = r_shoulder;
  srs.elbow_offset_m = r_elbow;
  srs.wrist_offset_m = r_wrist;
  srs.straight_offset_m = std::max(off_e, off_w);
  srs.max_offset_m = std::max({r_shoulder, r_elbow, r_wrist, off_e, off_w});
  const Eigen::Isometry3d X_C70 = PaperForwardKinematics(srs, Eigen::Matrix<double, 7, 1>::Zero());
  srs.X_7T = X_C70.inverse() * X_CT0;
  SetIdealisationBounds(model, axis, &srs);

  // Self-check: the paper's DH with these signs reproduces the URDF's FK (fixed, non-random angles).
  const double probe[3][7] = {{0.3, -0.7, 1.1, 1.2, -0.4, 0.9, -2.0},
                              {-1.4, 0.5, -0.6, -1.9, 2.1, -1.5, 0.7},
                              {2.5, 1.3, 0.2, 0.4, -2.6, 0.1, 2.9}};
  for (const auto& p : probe) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = p[i];
    const Eigen::Isometry3d X_urdf = ForwardKinematics(model, q);
    const Eigen::Isometry3d X_dh = srs.X_BC * PaperForwardKinematics(srs, srs.ToPaper(q)) * srs.X_7T;
    const PoseError e = ComputePoseError(X_dh, X_urdf);
    if (e.position_m > srs.idealisation_position_bound_m + 1e-9 ||
        e.rotation_rad > srs.idealisation_rotation_bound_rad + 1e-9) {
      throw ModelError(src + ": not an SRS arm: the paper's DH model with the detected signs misses the URDF's "
                       "forward kinematics by " + Mm(e.position_m) + " / " + Deg(e.rotation_rad));
    }
  }
  return srs;
}

}  // namespace srsplan
