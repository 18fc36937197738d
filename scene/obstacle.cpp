#include "scene/obstacle.h"

#include <array>
#include <cmath>
#include <sstream>

namespace srsplan {
namespace {

constexpr std::array<ObstacleShape, 6> kAllShapes{ObstacleShape::kBox,     ObstacleShape::kSphere,
                                                   ObstacleShape::kCylinder, ObstacleShape::kCapsule,
                                                   ObstacleShape::kPlane,   ObstacleShape::kMesh};

std::string Number(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

std::string Vector(const Eigen::Vector3d& v) {
  return "[" + Number(v.x()) + ", " + Number(v.y()) + ", " + Number(v.z()) + "]";
}

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }

std::optional<std::string> PositiveField(const char* field, double x) {
  if (Positive(x)) return std::nullopt;
  return std::string(field) + ": expected a positive number, got " + Number(x);
}

std::optional<std::string> ValidateMesh(const Obstacle& o) {
  if (!(o.scale.allFinite() && o.scale.minCoeff() > 0.0)) {
    return "scale: expected three positive numbers, got " + Vector(o.scale);
  }
  const std::string from = o.mesh_file.empty() ? std::string() : " from '" + o.mesh_file + "'";
  if (o.mesh.triangles.empty()) return "mesh: no triangles loaded" + from;
  const int n = static_cast<int>(o.mesh.vertices.size());
  for (const Eigen::Vector3d& v : o.mesh.vertices) {
    if (!v.allFinite()) return "mesh: a vertex is not finite" + from;
  }
  for (const Eigen::Vector3i& t : o.mesh.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
      return "mesh: triangle index out of range (" + std::to_string(n) + " vertices)" + from;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string to_string(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::kBox: return "box";
    case ObstacleShape::kSphere: return "sphere";
    case ObstacleShape::kCylinder: return "cylinder";
    case ObstacleShape::kCapsule: return "capsule";
    case ObstacleShape::kPlane: return "plane";
    case ObstacleShape::kMesh: return "mesh";
  }
  return "unknown";
}

std::optional<ObstacleShape> ParseObstacleShape(const std::string& name) {
  for (ObstacleShape s : kAllShapes) {
    if (to_string(s) == name) return s;
  }
  return std::nullopt;
}

std::optional<std::string> ValidateObstacle(const Obstacle& o) {
  if (o.name.empty()) return std::string("name: expected a non-empty name");
  if (!o.X_BO.matrix().allFinite()) return std::string("pose: expected finite numbers");
  const Eigen::Matrix3d R = o.X_BO.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 || R.determinant() < 0.0) {
    return std::string("pose: expected a rotation (orthonormal, determinant +1)");
  }
  switch (o.shape) {
    case ObstacleShape::kBox:
      if (o.size_m.allFinite() && o.size_m.minCoeff() > 0.0) return std::nullopt;
      return "size_m: expected three positive numbers, got " + Vector(o.size_m);
    case ObstacleShape::kSphere: return PositiveField("radius_m", o.radius_m);
    case ObstacleShape::kCylinder:
    case ObstacleShape::kCapsule:
      if (auto m = PositiveField("radius_m", o.radius_m)) return m;
      return PositiveField("length_m", o.length_m);
    case ObstacleShape::kPlane: return std::nullopt;
    case ObstacleShape::kMesh: return ValidateMesh(o);
  }
  return "shape: unknown shape " + std::to_string(static_cast<int>(o.shape)) +
         " (expected box, sphere, cylinder, capsule, plane or mesh)";
}

void LoadObstacleMesh(Obstacle* obstacle) { obstacle->mesh = LoadMesh(obstacle->mesh_file, obstacle->scale); }

}  // namespace srsplan
