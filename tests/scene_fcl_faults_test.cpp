// The FCL 0.7 faults the scene guards against, each reproduced with plain FCL (Debian's libfcl 0.7) and
// then passed through the guarded narrowphase (scene/fcl_narrowphase_internal.h) or the world. Oracles:
// hand-computed distances, the closed forms of scene/primitive_distance, exhaustive direction sampling.
#include "scene/fcl_narrowphase_internal.h"

#include <cmath>
#include <memory>
#include <random>

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include "scene/capsule.h"
#include "scene/collision_world.h"
#include "scene/primitive_distance.h"
#include "scene/shape_tessellation.h"

namespace srsplan {
namespace {

using internal::FclNarrowphase;
using internal::FclSolid;
using internal::GuardedDistance;

fcl::Transform3d FclPose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

double PlainSignedDistance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& Xa, const fcl::CollisionGeometryd& b,
                           const fcl::Transform3d& Xb, fcl::GJKSolverType solver, double tolerance = 1e-6) {
  fcl::DistanceRequestd request(true, true, 0.0, 0.0, tolerance, solver);
  fcl::DistanceResultd result;
  // Without a solver argument the call runs Debian's compiled fcl::distance (assertions enabled).
  if (solver == fcl::GST_LIBCCD && tolerance != 1e-6) {
    fcl::detail::GJKSolver_libccd<double> libccd;
    libccd.distance_tolerance = tolerance;
    fcl::distance(&a, Xa, &b, Xb, &libccd, request, result);
  } else {
    fcl::distance(&a, Xa, &b, Xb, request, result);
  }
  return result.min_distance;
}

class FclFaults : public ::testing::Test {
 protected:
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
  FclNarrowphase np{1000, 1e-9};
  int fallbacks = 0;
};

// Two equal boxes, faces parallel, touching to 3.6e-16 m (found by a random search over 30,000
// nearly touching pairs): FCL's EPA (signed distance, libccd) aborts on an assertion.
struct TouchingBoxes {
  fcl::Boxd box{0.25, 0.25, 0.25};
  Eigen::Matrix3d R = (Eigen::Matrix3d() << -0.43713491763536538, 0.25817604351801077, 0.86154407567884084,
                       -0.88193864107445541, 0.064771766099510741, -0.46689276252271578, -0.17634425752959787,
                       -0.96392414061986043, 0.19938142833924721).finished();
  fcl::Transform3d X1 = FclPose(R, {-0.52297026737449803, 0.42301378711540716, -0.66481334161247407});
  fcl::Transform3d X2 = FclPose(R, {-0.59243455948858204, 0.36997029679884563, -0.42762635384671766});
};

TEST_F(FclFaults, EpaAbortsOnTouchingBoxesTheGuardReportsTouching) {
  const TouchingBoxes t;
  // The gap along box 2's y axis, by hand: offset 0.24999999999999964 against the 0.25 sum of halves.
  const double offset = (t.R.transpose() * (t.X1.translation() - t.X2.translation())).y();
  EXPECT_NEAR(offset - 0.25, -3.6e-16, 1e-16);
  EXPECT_DEATH(PlainSignedDistance(t.box, t.X1, t.box, t.X2, fcl::GST_LIBCCD), "isOutsidePolytopeFace");
  const PairDistance d = GuardedDistance(FclSolid{&t.box, t.X1}, FclSolid{&t.box, t.X2}, np, &fallbacks);
  EXPECT_NEAR(d.distance_m, 0.0, 1e-12);
}

TEST_F(FclFaults, Issue493BoxesSeparatedByRoundingAreTouching) {
  // flexible-collision-library/fcl#493: reported to throw "origin is outside of the polytope".
  const fcl::Boxd box(0.25, 0.25, 0.25);
  const Eigen::Matrix3d R = (Eigen::Matrix3d() << 0.94096063217417758029, 0.29296840037289501035, 0.16959541586174811667,
                             -0.23569836841299879326, 0.92661523595848427348, -0.29296840037289506586,
                             -0.2429801799032638987, 0.23569836841299884878, 0.94096063217417758029).finished();
  const fcl::Transform3d X1 = FclPose(R, {0.073242100093223821977, 0.2316538089896212349, 1.3089245921032497399});
  const fcl::Transform3d X2 = FclPose(R, {0, 0, 1.25});
  const PairDistance d = GuardedDistance(FclSolid{&box, X1}, FclSolid{&box, X2}, np, &fallbacks);
  EXPECT_NEAR(d.distance_m, 0.0, 1e-12);
}

// A penetrating capsule-cylinder pair met in a random iiwa scene: EPA (at GJK tolerance 1e-9) aborts
// there as well.
TEST_F(FclFaults, EpaAbortsOnAPenetratingCapsuleCylinderTheGuardGivesTheDepth) {
  const fcl::Capsuled capsule(0.070467189048569995, 0.20093588096931742);
  const fcl::Cylinderd cylinder(0.05, 0.3);
  const fcl::Transform3d Xc = FclPose((Eigen::Matrix3d() << 0.76107680109289655, -0.49990650920821084, 0.41334680945843127,
                                    0.10753970556877857, 0.7256528609554489, 0.67960513323057847, -0.63968532464359695,
                                    -0.47278050661848675, 0.6060373569320483).finished(),
                                   {0.1318844420786261, 0.21683811699748679, 0.55336522471894467});
  const fcl::Transform3d Xy = FclPose((Eigen::Matrix3d() << 0.37767319003448019, 0.0004311320567941257, -0.92593886172593998,
                                    -0.45010987833875471, 0.87398200353170741, -0.18318448330733209, 0.80917492481604436,
                                    0.48595809657608591, 0.33027362810417776).finished(),
                                   {0.035380895077641965, 0.25422874600054468, 0.73896430667641022});
  EXPECT_DEATH(PlainSignedDistance(capsule, Xc, cylinder, Xy, fcl::GST_LIBCCD, 1e-9), "isOutsidePolytopeFace");
  const PairDistance d = GuardedDistance(FclSolid{&capsule, Xc}, FclSolid{&cylinder, Xy}, np, &fallbacks);
  ASSERT_LT(d.distance_m, 0.0);
  // Oracle: the depth is the minimum over directions u of the overlap h_capsule(u) + h_cylinder(-u);
  // sample 200,000 directions (Fibonacci sphere) with the supports written out here.
  const Eigen::Vector3d c0 = Xc * Eigen::Vector3d(0, 0, -0.5 * capsule.lz), c1 = Xc * Eigen::Vector3d(0, 0, 0.5 * capsule.lz);
  auto h_capsule = [&](const Eigen::Vector3d& u) { return std::max(u.dot(c0), u.dot(c1)) + capsule.radius; };
  auto h_cylinder = [&](const Eigen::Vector3d& u) {
    const Eigen::Vector3d v = Xy.linear().transpose() * u;
    return u.dot(Xy.translation()) + cylinder.radius * std::hypot(v.x(), v.y()) + 0.5 * cylinder.lz * std::abs(v.z());
  };
  double sampled = 1e9;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = i * M_PI * (3.0 - std::sqrt(5.0));
    const Eigen::Vector3d u(r * std::cos(phi), r * std::sin(phi), z);
    sampled = std::min(sampled, h_capsule(u) + h_cylinder(-u));
  }
  EXPECT_NEAR(-d.distance_m, sampled, 2e-4);
  EXPECT_LE(-d.distance_m, sampled + 1e-12);  // the sampled minimum is an upper bound of the depth too
  EXPECT_NEAR((d.p_a - d.p_b).norm(), -d.distance_m, 1e-5);
}

// Capsule 0.05 x 0.3 overlapping a 0.2 m cube by about 5 cm: with its iteration cap at 2, libccd's GJK
// calls the pair apart (+0.0174 m) with witness points inside the box.
struct PenetratingCapsuleBox {
  fcl::Capsuled capsule{0.05, 0.3};
  fcl::Boxd box{0.2, 0.2, 0.2};
  fcl::Transform3d Xc = FclPose(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(), {0.12, 0.01, 0.02});
  fcl::Transform3d Xb = fcl::Transform3d::Identity();
  PairDistance ClosedForm() const {
    return CapsuleBoxDistance(Xc * Eigen::Vector3d(0, 0, -0.15), Xc * Eigen::Vector3d(0, 0, 0.15), 0.05,
                              Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.1, 0.1, 0.1));
  }
};

TEST_F(FclFaults, GjkIterationCapReportsNoIntersectionTheGuardCatchesIt) {
  const PenetratingCapsuleBox t;
  const PairDistance exact = t.ClosedForm();
  ASSERT_LT(exact.distance_m, -0.04);
  fcl::detail::GJKSolver_libccd<double> capped;
  capped.max_distance_iterations = 2;
  fcl::DistanceRequestd request(true, false);
  fcl::DistanceResultd plain;
  fcl::distance(&t.capsule, t.Xc, &t.box, t.Xb, &capped, request, plain);
  EXPECT_GT(plain.min_distance, 0.0) << "plain FCL should call the penetrating pair apart";
  EXPECT_LT(PointBoxSignedDistance(plain.nearest_points[1], Eigen::Vector3d(0.1, 0.1, 0.1)), -1e-3)
      << "its box witness lies inside the box";
  FclNarrowphase capped_np(2, 1e-9);
  const PairDistance d = GuardedDistance(FclSolid{&t.capsule, t.Xc}, FclSolid{&t.box, t.Xb}, capped_np, &fallbacks);
  EXPECT_GE(fallbacks, 1);
  EXPECT_NEAR(d.distance_m, exact.distance_m, 1e-4);
}

TEST_F(FclFaults, IndependentGjkWithSignedDistanceAbortsOnAPenetratingCapsuleBoxTheGuardUsesLibccd) {
  const PenetratingCapsuleBox t;
  EXPECT_DEATH(PlainSignedDistance(t.capsule, t.Xc, t.box, t.Xb, fcl::GST_INDEP), "Assertion");
  const PairDistance d = GuardedDistance(FclSolid{&t.capsule, t.Xc}, FclSolid{&t.box, t.Xb}, np, &fallbacks);
  EXPECT_NEAR(d.distance_m, t.ClosedForm().distance_m, 1e-4);
  EXPECT_LE(-d.distance_m, -t.ClosedForm().distance_m + 1e-4);
}

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> CubeMesh(double half) {
  const TriangleMesh m = TessellateBox(Eigen::Vector3d::Constant(2 * half));
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel();
  bvh->addSubModel(m.vertices, tris);
  bvh->endModel();
  return bvh;
}

TEST_F(FclFaults, MeshSphereWitnessPointsComeInLocalFramesTheGuardMapsThem) {
  // Cube mesh (half 0.1) at (1, 2, 3) turned 0.5 rad about z; sphere r = 0.05 at 0.3 along its x axis.
  const auto mesh = CubeMesh(0.1);
  const fcl::Sphered sphere(0.05);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const fcl::Transform3d Xm = FclPose(R, {1, 2, 3});
  const fcl::Transform3d Xs = FclPose(Eigen::Matrix3d::Identity(), Xm * Eigen::Vector3d(0.3, 0, 0));
  const Eigen::Vector3d on_mesh = Xm * Eigen::Vector3d(0.1, 0, 0), on_sphere = Xm * Eigen::Vector3d(0.25, 0, 0);
  fcl::DistanceRequestd request(true, false);
  fcl::DistanceResultd plain;
  fcl::distance(mesh.get(), Xm, &sphere, Xs, request, plain);
  EXPECT_NEAR(plain.min_distance, 0.15, 1e-12);
  EXPECT_GT((plain.nearest_points[0] - on_mesh).norm(), 0.5) << "plain FCL's mesh point is not in the base frame";
  EXPECT_GT((plain.nearest_points[1] - on_sphere).norm(), 0.5) << "nor its sphere point";
  const PairDistance d = GuardedDistance(FclSolid{mesh.get(), Xm}, FclSolid{&sphere, Xs}, np, &fallbacks);
  EXPECT_NEAR(d.distance_m, 0.15, 1e-12);
  EXPECT_NEAR((d.p_a - on_mesh).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.p_b - on_sphere).norm(), 0.0, 1e-12);
}

TEST_F(FclFaults, SignedDistanceOnAPenetratingMeshAbortsTheGuardTakesTheHullDepth) {
  const auto mesh = CubeMesh(0.1);
  const fcl::Boxd box(0.2, 0.2, 0.2);
  const fcl::Transform3d Xm = fcl::Transform3d::Identity();
  const fcl::Transform3d Xb = FclPose(Eigen::Matrix3d::Identity(), {0.19, 0.0, 0.0});  // overlap 0.01 in x
  EXPECT_DEATH(PlainSignedDistance(*mesh, Xm, box, Xb, fcl::GST_LIBCCD), "Assertion");
  // The hull of the cube mesh: the same cube, as FCL Convex with its planes and edges.
  const TriangleMesh cube = TessellateBox(Eigen::Vector3d::Constant(0.2));
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(cube.vertices);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : cube.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  const fcl::Convexd hull(vertices, static_cast<int>(cube.triangles.size()), faces);
  const auto planes = internal::FacePlanes(cube.vertices, cube.triangles);
  const auto edges = internal::EdgeDirections(cube.vertices, cube.triangles);
  EXPECT_EQ(planes.size(), 6u);
  EXPECT_EQ(edges.size(), 3u);
  FclSolid a{mesh.get(), Xm};
  a.hull = &hull;
  a.hull_planes = &planes;
  a.hull_edges = &edges;
  const PairDistance d = GuardedDistance(a, FclSolid{&box, Xb}, np, &fallbacks);
  EXPECT_NEAR(d.distance_m, -0.01, 1e-9);
  EXPECT_NEAR(std::abs(d.p_a.x() - 0.1), 0.0, 1e-6);   // the mesh's deepest point: on its +x face
  EXPECT_NEAR(std::abs(d.p_b.x() - 0.09), 0.0, 1e-6);  // the box's -x face
}

// FCL's DefaultDistanceFunction stops at the first pair in contact; the world keeps searching and
// reports the deepest penetration.
TEST_F(FclFaults, DefaultBroadphaseCallbackStopsAtTheFirstContactTheWorldFindsTheDeepest) {
  // A 1 m bar link along x (probe robot) overlapping a shallow box near x = 0.95 by 0.01 and a deep one
  // near x = 0.05 by 0.05 (in z).
  const std::string xml = R"(<robot name="bar"><link name="base"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="bar"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="bar"><collision><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision></link>
</robot>)";
  const RobotModel bar = RobotModel::FromUrdfString(xml, "bar.urdf", "/tmp");
  const RobotGeometry geometry = RobotGeometry::FromModel(bar);
  Obstacle shallow, deep;
  shallow.name = "shallow";
  shallow.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  shallow.X_BO.translation() = Eigen::Vector3d(0.95, 0, 0.09);
  deep.name = "deep";
  deep.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  deep.X_BO.translation() = Eigen::Vector3d(0.05, 0, 0.05);
  int default_found_shallow = 0;
  for (const auto& order : {std::vector<Obstacle>{shallow, deep}, std::vector<Obstacle>{deep, shallow}}) {
    // Plain FCL: the same boxes in a DynamicAABBTreeCollisionManager with the default callback.
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    fcl::DynamicAABBTreeCollisionManagerd manager;
    for (const Obstacle& o : order) {
      objects.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(o.size_m),
                                                                FclPose(Eigen::Matrix3d::Identity(), o.X_BO.translation())));
      manager.registerObject(objects.back().get());
    }
    manager.setup();
    fcl::CollisionObjectd link(std::make_shared<fcl::Boxd>(1.0, 0.1, 0.1), FclPose(Eigen::Matrix3d::Identity(), {0.5, 0, 0}));
    fcl::DefaultDistanceData<double> data;
    data.request.enable_signed_distance = true;
    data.request.enable_nearest_points = true;
    manager.distance(&link, &data, fcl::DefaultDistanceFunction);
    if (data.result.min_distance > -0.03) ++default_found_shallow;

    CollisionWorldOptions options;
    options.model = CollisionModel::kConvex;
    const CollisionWorld world(bar, geometry, order, options);
    auto ws = world.MakeWorkspace();
    ClearanceResult r;
    world.Evaluate(Eigen::VectorXd::Zero(1), *ws, &r);
    EXPECT_NEAR(r.min_clearance_m, -0.05, 1e-9);
    EXPECT_EQ(world.obstacles()[static_cast<std::size_t>(r.closest_obstacle)].name, "deep");
  }
  EXPECT_GE(default_found_shallow, 1) << "FCL's default callback should stop at the shallow contact in one order";
}

// Our GJK fallback from a wrong starting pair: a 0.2 m cube at the origin and another turned 45 degrees
// about z with its centre 0.5 m away along the diagonal. By hand: the turned cube's near face is 0.4 m
// from the origin along the diagonal, the first cube's corner reaches 0.1 sqrt(2) along it, so the
// distance is 0.4 - 0.1 sqrt(2); started from a far corner and the other cube's centre it must find it.
TEST(GuardedNarrowphase, OurGjkFindsTheClosestPairFromAWrongStart) {
  const fcl::Boxd box(0.2, 0.2, 0.2);
  fcl::Transform3d X1 = fcl::Transform3d::Identity();
  fcl::Transform3d X2 = fcl::Transform3d::Identity();
  X2.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X2.translation() = 0.5 * Eigen::Vector3d(std::sqrt(0.5), std::sqrt(0.5), 0.0);
  PairDistance d;
  d.p_a = Eigen::Vector3d(0.1, -0.1, 0.1);
  d.p_b = X2.translation();
  d.distance_m = (d.p_a - d.p_b).norm();
  ASSERT_TRUE(internal::RefineApart(FclSolid{&box, X1}, FclSolid{&box, X2}, 1e-9, &d));
  EXPECT_NEAR(d.distance_m, 0.4 - 0.1 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(d.p_a.x(), 0.1, 1e-9);
  EXPECT_NEAR(d.p_a.y(), 0.1, 1e-9);
  EXPECT_NEAR((d.p_b - d.p_a).normalized().dot(Eigen::Vector3d(1, 1, 0).normalized()), 1.0, 1e-9);
}

// Our GJK fallback on a curved solid, where the iteration converges over many steps rather than in a few:
// 200 seeded spheres apart from turned boxes, each started from a wrong pair (a box corner and the sphere's
// centre). The oracle is the closed form: in the box's frame the nearest box point to the centre c is c
// clamped to the half extents h, and the distance is |c - clamp(c)| - r.
TEST(GuardedNarrowphase, OurGjkMatchesTheClosedFormOfSpheresApartFromTurnedBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  // Every draw in its own statement, so that GCC and clang (the sanitized build) test the same cases.
  const auto draw3 = [&](double scale) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = scale * unit(rng);
    return v;
  };
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(0.05) + 0.15 * draw3(1.0).cwiseAbs();
    const double r = 0.02 + 0.08 * std::abs(unit(rng));
    const fcl::Boxd box(2.0 * h);
    const fcl::Sphered sphere(r);
    fcl::Transform3d Xb = fcl::Transform3d::Identity();
    Eigen::Vector4d q;
    for (int i = 0; i < 4; ++i) q[i] = unit(rng);
    Xb.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    Xb.translation() = draw3(1.0);
    const Eigen::Vector3d c_local = draw3(0.5);
    const Eigen::Vector3d nearest_local = c_local.cwiseMax(-h).cwiseMin(h);
    const double distance = (c_local - nearest_local).norm() - r;
    if (distance < 0.01) continue;  // apart by at least 1 cm
    fcl::Transform3d Xs = fcl::Transform3d::Identity();
    Xs.translation() = Xb * c_local;
    PairDistance d;
    d.p_a = Xb * Eigen::Vector3d(-h.x(), h.y(), -h.z());
    d.p_b = Xs.translation();
    d.distance_m = (d.p_a - d.p_b).norm();
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_TRUE(internal::RefineApart(FclSolid{&box, Xb}, FclSolid{&sphere, Xs}, 1e-9, &d));
    EXPECT_NEAR(d.distance_m, distance, 1e-7);
    EXPECT_LT((d.p_a - Xb * nearest_local).norm(), 1e-4);
    EXPECT_NEAR((d.p_b - Xs.translation()).norm(), r, 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 50);
}

}  // namespace
}  // namespace srsplan
