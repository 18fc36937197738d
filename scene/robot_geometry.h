#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/robot_model.h"
#include "scene/capsule.h"
#include "scene/convex_hull.h"
#include "scene/mesh_loader.h"

namespace srsplan {

/** The collision geometry of one body of the chain, in that body's frame (the frame of the joint that
 *  moves it; the base frame for body 0), in three models of decreasing fidelity. */
struct LinkGeometry {
  /** 0 = the base, i = the body moved by joint i (as RobotModel's Shape::body). */
  int body{0};
  /** The chain link of that body (the base link, or the child link of joint i). */
  std::string name;
  /** Every collision shape of the body, links attached by fixed joints included, merged into one
   *  mesh in the body frame; URDF boxes, cylinders and spheres are tessellated so that the mesh
   *  contains the primitive (see shape_tessellation.h). */
  TriangleMesh mesh;
  /** Convex hull of the mesh's vertices (Qhull). */
  ConvexHull hull;
  /** The smallest-volume capsule along `axis` containing every vertex of `mesh` (FitCapsule). */
  Capsule capsule;
  /** Unit direction of the capsule's axis in the body frame: from the body's joint to the next joint
   *  (or the tip for the last body, joint 1 for the base), i.e. the chain direction; the mesh's
   *  principal axis when the two coincide. */
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
};

/** Options for building the robot's collision geometry. */
struct RobotGeometryOptions {
  /** Segments around the axis when a URDF cylinder or sphere is tessellated (>= 4, even). */
  int circle_segments{32};
  /** How far axes that must meet may miss each other for the chain to count as SRS when the elbow links
   *  are found (m; ExtractSrsStructure): the run's SRS tolerance, so that an arm accepted as SRS for the
   *  IK has its elbow links too. */
  double srs_tolerance_m{1e-4};
};

/**
 * The collision geometry of a RobotModel's chain, one LinkGeometry per body that has collision shapes,
 * fitted once and immutable afterwards (shared by any number of threads and worlds).
 *
 * A body without any collision shape (a geometry-less link) gets no entry: it never collides and has
 * no clearance column; LinkOfBody returns -1 for it.
 */
class RobotGeometry {
 public:
  /** Loads every collision mesh of `model` (LoadShapeMesh) and tessellates its primitives, then
   *  computes the hulls and fits the capsules. Throws ModelError naming the model's file, the link
   *  and the mesh when a mesh cannot be loaded or a body's geometry is flat (no volume). */
  static RobotGeometry FromModel(const RobotModel& model, const RobotGeometryOptions& options = {});

  /** Links in chain order (increasing body). */
  const std::vector<LinkGeometry>& links() const { return links_; }
  int num_links() const { return static_cast<int>(links_.size()); }
  const LinkGeometry& link(int i) const { return links_[static_cast<std::size_t>(i)]; }
  /** Bodies of the chain: num_joints + 1. */
  int num_bodies() const { return static_cast<int>(link_of_body_.size()); }
  /** Index into links() of the body's geometry, or -1 when the body has no collision shape. */
  int LinkOfBody(int body) const { return link_of_body_[static_cast<std::size_t>(body)]; }
  /** Chain link name of every body (also of bodies without geometry). */
  const std::vector<std::string>& body_names() const { return body_names_; }
  /** Index into links() of the link named `name`, or -1. */
  int LinkIndex(const std::string& name) const;

  /** The two bodies that meet at the elbow joint: for an SRS arm (ExtractSrsStructure accepts the
   *  chain at RobotGeometryOptions::srs_tolerance_m) joint 4 joins bodies 3 and 4. nullopt when the chain
   *  is not an SRS arm. */
  const std::optional<std::array<int, 2>>& elbow_bodies() const { return elbow_bodies_; }
  /** Indices into links() of the elbow bodies that have geometry (0, 1 or 2 entries). */
  const std::vector<int>& elbow_links() const { return elbow_links_; }

 private:
  std::vector<LinkGeometry> links_;
  std::vector<int> link_of_body_;
  std::vector<std::string> body_names_;
  std::optional<std::array<int, 2>> elbow_bodies_;
  std::vector<int> elbow_links_;
};

}  // namespace srsplan
