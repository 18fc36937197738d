// The first mapping h of the SRS IK: pose to joint positions by spatial iteration (Section 2.1,
// Eqs. 6-7), in the canonical frame C of SrsStructure.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ik/srs_geometry_internal.h"
#include "ik/srs_map_h_internal.h"

namespace srsplan::internal {
namespace {

using Vec3 = Eigen::Vector3d;

// R_u(theta) of Section 2.1 (Rodrigues' formula).
inline Vec3 RotateAbout(const Vec3& u, double theta, const Vec3& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return c * v + s * u.cross(v) + (1.0 - c) * u.dot(v) * u;
}

// Unit axis a x b; a fixed perpendicular of a when a and b are (anti)parallel.
inline Vec3 UnitCross(const Vec3& a, const Vec3& b) {
  const Vec3 c = a.cross(b);
  const double n = c.norm();
  return n > 1e-300 ? Vec3(c / n) : Vec3(a.unitOrthogonal());
}

inline Vec3 UnitOr(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-300 ? Vec3(v / n) : fallback;
}

// Bends a unit link direction `d` (leaving a joint whose incoming link is `d_in`) back inside the limit
// `bend_max`: the correction R_u(delta_phi) of Eqs. (6)-(7), with delta_phi = theta_max - theta < 0.
// `cos_bend_max` = cos(bend_max) lets the common case (inside the limit) skip the trigonometry.
inline Vec3 LimitBend(const Vec3& d_in, const Vec3& d, double bend_max, double cos_bend_max, bool* corrected) {
  if (d_in.dot(d) >= cos_bend_max) return d;
  const double bend = AngleBetween(d_in, d);
  if (bend <= bend_max) return d;
  *corrected = true;
  return RotateAbout(UnitCross(d_in, d), bend_max - bend, d);
}

// The point the iteration of Eqs. (6)-(7) converges to while no limit correction acts: every step then
// keeps the elbow in the plane of the shoulder P2, the wrist target P_nt and the current elbow, and the
// two-link chain settles where the spheres |P3 - P2| = l2 and |P3 - P_nt| = l3 meet in that plane, on
// the current elbow's side. Returns false when the side is undefined (elbow on the line P2-P_nt) or the
// limit point is not strictly inside the limits (then the corrections decide the path).
bool InPlaneFixedPoint(const HParams& p, const Vec3& P2, const Vec3& P_nt, const Vec3& P3_now, const Vec3& l4_hat,
                       const double cos_max[3], Vec3* P3, Vec3* P4) {
  const Vec3 w = P_nt - P2;
  const double d = w.norm();
  if (d < 1e-12) return false;
  const Vec3 e1 = w / d;
  const Vec3 r = P3_now - P2;
  const Vec3 perp = r - r.dot(e1) * e1;
  const double side = perp.norm();
  if (side < 1e-9 * p.l2) return false;
  const Vec3 e2 = perp / side;
  const double a = (p.l2 * p.l2 - p.l3 * p.l3 + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, p.l2 * p.l2 - a * a));
  const Vec3 P3_star = P2 + a * e1 + h * e2;
  const Vec3 d2 = (P3_star - P2).normalized();
  const Vec3 d3 = (P_nt - P3_star).normalized();
  constexpr double kMargin = 1e-12;
  if (Vec3::UnitZ().dot(d2) < cos_max[0] + kMargin || d2.dot(d3) < cos_max[1] + kMargin ||
      d3.dot(l4_hat) < cos_max[2] + kMargin) {
    return false;
  }
  *P3 = P3_star;
  *P4 = P3_star + d3 * p.l3;
  return true;
}

struct PaperStepResult {
  Vec3 P3, P4;
  bool corrected{false};  // a joint-limit correction R_u(delta_phi) acted
  double dot_l4{1.0};     // cos(theta_6) of the result: link 3 against the end link
  Vec3 d3;                // link 3's direction
};

// One iteration of Eqs. (6)-(7) from the elbow P3 of the previous iteration.
inline PaperStepResult PaperStep(const HParams& p, const Vec3& P2, const Vec3& P_nt, const Vec3& l4_hat,
                                 const double cos_max[3], const Vec3& P3) {
  PaperStepResult r;
  const Vec3 z0 = Vec3::UnitZ();
  // Phase 1 (Eq. 6): iP'_4 = P_nt, then the elbow pulled to it, joint 6 kept inside its limit (axis u1).
  // iP'_2 of Eq. (6) is not needed: phase 2 restarts from the fixed shoulder.
  const Vec3& P4p = P_nt;
  const Vec3 d3p = UnitOr(P4p - P3, l4_hat);  // elbow -> wrist
  const Vec3 d3c = LimitBend(l4_hat, d3p, p.bend_max[2], cos_max[2], &r.corrected);
  const Vec3 P3p = P4p - d3c * p.l3;
  // Phase 2 (Eq. 7): from the shoulder out, joint 2 (axis u3) and joint 4 (axis u4) kept inside limits.
  const Vec3 d2 = LimitBend(z0, UnitOr(P3p - P2, z0), p.bend_max[0], cos_max[0], &r.corrected);
  r.P3 = P2 + d2 * p.l2;
  const Vec3 d3 = LimitBend(d2, UnitOr(P4p - r.P3, d2), p.bend_max[1], cos_max[1], &r.corrected);
  r.P4 = r.P3 + d3 * p.l3;
  r.dot_l4 = d3.dot(l4_hat);
  r.d3 = d3;
  return r;
}

}  // namespace

HResult MapH(const HParams& p, const Vec3& P_nt, const Vec3& l4_hat, const Vec3& P3_start, const Vec3& P4_start) {
  HResult r;
  const Vec3 P2 = p.l1 * Vec3::UnitZ();  // iP''_2 = [0, 0, l1] (Eq. 7, first line)
  // Reachability before iterating: the wrist target must lie within the shoulder-elbow-wrist triangle's
  // range, |theta4| <= its limit.
  const WristRange range = WristDistanceRange(p.l2, p.l3, p.bend_max[1]);
  const double d = (P_nt - P2).norm();
  if (!(d <= range.max_m * (1 + 1e-12) + 1e-12) || !(d >= range.min_m * (1 - 1e-12) - 1e-12)) {
    r.status = HStatus::kOutOfReach;
    return r;
  }
  const double cos_max[3] = {std::cos(p.bend_max[0]), std::cos(p.bend_max[1]), std::cos(p.bend_max[2])};
  Vec3 P3 = P3_start, P4 = P4_start;
  for (int i = 1; i <= p.max_iterations; ++i) {
    const PaperStepResult next = PaperStep(p, P2, P_nt, l4_hat, cos_max, P3);
    const double moved = (next.P3 - P3).norm() + (next.P4 - P4).norm();
    P3 = next.P3;
    P4 = next.P4;
    r.iterations = i;
    r.error = (P4 - P_nt).norm();
    if (!std::isfinite(r.error)) break;
    if (p.exact_fixed_point && !next.corrected && next.dot_l4 >= cos_max[2]) {
      // No correction acted and the iterate is inside every limit: try the limit point of the rest of
      // the path, and take it only if it is a fixed point of one more step, with no correction.
      Vec3 P3_star, P4_star;
      if (InPlaneFixedPoint(p, P2, P_nt, P3, l4_hat, cos_max, &P3_star, &P4_star)) {
        const PaperStepResult check = PaperStep(p, P2, P_nt, l4_hat, cos_max, P3_star);
        if (!check.corrected && (check.P3 - P3_star).norm() + (check.P4 - P4_star).norm() <= 1e-12) {
          P3 = P3_star;
          P4 = P4_star;
          r.error = (P4 - P_nt).norm();
          r.status = HStatus::kConverged;
          r.limit_point = true;
          break;
        }
      }
    }
    // Converged: close enough, and theta_6 inside its limit (up to half the round-off g accepts).
    if (r.error <= p.epsilon_tol && moved <= p.fixed_point_tol &&
        AngleBetween(next.d3, l4_hat) <= p.bend_max[2] + 0.5 * kAngleSlack) {
      r.status = HStatus::kConverged;
      break;
    }
    if (moved == 0.0) {
      // The iteration cannot move any more (e.g. the elbow on the line from the shoulder to a wrist
      // target straight above it): stop instead of spinning to the cap.
      r.status = HStatus::kStalled;
      break;
    }
  }
  r.P3 = P3;
  r.P4 = P4;
  return r;
}

Vec3 MoveIntoReach(const HParams& p, const Vec3& P_nt, double slack_m) {
  const Vec3 P2 = p.l1 * Vec3::UnitZ();
  const WristRange range = WristDistanceRange(p.l2, p.l3, p.bend_max[1]);
  const Vec3 w = P_nt - P2;
  const double d = w.norm();
  if (!(d > range.max_m || d < range.min_m) || d < 1e-12) return P_nt;  // inside (or no direction)
  const double end = d > range.max_m ? range.max_m : range.min_m;
  if (!(std::abs(d - end) <= slack_m)) return P_nt;
  const double inside = d > range.max_m ? end - kSrsReachMoveInside * slack_m : end + kSrsReachMoveInside * slack_m;
  return P2 + w * (inside / d);
}

void ElbowAndWrist(const SrsStructure& srs, const Eigen::Matrix<double, 7, 1>& theta, Vec3* P3, Vec3* P4) {
  // The paper's DH reduces to R_2 = Rz(t1) Ry(t2), R_4 = R_2 Rz(t3) Ry(t4) (a_n = 0, alpha = -+pi/2).
  const Eigen::Matrix3d R2 = Rz(theta[0]) * Bend(theta[1]);
  const Eigen::Matrix3d R4 = R2 * Rz(theta[2]) * Bend(theta[3]);
  *P3 = Vec3(0, 0, srs.l1) + srs.l2 * R2.col(2);
  *P4 = *P3 + srs.l3 * R4.col(2);
}

int DefaultHIterationCap(double l2, double l3, double epsilon_tol_m) {
  const double bound = l2 * l3 / (2.0 * (l2 + l3) * epsilon_tol_m);
  const double cap = kHCapMargin * kHIterationsPerBound * bound + kHLimitCrawlIterations;
  constexpr double kMaxCap = std::numeric_limits<int>::max() / 2;
  return static_cast<int>(std::min(std::ceil(cap), kMaxCap));
}

}  // namespace srsplan::internal
