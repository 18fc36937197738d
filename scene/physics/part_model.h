#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"

namespace srsplan::physics {

/** A collision primitive of a part's link, in the link frame. */
struct PartCollision {
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind{Kind::kBox};
  /** Pose of the primitive in the link frame; cylinders lie along its z axis. */
  Eigen::Isometry3d X_LS{Eigen::Isometry3d::Identity()};
  /** Box: full sizes (x, y, z); cylinder: (radius, length, 0); sphere: (radius, 0, 0) (m). */
  Eigen::Vector3d dimensions_m{Eigen::Vector3d::Zero()};
};

/** A visual mesh of a part's link (drawn by the report; the physics uses the collisions only). */
struct PartVisual {
  /** The mesh file, resolved against the URDF's folder. */
  std::string mesh_path;
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  /** Pose of the mesh in the link frame. */
  Eigen::Isometry3d X_LV{Eigen::Isometry3d::Identity()};
};

/** Kind of the joint that attaches a part link to its parent. */
enum class PartJointKind { kRoot, kFixed, kPrismatic, kRevolute };

/** One link of a part (the gripper, the bolt in its hole), as its URDF describes it. */
struct PartLink {
  std::string name;
  /** Index of the parent link in PartModel::links; -1 for the root. */
  int parent{-1};
  PartJointKind joint{PartJointKind::kRoot};
  std::string joint_name;
  /** Pose of this link's frame (the joint frame) in the parent link's frame at q = 0. */
  Eigen::Isometry3d X_PL{Eigen::Isometry3d::Identity()};
  /** Unit joint axis in this link's frame. */
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  /** Joint limits (m or rad), velocity limit (m/s or rad/s) and effort (N or N m) as written. */
  double lower{0.0};
  double upper{0.0};
  double velocity{0.0};
  double effort{0.0};
  /** A <mimic>: the joint this one follows and the multiplier (q = multiplier * q_other). */
  std::string mimic_joint;
  double mimic_multiplier{1.0};
  /** Mass properties in the link frame (BodyInertia's convention). */
  BodyInertia inertia;
  std::vector<PartCollision> collisions;
  std::vector<PartVisual> visuals;
};

/** A small articulated part read from a URDF: links in the file's tree order (parents first). */
struct PartModel {
  std::string name;
  /** The file it came from, for messages. */
  std::string source;
  std::vector<PartLink> links;

  /** Index of the link named `name`, or -1. */
  int LinkIndex(const std::string& name) const;
  /** Index of the link whose joint is named `joint_name`, or -1. */
  int JointLinkIndex(const std::string& joint_name) const;
};

/** Reads a part from a URDF file. Throws ModelError naming the file and the element when the file is
 *  missing or malformed, or a joint is of a kind parts do not use (floating, planar). */
PartModel LoadPartModel(const std::string& urdf_path);

}  // namespace srsplan::physics
