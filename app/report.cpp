#include "app/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "planner/scenario/atomic_file.h"
#include "app/base64.h"
#include "planner/run_results.h"
#include "planner/scenario/robot_args.h"
#include "ik/ik_solver.h"
#include "ik/kinematics.h"
#include "ik/robot_model.h"
#include "scene/mesh_loader.h"
#include "scene/physics/part_model.h"

namespace srsplan::app {

using scenario::LoadRobot;
using scenario::RobotArgs;
using scenario::RobotArgsContext;
using scenario::WriteFileAtomically;

namespace report_assets {
extern const std::string_view kThreeJs;
extern const std::string_view kOrbitControlsJs;
extern const std::string_view kViewerJs;
extern const std::string_view kStyleCss;
}  // namespace report_assets

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kReportFile = "report.html";
constexpr const char* kMetricsFile = "metrics.json";
/** Version of the page's data block (the <script id="srsplan-data"> JSON). */
constexpr int kDataFormat = 1;
/** Clearance colouring margin when the scene's own margin_m is 0 (m); the page lets the user change it. */
constexpr double kDefaultColourMarginM = 0.03;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportError(path.string() + ": cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/** A CSV file with a header row, read as text cells. */
struct Csv {
  fs::path path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int Column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw ReportError(path.string() + ": no column " + name);
    return static_cast<int>(it - header.begin());
  }
  double Number(std::size_t row, int column) const {
    const std::string& cell = rows[row][static_cast<std::size_t>(column)];
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0') {
      throw ReportError(path.string() + ": row " + std::to_string(row + 2) + ", column " +
                        header[static_cast<std::size_t>(column)] + ": expected a number, got '" + cell + "'");
    }
    return v;
  }
};

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Csv ReadCsv(const fs::path& path) {
  Csv csv;
  csv.path = path;
  std::stringstream ss(ReadText(path));
  std::string line;
  if (!std::getline(ss, line)) throw ReportError(path.string() + ": empty file (expected a header row)");
  csv.header = SplitCells(line);
  while (std::getline(ss, line)) {
    if (line.empty()) continue;
    csv.rows.push_back(SplitCells(line));
    if (csv.rows.back().size() != csv.header.size()) {
      throw ReportError(path.string() + ": row " + std::to_string(csv.rows.size() + 1) + ": " +
                        std::to_string(csv.rows.back().size()) + " cells, the header has " +
                        std::to_string(csv.header.size()));
    }
  }
  return csv;
}

/**
 * A plan's trajectory (one row per interpolated state: `index`, `q<j>_rad`, ...) as a run's trajectory of
 * `frames` rows, so that projections with different state counts replay on one time line: the states are
 * resampled at even fractions of the path (linear between consecutive states, which the planner
 * interpolated densely: the joints and the planner's tool point), the elbow point (joint 4's origin, as in
 * a run's files) by FK, every frame "solved".
 */
Csv PlanAsTrajectory(const Csv& plan, const RobotModel& model, int frames) {
  const int n = model.num_joints();
  std::vector<int> q_cols;
  for (int j = 1; j <= n; ++j) q_cols.push_back(plan.Column("q" + std::to_string(j) + "_rad"));
  const std::vector<int> xyz{plan.Column("x_m"), plan.Column("y_m"), plan.Column("z_m")};
  const std::size_t states = plan.rows.size();
  if (states == 0) throw ReportError(plan.path.string() + ": no rows");
  Csv out;
  out.path = plan.path;
  for (int j = 1; j <= n; ++j) out.header.push_back("q" + std::to_string(j));
  for (const char* h : {"x_m", "y_m", "z_m", "elbow_x_m", "elbow_y_m", "elbow_z_m", "status"}) out.header.push_back(h);
  auto cell = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return std::string(buf);
  };
  std::vector<Eigen::Isometry3d> X;
  Eigen::VectorXd q(n);
  for (int f = 0; f < frames; ++f) {
    const double u = frames > 1 ? static_cast<double>(f) * static_cast<double>(states - 1) / (frames - 1) : 0.0;
    const std::size_t a = std::min(static_cast<std::size_t>(std::floor(u)), states - 1);
    const std::size_t b = std::min(a + 1, states - 1);
    const double t = u - static_cast<double>(a);
    for (int j = 0; j < n; ++j) {
      q[j] = (1 - t) * plan.Number(a, q_cols[static_cast<std::size_t>(j)]) + t * plan.Number(b, q_cols[static_cast<std::size_t>(j)]);
    }
    JointFrames(model, q, &X);
    std::vector<std::string> row;
    for (int j = 0; j < n; ++j) row.push_back(cell(q[j]));
    Eigen::Vector3d tool;  // the constrained tool point as the planner wrote it (a tool offset included)
    for (int k = 0; k < 3; ++k) tool[k] = (1 - t) * plan.Number(a, xyz[static_cast<std::size_t>(k)]) + t * plan.Number(b, xyz[static_cast<std::size_t>(k)]);
    const Eigen::Vector3d elbow = X[std::min<std::size_t>(3, static_cast<std::size_t>(n))].translation();
    for (int k = 0; k < 3; ++k) row.push_back(cell(tool[k]));
    for (int k = 0; k < 3; ++k) row.push_back(cell(elbow[k]));
    row.push_back(to_string(IkStatus::kSolved));
    out.rows.push_back(std::move(row));
  }
  return out;
}

/** Columns `names` of every row, row-major, as float32 base64. */
std::string Columns(const Csv& csv, const std::vector<std::string>& names) {
  std::vector<int> cols;
  for (const auto& n : names) cols.push_back(csv.Column(n));
  std::vector<double> values;
  values.reserve(csv.rows.size() * cols.size());
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    for (const int c : cols) values.push_back(csv.Number(r, c));
  }
  return Float32Base64(values);
}

const json& Field(const json& j, const std::string& key, const fs::path& file, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw ReportError(file.string() + ": " + where + key + ": missing");
  return j.at(key);
}

std::string StringField(const json& j, const std::string& key, const fs::path& file, const std::string& where) {
  const json& v = Field(j, key, file, where);
  if (!v.is_string()) throw ReportError(file.string() + ": " + where + key + ": expected a string, got " + v.dump());
  return v.get<std::string>();
}

json Pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  return json::array({p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
}

/** A triangle mesh as float32 positions and uint32 indices, base64. */
json MeshJson(const TriangleMesh& mesh) {
  std::vector<double> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices) positions.insert(positions.end(), {v.x(), v.y(), v.z()});
  std::vector<unsigned char> indices;
  indices.reserve(mesh.triangles.size() * 12);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto u = static_cast<std::uint32_t>(t[k]);
      for (int b = 0; b < 4; ++b) indices.push_back(static_cast<unsigned char>(u >> (8 * b)));
    }
  }
  return {{"vertices", mesh.vertices.size()},
          {"triangles", mesh.triangles.size()},
          {"positions_f32", Float32Base64(positions)},
          {"indices_u32", Base64Encode(indices.data(), indices.size())}};
}

/** One row of the summary table: a heading and how to show a solver's metrics.json object. */
struct SummaryColumn {
  const char* heading;
  const char* key;        ///< key of the solver object; "a.b" for a nested one
  const char* format;     ///< printf format of a number
  double scale;
};

constexpr SummaryColumn kSummaryColumns[] = {
    {"final drift (rad)", "final_drift_rad", "%.3e", 1},
    {"max position error (m)", "max_position_error_m", "%.2e", 1},
    {"max rotation error (rad)", "max_rotation_error_rad", "%.2e", 1},
    {"failures", "failures", "%.0f", 1},
    {"strict failures", "strict_failures", "%.0f", 1},
    {"elbow max displacement (mm)", "elbow_max_displacement_mm", "%.3f", 1},
    {"elbow path (mm)", "elbow_path_length_mm", "%.1f", 1},
    {"manipulability w avg", "w_avg", "%.4e", 1},
    {"mean solve (us)", "solve_us.mean", "%.1f", 1},
    {"median solve (us)", "solve_us.median", "%.1f", 1},
    {"p99 solve (us)", "solve_us.p99", "%.1f", 1},
    {"min clearance (mm)", "min_clearance_m", "%.1f", 1e3},
    {"elbow clearance (mm)", "min_elbow_clearance_m", "%.1f", 1e3},
    {"collision points", "collision_points", "%.0f", 1},
    // A plan's projections (task kind plan).
    {"planning time (s)", "planning_time_s", "%.4f", 1},
    {"states", "states", "%.0f", 1},
    {"joint path (rad)", "path_length_joint_rad", "%.3f", 1},
    {"tool path (m)", "path_length_tool_m", "%.3f", 1},
    {"max |F|", "max_violation", "%.2e", 1},
    {"elbow travel (rad)", "elbow_travel_rad", "%.3f", 1},
    {"projection median (us)", "projection.median_us", "%.2f", 1},
};

std::string Cell(const json& solver, const SummaryColumn& c) {
  const json* v = &solver;
  std::stringstream path(c.key);
  for (std::string part; std::getline(path, part, '.');) {
    if (!v->is_object() || !v->contains(part)) return "";
    v = &v->at(part);
  }
  if (!v->is_number()) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, c.format, v->get<double>() * c.scale);
  return buf;
}

std::string SummaryTable(const json& metrics, const std::vector<std::string>& labels) {
  const json& solvers = metrics.at("solvers");
  std::vector<const SummaryColumn*> shown;  // a column is shown when some solver has its key
  for (const auto& c : kSummaryColumns) {
    for (const auto& l : labels) {
      if (!Cell(solvers.at(l), c).empty()) {
        shown.push_back(&c);
        break;
      }
    }
  }
  std::string html = "<table class=\"summary\"><thead><tr><th>solver</th>";
  for (const auto* c : shown) html += "<th>" + Escape(c->heading) + "</th>";
  html += "</tr></thead><tbody>\n";
  const json names = metrics.value("solver_names", json::object());
  for (const auto& l : labels) {
    std::string label = Escape(l);
    if (names.contains(l) && names.at(l).is_string() && names.at(l).get<std::string>() != l) {
      label += " <span class=\"dim\">(" + Escape(names.at(l).get<std::string>()) + ")</span>";
    }
    html += "<tr><td>" + label + "</td>";
    for (const auto* c : shown) {
      const std::string cell = Cell(solvers.at(l), *c);
      html += "<td>" + Escape(cell.empty() ? "-" : cell) + "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</tbody></table>\n";
}

/** The run's description lines above the table. */
std::string RunFacts(const json& m) {
  std::string html = "<ul class=\"facts\">";
  auto fact = [&](const std::string& name, const std::string& value) {
    html += "<li><b>" + Escape(name) + "</b> " + Escape(value) + "</li>";
  };
  if (m.contains("task") && m["task"].is_string()) fact("task", m["task"].get<std::string>());
  if (m.contains("points")) {
    std::string pts = m["points"].dump() + " points";
    if (m.value("closed", false)) pts += " (" + m.value("cycles", json(0)).dump() + " cycles of " +
                                          m.value("points_per_cycle", json(0)).dump() + ")";
    fact("path", pts);
  }
  if (m.contains("tolerances")) fact("tolerances", m["tolerances"].dump());
  if (m.contains("drift_measured_at") && m["drift_measured_at"].is_string()) {
    fact("drift", m["drift_measured_at"].get<std::string>());
  }
  if (m.contains("machine") && m["machine"].is_string()) fact("machine", m["machine"].get<std::string>());
  return html + "</ul>\n";
}

/** Every *.svg of the folder, by name, as <figure>s with the SVG as a data URI (gnuplot's SVGs share
 *  element ids, which inline <svg> elements would mix up). */
std::string Plots(const fs::path& dir, int* count) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".svg") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::string html;
  for (const auto& f : files) {
    const std::string svg = ReadText(f);
    const std::string name = f.stem().string();
    html += "<figure><img alt=\"" + Escape(name) + "\" src=\"data:image/svg+xml;base64," +
            Base64Encode(svg.data(), svg.size()) + "\"><figcaption>" + Escape(f.filename().string()) +
            "</figcaption></figure>\n";
  }
  *count = static_cast<int>(files.size());
  if (files.empty()) html = "<p class=\"dim\">No plots in this folder (gnuplot was not run or not installed).</p>\n";
  return html;
}

/** The robot block: chain (joint frames and axes), the visual shapes and their meshes. */
json RobotJson(const RobotModel& model, int* visuals) {
  json chain = json::array();
  for (const Joint& jt : model.joints()) {
    chain.push_back({{"name", jt.name},
                     {"X_PJ", Pose(jt.X_PJ)},
                     {"axis", {jt.axis.x(), jt.axis.y(), jt.axis.z()}}});
  }
  json meshes = json::array();
  json shapes = json::array();
  std::map<std::string, int> mesh_index;
  for (const Shape& s : model.shapes()) {
    if (s.collision) continue;
    json v = {{"link", s.link_name}, {"body", s.body}, {"X_BS", Pose(s.X_BS)}};
    switch (s.type) {
      case ShapeType::kMesh: {
        char scale[96];
        std::snprintf(scale, sizeof scale, "|%.9g,%.9g,%.9g", s.mesh_scale.x(), s.mesh_scale.y(), s.mesh_scale.z());
        const std::string key = s.mesh_path + scale;
        auto it = mesh_index.find(key);
        if (it == mesh_index.end()) {
          json mj = MeshJson(LoadShapeMesh(s));
          mj["file"] = fs::path(s.mesh_path).filename().string();
          meshes.push_back(mj);
          it = mesh_index.emplace(key, static_cast<int>(meshes.size()) - 1).first;
        }
        v["type"] = "mesh";
        v["mesh"] = it->second;
        break;
      }
      case ShapeType::kBox: v["type"] = "box"; break;
      case ShapeType::kCylinder: v["type"] = "cylinder"; break;
      case ShapeType::kSphere: v["type"] = "sphere"; break;
    }
    v["dimensions_m"] = {s.dimensions_m.x(), s.dimensions_m.y(), s.dimensions_m.z()};
    shapes.push_back(v);
  }
  *visuals = static_cast<int>(shapes.size());
  return {{"name", model.name()},
          {"base_link", model.base_link()},
          {"tip_link", model.tip_link()},
          {"chain", chain},
          {"X_NT", Pose(model.X_NT())},
          {"visuals", shapes},
          {"meshes", meshes}};
}

RobotModel LoadResultsRobot(const json& metrics, const fs::path& file) {
  const json& r = Field(metrics, "robot", file, "");
  RobotArgs args;
  args.urdf = StringField(r, "urdf", file, "robot.");
  if (r.contains("base_link")) args.base_link = StringField(r, "base_link", file, "robot.");
  if (r.contains("tip_link")) args.tip_link = StringField(r, "tip_link", file, "robot.");
  if (r.contains("package_path")) args.package_path = StringField(r, "package_path", file, "robot.");
  try {
    return LoadRobot(args, RobotArgsContext::kScenarioFile);
  } catch (const ModelError& e) {
    throw ModelError(file.string() + ": robot: " + e.what(), e.kind());
  }
}

/** The scene block: metrics.json's obstacles as written, mesh obstacles' triangles added. */
json SceneJson(const json& metrics, int* obstacles) {
  *obstacles = 0;
  if (!metrics.contains("scene") || !metrics["scene"].is_object()) return nullptr;
  json scene = metrics["scene"];
  json out = {{"clearance_margin_m", scene.value("clearance_margin_m", 0.0)},
              {"collision_model", scene.value("collision_model", std::string())},
              {"obstacles", json::array()}};
  for (json o : scene.value("obstacles", json::array())) {
    if (o.value("shape", std::string()) == "mesh" && o.contains("mesh_file") && o["mesh_file"].is_string()) {
      Eigen::Vector3d scale = Eigen::Vector3d::Ones();
      if (o.contains("scale") && o["scale"].is_array() && o["scale"].size() == 3) {
        for (int k = 0; k < 3; ++k) scale[k] = o["scale"][static_cast<std::size_t>(k)].get<double>();
      }
      try {
        o["mesh"] = MeshJson(LoadMesh(o["mesh_file"].get<std::string>(), scale));
      } catch (const ModelError& e) {
        o["mesh_error"] = e.what();  // drawn as a marker; the page says why
      }
    }
    out["obstacles"].push_back(o);
  }
  *obstacles = static_cast<int>(out["obstacles"].size());
  return out;
}

/** The visual meshes of a part's URDF, each with the chain of joints from the part's root to its link
 *  (root first) and where the root is: "hole" (the bolt's plate, at the hole frame) or "tool" (the
 *  gripper, whose root the runs mount at the robot's tool frame: GripperMount's X_TG is the identity
 *  in planner/simulation_step.cpp). Appends to `parts`. */
void AddPartMeshes(const std::string& urdf, const std::string& field, const char* attach, const fs::path& file,
                   json* parts) {
  physics::PartModel part;
  try {
    part = physics::LoadPartModel(urdf);
  } catch (const ModelError& e) {
    throw ReportError(file.string() + ": simulation_settings." + field + ": " + e.what());
  }
  for (std::size_t i = 0; i < part.links.size(); ++i) {
    const physics::PartLink& link = part.links[i];
    if (link.visuals.empty()) continue;
    json chain = json::array();
    for (int k = static_cast<int>(i); k >= 0 && part.links[static_cast<std::size_t>(k)].parent >= 0;
         k = part.links[static_cast<std::size_t>(k)].parent) {
      const physics::PartLink& l = part.links[static_cast<std::size_t>(k)];
      const char* kind = l.joint == physics::PartJointKind::kPrismatic  ? "prismatic"
                         : l.joint == physics::PartJointKind::kRevolute ? "revolute"
                                                                         : "fixed";
      chain.insert(chain.begin(), json{{"joint", l.joint_name},
                                       {"kind", kind},
                                       {"multiplier", l.mimic_joint.empty() ? 1.0 : l.mimic_multiplier},
                                       {"X_PL", Pose(l.X_PL)},
                                       {"axis", {l.axis.x(), l.axis.y(), l.axis.z()}}});
    }
    for (const physics::PartVisual& v : link.visuals) {
      json mesh;
      try {
        mesh = MeshJson(LoadMesh(v.mesh_path, v.scale));
      } catch (const ModelError& e) {
        throw ReportError(urdf + ": link " + link.name + ": " + e.what());
      }
      mesh["file"] = fs::path(v.mesh_path).filename().string();
      parts->push_back({{"part", part.name},
                        {"link", link.name},
                        {"attach", attach},
                        {"chain", chain},
                        {"X_LV", Pose(v.X_LV)},
                        {"mesh", mesh}});
    }
  }
}

/** The simulated parts (metrics.json "simulation_settings"): the bolt's URDF (plate and bolt; the
 *  page poses its prismatic joint at -depth and its revolute one at -2 pi depth / pitch, the thread)
 *  and the gripper's (palm and fingers; prismatic joints at the sample's finger position times their
 *  mimic multiplier). Null when the run was not simulated. */
json SimulationPartsJson(const json& metrics, const fs::path& file, int* count) {
  *count = 0;
  if (!metrics.contains("simulation_settings") || !metrics["simulation_settings"].is_object()) return nullptr;
  const json& settings = metrics["simulation_settings"];
  json parts = json::array();
  AddPartMeshes(StringField(settings, "bolt_urdf", file, "simulation_settings."), "bolt_urdf", "hole", file, &parts);
  AddPartMeshes(StringField(settings, "gripper_urdf", file, "simulation_settings."), "gripper_urdf", "tool", file,
                &parts);
  *count = static_cast<int>(parts.size());
  return {{"parts", parts}};
}

/** A solver's simulation block: its samples' time and bolt depth (simulation_<label>.csv), the time
 *  each replay frame is reached, the hole frame and the pitch (metrics.json "simulation".<label>). */
json SolverSimulationJson(const json& metrics, const fs::path& dir, const std::string& label, int frames) {
  const fs::path csv_file = dir / ("simulation_" + label + ".csv");
  const fs::path metrics_file = dir / kMetricsFile;
  if (!fs::exists(csv_file) || !metrics.contains("simulation") || !metrics["simulation"].contains(label)) return nullptr;
  const json& sim = metrics["simulation"][label];
  const std::string where = "simulation." + label + ".";
  const json& hole = Field(sim, "hole_frame", metrics_file, where);
  const json& frame_time = Field(sim, "frame_time_s", metrics_file, where);
  if (!frame_time.is_array() || static_cast<int>(frame_time.size()) != frames) {
    throw ReportError(metrics_file.string() + ": " + where + "frame_time_s: expected " + std::to_string(frames) +
                      " times (one per trajectory row)");
  }
  const Csv csv = ReadCsv(csv_file);
  if (csv.rows.empty()) throw ReportError(csv_file.string() + ": no rows");
  const json& p = Field(hole, "position_m", metrics_file, where + "hole_frame.");
  const json& q = Field(hole, "quaternion_wxyz", metrics_file, where + "hole_frame.");
  return {{"hole_frame", {p[0], p[1], p[2], q[1], q[2], q[3], q[0]}},
          {"pitch_m", Field(sim, "pitch_m", metrics_file, where).get<double>()},
          {"status", sim.value("status", std::string())},
          {"samples", csv.rows.size()},
          {"time_f32", Columns(csv, {"time_s"})},
          {"depth_f32", Columns(csv, {"depth_m"})},
          {"finger_f32", Columns(csv, {"finger_m"})},
          {"frame_time_f32", Float32Base64(frame_time.get<std::vector<double>>())}};
}

/** `</` would end the <script> that holds the JSON; JSON allows `\/` for `/`. */
std::string ScriptSafe(const std::string& json_text) {
  std::string out;
  out.reserve(json_text.size());
  for (std::size_t i = 0; i < json_text.size(); ++i) {
    if (json_text[i] == '<' && i + 1 < json_text.size() && json_text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += json_text[i];
    }
  }
  return out;
}

std::string Page(const std::string& title, const std::string& body_html, const std::string& data_json) {
  std::string html;
  html.reserve(data_json.size() + report_assets::kThreeJs.size() + 200000);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + Escape(title) +
          "</title>\n<style>\n";
  html += report_assets::kStyleCss;
  html += "</style>\n</head>\n<body data-srsplan-status=\"loading\">\n";
  // Reports an error in any later script, three.js included (the viewer reports its own too).
  html += "<script>window.addEventListener('error', function (e) { window.srsplanFailed = true; "
          "document.body.setAttribute('data-srsplan-status', 'error: ' + e.message); });</script>\n";
  html += body_html;
  html += "<script type=\"application/json\" id=\"srsplan-data\">" + ScriptSafe(data_json) + "</script>\n";
  // three.js r111's classic build and its orbit controls, from Debian's libjs-three (MIT licence).
  html += "<script>\n";
  html += report_assets::kThreeJs;
  html += "\n</script>\n<script>\n";
  html += report_assets::kOrbitControlsJs;
  html += "\n</script>\n<script>\n";
  html += report_assets::kViewerJs;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace

std::vector<fs::path> ReportRunFolders(const fs::path& results_dir) {
  std::error_code ec;
  if (!fs::is_directory(results_dir, ec)) {
    throw ReportError(results_dir.string() + ": no such results folder (srsplan run --out writes one)");
  }
  if (fs::exists(results_dir / kMetricsFile)) return {results_dir};
  const fs::path sweep = results_dir / "sweep.json";
  if (!fs::exists(sweep)) {
    throw ReportError(results_dir.string() + ": not a results folder: it holds neither " + kMetricsFile +
                      " nor sweep.json (srsplan run writes them)");
  }
  json j;
  try {
    j = json::parse(ReadText(sweep));
  } catch (const json::parse_error& e) {
    throw ReportError(sweep.string() + ": not valid JSON: " + e.what());
  }
  std::vector<fs::path> out;
  const json& runs = Field(j, "runs", sweep, "");
  if (!runs.is_array()) throw ReportError(sweep.string() + ": runs: expected a list");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out.push_back(results_dir / StringField(runs[i], "dir", sweep, "runs[" + std::to_string(i) + "]."));
  }
  return out;
}

namespace {

ReportSummary BuildAndWriteReport(const fs::path& results_dir);

}  // namespace

ReportSummary WriteReport(const fs::path& results_dir) {
  try {
    return BuildAndWriteReport(results_dir);
  } catch (const json::exception& e) {  // a field of the wrong type in metrics.json
    throw ReportError((results_dir / kMetricsFile).string() + ": unexpected content: " + e.what());
  }
}

namespace {

ReportSummary BuildAndWriteReport(const fs::path& results_dir) {
  std::error_code ec;
  if (!fs::is_directory(results_dir, ec)) {
    throw ReportError(results_dir.string() + ": no such results folder (srsplan run --out writes one)");
  }
  const fs::path metrics_file = results_dir / kMetricsFile;
  if (!fs::exists(metrics_file)) {
    throw ReportError(metrics_file.string() + ": not found: not the folder of one run (srsplan run writes it)");
  }
  json metrics;
  try {
    metrics = json::parse(ReadText(metrics_file));
  } catch (const json::parse_error& e) {
    throw ReportError(metrics_file.string() + ": not valid JSON: " + e.what());
  }
  // A plan's folder (task kind plan) lists its projections under `solvers`, each with its own number of
  // states.
  const bool plan = metrics.value("task", std::string()) == "plan";
  const char* key = "solvers";
  const json& solvers = Field(metrics, key, metrics_file, "");
  if (!solvers.is_object() || solvers.empty()) {
    throw ReportError(metrics_file.string() + ": " + key + ": expected an object with one entry per " +
                      (plan ? "projection" : "solver"));
  }
  std::vector<std::string> labels;
  for (const auto& item : solvers.items()) {
    if (plan && !(item.value().is_object() && item.value().value("solved", false))) continue;  // nothing to replay
    labels.push_back(item.key());
  }
  if (labels.empty()) throw ReportError(metrics_file.string() + ": solvers: no projection solved, nothing to replay");

  ReportSummary summary;
  summary.file = results_dir / kReportFile;
  summary.solvers = static_cast<int>(labels.size());

  const RobotModel model = LoadResultsRobot(metrics, metrics_file);
  const int n = model.num_joints();
  json data;
  data["format"] = kDataFormat;
  data["scenario"] = metrics.value("scenario", std::string());
  data["closed"] = metrics.value("closed", false);
  data["points_per_cycle"] = metrics.value("points_per_cycle", 0);
  data["robot"] = RobotJson(model, &summary.link_visuals);
  data["scene"] = SceneJson(metrics, &summary.obstacles);
  const double scene_margin = data["scene"].is_null() ? 0.0 : data["scene"]["clearance_margin_m"].get<double>();
  data["colour_margin_m"] = scene_margin > 0 ? scene_margin : kDefaultColourMarginM;
  data["simulation"] = SimulationPartsJson(metrics, metrics_file, &summary.sim_parts);

  std::vector<std::string> q_columns;
  for (int j = 1; j <= n; ++j) q_columns.push_back("q" + std::to_string(j));
  json solver_blocks = json::array();
  summary.clearance = true;
  std::map<std::string, Csv> plan_paths;  // a plan's projections, resampled to its longest path's states
  if (plan) {
    std::size_t longest = 0;
    for (const auto& label : labels) {
      const fs::path traj_file = results_dir / ("trajectory_" + label + ".csv");
      if (!fs::exists(traj_file)) {
        throw ReportError(traj_file.string() + ": not found (metrics.json lists projection " + label + " as solved)");
      }
      plan_paths[label] = ReadCsv(traj_file);
      longest = std::max(longest, plan_paths[label].rows.size());
    }
    for (auto& [label, csv] : plan_paths) csv = PlanAsTrajectory(csv, model, static_cast<int>(longest));
  }
  for (const auto& label : labels) {
    const fs::path traj_file = results_dir / ("trajectory_" + label + ".csv");
    if (!plan && !fs::exists(traj_file)) {
      throw ReportError(traj_file.string() + ": not found (metrics.json lists solver " + label + ")");
    }
    const Csv traj = plan ? plan_paths.at(label) : ReadCsv(traj_file);
    const int frames = static_cast<int>(traj.rows.size());
    if (frames == 0) throw ReportError(traj_file.string() + ": no rows");
    if (solver_blocks.empty()) {
      summary.frames = frames;
      data["tool_path_f32"] = Columns(traj, {"x_m", "y_m", "z_m"});
    } else if (frames != summary.frames) {
      throw ReportError(traj_file.string() + ": " + std::to_string(frames) + " rows, the first solver's file has " +
                        std::to_string(summary.frames));
    }
    json b = {{"label", label},
              {"solver_name", metrics.value("solver_names", json::object()).value(label, label)},
              {"q_f32", Columns(traj, q_columns)},
              {"elbow_f32", Columns(traj, {"elbow_x_m", "elbow_y_m", "elbow_z_m"})}};
    // Per frame the index of its status in status_names (IkStatus names, "solved" first).
    std::vector<std::string> status_names{to_string(IkStatus::kSolved)};
    std::vector<double> status_index;
    const int status = traj.Column("status");
    for (const auto& row : traj.rows) {
      const std::string& st = row[static_cast<std::size_t>(status)];
      auto it = std::find(status_names.begin(), status_names.end(), st);
      if (it == status_names.end()) it = status_names.insert(status_names.end(), st);
      status_index.push_back(static_cast<double>(it - status_names.begin()));
    }
    b["status_names"] = status_names;
    b["status_f32"] = Float32Base64(status_index);
    const fs::path clear_file = results_dir / ("clearance_" + label + ".csv");
    // A plan's states are resampled to one time line (PlanAsTrajectory): its clearance rows are not.
    if (!plan && fs::exists(clear_file) && !data["scene"].is_null()) {
      const Csv clear = ReadCsv(clear_file);
      if (static_cast<int>(clear.rows.size()) != frames) {
        throw ReportError(clear_file.string() + ": " + std::to_string(clear.rows.size()) + " rows, " +
                          traj_file.filename().string() + " has " + std::to_string(frames));
      }
      std::vector<std::string> links, columns;
      for (const auto& h : clear.header) {
        if (h.rfind("d_", 0) == 0) {
          links.push_back(h.substr(2));
          columns.push_back(h);
        }
      }
      b["clearance_links"] = links;
      b["link_clearance_f32"] = Columns(clear, columns);
      b["min_clearance_f32"] = Columns(clear, {"min_clearance_m"});
      b["collision_f32"] = Columns(clear, {"collision"});
    } else {
      summary.clearance = false;
    }
    b["simulation"] = data["simulation"].is_null() ? json(nullptr)
                                                    : SolverSimulationJson(metrics, results_dir, label, frames);
    if (!b["simulation"].is_null()) ++summary.simulated_solvers;
    solver_blocks.push_back(b);
  }
  data["frames"] = summary.frames;
  data["solvers"] = solver_blocks;
  summary.robot_meshes = summary.solvers * summary.link_visuals;

  const std::string title = "srsplan report: " + metrics.value("scenario", results_dir.filename().string());
  std::string body = "<header><h1>" + Escape(title) + "</h1>";
  if (metrics.contains("description") && metrics["description"].is_string()) {
    body += "<p>" + Escape(metrics["description"].get<std::string>()) + "</p>";
  }
  body += "</header>\n<section id=\"replay\"><h2>3D replay</h2>\n"
          "<div id=\"controls\">"
          "<button id=\"play\" type=\"button\">Pause</button>"
          "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\">"
          "<span id=\"frame-label\"></span>"
          "<label>speed <select id=\"speed\"><option>0.25</option><option>0.5</option><option selected>1</option>"
          "<option>2</option><option>4</option><option>10</option></select></label>"
          "<label>solver <select id=\"solver\"></select></label>"
          "<label>compare with <select id=\"compare\"><option value=\"\">none</option></select></label>"
          "<label>margin (mm) <input id=\"margin\" type=\"number\" min=\"0\" step=\"1\"></label>"
          "<button id=\"reset\" type=\"button\">Reset view</button>"
          "</div>\n<div id=\"viewport\"></div>\n<div id=\"readout\"></div>\n"
          "<p class=\"dim\">Drag to orbit, wheel to zoom, right-drag to pan; space plays or pauses, arrow keys "
          "step. Grey line: the tool path; coloured lines: each solver's elbow trail; a link turns red within the "
          "margin of an obstacle (dark red in contact). URL hash "
          "<code>#frame=K&amp;solver=LABEL&amp;compare=LABEL</code> opens a fixed frame.</p>"
          "</section>\n<section><h2>Summary</h2>\n";
  body += RunFacts(metrics) + SummaryTable(metrics, labels);
  body += "</section>\n<section><h2>Plots</h2>\n";
  body += Plots(results_dir, &summary.plots);
  body += "</section>\n";

  const std::string html = Page(title, body, data.dump());
  summary.bytes = html.size();
  WriteFileAtomically(summary.file.string(), html);
  return summary;
}

}  // namespace

void WriteRunReport(const fs::path& dir, const planner::RunResults& results) {
  if (planner::NoPlanSolved(results)) return;  // nothing to replay
  try {
    WriteReport(dir);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("no report.html: ") + e.what());
  }
}

int RunReport(const std::string& results_dir) {
  for (const fs::path& dir : ReportRunFolders(results_dir)) {
    const ReportSummary s = WriteReport(dir);
    std::string sim;
    if (s.sim_parts > 0) sim = ", " + std::to_string(s.sim_parts) + " simulated parts";
    std::printf("report: %s (%d solvers, %d frames, %d robot meshes, %d obstacles%s%s, %.1f MB)\n",
                s.file.string().c_str(), s.solvers, s.frames, s.robot_meshes, s.obstacles,
                s.clearance ? ", clearance" : "", sim.c_str(), static_cast<double>(s.bytes) / 1e6);
  }
  return 0;
}

}  // namespace srsplan::app
