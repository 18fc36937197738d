#include "scene/robot_geometry.h"

#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "ik/srs_structure.h"
#include "scene/shape_tessellation.h"

namespace srsplan {
namespace {

void Append(const TriangleMesh& part, const Eigen::Isometry3d& X_BS, TriangleMesh* out) {
  const int offset = static_cast<int>(out->vertices.size());
  for (const Eigen::Vector3d& v : part.vertices) out->vertices.push_back(X_BS * v);
  for (const Eigen::Vector3i& t : part.triangles) out->triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

TriangleMesh ShapeMesh(const Shape& shape, const RobotGeometryOptions& options) {
  switch (shape.type) {
    case ShapeType::kMesh: return LoadShapeMesh(shape);
    case ShapeType::kBox: return TessellateBox(shape.dimensions_m);
    case ShapeType::kCylinder:
      return TessellateCylinder(shape.dimensions_m.x(), shape.dimensions_m.y(), options.circle_segments);
    case ShapeType::kSphere: return TessellateSphere(shape.dimensions_m.x(), options.circle_segments);
  }
  throw ModelError(shape.link_name + ": unknown shape type");
}

std::string ShapeLabel(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kMesh: return "mesh '" + shape.mesh_uri + "'";
    case ShapeType::kBox: return "box";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kSphere: return "sphere";
  }
  return "shape";
}

// The chain direction of `body` in its own frame: towards the next joint (the tip for the last body).
Eigen::Vector3d ChainDirection(const RobotModel& model, int body) {
  return body < model.num_joints() ? model.joint(body).X_PJ.translation() : model.X_NT().translation();
}

Eigen::Vector3d PrincipalAxis(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return eig.eigenvectors().col(2);
}

}  // namespace

RobotGeometry RobotGeometry::FromModel(const RobotModel& model, const RobotGeometryOptions& options) {
  if (options.circle_segments < 4 || options.circle_segments % 2 != 0) {
    throw ModelError("robot geometry: circle_segments: expected an even number >= 4, got " +
                     std::to_string(options.circle_segments));
  }
  if (!(options.srs_tolerance_m > 0.0)) {
    throw ModelError("robot geometry: srs_tolerance_m: expected a positive number of metres");
  }
  const int bodies = model.num_joints() + 1;
  RobotGeometry g;
  g.link_of_body_.assign(static_cast<std::size_t>(bodies), -1);
  g.body_names_.resize(static_cast<std::size_t>(bodies));
  g.body_names_[0] = model.base_link();
  for (int i = 1; i < bodies; ++i) {
    const std::string& child = model.joint(i - 1).child_link;
    g.body_names_[static_cast<std::size_t>(i)] = child.empty() ? "body_" + std::to_string(i) : child;
  }

  std::vector<TriangleMesh> meshes(static_cast<std::size_t>(bodies));
  for (const Shape& shape : model.shapes()) {
    if (!shape.collision) continue;
    if (shape.body < 0 || shape.body >= bodies) {
      throw ModelError(model.source_name() + ": link '" + shape.link_name + "': shape on body " +
                       std::to_string(shape.body) + ", the chain has " + std::to_string(bodies) + " bodies");
    }
    try {
      Append(ShapeMesh(shape, options), shape.X_BS, &meshes[static_cast<std::size_t>(shape.body)]);
    } catch (const std::exception& e) {
      throw ModelError(model.source_name() + ": link '" + shape.link_name + "' collision " + ShapeLabel(shape) +
                       ": " + e.what());
    }
  }

  for (int body = 0; body < bodies; ++body) {
    TriangleMesh& mesh = meshes[static_cast<std::size_t>(body)];
    if (mesh.triangles.empty()) continue;
    LinkGeometry link;
    link.body = body;
    link.name = g.body_names_[static_cast<std::size_t>(body)];
    const Eigen::Vector3d chain = ChainDirection(model, body);
    link.axis = chain.norm() > 1e-9 ? chain.normalized() : PrincipalAxis(mesh.vertices);
    try {
      link.hull = ComputeConvexHull(mesh.vertices);
      link.capsule = FitCapsule(mesh.vertices, link.axis);
    } catch (const std::invalid_argument& e) {
      throw ModelError(model.source_name() + ": link '" + link.name + "' collision geometry: " + e.what());
    }
    link.mesh = std::move(mesh);
    g.link_of_body_[static_cast<std::size_t>(body)] = static_cast<int>(g.links_.size());
    g.links_.push_back(std::move(link));
  }

  try {
    ExtractSrsStructure(model, options.srs_tolerance_m);
    // The elbow of an SRS arm is joint 4 (paper Fig. 1, P3): it joins bodies 3 and 4.
    g.elbow_bodies_ = std::array<int, 2>{3, 4};
    for (int body : *g.elbow_bodies_) {
      if (g.LinkOfBody(body) >= 0) g.elbow_links_.push_back(g.LinkOfBody(body));
    }
  } catch (const ModelError&) {
    g.elbow_bodies_.reset();
  }
  return g;
}

int RobotGeometry::LinkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace srsplan
