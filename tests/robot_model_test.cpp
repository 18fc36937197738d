// Unit tests of ik/robot_model: loading the bundled iiwa and URDF variants written here, and every
// error path with its message.
#include "ik/robot_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using srsplan::testing::IiwaMeshOptions;
using srsplan::testing::IiwaUrdfPath;
using srsplan::testing::ReadText;
using srsplan::testing::ReplaceOnce;
using srsplan::testing::ScopedTempDir;
using srsplan::testing::WriteText;

constexpr double kDeg = M_PI / 180.0;

std::string IiwaText() { return ReadText(IiwaUrdfPath()); }

// Loads `urdf_text` written to `dir`/name and returns the ModelError message ("" if it loaded).
std::string LoadErrorOf(const ScopedTempDir& dir, const std::string& name, const std::string& urdf_text,
                        const RobotModelOptions& options = IiwaMeshOptions()) {
  const auto path = dir / name;
  WriteText(path, urdf_text);
  try {
    RobotModel::FromUrdfFile(path.string(), options);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

TEST(RobotModel, LoadsTheIiwaWithSevenNamedJoints) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  EXPECT_EQ(model.name(), "iiwa14");
  EXPECT_EQ(model.source_name(), IiwaUrdfPath());
  EXPECT_FALSE(model.urdf_xml().empty());
  ASSERT_EQ(model.num_joints(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model.joint(i).name, "iiwa_joint_" + std::to_string(i + 1));
    EXPECT_EQ(model.joint(i).type, JointType::kRevolute);
    EXPECT_EQ(model.JointIndex(model.joint(i).name), i);
  }
  EXPECT_EQ(model.JointIndex("no_such_joint"), -1);
}

TEST(RobotModel, IiwaLimitsAreTheDatasheetFigures) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  const double limit_deg[7] = {170, 120, 170, 120, 170, 120, 175};
  const double velocity_deg_s[7] = {85, 85, 100, 75, 130, 135, 135};
  const double effort_nm[7] = {320, 320, 176, 176, 110, 40, 40};
  for (int i = 0; i < 7; ++i) {
    SCOPED_TRACE(model.joint(i).name);
    EXPECT_NEAR(model.joint(i).lower_rad, -limit_deg[i] * kDeg, 1e-4);
    EXPECT_NEAR(model.joint(i).upper_rad, limit_deg[i] * kDeg, 1e-4);
    EXPECT_NEAR(model.lower_limits()[i], -limit_deg[i] * kDeg, 1e-4);
    EXPECT_NEAR(model.upper_limits()[i], limit_deg[i] * kDeg, 1e-4);
    EXPECT_NEAR(model.joint(i).velocity_rad_s, velocity_deg_s[i] * kDeg, 1e-5);
    EXPECT_DOUBLE_EQ(model.joint(i).effort_nm, effort_nm[i]);
  }
}

TEST(RobotModel, WithinLimitsChecksEveryJointAndTheSize) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  EXPECT_TRUE(model.WithinLimits(q));
  q[3] = 121 * kDeg;
  EXPECT_FALSE(model.WithinLimits(q));
  EXPECT_TRUE(model.WithinLimits(q, 2 * kDeg));
  q[3] = 0.0;
  q[6] = -176 * kDeg;
  EXPECT_FALSE(model.WithinLimits(q));
  q[6] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(model.WithinLimits(q));
  EXPECT_FALSE(model.WithinLimits(Eigen::VectorXd::Zero(6)));
}

TEST(RobotModel, FixedFlangeIsFoldedIntoTheTip) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  EXPECT_EQ(model.base_link(), "iiwa_link_0");
  EXPECT_EQ(model.tip_link(), "iiwa_flange");  // the single leaf, chosen by default
  EXPECT_TRUE(model.X_NT().linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_LE((model.X_NT().translation() - Eigen::Vector3d(0, 0, 0.045)).norm(), 1e-15);
  // Joint origins along the arm (fixed joints folded, no rotation in any origin).
  const double z[7] = {0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081};
  const Eigen::Vector3d axis[7] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                   -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 7; ++i) {
    EXPECT_LE((model.joint(i).X_PJ.translation() - Eigen::Vector3d(0, 0, z[i])).norm(), 1e-15) << i;
    EXPECT_LE((model.joint(i).axis - axis[i]).norm(), 1e-15) << i;
  }
}

TEST(RobotModel, ShapesOfEveryLinkOnTheirBodies) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath());
  // Nine links (base, seven moving links, flange), one visual and one collision mesh each.
  ASSERT_EQ(model.shapes().size(), 18u);
  int visual = 0, collision = 0;
  for (const Shape& s : model.shapes()) {
    SCOPED_TRACE(s.link_name + " " + s.mesh_uri);
    EXPECT_EQ(s.type, ShapeType::kMesh);
    (s.collision ? collision : visual)++;
    const int expected_body = s.link_name == "iiwa_flange" ? 7 : std::stoi(s.link_name.substr(s.link_name.size() - 1));
    EXPECT_EQ(s.body, expected_body);
    EXPECT_THAT(s.mesh_uri, HasSubstr("package://iiwa14_description/meshes/"));
    EXPECT_THAT(s.mesh_uri, HasSubstr(s.collision ? ".stl" : ".obj"));
    EXPECT_FALSE(s.mesh_path.empty());
    EXPECT_TRUE(std::filesystem::is_regular_file(s.mesh_path)) << s.mesh_path;
    EXPECT_EQ(s.mesh_scale, Eigen::Vector3d::Ones());
    if (s.link_name == "iiwa_flange") {
      // The flange's shapes sit on body 7 at the folded fixed-joint offset.
      EXPECT_LE((s.X_BS.translation() - Eigen::Vector3d(0, 0, 0.045)).norm(), 1e-15);
    } else {
      EXPECT_LE(s.X_BS.translation().norm(), 1e-15);
    }
  }
  EXPECT_EQ(visual, 9);
  EXPECT_EQ(collision, 9);
}

TEST(RobotModel, TipChosenByNameShortensTheChain) {
  RobotModelOptions options;
  options.tip_link = "iiwa_link_7";
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
  EXPECT_EQ(model.tip_link(), "iiwa_link_7");
  EXPECT_EQ(model.num_joints(), 7);
  EXPECT_TRUE(model.X_NT().isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  const RobotModel full = RobotModel::FromUrdfFile(IiwaUrdfPath());
  EXPECT_FALSE(model.X_NT().isApprox(full.X_NT()));
  // The flange is rigidly attached to link 7, so its shapes still ride on body 7.
  EXPECT_EQ(model.shapes().size(), 18u);
  for (const Shape& s : model.shapes()) {
    if (s.link_name != "iiwa_flange") continue;
    EXPECT_EQ(s.body, 7);
    EXPECT_LE((s.X_BS.translation() - Eigen::Vector3d(0, 0, 0.045)).norm(), 1e-15);
  }

  options.tip_link = "iiwa_link_4";
  const RobotModel four = RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
  EXPECT_EQ(four.num_joints(), 4);
  EXPECT_EQ(four.joint(3).name, "iiwa_joint_4");
}

TEST(RobotModel, BaseChosenByNameDropsTheJointsAbove) {
  RobotModelOptions options;
  options.base_link = "iiwa_link_2";
  const RobotModel model = RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
  EXPECT_EQ(model.base_link(), "iiwa_link_2");
  EXPECT_EQ(model.tip_link(), "iiwa_flange");
  ASSERT_EQ(model.num_joints(), 5);
  EXPECT_EQ(model.joint(0).name, "iiwa_joint_3");
  // FK from link 2 at q = 0: flange 1.306 - 0.36 above the joint 2 frame.
  const Eigen::Isometry3d X = ForwardKinematics(model, Eigen::VectorXd::Zero(5));
  EXPECT_LE((X.translation() - Eigen::Vector3d(0, 0, 1.306 - 0.36)).norm(), 1e-12);
  // The shapes of links above the base are not part of the model; the base's own are body 0.
  for (const Shape& s : model.shapes()) {
    EXPECT_NE(s.link_name, "iiwa_link_0");
    EXPECT_NE(s.link_name, "iiwa_link_1");
    if (s.link_name == "iiwa_link_2") {
      EXPECT_EQ(s.body, 0);
    }
  }
}

TEST(RobotModel, FromUrdfStringResolvesAgainstTheGivenFolder) {
  const std::string dir = SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf";
  const RobotModel model = RobotModel::FromUrdfString(IiwaText(), "in-memory iiwa", dir);
  EXPECT_EQ(model.source_name(), "in-memory iiwa");
  EXPECT_EQ(model.num_joints(), 7);
  EXPECT_EQ(model.shapes().size(), 18u);
}

TEST(RobotModel, AmbiguousLeavesAreAnErrorListingThem) {
  ScopedTempDir dir("urdf");
  const std::string camera = R"(  <joint name="camera_joint" type="fixed">
    <parent link="iiwa_link_3"/>
    <child link="camera_link"/>
    <origin xyz="0.08 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="camera_link"/>
</robot>)";
  const std::string text = ReplaceOnce(IiwaText(), "</robot>", camera);
  const std::string message = LoadErrorOf(dir, "two_leaves.urdf", text);
  EXPECT_THAT(message, HasSubstr("two_leaves.urdf"));
  EXPECT_THAT(message, HasSubstr("2 leaf links"));
  EXPECT_THAT(message, HasSubstr("'camera_link', 'iiwa_flange'"));
  EXPECT_THAT(message, HasSubstr("choose the tip link by name"));
  try {
    RobotModel::FromUrdfFile((dir / "two_leaves.urdf").string(), IiwaMeshOptions());
  } catch (const ModelError& e) {
    EXPECT_EQ(e.kind(), ModelErrorKind::kAmbiguousTip);
  }

  // Naming the tip resolves the ambiguity; the camera then rides on body 3.
  RobotModelOptions options = IiwaMeshOptions();
  options.tip_link = "iiwa_flange";
  const RobotModel model = RobotModel::FromUrdfFile((dir / "two_leaves.urdf").string(), options);
  EXPECT_EQ(model.num_joints(), 7);
}

TEST(RobotModel, ContinuousJointsHaveInfiniteLimits) {
  ScopedTempDir dir("urdf");
  const std::string text = ReplaceOnce(IiwaText(), R"(<joint name="iiwa_joint_7" type="revolute">)",
                                       R"(<joint name="iiwa_joint_7" type="continuous">)");
  const auto path = dir / "continuous.urdf";
  WriteText(path, text);
  const RobotModel model = RobotModel::FromUrdfFile(path.string(), IiwaMeshOptions());
  ASSERT_EQ(model.num_joints(), 7);
  EXPECT_EQ(model.joint(6).type, JointType::kContinuous);
  EXPECT_EQ(model.joint(6).lower_rad, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.joint(6).upper_rad, std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.lower_limits()[6], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.upper_limits()[6], std::numeric_limits<double>::infinity());
  EXPECT_NEAR(model.joint(6).velocity_rad_s, 135 * kDeg, 1e-5);  // velocity limit is kept
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[6] = 100.0;
  EXPECT_TRUE(model.WithinLimits(q));
  EXPECT_EQ(model.joint(5).type, JointType::kRevolute);
}

TEST(RobotModel, MissingFileNamesIt) {
  const std::string path = "/nonexistent/srsplan/robot.urdf";
  try {
    RobotModel::FromUrdfFile(path);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path), HasSubstr("cannot open URDF file"), HasSubstr("no such file")));
  }
}

TEST(RobotModel, MalformedXmlGivesTheLine) {
  ScopedTempDir dir("urdf");
  // An attribute value without quotes on joint 3's origin line.
  const std::string text = ReplaceOnce(IiwaText(), R"(<origin xyz="0 0 0.2045" rpy="0 0 0"/>)",
                                       R"(<origin xyz=0 0 0.2045 rpy="0 0 0"/>)");
  const int line = LineOf(text, "<origin xyz=0 0 0.2045");
  const std::string message = LoadErrorOf(dir, "broken.urdf", text);
  EXPECT_THAT(message, HasSubstr((dir / "broken.urdf").string()));
  EXPECT_THAT(message, HasSubstr("malformed XML at line " + std::to_string(line)));
}

TEST(RobotModel, UnclosedElementIsMalformedXml) {
  ScopedTempDir dir("urdf");
  const std::string text = ReplaceOnce(IiwaText(), "</robot>", "");
  const std::string message = LoadErrorOf(dir, "unclosed.urdf", text);
  EXPECT_THAT(message, AllOf(HasSubstr("unclosed.urdf"), HasSubstr("malformed XML at line")));
}

TEST(RobotModel, NotARobotElement) {
  ScopedTempDir dir("urdf");
  const std::string message = LoadErrorOf(dir, "scene.urdf", "<?xml version=\"1.0\"?>\n<scene/>\n");
  EXPECT_THAT(message, AllOf(HasSubstr("scene.urdf"), HasSubstr("root element must be <robot>")));
}

TEST(RobotModel, InvalidUrdfCarriesUrdfdomsReason) {
  ScopedTempDir dir("urdf");
  // Joint 3 names a parent link that does not exist: well-formed XML, invalid URDF.
  const std::string text =
      ReplaceOnce(IiwaText(), R"(<parent link="iiwa_link_2"/>)", R"(<parent link="iiwa_link_9"/>)");
  const std::string message = LoadErrorOf(dir, "orphan.urdf", text);
  EXPECT_THAT(message, AllOf(HasSubstr("orphan.urdf"), HasSubstr("invalid URDF"), HasSubstr("iiwa_link_9")));
}

// Joints that do not form a tree are refused by name before urdfdom sees them (found by the URDF fuzz
// target: urdfdom leaked the links it had linked into a cycle).
TEST(RobotModel, JointsThatDoNotFormATreeAreNamed) {
  ScopedTempDir dir("urdf");
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases{
      {R"(<child link="iiwa_link_2"/>)", R"(<child link="iiwa_link_1"/>)",
       "joint 'iiwa_joint_2' connects link 'iiwa_link_1' to itself"},
      {R"(<child link="iiwa_link_4"/>)", R"(<child link="iiwa_link_2"/>)",
       "link 'iiwa_link_2' is the child of two joints, 'iiwa_joint_2' and 'iiwa_joint_4' (the links of a URDF form a tree)"},
      {R"(<parent link="iiwa_link_2"/>)", R"(<parent link="iiwa_link_3"/>)", "joint 'iiwa_joint_3' connects link 'iiwa_link_3' to itself"},
      {R"(<parent link="iiwa_link_0"/>)", R"(<parent link="iiwa_link_4"/>)",
       "the joints form a loop through link 'iiwa_link_"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    EXPECT_THAT(LoadErrorOf(dir, "loop.urdf", ReplaceOnce(IiwaText(), c.from, c.to)),
                AllOf(HasSubstr((dir / "loop.urdf").string() + ": "), HasSubstr(c.message)));
  }
}

TEST(RobotModel, MissingMeshNamesTheLinkAndTheUri) {
  ScopedTempDir dir("urdf");
  const std::string uri = "package://iiwa14_description/meshes/collision/link_3_missing.stl";
  const std::string text =
      ReplaceOnce(IiwaText(), "package://iiwa14_description/meshes/collision/link_3.stl", uri);
  const std::string message = LoadErrorOf(dir, "missing_mesh.urdf", text);
  EXPECT_THAT(message, HasSubstr("missing_mesh.urdf"));
  EXPECT_THAT(message, HasSubstr("link 'iiwa_link_3'"));
  EXPECT_THAT(message, HasSubstr("collision mesh '" + uri + "'"));
  EXPECT_THAT(message, HasSubstr("file not found"));
  EXPECT_THAT(message, HasSubstr("link_3_missing.stl"));  // the candidates tried are listed

  // Without the mesh check the model loads and the shape stays unresolved.
  RobotModelOptions options = IiwaMeshOptions();
  options.require_meshes = false;
  const RobotModel model = RobotModel::FromUrdfFile((dir / "missing_mesh.urdf").string(), options);
  const auto it = std::find_if(model.shapes().begin(), model.shapes().end(),
                               [&](const Shape& s) { return s.mesh_uri == uri; });
  ASSERT_NE(it, model.shapes().end());
  EXPECT_TRUE(it->mesh_path.empty());
}

TEST(RobotModel, UnknownPackageListsTheFoldersSearched) {
  // The package appears nowhere: not in the package path, not above the URDF (written to a temp dir).
  ScopedTempDir dir("urdf");
  const std::string uri = "package://no_such_package/meshes/link_3.stl";
  const std::string text = ReplaceOnce(IiwaText(), "package://iiwa14_description/meshes/collision/link_3.stl", uri);
  const auto path = dir / "unknown_package.urdf";
  WriteText(path, text);
  RobotModelOptions options = IiwaMeshOptions();
  options.package_path = {(dir / "a").string(), srsplan::testing::MeshesDir()};
  try {
    RobotModel::FromUrdfFile(path.string(), options);
    ADD_FAILURE() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.kind(), ModelErrorKind::kPackageNotFound);
    EXPECT_THAT(e.what(), HasSubstr("collision mesh '" + uri + "': package 'no_such_package' not found in the package "
                                    "path ('" + (dir / "a").string() + "', '" + srsplan::testing::MeshesDir() +
                                    "') nor in a folder above the URDF"));
    EXPECT_THAT(e.what(), HasSubstr("tried '" + (dir / "a/no_such_package/meshes/link_3.stl").string()));
  }
  options.package_path.clear();
  try {
    RobotModel::FromUrdfFile(path.string(), options);
    ADD_FAILURE() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("package 'iiwa14_description' not found in the package path (no folders given)"));
  }
}

TEST(RobotModel, XacroIsRecognisedAndMustBeExpandedFirst) {
  ScopedTempDir dir("urdf");
  const std::string xacro = R"(<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="link_m" params="n"><link name="${n}"/></xacro:macro>
  <xacro:link_m n="world"/>
</robot>
)";
  for (const char* name : {"arm.urdf.xacro", "arm.urdf"}) {
    SCOPED_TRACE(name);
    const auto path = dir / name;
    WriteText(path, xacro);
    try {
      RobotModel::FromUrdfFile(path.string());
      ADD_FAILURE() << "expected ModelError";
    } catch (const ModelError& e) {
      EXPECT_EQ(e.kind(), ModelErrorKind::kXacro);
      EXPECT_THAT(e.what(), HasSubstr(path.string() + ": this is a xacro file, not a URDF (element <xacro:macro> on line 3)"));
      const std::string expanded = std::string(name) == "arm.urdf.xacro" ? (dir / "arm.urdf").string() : "robot.urdf";
      EXPECT_THAT(e.what(), HasSubstr("expand it first, e.g. `xacro " + path.string() + " > " + expanded + "`"));
    }
  }
}

// ROS's xacro keeps `xmlns:xacro` on <robot> in the URDF it writes: the declaration alone is not xacro.
TEST(RobotModel, AUrdfThatOnlyDeclaresTheXacroNamespaceLoads) {
  ScopedTempDir dir("urdf");
  const std::string text =
      ReplaceOnce(IiwaText(), "<robot name=\"iiwa14\"", "<robot name=\"iiwa14\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"");
  for (const char* name : {"iiwa14.urdf", "iiwa14.urdf.xacro"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(LoadErrorOf(dir, name, text), "");
    const RobotModel model = RobotModel::FromUrdfFile((dir / name).string(), IiwaMeshOptions());
    // The same chain as the shipped file: 7 joints, the flange 1.306 m above the base at q = 0 (datasheet).
    ASSERT_EQ(model.num_joints(), 7);
    EXPECT_NEAR(ForwardKinematics(model, Eigen::VectorXd::Zero(7)).translation().z(), 1.306, 1e-12);
  }
}

// xacro's substitutions in attributes, and its elements under another prefix bound to its namespace.
TEST(RobotModel, XacroSubstitutionsAndPrefixesAreRecognised) {
  ScopedTempDir dir("urdf");
  struct Case {
    std::string edit_from, edit_to, what;
  };
  const std::vector<Case> cases{
      {"<link name=\"iiwa_link_3\">", "<link name=\"${prefix}iiwa_link_3\">",
       "substitution ${...} in attribute name of <link>"},
      {"package://iiwa14_description/meshes/visual/link_5.obj", "$(find iiwa14_description)/meshes/visual/link_5.obj",
       "substitution $(...) in attribute filename of <mesh>"},
      {"<robot name=\"iiwa14\">", "<robot name=\"iiwa14\" xmlns:x=\"http://www.ros.org/wiki/xacro\"><x:property name=\"a\" value=\"1\"/>",
       "element <x:property>"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const auto path = dir / "arm.urdf";
    WriteText(path, ReplaceOnce(IiwaText(), c.edit_from, c.edit_to));
    try {
      RobotModel::FromUrdfFile(path.string(), IiwaMeshOptions());
      ADD_FAILURE() << "expected ModelError";
    } catch (const ModelError& e) {
      EXPECT_EQ(e.kind(), ModelErrorKind::kXacro);
      EXPECT_THAT(e.what(), HasSubstr("this is a xacro file, not a URDF (" + c.what));
      EXPECT_THAT(e.what(), HasSubstr("e.g. `xacro " + path.string() + " > robot.urdf`"));
    }
  }
}

TEST(RobotModel, MissingRelativeMeshNamesThePathTried) {
  ScopedTempDir dir("urdf");
  const std::string text = ReplaceOnce(IiwaText(), "package://iiwa14_description/meshes/visual/link_5.obj",
                                       "meshes/nowhere/link_5.obj");
  const std::string message = LoadErrorOf(dir, "relative.urdf", text);
  EXPECT_THAT(message, HasSubstr("relative.urdf"));
  EXPECT_THAT(message, HasSubstr("link 'iiwa_link_5' visual mesh 'meshes/nowhere/link_5.obj'"));
  EXPECT_THAT(message, HasSubstr((dir / "meshes/nowhere/link_5.obj").string()));
}

TEST(RobotModel, UnknownTipLink) {
  RobotModelOptions options;
  options.tip_link = "iiwa_tool";
  try {
    RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(IiwaUrdfPath()), HasSubstr("tip link 'iiwa_tool' not found"),
                                HasSubstr("'iiwa_flange'")));
  }
}

TEST(RobotModel, UnknownBaseLink) {
  RobotModelOptions options;
  options.base_link = "world";
  try {
    RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(IiwaUrdfPath()), HasSubstr("base link 'world' not found"),
                                HasSubstr("'iiwa_link_0'")));
  }
}

TEST(RobotModel, TipNotBelowBase) {
  RobotModelOptions options;
  options.base_link = "iiwa_link_5";
  options.tip_link = "iiwa_link_2";
  try {
    RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(IiwaUrdfPath()),
                                HasSubstr("'iiwa_link_2' is not below base link 'iiwa_link_5'")));
  }
}

TEST(RobotModel, ChainWithoutMovableJoints) {
  RobotModelOptions options;
  options.base_link = "iiwa_link_7";
  options.tip_link = "iiwa_flange";
  try {
    RobotModel::FromUrdfFile(IiwaUrdfPath(), options);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(IiwaUrdfPath()), HasSubstr("has no movable joint")));
  }
}

TEST(RobotModel, PrismaticJointIsUnsupported) {
  ScopedTempDir dir("urdf");
  const std::string text = ReplaceOnce(IiwaText(), R"(<joint name="iiwa_joint_3" type="revolute">)",
                                       R"(<joint name="iiwa_joint_3" type="prismatic">)");
  const std::string message = LoadErrorOf(dir, "prismatic.urdf", text);
  EXPECT_THAT(message, HasSubstr("prismatic.urdf"));
  EXPECT_THAT(message, HasSubstr("joint 'iiwa_joint_3'"));
  EXPECT_THAT(message, HasSubstr("type prismatic is not supported"));
  EXPECT_THAT(message, Not(HasSubstr("iiwa_joint_2'")));
}

TEST(RobotModel, PrismaticJointOffTheChainIsIgnored) {
  ScopedTempDir dir("urdf");
  const std::string gripper = R"(  <joint name="slider" type="prismatic">
    <parent link="iiwa_link_3"/>
    <child link="slider_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" velocity="0.1" effort="10"/>
  </joint>
  <link name="slider_link"/>
</robot>)";
  const auto path = dir / "side_slider.urdf";
  WriteText(path, ReplaceOnce(IiwaText(), "</robot>", gripper));
  RobotModelOptions options = IiwaMeshOptions();
  options.tip_link = "iiwa_flange";
  const RobotModel model = RobotModel::FromUrdfFile(path.string(), options);
  EXPECT_EQ(model.num_joints(), 7);
}

TEST(RobotModel, InvertedLimitsAreAnError) {
  ScopedTempDir dir("urdf");
  const std::string text = ReplaceOnce(
      IiwaText(), R"(<limit lower="-2.967060" upper="2.967060" velocity="1.745329" effort="176"/>)",
      R"(<limit lower="1.0" upper="-1.0" velocity="1.745329" effort="176"/>)");
  const std::string message = LoadErrorOf(dir, "inverted.urdf", text);
  EXPECT_THAT(message,
              AllOf(HasSubstr("inverted.urdf"), HasSubstr("joint 'iiwa_joint_3'"), HasSubstr("lower > upper")));
}

TEST(RobotModel, ConstructedModelNormalisesAxes) {
  Joint j;
  j.name = "j";
  j.axis = Eigen::Vector3d(0, 0, 2);
  j.lower_rad = -1;
  j.upper_rad = 1;
  const RobotModel model("m", "base", "tip", {j}, Eigen::Isometry3d::Identity());
  EXPECT_DOUBLE_EQ(model.joint(0).axis.norm(), 1.0);
  EXPECT_EQ(model.lower_limits()[0], -1);
  EXPECT_EQ(model.upper_limits()[0], 1);
  EXPECT_TRUE(model.urdf_xml().empty());
}

}  // namespace
}  // namespace srsplan
