#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "scene/mesh_loader.h"

namespace srsplan {

/** Shape of an obstacle. Cylinders and capsules lie along the obstacle's z axis, centred on its
 *  origin; a plane is the half-space below the obstacle frame's x-y plane (normal = its +z axis, solid
 *  on the -z side), e.g. a table top. */
enum class ObstacleShape { kBox, kSphere, kCylinder, kCapsule, kPlane, kMesh };

/** "box", "sphere", "cylinder", "capsule", "plane", "mesh" (the names of results_formats.md). */
std::string to_string(ObstacleShape shape);

/** The shape named by `name` (the strings of to_string), or nullopt for any other text. */
std::optional<ObstacleShape> ParseObstacleShape(const std::string& name);

/** One rigid obstacle in the robot's base frame: plain data, as a scenario file describes it. */
struct Obstacle {
  std::string name;
  ObstacleShape shape{ObstacleShape::kBox};
  /** Pose of the obstacle frame O in the base frame B. */
  Eigen::Isometry3d X_BO{Eigen::Isometry3d::Identity()};
  /** Box: full edge lengths along x, y, z of O (m), centred on O's origin. */
  Eigen::Vector3d size_m{Eigen::Vector3d::Zero()};
  /** Sphere, cylinder, capsule: radius (m). */
  double radius_m{0.0};
  /** Cylinder, capsule: length along O's z axis (m); for a capsule the length of its segment, the
   *  hemispherical caps add radius_m at each end. */
  double length_m{0.0};
  /** Mesh: the file it was loaded from (for results and messages) and the per-axis scale applied. */
  std::string mesh_file;
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  /** Mesh: its triangles in O, already scaled (see LoadObstacleMesh). */
  TriangleMesh mesh;
};

/** Checks that an obstacle describes a solid: a name, a finite pose with an orthonormal rotation, and
 *  the fields of its shape positive and finite (box size_m, radius_m, length_m, a mesh with triangles
 *  whose indices are in range and finite vertices). Returns nullopt when it does, otherwise a message
 *  naming the field and what was expected, e.g. "size_m: expected three positive numbers, got
 *  [0.1, 0, 0.2]" (the caller prefixes the file and the obstacle). */
std::optional<std::string> ValidateObstacle(const Obstacle& obstacle);

/** Loads `obstacle->mesh` from `obstacle->mesh_file` with `obstacle->scale` (through LoadMesh).
 *  Throws ModelError naming the file when it is missing, unreadable or has no triangles. */
void LoadObstacleMesh(Obstacle* obstacle);

}  // namespace srsplan
