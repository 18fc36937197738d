// Reading a gripper or a bolt from its URDF with urdfdom. urdfdom types stay in this file.
#include "scene/physics/part_model.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "ik/urdf_internal.h"

namespace srsplan::physics {
namespace {

using internal::ToIsometry;


}  // namespace

int PartModel::LinkIndex(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int PartModel::JointLinkIndex(const std::string& joint_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].joint_name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

PartModel LoadPartModel(const std::string& urdf_path) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw ModelError(urdf_path + ": cannot open the part's URDF");
  std::stringstream text;
  text << in.rdbuf();
  std::string messages;  // urdfdom's output, kept off stderr under the one lock of console_bridge's handler
  const urdf::ModelInterfaceSharedPtr urdf = internal::ParseUrdf(text.str(), &messages);
  if (!urdf || !urdf->getRoot()) {
    throw ModelError(urdf_path + ": not a valid URDF (urdfdom could not parse it)" + (messages.empty() ? "" : ": " + messages));
  }

  PartModel model;
  model.name = urdf->getName();
  model.source = urdf_path;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit = [&](const urdf::LinkConstSharedPtr& link,
                                                                        int parent) {
    PartLink out;
    out.name = link->name;
    out.parent = parent;
    if (const auto& j = link->parent_joint) {
      out.joint_name = j->name;
      out.X_PL = ToIsometry(j->parent_to_joint_origin_transform);
      out.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      switch (j->type) {
        case urdf::Joint::FIXED: out.joint = PartJointKind::kFixed; break;
        case urdf::Joint::PRISMATIC: out.joint = PartJointKind::kPrismatic; break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: out.joint = PartJointKind::kRevolute; break;
        default:
          throw ModelError(urdf_path + ": joint '" + j->name +
                           "': only fixed, prismatic, revolute and continuous joints are supported in parts");
      }
      if (out.joint != PartJointKind::kFixed) {
        if (out.axis.norm() < 1e-12) throw ModelError(urdf_path + ": joint '" + j->name + "': axis is zero");
        out.axis.normalize();
      }
      if (j->limits) {
        out.lower = j->limits->lower;
        out.upper = j->limits->upper;
        out.velocity = j->limits->velocity;
        out.effort = j->limits->effort;
      }
      if (j->mimic) {
        out.mimic_joint = j->mimic->joint_name;
        out.mimic_multiplier = j->mimic->multiplier;
      }
    }
    if (link->inertial) {
      const auto& inertial = *link->inertial;
      const Eigen::Isometry3d X_LI = ToIsometry(inertial.origin);
      Eigen::Matrix3d I_I;
      I_I << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
          inertial.iyz, inertial.izz;
      out.inertia.mass_kg = inertial.mass;
      out.inertia.p_BC = X_LI.translation();
      out.inertia.I_C = X_LI.linear() * I_I * X_LI.linear().transpose();
    }
    for (const auto& c : link->collision_array) {
      if (!c->geometry) continue;
      PartCollision pc;
      pc.X_LS = ToIsometry(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          pc.kind = PartCollision::Kind::kBox;
          pc.dimensions_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          pc.kind = PartCollision::Kind::kCylinder;
          pc.dimensions_m = Eigen::Vector3d(cy.radius, cy.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
          pc.kind = PartCollision::Kind::kSphere;
          pc.dimensions_m = Eigen::Vector3d(s.radius, 0.0, 0.0);
          break;
        }
        default:
          throw ModelError(urdf_path + ": link '" + link->name +
                           "': part collisions must be boxes, cylinders or spheres (meshes are visual only)");
      }
      out.collisions.push_back(pc);
    }
    for (const auto& v : link->visual_array) {
      if (!v || !v->geometry || v->geometry->type != urdf::Geometry::MESH) continue;  // only meshes are drawn
      const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
      PartVisual pv;
      const std::filesystem::path file(m.filename);
      pv.mesh_path = (file.is_absolute() ? file : std::filesystem::path(urdf_path).parent_path() / file)
                         .lexically_normal()
                         .string();
      pv.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      pv.X_LV = ToIsometry(v->origin);
      out.visuals.push_back(pv);
    }
    model.links.push_back(std::move(out));
    const int self = static_cast<int>(model.links.size()) - 1;
    for (const auto& child : link->child_links) visit(child, self);
  };
  visit(urdf->getRoot(), -1);
  return model;
}

}  // namespace srsplan::physics
