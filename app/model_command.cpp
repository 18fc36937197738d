#include "app/model_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/scenario/atomic_file.h"
#include "planner/scenario/srs_report.h"
#include "ik/package_path.h"
#include "ik/srs_structure.h"
#include "scene/mesh_loader.h"
#include "scene/robot_geometry.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

namespace {

struct MeshReport {
  const Shape* shape;
  std::string path;  // resolved file, "" when none
  int triangles{-1};
  std::string error;
};

std::string Vec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g, %.6g]", v.x(), v.y(), v.z());
  return buf;
}

std::vector<double> ToVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

int RunModel(const ModelArgs& args) {
  // Every mesh is reported, missing ones included: load without the mesh check, then resolve each.
  RobotModelOptions options;
  options.base_link = args.robot.base_link;
  options.tip_link = args.robot.tip_link;
  options.package_path = SplitSearchPath(args.robot.package_path);
  for (const auto& dir : PackagePathFromEnvironment()) options.package_path.push_back(dir);
  options.require_meshes = false;
  RobotModel model = [&] {
    try {
      return RobotModel::FromUrdfFile(args.robot.urdf, options);
    } catch (const ModelError& e) {
      const std::string advice = RobotAdvice(e.kind(), RobotArgsContext::kCommandLine);
      if (advice.empty()) throw;
      throw ModelError(e.what() + advice, e.kind());
    }
  }();

  // The SRS check at the user's tolerance; when it fails on offsets, the offsets measured with the check
  // relaxed to 50 mm say by how much.
  const SrsReport report = CheckSrs(model, args.robot.srs_tolerance_mm, RobotArgsContext::kCommandLine);
  const std::optional<SrsStructure>& srs = report.srs;
  const std::optional<SrsStructure>& measured = report.measured;
  const std::string& srs_error = report.error;

  std::vector<MeshReport> meshes;
  int broken = 0;
  bool package_not_found = false;
  for (const Shape& shape : model.shapes()) {
    if (shape.type != ShapeType::kMesh) continue;
    MeshReport r{&shape, shape.mesh_path, -1, ""};
    if (shape.mesh_path.empty()) {
      // Resolve again for the paths tried (the loader's message, without throwing).
      std::vector<std::string> tried;
      bool package_found = false;
      const std::string dir = std::filesystem::path(args.robot.urdf).parent_path().string();
      ResolveMeshUri(shape.mesh_uri, dir.empty() ? "." : dir, options.package_path, &tried, &package_found);
      const MeshNotFound why = DescribeMeshNotFound(shape.mesh_uri, options.package_path, tried, package_found);
      r.error = why.detail;
      package_not_found = package_not_found || why.package_not_found;
    } else {
      try {
        r.triangles = static_cast<int>(LoadShapeMesh(shape).triangles.size());
      } catch (const ModelError& e) {
        r.error = e.what();
      }
    }
    broken += r.error.empty() ? 0 : 1;
    meshes.push_back(r);
  }

  // The capsules fitted to the collision geometry (the scene's link model), when every mesh loads.
  std::optional<RobotGeometry> geometry;
  std::string geometry_error;
  if (broken == 0) {
    try {
      RobotGeometryOptions geometry_options;
      geometry_options.srs_tolerance_m = 1e-3 * args.robot.srs_tolerance_mm;  // elbow links at the run's tolerance
      geometry = RobotGeometry::FromModel(model, geometry_options);
    } catch (const ModelError& e) {
      geometry_error = e.what();
    }
  }

  if (!args.json_path.empty()) {
    nlohmann::json j;
    j["name"] = model.name();
    j["urdf"] = args.robot.urdf;
    j["base_link"] = model.base_link();
    j["tip_link"] = model.tip_link();
    j["joints"] = nlohmann::json::array();
    for (const Joint& joint : model.joints()) {
      j["joints"].push_back({{"name", joint.name},
                             {"type", joint.type == JointType::kRevolute ? "revolute" : "continuous"},
                             {"axis", ToVector(joint.axis)},
                             {"lower", joint.lower_rad},
                             {"upper", joint.upper_rad},
                             {"velocity", joint.velocity_rad_s},
                             {"effort", joint.effort_nm}});
    }
    j["srs"] = SrsReportJson(report);
    j["capsules"] = nlohmann::json::array();
    if (geometry) {
      for (const auto& l : geometry->links()) {
        j["capsules"].push_back({{"link", l.name},
                                 {"body", l.body},
                                 {"radius_mm", 1e3 * l.capsule.radius_m},
                                 {"length_mm", 1e3 * (l.capsule.b_m - l.capsule.a_m).norm()},
                                 {"a_m", ToVector(l.capsule.a_m)},
                                 {"b_m", ToVector(l.capsule.b_m)}});
      }
    }
    j["meshes"] = nlohmann::json::array();
    for (const auto& m : meshes) {
      j["meshes"].push_back({{"link", m.shape->link_name},
                             {"collision", m.shape->collision},
                             {"uri", m.shape->mesh_uri},
                             {"path", m.path},
                             {"triangles", m.triangles < 0 ? nlohmann::json(nullptr) : nlohmann::json(m.triangles)},
                             {"error", m.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.error)}});
    }
    const std::string text = j.dump(2) + "\n";
    if (args.json_path == "-") {
      std::fputs(text.c_str(), stdout);
    } else {
      WriteFileAtomically(args.json_path, text);
    }
  } else {
    std::printf("robot '%s' (%s): chain '%s' -> '%s', %d movable joints\n", model.name().c_str(),
                args.robot.urdf.c_str(), model.base_link().c_str(), model.tip_link().c_str(), model.num_joints());
    std::printf("  %-18s %-10s %-22s %10s %10s %10s %9s\n", "joint", "type", "axis (joint frame)", "lower_rad",
                "upper_rad", "vel_rad_s", "effort_nm");
    for (const Joint& joint : model.joints()) {
      std::printf("  %-18s %-10s %-22s %10.4f %10.4f %10.4f %9.1f\n", joint.name.c_str(),
                  joint.type == JointType::kRevolute ? "revolute" : "continuous", Vec(joint.axis).c_str(),
                  joint.lower_rad, joint.upper_rad, joint.velocity_rad_s, joint.effort_nm);
    }
    if (srs) {
      std::printf("SRS: yes (axes meet within %.3f mm)\n", args.robot.srs_tolerance_mm);
    } else {
      std::printf("SRS: no: %s\n", srs_error.c_str());
    }
    if (measured) {
      std::printf("  offsets: shoulder %.3f mm, elbow %.3f mm, wrist %.3f mm, off the straight arm at q = 0 %.3f mm\n",
                  1e3 * measured->shoulder_offset_m, 1e3 * measured->elbow_offset_m, 1e3 * measured->wrist_offset_m,
                  1e3 * measured->straight_offset_m);
      std::printf("  l1..l4: %.6f %.6f %.6f %.6f m\n", measured->l1, measured->l2, measured->l3, measured->l4);
      std::printf("  sign (theta_paper = sign * q_urdf): [");
      for (std::size_t i = 0; i < 7; ++i) std::printf("%s%g", i ? ", " : "", measured->sign[i]);
      std::printf("]\n");
      const auto& X = measured->X_BC;
      std::printf("  paper frame C in the base frame: origin %s m, x %s, y %s, z %s\n", Vec(X.translation()).c_str(),
                  Vec(X.linear().col(0)).c_str(), Vec(X.linear().col(1)).c_str(), Vec(X.linear().col(2)).c_str());
    }
    if (geometry) {
      std::printf("collision capsules (fitted to each body's collision geometry, in its frame):\n");
      for (const auto& l : geometry->links()) {
        std::printf("  %-16s radius %6.1f mm, segment %6.1f mm from %s to %s m%s\n", l.name.c_str(),
                    1e3 * l.capsule.radius_m, 1e3 * (l.capsule.b_m - l.capsule.a_m).norm(), Vec(l.capsule.a_m).c_str(),
                    Vec(l.capsule.b_m).c_str(),
                    std::find(geometry->elbow_links().begin(), geometry->elbow_links().end(),
                              &l - geometry->links().data()) != geometry->elbow_links().end()
                        ? "  (elbow link)"
                        : "");
      }
    } else if (!geometry_error.empty()) {
      std::printf("collision capsules: none (%s)\n", geometry_error.c_str());
    }
    std::printf("meshes: %zu (%d missing or broken)\n", meshes.size(), broken);
    for (const auto& m : meshes) {
      if (m.error.empty()) {
        std::printf("  %-16s %-9s %7d triangles  %s\n", m.shape->link_name.c_str(),
                    m.shape->collision ? "collision" : "visual", m.triangles, m.path.c_str());
      } else {
        std::printf("  %-16s %-9s %s: %s\n", m.shape->link_name.c_str(), m.shape->collision ? "collision" : "visual",
                    m.shape->mesh_uri.c_str(), m.error.c_str());
      }
    }
  }
  if (broken > 0) {
    // The advice `run` and `bench` give for the same description.
    const std::string advice =
        package_not_found ? RobotAdvice(ModelErrorKind::kPackageNotFound, RobotArgsContext::kCommandLine) : "";
    std::fprintf(stderr, "srsplan: error: %s: %d of %zu meshes are missing or cannot be read (%s)%s\n",
                 args.robot.urdf.c_str(), broken, meshes.size(),
                 args.json_path.empty() ? "listed above" : "their errors are in the JSON report", advice.c_str());
    return 1;
  }
  return 0;
}

}  // namespace srsplan::app
