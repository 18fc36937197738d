#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace srsplan {

/** What kind of problem a ModelError reports, for callers that add advice in their own terms (the
 *  command line's options, a scenario file's fields). */
enum class ModelErrorKind {
  kOther,
  kMeshNotFound,  ///< a mesh URI resolved to no file (the message lists every path tried)
  kPackageNotFound,  ///< a package:// URI names a package found in no folder searched
  kAmbiguousTip,  ///< no tip link given and the tree has several leaf links (the message lists them)
  kXacro,         ///< the file is xacro, not URDF: it must be expanded first
  kSrsOffset,     ///< axes that must meet miss each other by more than the SRS tolerance
};

/** Raised when a robot description cannot be loaded or does not fit what is asked of it.
 *  The message names the file, the element and what was expected. */
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what, ModelErrorKind kind = ModelErrorKind::kOther)
      : std::runtime_error(what), kind_(kind) {}
  ModelErrorKind kind() const { return kind_; }

 private:
  ModelErrorKind kind_;
};

/** Kind of a movable joint of the chain. Fixed joints are folded into the transforms. */
enum class JointType { kRevolute, kContinuous };

/** One movable joint of the kinematic chain, in chain order from base to tip. */
struct Joint {
  std::string name;
  /** Name of the URDF link this joint moves (the chain link of body i + 1); empty for constructed
   *  models that do not name it. */
  std::string child_link;
  JointType type{JointType::kRevolute};
  /** Pose of the joint frame in the previous joint's frame (the base frame for the first
   *  joint), with every fixed joint in between folded in. */
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};
  /** Unit rotation axis in the joint frame. */
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  /** Position limits in rad; +-infinity for continuous joints. */
  double lower_rad{-std::numeric_limits<double>::infinity()};
  double upper_rad{std::numeric_limits<double>::infinity()};
  /** Velocity and effort limits as the URDF gives them (0 when unset). */
  double velocity_rad_s{0.0};
  double effort_nm{0.0};
};

/** Kind of a geometric shape attached to a link. */
enum class ShapeType { kMesh, kBox, kCylinder, kSphere };

/** A visual or collision shape, rigidly attached to one body of the chain. */
struct Shape {
  ShapeType type{ShapeType::kMesh};
  /** Name of the URDF link that declares the shape. */
  std::string link_name;
  /** 0 = the base body, i (1..n) = the body moved by joint i. */
  int body{0};
  /** Pose of the shape in the body frame (fixed joints folded in). */
  Eigen::Isometry3d X_BS{Eigen::Isometry3d::Identity()};
  bool collision{false};
  /** Meshes: the URI as written in the URDF and the file it resolved to. */
  std::string mesh_uri;
  std::string mesh_path;
  Eigen::Vector3d mesh_scale{Eigen::Vector3d::Ones()};
  /** Primitives: box size (x, y, z) in m; cylinder (radius, length, 0); sphere (radius, 0, 0). */
  Eigen::Vector3d dimensions_m{Eigen::Vector3d::Zero()};
};

/** Mass properties of one body of the chain (every link rigidly attached to it folded in), in the
 *  body frame (the frame of the joint that moves it; the base frame for body 0). */
struct BodyInertia {
  double mass_kg{0.0};
  /** Centre of mass in the body frame (m). */
  Eigen::Vector3d p_BC{Eigen::Vector3d::Zero()};
  /** Rotational inertia about the centre of mass, in the body frame's axes (kg m^2). */
  Eigen::Matrix3d I_C{Eigen::Matrix3d::Zero()};
};

/** Options for loading a robot model from a URDF. */
struct RobotModelOptions {
  /** Base link of the chain; empty = the URDF's root link. */
  std::string base_link;
  /** Tip link of the chain; empty = the single leaf below the base (an error if there are several). */
  std::string tip_link;
  /** Directories searched for `package://NAME/...` URIs, in order (see ResolveMeshUri). */
  std::vector<std::string> package_path;
  /** Check that every mesh file exists; a missing one is an error naming the link and URI. */
  bool require_meshes{true};
};

/**
 * An immutable serial chain loaded from a URDF: its movable joints, limits and attached shapes.
 * After loading nothing changes, so one model can be shared by any number of threads.
 */
class RobotModel {
 public:
  /** Loads `urdf_path`. Throws ModelError naming the file and the problem. */
  static RobotModel FromUrdfFile(const std::string& urdf_path, const RobotModelOptions& options = {});
  /** Parses a URDF held in memory; `source_name` names it in errors, and relative mesh paths
   *  resolve against `base_directory`. */
  static RobotModel FromUrdfString(const std::string& urdf_xml, const std::string& source_name,
                                   const std::string& base_directory,
                                   const RobotModelOptions& options = {});

  /** Builds a chain directly (used for constructed test models and by loaders). */
  RobotModel(std::string name, std::string base_link, std::string tip_link, std::vector<Joint> joints,
             Eigen::Isometry3d X_NT, std::vector<Shape> shapes = {}, std::string urdf_xml = {},
             std::string source_name = {}, std::vector<BodyInertia> inertias = {});

  const std::string& name() const { return name_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }
  /** Where the model came from (file path or given name), for messages. */
  const std::string& source_name() const { return source_name_; }
  /** The URDF text the model was parsed from (empty for constructed models). */
  const std::string& urdf_xml() const { return urdf_xml_; }

  int num_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  /** Pose of the tip link in the last joint's frame. */
  const Eigen::Isometry3d& X_NT() const { return X_NT_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  /** Mass properties of bodies 0..n (the URDF's <inertial> elements, links on fixed joints folded in
   *  with the parallel-axis theorem; a body whose links give none has mass 0). Empty for constructed
   *  models built without them. */
  const std::vector<BodyInertia>& inertias() const { return inertias_; }

  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  /** True when every q_i is within [lower_i - tol, upper_i + tol]. */
  bool WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance_rad = 0.0) const;
  /** Index of the joint with that name, or -1. */
  int JointIndex(const std::string& joint_name) const;

 private:
  std::string name_;
  std::string base_link_;
  std::string tip_link_;
  std::vector<Joint> joints_;
  Eigen::Isometry3d X_NT_;
  std::vector<Shape> shapes_;
  std::vector<BodyInertia> inertias_;
  std::string urdf_xml_;
  std::string source_name_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace srsplan
