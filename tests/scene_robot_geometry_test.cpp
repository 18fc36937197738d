// Unit tests of the robot's collision geometry (scene/robot_geometry, capsule, convex_hull,
// shape_tessellation) and of obstacle validation. Oracles: closed-form volumes and capsules, the
// generator's shell dimensions (tools/generate_iiwa14_meshes.py), plane tests written here.
#include "scene/robot_geometry.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/capsule.h"
#include "scene/convex_hull.h"
#include "scene/obstacle.h"
#include "scene/shape_tessellation.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using ::testing::HasSubstr;
using srsplan::testing::Iiwa;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::ReadText;
using srsplan::testing::ReplaceOnce;

// Signed distance from p to the plane of triangle t (positive outside for an outward triangle).
double PlaneDistance(const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3i& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d& a = v[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d n = (v[static_cast<std::size_t>(t[1])] - a).cross(v[static_cast<std::size_t>(t[2])] - a);
  return (p - a).dot(n.normalized());
}

double MeshVolume(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& tris) {
  double six = 0.0;
  for (const auto& t : tris) {
    six += v[static_cast<std::size_t>(t[0])].dot(v[static_cast<std::size_t>(t[1])].cross(v[static_cast<std::size_t>(t[2])]));
  }
  return six / 6.0;
}

void ExpectHullContains(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points, double tol) {
  for (const auto& t : hull.triangles) {
    for (const auto& p : points) ASSERT_LE(PlaneDistance(hull.vertices, t, p), tol) << p.transpose();
  }
}

// ---------- tessellation ----------

TEST(ShapeTessellation, BoxIsTheBoxWithOutwardFaces) {
  const TriangleMesh m = TessellateBox({0.2, 0.4, 0.6});
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(MeshVolume(m.vertices, m.triangles), 0.2 * 0.4 * 0.6, 1e-15);
  for (const auto& v : m.vertices) EXPECT_TRUE((v.cwiseAbs() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm() < 1e-15);
}

TEST(ShapeTessellation, CylinderPrismTouchesAndContainsTheCylinder) {
  const double r = 0.05, l = 0.3;
  const TriangleMesh m = TessellateCylinder(r, l, 16);
  // Every face plane is at distance >= r from the axis segment's nearest point: side faces exactly r.
  double nearest_side = 1e9;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (m.vertices[static_cast<std::size_t>(t[1])] - a).cross(m.vertices[static_cast<std::size_t>(t[2])] - a).normalized();
    if (std::abs(n.z()) < 1e-12) nearest_side = std::min(nearest_side, a.dot(n));
    else EXPECT_NEAR(std::abs(a.z()), 0.5 * l, 1e-15);
  }
  EXPECT_NEAR(nearest_side, r, 1e-15);
  // Volume of a regular 16-gon prism circumscribing the circle: N r^2 tan(pi/N) l.
  EXPECT_NEAR(MeshVolume(m.vertices, m.triangles), 16 * r * r * std::tan(M_PI / 16) * l, 1e-15);
}

TEST(ShapeTessellation, SpherePolyhedronContainsAndTouchesTheSphere) {
  const double r = 0.08;
  const TriangleMesh m = TessellateSphere(r, 16);
  double nearest = 1e9;
  for (const auto& t : m.triangles) nearest = std::min(nearest, -PlaneDistance(m.vertices, t, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(nearest, r, 1e-15);
  EXPECT_GT(MeshVolume(m.vertices, m.triangles), 4.0 / 3.0 * M_PI * r * r * r);
}

// ---------- convex hull ----------

TEST(ConvexHull, CubeWithInteriorAndFacePointsIsTheCube) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 20; ++i) points.emplace_back(u(rng), u(rng), 1.0);  // on the top face
  std::shuffle(points.begin(), points.end(), rng);
  const ConvexHull hull = ComputeConvexHull(points);
  std::set<std::array<double, 3>> corners;
  for (const auto& v : hull.vertices) corners.insert({v.x(), v.y(), v.z()});
  std::set<std::array<double, 3>> expected;
  for (int i = 0; i < 8; ++i) expected.insert({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  EXPECT_EQ(corners, expected);
  EXPECT_EQ(hull.triangles.size(), 12u);
  EXPECT_NEAR(MeshVolume(hull.vertices, hull.triangles), 1.0, 1e-12);
  ExpectHullContains(hull, points, 1e-12);
}

TEST(ConvexHull, RandomCloudIsContainedWithOutwardFaces) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 500; ++i) points.emplace_back(n(rng), n(rng), 0.3 * n(rng));
  const ConvexHull hull = ComputeConvexHull(points);
  ExpectHullContains(hull, points, 1e-9);
  EXPECT_GT(MeshVolume(hull.vertices, hull.triangles), 0.0);
  // Every hull vertex is one of the input points.
  for (const auto& v : hull.vertices) {
    EXPECT_TRUE(std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& p) { return (p - v).norm() < 1e-12; }));
  }
}

TEST(ConvexHull, FlatOrTooFewPointsAreErrors) {
  std::vector<Eigen::Vector3d> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  try {
    ComputeConvexHull(flat);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("lie in one plane"));
  }
  try {
    ComputeConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("at least 4 points, got 3"));
  }
}

// ---------- capsule fit ----------

void ExpectContainsAndTight(const Capsule& c, const std::vector<Eigen::Vector3d>& points) {
  double worst = -1e9;
  for (const auto& p : points) worst = std::max(worst, CapsuleSignedDistance(c, p));
  EXPECT_LE(worst, 1e-12) << "a point is outside the capsule";
  EXPECT_GE(worst, -1e-12) << "no point lies on the capsule: the fit is not tight";
}

TEST(CapsuleFit, PointsOnACapsuleGiveThatCapsule) {
  // Rings on the cylinder and both hemispheres of r = 0.1 around the segment (0.2, -0.1, 0)-(0.2, -0.1, 0.5).
  const Eigen::Vector3d a(0.2, -0.1, 0.0), b(0.2, -0.1, 0.5);
  const double r = 0.1;
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 12; ++k) {
    const double phi = 2 * M_PI * k / 12;
    for (int j = 0; j <= 6; ++j) {
      const double lat = 0.5 * M_PI * j / 6;  // from the equator to the pole
      const Eigen::Vector3d d(std::cos(lat) * std::cos(phi), std::cos(lat) * std::sin(phi), std::sin(lat));
      points.push_back(b + r * d);
      points.push_back(a + r * Eigen::Vector3d(d.x(), d.y(), -d.z()));
    }
    for (int j = 1; j < 5; ++j) points.push_back(a + (b - a) * j / 5.0 + r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0));
  }
  const Capsule c = FitCapsule(points, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(c.radius_m, r, 1e-9);
  EXPECT_NEAR((c.a_m - a).norm(), 0.0, 1e-8);
  EXPECT_NEAR((c.b_m - b).norm(), 0.0, 1e-8);
  ExpectContainsAndTight(c, points);
}

TEST(CapsuleFit, RandomCloudsAreContainedAndTight) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("seed 3, trial " + std::to_string(trial));
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 100; ++i) points.emplace_back(0.05 * n(rng), 0.05 * n(rng), 0.2 * n(rng));
    const Eigen::Vector3d axis(0.1 * n(rng), 0.1 * n(rng), 1.0);
    const Capsule c = FitCapsule(points, axis);
    ExpectContainsAndTight(c, points);
    EXPECT_LT((c.b_m - c.a_m).cross(axis).norm(), 1e-12 * (1 + (c.b_m - c.a_m).norm()));
  }
}

TEST(CapsuleFit, BadInputIsAnError) {
  EXPECT_THROW(FitCapsule({}, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(FitCapsule({Eigen::Vector3d::Zero()}, Eigen::Vector3d::Zero()), std::invalid_argument);
}

// ---------- the iiwa ----------

TEST(RobotGeometry, IiwaHasOneLinkPerBodyInChainOrderAndTheElbowFromTheChain) {
  const RobotGeometry g = RobotGeometry::FromModel(Iiwa());
  ASSERT_EQ(g.num_bodies(), 8);
  ASSERT_EQ(g.num_links(), 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(g.link(i).body, i);
    EXPECT_EQ(g.link(i).name, "iiwa_link_" + std::to_string(i));
    EXPECT_EQ(g.LinkOfBody(i), i);
    EXPECT_EQ(g.LinkIndex("iiwa_link_" + std::to_string(i)), i);
  }
  EXPECT_EQ(g.LinkIndex("iiwa_flange"), -1);  // folded into body 7
  ASSERT_TRUE(g.elbow_bodies().has_value());
  EXPECT_EQ((*g.elbow_bodies())[0], 3);
  EXPECT_EQ((*g.elbow_bodies())[1], 4);
  ASSERT_EQ(g.elbow_links().size(), 2u);
  EXPECT_EQ(g.link(g.elbow_links()[0]).name, "iiwa_link_3");
  EXPECT_EQ(g.link(g.elbow_links()[1]).name, "iiwa_link_4");
}

TEST(RobotGeometry, IiwaCapsulesAndHullsContainEveryVertexAndFitTheShells) {
  const RobotGeometry g = RobotGeometry::FromModel(Iiwa());
  // Shell radii and z extents of tools/generate_iiwa14_meshes.py (flat or hemispherical ends); body 7
  // carries link 7 (z 0 .. 0.035) and the flange disc (0.035 .. 0.045).
  const double radius[8] = {0.090, 0.070, 0.070, 0.070, 0.065, 0.060, 0.060, 0.050};
  const double z_lo[8] = {0.0, 0.0, -0.070, 0.0, -0.065, 0.0, -0.060, 0.0};
  const double z_hi[8] = {0.1575, 0.2725, 0.2045, 0.2855, 0.1845, 0.2755, 0.081, 0.045};
  for (int i = 0; i < g.num_links(); ++i) {
    const LinkGeometry& link = g.link(i);
    SCOPED_TRACE(link.name);
    EXPECT_NEAR((link.axis - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
    double lo = 1e9, hi = -1e9, rho = 0;
    for (const auto& v : link.mesh.vertices) {
      lo = std::min(lo, v.z());
      hi = std::max(hi, v.z());
      rho = std::max(rho, std::hypot(v.x(), v.y()));
    }
    EXPECT_NEAR(lo, z_lo[i], 1e-6);
    EXPECT_NEAR(hi, z_hi[i], 1e-6);
    EXPECT_NEAR(rho, radius[i], 1e-6);
    ExpectContainsAndTight(link.capsule, link.mesh.vertices);
    // The shells are round about z: the capsule's axis is the link's z axis, no thinner than the
    // shell, and at most 10 mm fatter (the volume trade-off against the flat ends).
    EXPECT_LT(std::hypot(link.capsule.a_m.x(), link.capsule.a_m.y()), 1e-6);
    EXPECT_LT(std::hypot(link.capsule.b_m.x(), link.capsule.b_m.y()), 1e-6);
    EXPECT_GE(link.capsule.radius_m, radius[i] - 1e-6);
    EXPECT_LE(link.capsule.radius_m, radius[i] + 0.010);
    ExpectHullContains(link.hull, link.mesh.vertices, 1e-9);
    // Each shell is a convex solid of revolution: the hull's volume is the mesh's. Body 7 joins two
    // shells (link 7 and the flange, chamfered where they meet): its hull is larger.
    const double hull_volume = MeshVolume(link.hull.vertices, link.hull.triangles);
    const double mesh_volume = MeshVolume(link.mesh.vertices, link.mesh.triangles);
    // (to 1e-5 relative: the generator rounds to 1e-6 m and the STL stores floats, so the shells are convex only to rounding).
    if (i < 7) EXPECT_NEAR(hull_volume, mesh_volume, 1e-5 * mesh_volume);
    else EXPECT_GT(hull_volume, mesh_volume);
  }
}

// The iiwa URDF with link 2 a box, link 3 a cylinder, link 5 a sphere, link 6 without collision.
std::string PrimitivesUrdf() {
  std::string xml = ReadText(IiwaUrdfPath());
  xml = ReplaceOnce(xml, R"(<geometry><mesh filename="package://iiwa14_description/meshes/collision/link_2.stl"/></geometry>)",
                    R"(<geometry><box size="0.1 0.12 0.2"/></geometry>)");
  xml = ReplaceOnce(xml, R"(<geometry><mesh filename="package://iiwa14_description/meshes/collision/link_3.stl"/></geometry>)",
                    R"(<geometry><cylinder radius="0.06" length="0.25"/></geometry>)");
  xml = ReplaceOnce(xml, R"(<geometry><mesh filename="package://iiwa14_description/meshes/collision/link_5.stl"/></geometry>)",
                    R"(<geometry><sphere radius="0.07"/></geometry>)");
  xml = ReplaceOnce(xml, R"(<collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://iiwa14_description/meshes/collision/link_6.stl"/></geometry>
    </collision>)", "");
  return xml;
}

TEST(RobotGeometry, UrdfPrimitivesAreTessellatedAroundThemAndABodyWithoutGeometryHasNoLink) {
  const RobotModel model = RobotModel::FromUrdfString(PrimitivesUrdf(), "primitives.urdf",
                                                      SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf");
  const RobotGeometry g = RobotGeometry::FromModel(model);
  EXPECT_EQ(g.num_bodies(), 8);
  ASSERT_EQ(g.num_links(), 7);
  EXPECT_EQ(g.LinkOfBody(6), -1);
  EXPECT_EQ(g.body_names()[6], "iiwa_link_6");
  EXPECT_EQ(g.LinkIndex("iiwa_link_6"), -1);

  const LinkGeometry& box = g.link(g.LinkOfBody(2));
  EXPECT_EQ(box.mesh.vertices.size(), 8u);
  EXPECT_EQ(box.hull.vertices.size(), 8u);
  EXPECT_NEAR(MeshVolume(box.hull.vertices, box.hull.triangles), 0.1 * 0.12 * 0.2, 1e-12);
  ExpectContainsAndTight(box.capsule, box.mesh.vertices);

  const LinkGeometry& cyl = g.link(g.LinkOfBody(3));
  // The capsule contains the true cylinder: its rim circles (radius 0.06 at z = +-0.125).
  std::vector<Eigen::Vector3d> rim;
  for (int k = 0; k < 360; ++k) {
    for (double z : {-0.125, 0.125}) rim.emplace_back(0.06 * std::cos(k * M_PI / 180), 0.06 * std::sin(k * M_PI / 180), z);
  }
  for (const auto& p : rim) EXPECT_LE(CapsuleSignedDistance(cyl.capsule, p), 1e-12);
  ExpectHullContains(cyl.hull, rim, 1e-12);

  const LinkGeometry& sph = g.link(g.LinkOfBody(5));
  // A sphere's smallest enclosing capsule along the chain is a ball no smaller than the sphere.
  EXPECT_GE(sph.capsule.radius_m, 0.07 - 1e-12);
  EXPECT_LT((sph.capsule.b_m - sph.capsule.a_m).norm(), 0.01);
  ASSERT_EQ(g.elbow_links().size(), 2u);
}

TEST(RobotGeometry, ANonSrsChainHasNoElbow) {
  std::string xml = ReadText(IiwaUrdfPath());
  xml = ReplaceOnce(xml, R"(<origin xyz="0 0 0.2045" rpy="0 0 0"/>)", R"(<origin xyz="0.03 0 0.2045" rpy="0 0 0"/>)");
  const RobotModel model = RobotModel::FromUrdfString(xml, "offset.urdf", SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf");
  const RobotGeometry g = RobotGeometry::FromModel(model);
  EXPECT_FALSE(g.elbow_bodies().has_value());
  EXPECT_TRUE(g.elbow_links().empty());
  EXPECT_EQ(g.num_links(), 8);
}

TEST(RobotGeometry, AMissingMeshIsAnErrorNamingTheLinkAndTheFile) {
  std::string xml = ReadText(IiwaUrdfPath());
  xml = ReplaceOnce(xml, "collision/link_4.stl", "collision/no_such_link.stl");
  RobotModelOptions options;
  options.require_meshes = false;
  const RobotModel model = RobotModel::FromUrdfString(xml, "missing.urdf", SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf", options);
  try {
    RobotGeometry::FromModel(model);
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing.urdf: link 'iiwa_link_4' collision mesh"));
    EXPECT_THAT(e.what(), HasSubstr("no_such_link.stl"));
  }
}

// ---------- obstacles ----------

Obstacle GeometryBox(const Eigen::Vector3d& size) {
  Obstacle o;
  o.name = "crate";
  o.shape = ObstacleShape::kBox;
  o.size_m = size;
  return o;
}

TEST(Obstacle, ShapeNamesRoundTripAndUnknownNamesAreRejected) {
  for (ObstacleShape s : {ObstacleShape::kBox, ObstacleShape::kSphere, ObstacleShape::kCylinder, ObstacleShape::kCapsule,
                          ObstacleShape::kPlane, ObstacleShape::kMesh}) {
    EXPECT_EQ(ParseObstacleShape(to_string(s)), s);
  }
  EXPECT_EQ(to_string(ObstacleShape::kPlane), "plane");
  EXPECT_FALSE(ParseObstacleShape("cone").has_value());
  Obstacle o = GeometryBox({1, 1, 1});
  o.shape = static_cast<ObstacleShape>(42);
  EXPECT_EQ(ValidateObstacle(o).value_or(""), "shape: unknown shape 42 (expected box, sphere, cylinder, capsule, plane or mesh)");
}

TEST(Obstacle, NonPositiveSizesAreNamedWithTheirField) {
  EXPECT_FALSE(ValidateObstacle(GeometryBox({0.1, 0.2, 0.3})).has_value());
  EXPECT_EQ(ValidateObstacle(GeometryBox({0.1, 0.0, 0.3})).value_or(""), "size_m: expected three positive numbers, got [0.1, 0, 0.3]");
  Obstacle s;
  s.name = "ball";
  s.shape = ObstacleShape::kSphere;
  s.radius_m = -0.1;
  EXPECT_EQ(ValidateObstacle(s).value_or(""), "radius_m: expected a positive number, got -0.1");
  Obstacle c;
  c.name = "pillar";
  c.shape = ObstacleShape::kCylinder;
  c.radius_m = 0.1;
  EXPECT_EQ(ValidateObstacle(c).value_or(""), "length_m: expected a positive number, got 0");
  c.shape = ObstacleShape::kCapsule;
  c.length_m = std::nan("");
  EXPECT_EQ(ValidateObstacle(c).value_or(""), "length_m: expected a positive number, got nan");
  Obstacle unnamed = GeometryBox({1, 1, 1});
  unnamed.name.clear();
  EXPECT_EQ(ValidateObstacle(unnamed).value_or(""), "name: expected a non-empty name");
  Obstacle skew = GeometryBox({1, 1, 1});
  skew.X_BO.linear() << 1, 0.1, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_EQ(ValidateObstacle(skew).value_or(""), "pose: expected a rotation (orthonormal, determinant +1)");
  Obstacle plane;
  plane.name = "table";
  plane.shape = ObstacleShape::kPlane;
  EXPECT_FALSE(ValidateObstacle(plane).has_value());
}

TEST(Obstacle, MeshesNeedTrianglesAndAFileThatExists) {
  Obstacle m;
  m.name = "fixture";
  m.shape = ObstacleShape::kMesh;
  m.mesh_file = "/nonexistent/fixture.stl";
  EXPECT_EQ(ValidateObstacle(m).value_or(""), "mesh: no triangles loaded from '/nonexistent/fixture.stl'");
  try {
    LoadObstacleMesh(&m);
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/fixture.stl: mesh file not found");
  }
  m.mesh_file = SRSPLAN_SOURCE_DIR "/meshes/iiwa14/meshes/collision/link_1.stl";
  m.scale = {2, 2, 2};
  LoadObstacleMesh(&m);
  EXPECT_FALSE(ValidateObstacle(m).has_value());
  m.scale = {1, 0, 1};
  EXPECT_EQ(ValidateObstacle(m).value_or(""), "scale: expected three positive numbers, got [1, 0, 1]");
  m.scale = {1, 1, 1};
  m.mesh.triangles.back() = Eigen::Vector3i(0, 1, 100000);
  EXPECT_THAT(ValidateObstacle(m).value_or(""), HasSubstr("mesh: triangle index out of range"));
}

}  // namespace
}  // namespace srsplan
