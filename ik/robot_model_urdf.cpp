// Loading a RobotModel from a URDF with urdfdom. urdfdom and tinyxml2 types stay in this file.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "ik/package_path.h"
#include "ik/robot_model.h"
#include "ik/urdf_internal.h"

namespace srsplan {
namespace {

using internal::ToIsometry;

namespace fs = std::filesystem;


std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += "'" + n + "'";
  }
  return out;
}

// Mass properties of the links of one body, summed about the body frame's origin.
struct InertiaSum {
  double mass{0.0};
  Eigen::Vector3d first_moment{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_origin{Eigen::Matrix3d::Zero()};

  // A link of mass m with its centre at p and inertia I_c about it (body axes); parallel-axis theorem.
  void Add(double m, const Eigen::Vector3d& p, const Eigen::Matrix3d& I_c) {
    mass += m;
    first_moment += m * p;
    I_origin += I_c + m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
  }
  BodyInertia ToBodyInertia() const {
    BodyInertia out;
    out.mass_kg = mass;
    if (mass <= 0.0) return out;
    out.p_BC = first_moment / mass;
    const Eigen::Vector3d& c = out.p_BC;
    out.I_C = I_origin - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    return out;
  }
};

class UrdfChainBuilder {
 public:
  UrdfChainBuilder(const urdf::ModelInterface& urdf, const std::string& source, const std::string& dir,
                   const RobotModelOptions& options)
      : urdf_(urdf), source_(source), dir_(dir), options_(options) {}

  RobotModel Build(const std::string& xml) {
    const std::string base = options_.base_link.empty() ? urdf_.getRoot()->name : options_.base_link;
    auto base_link = urdf_.getLink(base);
    if (!base_link) {
      throw ModelError(source_ + ": base link '" + base + "' not found in the URDF (links: " +
                       JoinNames(LinkNames()) + ")");
    }
    const std::string tip = options_.tip_link.empty() ? DefaultTip(base_link) : options_.tip_link;
    auto tip_link = urdf_.getLink(tip);
    if (!tip_link) {
      throw ModelError(source_ + ": tip link '" + tip + "' not found in the URDF (links: " +
                       JoinNames(LinkNames()) + ")");
    }

    // Path of joints from the tip up to the base.
    std::vector<urdf::JointConstSharedPtr> path;
    for (urdf::LinkConstSharedPtr link = tip_link; link->name != base;) {
      if (!link->parent_joint) {
        throw ModelError(source_ + ": tip link '" + tip + "' is not below base link '" + base + "'");
      }
      path.push_back(link->parent_joint);
      link = urdf_.getLink(link->parent_joint->parent_link_name);
    }
    std::reverse(path.begin(), path.end());

    std::vector<Joint> joints;
    Eigen::Isometry3d X_acc = Eigen::Isometry3d::Identity();
    for (const auto& uj : path) {
      on_chain_[uj->name] = true;
      X_acc = X_acc * ToIsometry(uj->parent_to_joint_origin_transform);
      if (uj->type == urdf::Joint::FIXED) continue;
      if (uj->type != urdf::Joint::REVOLUTE && uj->type != urdf::Joint::CONTINUOUS) {
        throw ModelError(source_ + ": joint '" + uj->name + "': type " + TypeName(uj->type) +
                         " is not supported (srsplan chains have revolute and continuous joints)");
      }
      Joint j;
      j.name = uj->name;
      j.child_link = uj->child_link_name;
      j.type = uj->type == urdf::Joint::REVOLUTE ? JointType::kRevolute : JointType::kContinuous;
      j.X_PJ = X_acc;
      j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
      if (j.axis.norm() < 1e-12) {
        throw ModelError(source_ + ": joint '" + uj->name + "': axis is zero");
      }
      if (uj->limits) {
        if (j.type == JointType::kRevolute) {
          j.lower_rad = uj->limits->lower;
          j.upper_rad = uj->limits->upper;
          if (!(j.lower_rad <= j.upper_rad)) {
            throw ModelError(source_ + ": joint '" + uj->name + "': limit lower > upper");
          }
        }
        j.velocity_rad_s = uj->limits->velocity;
        j.effort_nm = uj->limits->effort;
      }
      joints.push_back(j);
      X_acc = Eigen::Isometry3d::Identity();
    }
    if (joints.empty()) {
      throw ModelError(source_ + ": the chain from '" + base + "' to '" + tip + "' has no movable joint");
    }

    // Shapes of every link rigidly attached to a body of the chain.
    std::vector<Shape> shapes;
    std::vector<InertiaSum> sums(joints.size() + 1);
    CollectShapes(base_link, 0, Eigen::Isometry3d::Identity(), &shapes, &sums);
    std::vector<BodyInertia> inertias;
    for (const InertiaSum& sum : sums) inertias.push_back(sum.ToBodyInertia());

    const std::string name = urdf_.getName();
    return RobotModel(name, base, tip, std::move(joints), X_acc, std::move(shapes), xml, source_,
                      std::move(inertias));
  }

 private:
  static std::string TypeName(int type) {
    switch (type) {
      case urdf::Joint::PRISMATIC: return "prismatic";
      case urdf::Joint::FLOATING: return "floating";
      case urdf::Joint::PLANAR: return "planar";
      default: return "unknown";
    }
  }

  std::vector<std::string> LinkNames() const {
    std::vector<std::string> names;
    for (const auto& [n, l] : urdf_.links_) names.push_back(n);
    return names;
  }

  std::string DefaultTip(const urdf::LinkConstSharedPtr& base) const {
    std::vector<std::string> leaves;
    std::vector<urdf::LinkConstSharedPtr> stack{base};
    while (!stack.empty()) {
      auto link = stack.back();
      stack.pop_back();
      if (link->child_links.empty()) leaves.push_back(link->name);
      for (const auto& c : link->child_links) stack.push_back(c);
    }
    if (leaves.size() != 1) {
      std::sort(leaves.begin(), leaves.end());
      throw ModelError(source_ + ": the tree below '" + base->name + "' has " +
                           std::to_string(leaves.size()) + " leaf links (" + JoinNames(leaves) +
                           "); choose the tip link by name",
                       ModelErrorKind::kAmbiguousTip);
    }
    return leaves.front();
  }

  // Walks the tree from `link` (on body `body`, at pose X_BL in the body frame): fixed joints stay
  // on the body, chain joints start the next body, other movable joints are not part of the chain.
  void CollectShapes(const urdf::LinkConstSharedPtr& link, int body, const Eigen::Isometry3d& X_BL,
                     std::vector<Shape>* shapes, std::vector<InertiaSum>* sums) {
    AddLinkShapes(*link, body, X_BL, shapes);
    if (link->inertial) {
      const auto& in = *link->inertial;
      const Eigen::Isometry3d X_BI = X_BL * ToIsometry(in.origin);
      Eigen::Matrix3d I_I;
      I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      (*sums)[static_cast<std::size_t>(body)].Add(in.mass, X_BI.translation(),
                                                   X_BI.linear() * I_I * X_BI.linear().transpose());
    }
    for (const auto& child_joint : link->child_joints) {
      auto child = urdf_.getLink(child_joint->child_link_name);
      const Eigen::Isometry3d X_LC = ToIsometry(child_joint->parent_to_joint_origin_transform);
      if (child_joint->type == urdf::Joint::FIXED) {
        CollectShapes(child, body, X_BL * X_LC, shapes, sums);
      } else if (on_chain_.count(child_joint->name)) {
        CollectShapes(child, body + 1, Eigen::Isometry3d::Identity(), shapes, sums);
      }
    }
  }

  void AddLinkShapes(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL,
                     std::vector<Shape>* shapes) {
    auto add = [&](const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin, bool collision) {
      if (!geometry) return;
      Shape s;
      s.link_name = link.name;
      s.body = body;
      s.collision = collision;
      s.X_BS = X_BL * ToIsometry(origin);
      switch (geometry->type) {
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
          s.type = ShapeType::kMesh;
          s.mesh_uri = mesh.filename;
          s.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
          std::vector<std::string> tried;
          bool package_found = false;
          auto path = ResolveMeshUri(mesh.filename, dir_, options_.package_path, &tried, &package_found);
          if (path) {
            s.mesh_path = *path;
          } else if (options_.require_meshes) {
            const MeshNotFound why = DescribeMeshNotFound(mesh.filename, options_.package_path, tried, package_found);
            throw ModelError(source_ + ": link '" + link.name + "' " + (collision ? "collision" : "visual") +
                                 " mesh '" + mesh.filename + "': " + why.detail,
                             why.package_not_found ? ModelErrorKind::kPackageNotFound : ModelErrorKind::kMeshNotFound);
          }
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*geometry);
          s.type = ShapeType::kBox;
          s.dimensions_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(*geometry);
          s.type = ShapeType::kCylinder;
          s.dimensions_m = Eigen::Vector3d(cyl.radius, cyl.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sph = static_cast<const urdf::Sphere&>(*geometry);
          s.type = ShapeType::kSphere;
          s.dimensions_m = Eigen::Vector3d(sph.radius, 0.0, 0.0);
          break;
        }
        default:
          return;
      }
      shapes->push_back(std::move(s));
    };
    for (const auto& v : link.visual_array) add(v->geometry, v->origin, false);
    if (link.visual_array.empty() && link.visual) add(link.visual->geometry, link.visual->origin, false);
    for (const auto& c : link.collision_array) add(c->geometry, c->origin, true);
    if (link.collision_array.empty() && link.collision) add(link.collision->geometry, link.collision->origin, true);
  }

  const urdf::ModelInterface& urdf_;
  const std::string& source_;
  const std::string& dir_;
  const RobotModelOptions& options_;
  std::map<std::string, bool> on_chain_;
};

// What makes a document xacro rather than URDF, for the message: an element in the xacro namespace
// (`<xacro:macro>`, `<xacro:include>`, `<xacro:property>`, a macro call, ...) or a `${...}` / `$(...)`
// substitution in an attribute; nullopt for a plain URDF. Declaring the namespace alone (`xmlns:xacro`
// on <robot>, as xacro's own output keeps it) does not count. Iterative, so deep nesting cannot exhaust
// the stack.
std::optional<std::string> FindXacroUse(const tinyxml2::XMLDocument& doc) {
  std::vector<std::string> prefixes{"xacro:"};
  std::vector<const tinyxml2::XMLElement*> stack;
  if (doc.RootElement()) stack.push_back(doc.RootElement());
  // Namespace prefixes bound to xacro's URI anywhere in the document (usually `xacro`).
  for (std::vector<const tinyxml2::XMLElement*> todo = stack; !todo.empty();) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name.rfind("xmlns:", 0) == 0 && std::string(a->Value()).find("xacro") != std::string::npos) {
        prefixes.push_back(name.substr(6) + ":");
      }
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
  }
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    const std::string name = e->Name();
    for (const auto& p : prefixes) {
      if (name.size() > p.size() && name.compare(0, p.size(), p) == 0) {
        return "element <" + name + "> on line " + std::to_string(e->GetLineNum());
      }
    }
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string value = a->Value();
      for (const char* sub : {"${...}", "$(...)"}) {
        if (value.find(std::string(sub, 2)) != std::string::npos) {
          return std::string("substitution ") + sub + " in attribute " + a->Name() + " of <" + name + "> on line " +
                 std::to_string(e->GetLineNum());
        }
      }
    }
    // Children in reverse, so that the first use in document order is the one reported.
    const std::size_t first = stack.size();
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
    std::reverse(stack.begin() + static_cast<std::ptrdiff_t>(first), stack.end());
  }
  return std::nullopt;
}

// Joints that do not form a tree: a link that is its own parent, the child of two joints, or on a loop.
// urdfdom rejects these too, but only after linking the links into a cycle of shared pointers that is
// never freed (found by the URDF fuzz target under LeakSanitizer), so they are refused here first.
std::optional<std::string> FindJointTreeError(const tinyxml2::XMLElement& robot) {
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child link -> (parent link, joint)
  auto link_of = [](const tinyxml2::XMLElement* joint, const char* end) -> std::string {
    const tinyxml2::XMLElement* e = joint->FirstChildElement(end);
    const char* link = e ? e->Attribute("link") : nullptr;
    return link ? link : "";
  };
  for (const tinyxml2::XMLElement* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "";
    const std::string parent = link_of(j, "parent"), child = link_of(j, "child");
    if (parent.empty() || child.empty()) continue;  // urdfdom names what is missing
    if (parent == child) return "joint '" + name + "' connects link '" + child + "' to itself";
    const auto [it, inserted] = parent_of.emplace(child, std::make_pair(parent, name));
    if (!inserted) {
      return "link '" + child + "' is the child of two joints, '" + it->second.second + "' and '" + name +
             "' (the links of a URDF form a tree)";
    }
  }
  for (const auto& [start, up] : parent_of) {
    std::string link = up.first;
    for (std::size_t steps = 0; steps <= parent_of.size(); ++steps) {
      if (link == start) return "the joints form a loop through link '" + start + "' (the links of a URDF form a tree)";
      const auto next = parent_of.find(link);
      if (next == parent_of.end()) break;
      link = next->second.first;
    }
  }
  return std::nullopt;
}

}  // namespace

RobotModel RobotModel::FromUrdfFile(const std::string& urdf_path, const RobotModelOptions& options) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const bool exists = fs::exists(urdf_path, ec);
    throw ModelError(urdf_path + ": cannot open URDF file (" +
                     (exists ? "permission denied or not a file" : "no such file") + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = fs::path(urdf_path).parent_path().string();
  return FromUrdfString(ss.str(), urdf_path, dir.empty() ? "." : dir, options);
}

RobotModel RobotModel::FromUrdfString(const std::string& urdf_xml, const std::string& source_name,
                                      const std::string& base_directory, const RobotModelOptions& options) {
  // tinyxml2 first: it reports where malformed XML breaks, which urdfdom does not.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf_xml.c_str(), urdf_xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ModelError(source_name + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " +
                     (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  }
  // xacro is a macro language over URDF: urdfdom would read its unexpanded macros as an empty robot.
  if (const auto use = FindXacroUse(doc)) {
    std::string expanded = source_name;
    const std::string ext = ".xacro";
    if (expanded.size() > ext.size() && expanded.compare(expanded.size() - ext.size(), ext.size(), ext) == 0) {
      expanded.resize(expanded.size() - ext.size());
    } else {
      expanded = "robot.urdf";
    }
    throw ModelError(source_name + ": this is a xacro file, not a URDF (" + *use + "): expand it first, e.g. `xacro " +
                         source_name + " > " + expanded + "` (ROS's xacro tool), and load the result",
                     ModelErrorKind::kXacro);
  }
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "robot") {
    throw ModelError(source_name + ": not a URDF: the root element must be <robot>");
  }
  if (const auto loop = FindJointTreeError(*doc.RootElement())) throw ModelError(source_name + ": " + *loop);
  std::string messages;
  urdf::ModelInterfaceSharedPtr urdf = internal::ParseUrdf(urdf_xml, &messages);
  if (!urdf) {
    throw ModelError(source_name + ": invalid URDF: " + (messages.empty() ? "urdfdom rejected it" : messages));
  }
  UrdfChainBuilder builder(*urdf, source_name, base_directory, options);
  return builder.Build(urdf_xml);
}

}  // namespace srsplan
