// Unit tests of scene/mesh_loader: every mesh of the iiwa model loads with assimp in the right place
// and size, STL, OBJ and DAE files load, and bad files give errors naming the path.
#include "scene/mesh_loader.h"

#include <algorithm>
#include <map>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace srsplan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

struct MeshBounds {
  Eigen::Vector3d min{Eigen::Vector3d::Constant(1e300)};
  Eigen::Vector3d max{Eigen::Vector3d::Constant(-1e300)};
};

MeshBounds BoundsOf(const TriangleMesh& mesh) {
  MeshBounds b;
  for (const auto& v : mesh.vertices) {
    b.min = b.min.cwiseMin(v);
    b.max = b.max.cwiseMax(v);
  }
  return b;
}

void ExpectWellFormed(const TriangleMesh& mesh) {
  ASSERT_FALSE(mesh.vertices.empty());
  ASSERT_FALSE(mesh.triangles.empty());
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    ASSERT_TRUE(t.minCoeff() >= 0 && t.maxCoeff() < n) << t.transpose();
  }
  for (const auto& v : mesh.vertices) ASSERT_TRUE(v.allFinite());
}

TEST(MeshLoader, EveryIiwaMeshLoadsAroundItsLink) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  // Length of each link along z: the offset to the next joint (the flange's fixed joint for link 7).
  std::map<std::string, double> length;
  for (int i = 0; i < 7; ++i) length["iiwa_link_" + std::to_string(i)] = model.joint(i).X_PJ.translation().z();
  length["iiwa_link_7"] = model.X_NT().translation().z();
  length["iiwa_flange"] = 0.0;

  std::map<std::string, MeshBounds> visual, collision;
  int obj = 0, stl = 0;
  for (const Shape& shape : model.shapes()) {
    SCOPED_TRACE(shape.link_name + " " + shape.mesh_path);
    ASSERT_EQ(shape.type, ShapeType::kMesh);
    const TriangleMesh mesh = LoadShapeMesh(shape);
    ExpectWellFormed(mesh);
    const std::string ext = shape.mesh_path.substr(shape.mesh_path.size() - 4);
    (ext == ".obj" ? obj : stl)++;
    EXPECT_EQ(ext, shape.collision ? ".stl" : ".obj");
    const MeshBounds b = BoundsOf(mesh);
    const double L = length.at(shape.link_name);
    // In the link's own frame, within 0.2 m of the segment from its origin to the next joint.
    EXPECT_GE(b.min.head<2>().minCoeff(), -0.2);
    EXPECT_LE(b.max.head<2>().maxCoeff(), 0.2);
    EXPECT_GE(b.min.z(), std::min(0.0, L) - 0.2);
    EXPECT_LE(b.max.z(), std::max(0.0, L) + 0.2);
    // Not shrunk by a unit mistake: a link shell is at least 3 cm across.
    EXPECT_GE((b.max - b.min).head<2>().minCoeff(), 0.03);
    (shape.collision ? collision : visual)[shape.link_name] = b;
  }
  EXPECT_EQ(obj, 9);
  EXPECT_EQ(stl, 9);
  // Visual and collision shells of a link agree to within 1 cm.
  for (const auto& [link, vb] : visual) {
    ASSERT_EQ(collision.count(link), 1u) << link;
    const MeshBounds& cb = collision.at(link);
    EXPECT_LE((vb.min - cb.min).cwiseAbs().maxCoeff(), 0.01) << link;
    EXPECT_LE((vb.max - cb.max).cwiseAbs().maxCoeff(), 0.01) << link;
  }
}

TEST(MeshLoader, ScaleIsAppliedPerAxis) {
  const std::string path = SRSPLAN_SOURCE_DIR "/meshes/iiwa14/meshes/collision/link_3.stl";
  const TriangleMesh unit = LoadMesh(path);
  const TriangleMesh scaled = LoadMesh(path, Eigen::Vector3d(2.0, 1.0, 0.5));
  ASSERT_EQ(unit.vertices.size(), scaled.vertices.size());
  ASSERT_EQ(unit.triangles.size(), scaled.triangles.size());
  for (std::size_t i = 0; i < unit.vertices.size(); ++i) {
    const Eigen::Vector3d expected = unit.vertices[i].cwiseProduct(Eigen::Vector3d(2.0, 1.0, 0.5));
    ASSERT_LE((scaled.vertices[i] - expected).norm(), 1e-12);
  }
}

TEST(MeshLoader, HandWrittenObjStlAndDae) {
  ScopedTempDir dir("meshes");
  WriteText(dir / "quad.obj", "v 0 0 0\nv 0.1 0 0\nv 0.1 0.2 0\nv 0 0.2 0\nf 1 2 3 4\n");
  const TriangleMesh quad = LoadMesh((dir / "quad.obj").string());
  ExpectWellFormed(quad);
  EXPECT_EQ(quad.triangles.size(), 2u);  // the quad is triangulated
  const MeshBounds qb = BoundsOf(quad);
  EXPECT_LE((qb.max - Eigen::Vector3d(0.1, 0.2, 0.0)).norm(), 1e-7);

  WriteText(dir / "tri.stl", R"(solid t
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 0.3 0 0
  vertex 0 0.3 0
 endloop
endfacet
endsolid t
)");
  const TriangleMesh tri = LoadMesh((dir / "tri.stl").string());
  ExpectWellFormed(tri);
  EXPECT_EQ(tri.triangles.size(), 1u);
  EXPECT_NEAR(BoundsOf(tri).max.x(), 0.3, 1e-7);

  // COLLADA written in millimetres: the unit tag converts it to metres.
  WriteText(dir / "tri.dae", srsplan::testing::TriangleDaeMillimetres(40, 60));
  const TriangleMesh dae = LoadMesh((dir / "tri.dae").string());
  ExpectWellFormed(dae);
  ASSERT_EQ(dae.triangles.size(), 1u);
  const MeshBounds db = BoundsOf(dae);
  EXPECT_NEAR(db.max.x(), 0.04, 1e-7);
  EXPECT_NEAR(db.max.y(), 0.06, 1e-7);
  EXPECT_NEAR(db.max.z(), 0.0, 1e-7);
}

TEST(MeshLoader, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/srsplan/link.stl";
  try {
    LoadMesh(path);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path), HasSubstr("not found")));
  }
}

TEST(MeshLoader, GarbageFileNamesThePath) {
  ScopedTempDir dir("meshes");
  const auto path = (dir / "garbage.stl").string();
  WriteText(path, "this is not a mesh at all\n\x01\x02\x03 nor is this\n");
  try {
    LoadMesh(path);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  const auto unknown = (dir / "mesh.xyz123").string();
  WriteText(unknown, "0 0 0\n");
  try {
    LoadMesh(unknown);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr(unknown));
  }
}

TEST(MeshLoader, FileWithoutTrianglesNamesThePath) {
  ScopedTempDir dir("meshes");
  const auto path = (dir / "points.obj").string();
  WriteText(path, "v 0 0 0\nv 1 0 0\nl 1 2\n");
  try {
    LoadMesh(path);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

TEST(MeshLoader, ShapeErrorsNameTheLink) {
  Shape box;
  box.type = ShapeType::kBox;
  box.link_name = "table";
  try {
    LoadShapeMesh(box);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("table"), HasSubstr("not a mesh")));
  }
  Shape unresolved;
  unresolved.link_name = "gripper";
  unresolved.mesh_uri = "package://nowhere/g.stl";
  try {
    LoadShapeMesh(unresolved);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("gripper"), HasSubstr("package://nowhere/g.stl"), HasSubstr("not resolved")));
  }
}

}  // namespace
}  // namespace srsplan
