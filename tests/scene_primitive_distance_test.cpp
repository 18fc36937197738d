// Unit tests of the closed-form signed distances (scene/primitive_distance): hand-computed distances,
// depths and witness points, and FCL's GJK/EPA (libccd) as an independent oracle on random poses.
#include "scene/primitive_distance.h"

#include <cmath>
#include <random>
#include <string>

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "scene/capsule.h"

namespace srsplan {
namespace {

constexpr double kTol = 1e-12;

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::AngleAxisd& r = Eigen::AngleAxisd(0, Eigen::Vector3d::UnitZ())) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = r.toRotationMatrix();
  X.translation() = p;
  return X;
}

double BoxSd(const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& half, const Eigen::Vector3d& p_W) {
  return PointBoxSignedDistance(X_WO.inverse() * p_W, half);
}

// The witness points lie on the two surfaces and their separation is the reported distance.
void ExpectWitnesses(const PairDistance& r, const Capsule& a, double sd_b_at_pb) {
  EXPECT_NEAR(CapsuleSignedDistance(a, r.p_a), 0.0, 1e-12);
  EXPECT_NEAR(sd_b_at_pb, 0.0, 1e-12);
  EXPECT_NEAR((r.p_a - r.p_b).norm(), std::abs(r.distance_m), 1e-12);
}

TEST(PrimitiveDistance, SphereToBoxFaceEdgeAndCornerByHand) {
  // A sphere is a capsule of zero length. Box 0.4 x 0.2 x 0.6 at (1, 2, 3) turned 30 deg about z.
  const Eigen::Vector3d half(0.2, 0.1, 0.3);
  const Eigen::Isometry3d X = Pose({1, 2, 3}, Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()));
  struct Case {
    Eigen::Vector3d c_O;
    double expected;
  };
  const double r = 0.05;
  const Case cases[] = {
      {{0.5, 0.0, 0.0}, 0.3 - r},                                  // facing the +x face
      {{0.5, 0.3, 0.0}, std::hypot(0.3, 0.2) - r},                 // beyond the +x +y edge
      {{0.5, 0.3, -0.7}, std::sqrt(0.09 + 0.04 + 0.16) - r},       // beyond a corner
      {{0.0, 0.13, 0.0}, 0.03 - r},                                // overlapping the +y face: depth 0.02
      {{0.15, 0.0, 0.1}, -0.05 - r},                               // centre inside, 0.05 below the +x face
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(::testing::PrintToString(k.c_O.transpose()));
    const Eigen::Vector3d c = X * k.c_O;
    const PairDistance d = CapsuleBoxDistance(c, c, r, X, half);
    EXPECT_NEAR(d.distance_m, k.expected, 1e-12);
    ExpectWitnesses(d, Capsule{c, c, r}, BoxSd(X, half, d.p_b));
  }
}

TEST(PrimitiveDistance, CapsuleToPlaneByHand) {
  // Plane through (0, 0, 0.5) with normal (0, sin 0.3, cos 0.3): the x-y plane of a frame turned about x.
  const Eigen::Isometry3d X = Pose({0, 0, 0.5}, Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d n(0, std::sin(0.3), std::cos(0.3));
  const Eigen::Vector3d a0(0.1, 0.2, 1.0), a1(-0.3, -0.4, 0.9);
  const double r = 0.07;
  const double h0 = n.dot(a0 - Eigen::Vector3d(0, 0, 0.5)), h1 = n.dot(a1 - Eigen::Vector3d(0, 0, 0.5));
  const PairDistance d = CapsuleHalfspaceDistance(a0, a1, r, X);
  EXPECT_NEAR(d.distance_m, std::min(h0, h1) - r, 1e-15);
  ExpectWitnesses(d, Capsule{a0, a1, r}, n.dot(d.p_b - Eigen::Vector3d(0, 0, 0.5)));
  // Sunk 0.2 below the plane: depth 0.2 + r.
  const Eigen::Vector3d down = -(std::min(h0, h1) + 0.2) * n;
  const PairDistance p = CapsuleHalfspaceDistance(a0 + down, a1 + down, r, X);
  EXPECT_NEAR(p.distance_m, -0.2 - r, 1e-14);
  ExpectWitnesses(p, Capsule{a0 + down, a1 + down, r}, n.dot(p.p_b - Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_LT((p.p_b - p.p_a).normalized().dot(n), -1.0 + 1e-12 + 2.0);  // defined direction
  EXPECT_NEAR((p.p_b - p.p_a).normalized().dot(n), 1.0, 1e-12);       // separating translation along +n
}

TEST(PrimitiveDistance, CapsuleToBoxByHand) {
  const Eigen::Vector3d half(0.1, 0.1, 0.1);
  const Eigen::Isometry3d X = Pose({0.3, -0.2, 0.4}, Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const double r = 0.02;
  // Apart: segment parallel to the +x face, 0.15 beyond it, overhanging the box on both sides.
  {
    const Eigen::Vector3d a0 = X * Eigen::Vector3d(0.25, -0.5, 0.05), a1 = X * Eigen::Vector3d(0.25, 0.5, 0.05);
    const PairDistance d = CapsuleBoxDistance(a0, a1, r, X, half);
    EXPECT_NEAR(d.distance_m, 0.15 - r, kTol);
    ExpectWitnesses(d, Capsule{a0, a1, r}, BoxSd(X, half, d.p_b));
  }
  // Apart, skew to an edge: the segment x = 0.2, z = 0.1 + 0.2 - y crosses above the +x +z edge region.
  {
    const Eigen::Vector3d a0 = X * Eigen::Vector3d(0.2, -1.0, 1.3), a1 = X * Eigen::Vector3d(0.2, 1.0, -0.7);
    // Closest to the edge (x = 0.1, z = 0.1, y free): minimise (0.1)^2 + (0.2 - y)^2 / ... by hand:
    // points (0.2, y, 0.3 - y); distance to the edge line squared = 0.01 + (0.2 - y)^2, but y is limited to
    // the edge's extent [-0.1, 0.1] for the nearest edge point; at y = 0.1 the point (0.2, 0.1, 0.2) is
    // 0.1 above the top face and 0.1 beyond the +x face: distance sqrt(0.02); further y > 0.1 moves the
    // point to (0.2, y, 0.3 - y) beyond the +y face as well: (0.1)^2 + (y - 0.1)^2 + (0.2 - y)^2 is
    // smallest at y = 0.15: 0.01 + 0.0025 + 0.0025 = 0.015.
    const PairDistance d = CapsuleBoxDistance(a0, a1, r, X, half);
    EXPECT_NEAR(d.distance_m, std::sqrt(0.015) - r, kTol);
    ExpectWitnesses(d, Capsule{a0, a1, r}, BoxSd(X, half, d.p_b));
  }
  // Crossing the box through the x faces at z = 0.07: pushed out through +z by 0.03 (+ r).
  {
    const Eigen::Vector3d a0 = X * Eigen::Vector3d(-0.5, 0.02, 0.07), a1 = X * Eigen::Vector3d(0.5, 0.02, 0.07);
    const PairDistance d = CapsuleBoxDistance(a0, a1, r, X, half);
    EXPECT_NEAR(d.distance_m, -0.03 - r, kTol);
    ExpectWitnesses(d, Capsule{a0, a1, r}, BoxSd(X, half, d.p_b));
    EXPECT_NEAR((X.linear().transpose() * (d.p_b - d.p_a)).normalized().z(), 1.0, 1e-12);
  }
  // One end inside near the +y face (0.08 deep), the other far outside along +y: out through +y? No: the
  // segment runs along y, so pushing along y needs 0.18; the shortest way out is through +x (0.1 - 0.06).
  {
    const Eigen::Vector3d a0 = X * Eigen::Vector3d(0.06, 0.02, 0.0), a1 = X * Eigen::Vector3d(0.06, 0.6, 0.0);
    const PairDistance d = CapsuleBoxDistance(a0, a1, r, X, half);
    EXPECT_NEAR(d.distance_m, -0.04 - r, kTol);
    ExpectWitnesses(d, Capsule{a0, a1, r}, BoxSd(X, half, d.p_b));
  }
  // A diagonal segment through the middle of a face edge region: the cross-product axis wins. Segment
  // from (0.09, 0.5, 0.09) to (0.09, -0.5, 0.09) turned 45 deg... kept simple: along y through the
  // corner region x = z = 0.09 -> out through the edge direction (1, 0, 1)/sqrt2 by 0.01 * sqrt2... but a
  // face normal gives 0.01 < 0.0141: the face wins, depth 0.01.
  {
    const Eigen::Vector3d a0 = X * Eigen::Vector3d(0.09, 0.5, 0.09), a1 = X * Eigen::Vector3d(0.09, -0.5, 0.09);
    const PairDistance d = CapsuleBoxDistance(a0, a1, r, X, half);
    EXPECT_NEAR(d.distance_m, -0.01 - r, kTol);
    ExpectWitnesses(d, Capsule{a0, a1, r}, BoxSd(X, half, d.p_b));
  }
}

TEST(PrimitiveDistance, CapsuleToCapsuleAndSphereByHand) {
  // Crossing segments 0.3 apart along z.
  const PairDistance d = CapsuleCapsuleDistance({-1, 0, 0}, {1, 0, 0}, 0.05, {0.2, -1, 0.3}, {0.2, 1, 0.3}, 0.1);
  EXPECT_NEAR(d.distance_m, 0.15, 1e-15);
  EXPECT_TRUE(d.p_a.isApprox(Eigen::Vector3d(0.2, 0, 0.05), 1e-15));
  EXPECT_TRUE(d.p_b.isApprox(Eigen::Vector3d(0.2, 0, 0.2), 1e-15));
  // Intersecting segments: depth = ra + rb.
  const PairDistance x = CapsuleCapsuleDistance({-1, 0, 0}, {1, 0, 0}, 0.05, {0.2, -1, 0}, {0.2, 1, 0}, 0.1);
  EXPECT_NEAR(x.distance_m, -0.15, 1e-15);
  EXPECT_NEAR((x.p_a - x.p_b).norm(), 0.15, 1e-15);
  // Parallel segments overlapping in x, 0.5 apart.
  const PairDistance p = CapsuleCapsuleDistance({0, 0, 0}, {1, 0, 0}, 0.1, {0.5, 0.5, 0}, {2, 0.5, 0}, 0.1);
  EXPECT_NEAR(p.distance_m, 0.3, 1e-15);
  EXPECT_NEAR((p.p_a - p.p_b).norm(), 0.3, 1e-15);
  // Sphere beyond a capsule's end.
  const PairDistance s = CapsuleSphereDistance({0, 0, 0}, {0, 0, 1}, 0.1, {0, 0.3, 1.4}, 0.2);
  EXPECT_NEAR(s.distance_m, 0.5 - 0.3, 1e-15);
  EXPECT_NEAR(CapsuleSignedDistance(Capsule{{0, 0, 0}, {0, 0, 1}, 0.1}, s.p_a), 0.0, 1e-15);
  EXPECT_NEAR((s.p_b - Eigen::Vector3d(0, 0.3, 1.4)).norm(), 0.2, 1e-15);
}

TEST(PrimitiveDistance, HullVerticesToPlaneTakeTheLowestVertex) {
  const std::vector<Eigen::Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Eigen::Isometry3d X_WB = Pose({0, 0, 0.3}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  // Rotated: (0, 1, 0) -> (0, 0, 1), (0, 0, 1) -> (0, -1, 0); the plane z = 0.5 is above the base vertices.
  const PairDistance d = VerticesHalfspaceDistance(v, X_WB, Pose({0, 0, 0.5}));
  EXPECT_NEAR(d.distance_m, -0.2, 1e-15);
  EXPECT_TRUE(d.p_a.isApprox(Eigen::Vector3d(0, 0, 0.3), 1e-15) || d.p_a.isApprox(Eigen::Vector3d(1, 0, 0.3), 1e-15) ||
              d.p_a.isApprox(Eigen::Vector3d(0, -1, 0.3), 1e-15));
  EXPECT_NEAR(d.p_b.z(), 0.5, 1e-15);
}

// FCL (GJK for apart pairs, EPA for overlapping ones, libccd) as an independent oracle.
TEST(PrimitiveDistance, CapsuleBoxAgreesWithFclOnRandomPoses) {
  const std::uint64_t seed = 17;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d half(0.15, 0.1, 0.2);
  const fcl::Boxd box(2 * half.x(), 2 * half.y(), 2 * half.z());
  int overlapping = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Isometry3d X = Pose({u(rng), u(rng), u(rng)}, Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
    const Eigen::Vector3d mid = X * Eigen::Vector3d(0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng));
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double len = 0.3 * (1 + u(rng)), r = 0.03 + 0.03 * u(rng);
    const Eigen::Vector3d a0 = mid - 0.5 * len * dir, a1 = mid + 0.5 * len * dir;
    const PairDistance d = CapsuleBoxDistance(a0, a1, r, X, half);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", sample " + std::to_string(k) + ", distance " + std::to_string(d.distance_m));
    ExpectWitnesses(d, Capsule{a0, a1, r}, BoxSd(X, half, d.p_b));
    // FCL's capsule: centred, along its z axis.
    fcl::Transform3d X_cap = fcl::Transform3d::Identity();
    X_cap.translation() = mid;
    X_cap.linear() = RotationBetween(Eigen::Vector3d::UnitZ(), dir);
    const fcl::Capsuled cap(r, len);
    fcl::DistanceRequestd request(true, true, 0.0, 0.0, 1e-9, fcl::GST_LIBCCD);
    fcl::DistanceResultd result;
    fcl::Transform3d X_box = fcl::Transform3d::Identity();
    X_box.linear() = X.linear();
    X_box.translation() = X.translation();
    fcl::distance(&cap, X_cap, &box, X_box, request, result);
    if (d.distance_m > 0) {
      EXPECT_NEAR(result.min_distance, d.distance_m, 1e-6);
      // The closed form is never worse than GJK's answer (it is the minimum).
      EXPECT_LE(d.distance_m, result.min_distance + 1e-12);
    } else {
      ++overlapping;
      EXPECT_NEAR(result.min_distance, d.distance_m, 1e-4);
    }
  }
  EXPECT_GT(overlapping, 20);
}

}  // namespace
}  // namespace srsplan
