// Scenario files: every yaml-cpp type stays in this file.
#include "app/scenario_loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "ik/kinematics.h"
#include "ik/srs_structure.h"
#include "planner/reach_check.h"

namespace srsplan::app {

namespace {

namespace fs = std::filesystem;

constexpr long long kMaxPathPoints = 10'000'000;

// Error context of one file.
class Doc {
 public:
  explicit Doc(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw ScenarioError(file_ + ": " + (field.empty() ? "" : field + ": ") + what);
  }
  const std::string& file() const { return file_; }
  fs::path dir() const { return fs::path(file_).parent_path(); }

 private:
  std::string file_;
};

std::string Join(const std::string& field, const std::string& key) { return field.empty() ? key : field + "." + key; }
std::string Index(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

std::string Joined(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : separator) + s;
  return out;
}

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// What a value looks like, for "got ..." in messages.
std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a map";
  if (node.Tag() == "!") return "\"" + node.Scalar() + "\"";  // quoted: a string, not a number
  return node.Scalar();
}

bool IsPlainScalar(const YAML::Node& node) { return node.IsDefined() && node.IsScalar() && node.Tag() != "!"; }

YAML::Node Child(const YAML::Node& node, const std::string& key) {
  const YAML::Node& c = node;  // const access never inserts
  return node.IsMap() ? YAML::Node(c[key]) : YAML::Node();
}

bool Has(const YAML::Node& node, const std::string& key) {
  const YAML::Node c = Child(node, key);
  return c.IsDefined();
}

// Requires a map whose keys are all in `allowed` (and unique).
void CheckMap(const Doc& doc, const YAML::Node& node, const std::string& field, const std::vector<std::string>& allowed) {
  if (!node.IsMap()) doc.Fail(field.empty() ? "" : field, "expected a map, got " + Describe(node));
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) doc.Fail(field, "expected text keys, got " + Describe(kv.first));
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) doc.Fail(Join(field, key), "duplicate key");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      doc.Fail(Join(field, key), "unknown key (expected one of: " + Joined(allowed) + ")");
    }
  }
}

double Number(const Doc& doc, const YAML::Node& node, const std::string& field, const char* expected = "a number") {
  if (IsPlainScalar(node)) {
    const std::string& s = node.Scalar();
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0 && std::isfinite(v)) return v;
  }
  doc.Fail(field, std::string("expected ") + expected + ", got " + Describe(node));
}

double Positive(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const double v = Number(doc, node, field, "a positive number");
  if (!(v > 0)) doc.Fail(field, "expected a positive number, got " + Describe(node));
  return v;
}

double NonNegative(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const double v = Number(doc, node, field, "a non-negative number");
  if (v < 0) doc.Fail(field, "expected a non-negative number, got " + Describe(node));
  return v;
}

long long Integer(const Doc& doc, const YAML::Node& node, const std::string& field, long long min_value) {
  const std::string expected = min_value == 1   ? "a positive integer"
                               : min_value == 0 ? "a non-negative integer"
                                                : "an integer >= " + std::to_string(min_value);
  if (IsPlainScalar(node)) {
    const std::string& s = node.Scalar();
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0 && v >= min_value) return v;
  }
  doc.Fail(field, "expected " + expected + ", got " + Describe(node));
}

int Int(const Doc& doc, const YAML::Node& node, const std::string& field, int min_value) {
  const long long v = Integer(doc, node, field, min_value);
  if (v > kMaxPathPoints) doc.Fail(field, "expected at most " + std::to_string(kMaxPathPoints) + ", got " + Describe(node));
  return static_cast<int>(v);
}

bool Bool(const Doc& doc, const YAML::Node& node, const std::string& field) {
  if (IsPlainScalar(node)) {
    if (node.Scalar() == "true") return true;
    if (node.Scalar() == "false") return false;
  }
  doc.Fail(field, "expected true or false, got " + Describe(node));
}

std::string Text(const Doc& doc, const YAML::Node& node, const std::string& field) {
  if (!node.IsDefined() || !node.IsScalar()) doc.Fail(field, "expected text, got " + Describe(node));
  return node.Scalar();
}

std::string Choice(const Doc& doc, const YAML::Node& node, const std::string& field,
                   const std::vector<std::string>& choices) {
  if (node.IsDefined() && node.IsScalar() &&
      std::find(choices.begin(), choices.end(), node.Scalar()) != choices.end()) {
    return node.Scalar();
  }
  doc.Fail(field, "expected one of " + Joined(choices) + ", got " + Describe(node));
}

std::vector<double> Numbers(const Doc& doc, const YAML::Node& node, const std::string& field, std::size_t size) {
  if (!node.IsSequence() || node.size() != size) {
    doc.Fail(field, "expected a list of " + std::to_string(size) + " numbers, got " + Describe(node));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < size; ++i) v.push_back(Number(doc, node[i], Index(field, i)));
  return v;
}

Eigen::Vector3d Vector3(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const auto v = Numbers(doc, node, field, 3);
  return {v[0], v[1], v[2]};
}

std::string Name(const Doc& doc, const YAML::Node& node, const std::string& field) {
  const std::string s = Text(doc, node, field);
  // Names become folder names: no separators, and no leading '.' (".", ".." and hidden folders).
  const bool ok = !s.empty() && s.front() != '.' && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!ok) doc.Fail(field, "expected letters, digits, '_', '-' or '.' (not first), got " + Describe(node));
  return s;
}

YAML::Node ReadYaml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot read the scenario file (" + std::strerror(errno) + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return YAML::Load(ss.str());
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": malformed YAML: " + e.msg);
  }
}

// --set FIELD=VALUE on a document.
void ApplyOverride(YAML::Node root, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError("--set " + spec + ": expected FIELD=VALUE");
  std::vector<std::string> keys;
  std::stringstream ss(spec.substr(0, eq));
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw ScenarioError("--set " + spec + ": empty field name");
    keys.push_back(k);
  }
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw ScenarioError("--set " + spec + ": malformed YAML value: " + e.msg);
  }
  if (!root.IsMap()) throw ScenarioError("--set " + spec + ": the scenario is not a map");
  YAML::Node node = root;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string& key = keys[i];
    const bool last = i + 1 == keys.size();
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(key.c_str(), &end, 10);
      if (end != key.c_str() + key.size() || index < 0 || static_cast<std::size_t>(index) >= node.size()) {
        throw ScenarioError("--set " + spec + ": '" + key + "' is not an index of a list of " +
                            std::to_string(node.size()));
      }
      if (last) {
        node[static_cast<std::size_t>(index)] = value;
      } else {
        YAML::Node next = node[static_cast<std::size_t>(index)];
        node.reset(next);
      }
      continue;
    }
    if (!node.IsMap()) throw ScenarioError("--set " + spec + ": '" + key + "' is below a value that is not a map");
    if (last) {
      node[key] = value;
    } else {
      if (!Has(node, key)) node[key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = node[key];
      node.reset(next);
    }
  }
}

// --- joints -------------------------------------------------------------------------------------

struct Robot {
  const RobotModel* model{nullptr};
  std::optional<SrsStructure> srs;
  std::string srs_error;  // why the chain is not SRS, when srs is unset
};

// A joint list: `[..]` (URDF) or `{values: [..], convention: urdf|paper}`. Returned in the URDF convention.
Eigen::VectorXd Joints(const Doc& doc, const YAML::Node& node, const std::string& field, const Robot& robot,
                       bool check_limits) {
  const int n = robot.model->num_joints();
  YAML::Node values = node;
  std::string values_field = field;
  bool paper = false;
  if (node.IsMap()) {
    CheckMap(doc, node, field, {"values", "convention"});
    values.reset(Child(node, "values"));
    values_field = Join(field, "values");
    if (!values.IsDefined()) doc.Fail(values_field, "missing (expected a list of " + std::to_string(n) + " numbers)");
    if (Has(node, "convention")) {
      paper = Choice(doc, Child(node, "convention"), Join(field, "convention"), {"urdf", "paper"}) == "paper";
    }
  } else if (!node.IsSequence()) {
    doc.Fail(field, "expected a list of " + std::to_string(n) + " numbers or {values: [...], convention: urdf|paper}, got " +
                        Describe(node));
  }
  const auto v = Numbers(doc, values, values_field, static_cast<std::size_t>(n));
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  if (paper) {
    if (!robot.srs) doc.Fail(Join(field, "convention"), "the paper's convention needs an SRS arm: " + robot.srs_error);
    q = robot.srs->FromPaper(q);
  }
  if (check_limits) {
    for (int i = 0; i < n; ++i) {
      const Joint& j = robot.model->joint(i);
      if (q[i] < j.lower_rad || q[i] > j.upper_rad) {
        doc.Fail(Index(values_field, static_cast<std::size_t>(i)),
                 "expected a value inside the limits of joint " + std::to_string(i + 1) + " '" + j.name + "' [" +
                     Fmt(j.lower_rad) + ", " + Fmt(j.upper_rad) + "] rad, got " + Fmt(v[static_cast<std::size_t>(i)]) +
                     (paper ? " (" + Fmt(q[i]) + " in the URDF convention)" : ""));
      }
    }
  }
  return q;
}

// --- solvers ------------------------------------------------------------------------------------

enum class Family { kKdl, kSrs, kTracIk };

Family FamilyOf(const std::string& name) {
  if (name.rfind("srs", 0) == 0) return Family::kSrs;
  if (name.rfind("tracik", 0) == 0) return Family::kTracIk;
  return Family::kKdl;
}

std::string TracIkNameOf(const std::string& type) { return type == "speed" ? "tracik" : "tracik_" + type; }

SolverEntry ParseSolver(const Doc& doc, const std::string& label, const YAML::Node& options, const std::string& field,
                        const Robot& robot, const IkOptions& ik) {
  SolverEntry entry;
  entry.label = label;
  const YAML::Node opts = options.IsDefined() && !options.IsNull() ? options : YAML::Node(YAML::NodeType::Map);
  if (!opts.IsMap()) doc.Fail(field, "expected a map of solver options ({} for the defaults), got " + Describe(opts));
  const auto available = SolverNames();
  std::string name = label;
  std::string name_field = field;
  if (Has(opts, "solver")) {
    name_field = Join(field, "solver");
    name = Text(doc, Child(opts, "solver"), name_field);
  }
  if (std::find(available.begin(), available.end(), name) == available.end()) {
    doc.Fail(name_field, "unknown solver '" + name + "' (expected one of: " + Joined(available) + ")");
  }
  SolverConfig& c = entry.config;
  c.name = name;
  switch (FamilyOf(name)) {
    case Family::kKdl: {
      CheckMap(doc, opts, field, {"solver", "max_iterations", "eps"});
      if (Has(opts, "max_iterations")) c.kdl.max_iterations = Int(doc, Child(opts, "max_iterations"), Join(field, "max_iterations"), 1);
      if (Has(opts, "eps")) c.kdl.eps = Positive(doc, Child(opts, "eps"), Join(field, "eps"));
      break;
    }
    case Family::kTracIk: {
      CheckMap(doc, opts, field, {"solver", "timeout_ms", "solve_type", "seed", "workers"});
      if (Has(opts, "timeout_ms")) c.tracik.timeout_s = 1e-3 * Positive(doc, Child(opts, "timeout_ms"), Join(field, "timeout_ms"));
      if (Has(opts, "solve_type")) {
        const std::string f = Join(field, "solve_type");
        const std::string type = Choice(doc, Child(opts, "solve_type"), f, {"speed", "distance", "manip1", "manip2"});
        if (name != "tracik" && TracIkNameOf(type) != name) {
          doc.Fail(f, "expected " + name.substr(7) + " (the solve type of " + name + "), got " + type);
        }
        c.name = TracIkNameOf(type);
      }
      if (Has(opts, "seed")) c.tracik.seed = static_cast<std::uint64_t>(Integer(doc, Child(opts, "seed"), Join(field, "seed"), 0));
      if (Has(opts, "workers")) {
        const std::string f = Join(field, "workers");
        const long long w = Integer(doc, Child(opts, "workers"), f, 1);
        if (w > 2) doc.Fail(f, "expected 1 or 2, got " + Describe(Child(opts, "workers")));
        c.tracik.workers = static_cast<int>(w);
      }
      break;
    }
    case Family::kSrs: {
      CheckMap(doc, opts, field,
               {"solver", "q0", "eps1", "epsilon_tol_m", "fixed_point_tol_m", "exact_fixed_point", "max_iterations",
                "omit_from_distance", "fallback"});
      if (Has(opts, "q0")) c.srs.q0 = Joints(doc, Child(opts, "q0"), Join(field, "q0"), robot, true);
      if (Has(opts, "eps1")) c.srs.eps1 = Positive(doc, Child(opts, "eps1"), Join(field, "eps1"));
      c.srs.epsilon_tol_m = Has(opts, "epsilon_tol_m")
                                ? Positive(doc, Child(opts, "epsilon_tol_m"), Join(field, "epsilon_tol_m"))
                                : ik.position_tolerance_m;
      if (Has(opts, "fixed_point_tol_m")) {
        c.srs.fixed_point_tol_m = NonNegative(doc, Child(opts, "fixed_point_tol_m"), Join(field, "fixed_point_tol_m"));
      }
      if (Has(opts, "max_iterations")) c.srs.max_iterations = Int(doc, Child(opts, "max_iterations"), Join(field, "max_iterations"), 1);
      if (Has(opts, "omit_from_distance")) {
        const std::string f = Join(field, "omit_from_distance");
        const YAML::Node list = Child(opts, "omit_from_distance");
        if (!list.IsSequence()) doc.Fail(f, "expected a list of joint numbers 1..7, got " + Describe(list));
        for (std::size_t i = 0; i < list.size(); ++i) {
          const long long j = Integer(doc, list[i], Index(f, i), 1);
          if (j > 7) doc.Fail(Index(f, i), "expected a joint number 1..7, got " + Describe(list[i]));
          c.srs.omit_from_distance[static_cast<std::size_t>(j - 1)] = true;
        }
      }
      const bool exact = Has(opts, "exact_fixed_point")
                             ? Bool(doc, Child(opts, "exact_fixed_point"), Join(field, "exact_fixed_point"))
                             : name == "srs_exact" || name == "srs_exact_fallback";
      const bool fallback = Has(opts, "fallback") ? Bool(doc, Child(opts, "fallback"), Join(field, "fallback"))
                                                  : name == "srs_fallback" || name == "srs_exact_fallback";
      c.srs.exact_fixed_point = exact;
      c.name = fallback ? "srs_fallback" : exact ? "srs_exact" : "srs";
      break;
    }
  }
  return entry;
}

bool IsLabel(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

std::vector<SolverEntry> Solvers(const Doc& doc, const YAML::Node& node, const Robot& robot, const IkOptions& ik,
                                 const std::vector<std::string>& selection) {
  if (!node.IsDefined()) doc.Fail("solvers", "missing (expected a map of solver labels to options, e.g. {kdl: {}, srs: {}})");
  if (!node.IsMap() || node.size() == 0) {
    doc.Fail("solvers", "expected a map of solver labels to options, e.g. {kdl: {}, srs: {}}, got " + Describe(node));
  }
  std::vector<SolverEntry> all;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string label = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (!IsLabel(label)) doc.Fail("solvers", "expected labels of lower-case letters, digits and '_', got " + Describe(kv.first));
    if (!seen.insert(label).second) doc.Fail("solvers." + label, "duplicate key");
    all.push_back(ParseSolver(doc, label, kv.second, "solvers." + label, robot, ik));
  }
  if (selection.empty()) return all;
  std::vector<SolverEntry> chosen;
  std::vector<std::string> labels;
  for (const auto& e : all) labels.push_back(e.label);
  const auto available = SolverNames();
  for (const auto& name : selection) {
    auto it = std::find_if(all.begin(), all.end(), [&](const SolverEntry& e) { return e.label == name; });
    if (it != all.end()) {
      chosen.push_back(*it);
    } else if (std::find(available.begin(), available.end(), name) != available.end()) {
      chosen.push_back(ParseSolver(doc, name, YAML::Node(), "solvers." + name, robot, ik));
    } else {
      throw ScenarioError("--solvers: '" + name + "' is neither a solver of " + doc.file() + " (" + Joined(labels) +
                          ") nor a known solver (" + Joined(available) + ")");
    }
  }
  return chosen;
}

// --- task ---------------------------------------------------------------------------------------

planner::Plane ParsePlane(const Doc& doc, const YAML::Node& task, const std::string& field) {
  if (!Has(task, "plane")) return planner::Plane::kXY;
  const std::string p = Choice(doc, Child(task, "plane"), Join(field, "plane"), {"xy", "yz", "zx"});
  return p == "xy" ? planner::Plane::kXY : p == "yz" ? planner::Plane::kYZ : planner::Plane::kZX;
}

planner::Turn ParseTurn(const Doc& doc, const YAML::Node& task, const std::string& field) {
  if (!Has(task, "direction")) return planner::Turn::kCounterClockwise;
  return Choice(doc, Child(task, "direction"), Join(field, "direction"), {"ccw", "cw"}) == "ccw"
             ? planner::Turn::kCounterClockwise
             : planner::Turn::kClockwise;
}

YAML::Node Required(const Doc& doc, const YAML::Node& node, const std::string& field, const std::string& key,
                    const std::string& expected) {
  const YAML::Node c = Child(node, key);
  if (!c.IsDefined()) doc.Fail(Join(field, key), "missing (expected " + expected + ")");
  return c;
}

void CheckTotal(const Doc& doc, const std::string& field, long long points) {
  if (points > kMaxPathPoints) {
    doc.Fail(field, "the path would have " + std::to_string(points) + " points (at most " +
                        std::to_string(kMaxPathPoints) + ")");
  }
}

planner::CartesianTask Task(const Doc& doc, const YAML::Node& node, const Robot& robot, const Eigen::VectorXd& q_init) {
  const std::string field = "task";
  if (!node.IsDefined()) doc.Fail(field, "missing (expected a map with kind: circle, square, screw, joint_line or waypoints)");
  if (!node.IsMap()) doc.Fail(field, "expected a map, got " + Describe(node));
  const std::string kind = Choice(doc, Required(doc, node, field, "kind", "circle, square, screw, joint_line or waypoints"),
                                  "task.kind", {"circle", "square", "screw", "joint_line", "waypoints"});
  if (kind == "circle") {
    CheckMap(doc, node, field, {"kind", "radius_m", "plane", "center_direction", "direction", "points_per_cycle", "cycles"});
    planner::CircleTask t;
    t.radius_m = Positive(doc, Required(doc, node, field, "radius_m", "a positive number"), "task.radius_m");
    t.plane = ParsePlane(doc, node, field);
    t.direction = ParseTurn(doc, node, field);
    if (Has(node, "center_direction")) {
      Eigen::Vector3d d = Vector3(doc, Child(node, "center_direction"), "task.center_direction");
      const planner::PlaneAxes axes = planner::AxesOf(t.plane);
      if (d.norm() == 0 || std::abs(d.normalized().dot(axes.n)) > 1e-9) {
        doc.Fail("task.center_direction", std::string("expected a non-zero vector in the ") + planner::to_string(t.plane) +
                                              " plane, got [" + Fmt(d.x()) + ", " + Fmt(d.y()) + ", " + Fmt(d.z()) + "]");
      }
      t.center_direction = d.normalized();
    }
    if (Has(node, "points_per_cycle")) t.points_per_cycle = Int(doc, Child(node, "points_per_cycle"), "task.points_per_cycle", 3);
    if (Has(node, "cycles")) t.cycles = Int(doc, Child(node, "cycles"), "task.cycles", 1);
    CheckTotal(doc, field, static_cast<long long>(t.points_per_cycle) * t.cycles);
    return t;
  }
  if (kind == "square") {
    CheckMap(doc, node, field, {"kind", "side_m", "plane", "direction", "points_per_cycle", "cycles"});
    planner::SquareTask t;
    t.side_m = Positive(doc, Required(doc, node, field, "side_m", "a positive number"), "task.side_m");
    t.plane = ParsePlane(doc, node, field);
    t.direction = ParseTurn(doc, node, field);
    if (Has(node, "points_per_cycle")) {
      const YAML::Node p = Child(node, "points_per_cycle");
      t.points_per_cycle = Int(doc, p, "task.points_per_cycle", 4);
      if (t.points_per_cycle % 4 != 0) doc.Fail("task.points_per_cycle", "expected a multiple of 4, got " + Describe(p));
    }
    if (Has(node, "cycles")) t.cycles = Int(doc, Child(node, "cycles"), "task.cycles", 1);
    CheckTotal(doc, field, static_cast<long long>(t.points_per_cycle) * t.cycles);
    return t;
  }
  if (kind == "screw") {
    CheckMap(doc, node, field, {"kind", "theta7_range_rad", "pitch_m", "lift_m", "strokes", "screw_points", "reset_points"});
    planner::ScrewTask t;
    const std::string rf = "task.theta7_range_rad";
    const auto range = Numbers(doc, Required(doc, node, field, "theta7_range_rad", "[from, to]"), rf, 2);
    t.theta7_from_rad = range[0];
    t.theta7_to_rad = range[1];
    const int last = robot.model->num_joints() - 1;
    const Joint& j7 = robot.model->joint(last);
    if (range[0] == range[1]) doc.Fail(rf, "expected two different angles, got " + Fmt(range[0]) + " twice");
    for (std::size_t i = 0; i < 2; ++i) {
      if (range[i] < j7.lower_rad || range[i] > j7.upper_rad) {
        doc.Fail(Index(rf, i), "expected a value inside the limits of joint " + std::to_string(last + 1) + " [" +
                                   Fmt(j7.lower_rad) + ", " + Fmt(j7.upper_rad) + "] rad, got " + Fmt(range[i]));
      }
    }
    if (std::abs(range[0] - q_init[last]) > 1e-6) {
      doc.Fail(Index(rf, 0), "expected the initial joints' theta7 (" + Fmt(q_init[last]) + "), got " + Fmt(range[0]));
    }
    if (Has(node, "pitch_m")) t.pitch_m = NonNegative(doc, Child(node, "pitch_m"), "task.pitch_m");
    if (Has(node, "lift_m")) t.lift_m = NonNegative(doc, Child(node, "lift_m"), "task.lift_m");
    if (Has(node, "strokes")) t.strokes = Int(doc, Child(node, "strokes"), "task.strokes", 1);
    if (Has(node, "screw_points")) t.screw_points = Int(doc, Child(node, "screw_points"), "task.screw_points", 2);
    if (Has(node, "reset_points")) t.reset_points = Int(doc, Child(node, "reset_points"), "task.reset_points", 2);
    CheckTotal(doc, field, static_cast<long long>(t.strokes) * (t.screw_points + t.reset_points));
    return t;
  }
  if (kind == "joint_line") {
    CheckMap(doc, node, field, {"kind", "to", "points"});
    planner::JointLineTask t;
    t.q_to = Joints(doc, Required(doc, node, field, "to", "a joint list"), "task.to", robot, true);
    if (Has(node, "points")) t.points = Int(doc, Child(node, "points"), "task.points", 2);
    return t;
  }
  CheckMap(doc, node, field, {"kind", "poses", "cycles"});
  planner::WaypointsTask t;
  const YAML::Node poses = Required(doc, node, field, "poses", "a list of poses");
  if (!poses.IsSequence() || poses.size() == 0) {
    doc.Fail("task.poses", "expected a non-empty list of {position_m: [x, y, z], rpy_rad: [r, p, y]}, got " + Describe(poses));
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string pf = Index("task.poses", i);
    const YAML::Node pose = poses[i];
    CheckMap(doc, pose, pf, {"position_m", "rpy_rad", "quaternion_wxyz"});
    t.p_BT.push_back(Vector3(doc, Required(doc, pose, pf, "position_m", "[x, y, z]"), Join(pf, "position_m")));
    if (Has(pose, "rpy_rad") && Has(pose, "quaternion_wxyz")) doc.Fail(pf, "expected rpy_rad or quaternion_wxyz, not both");
    if (Has(pose, "rpy_rad")) {
      const Eigen::Vector3d rpy = Vector3(doc, Child(pose, "rpy_rad"), Join(pf, "rpy_rad"));
      // URDF's convention: R = Rz(yaw) Ry(pitch) Rx(roll).
      t.R_BT.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX())));
    } else if (Has(pose, "quaternion_wxyz")) {
      const std::string qf = Join(pf, "quaternion_wxyz");
      const auto w = Numbers(doc, Child(pose, "quaternion_wxyz"), qf, 4);
      const Eigen::Quaterniond quat(w[0], w[1], w[2], w[3]);
      if (quat.norm() < 1e-9) doc.Fail(qf, "expected a non-zero quaternion");
      t.R_BT.push_back(quat.normalized());
    } else {
      t.R_BT.emplace_back(std::nullopt);
    }
  }
  if (Has(node, "cycles")) t.cycles = Int(doc, Child(node, "cycles"), "task.cycles", 1);
  CheckTotal(doc, field, static_cast<long long>(t.p_BT.size()) * t.cycles);
  return t;
}

// --- one run ------------------------------------------------------------------------------------

std::string ResolvePath(const Doc& doc, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() ? p : (doc.dir() / path).lexically_normal().string();
}

struct RunOverrides {
  std::optional<double> position_tolerance_m;
  // Solvers from a sweep file, parsed in that file's context.
  const YAML::Node* solvers{nullptr};
  const Doc* solvers_doc{nullptr};
};

Scenario BuildScenario(const Doc& doc, const YAML::Node& root, const LoadOptions& options, const RunOverrides& over) {
  if (!root.IsMap()) doc.Fail("", "expected a map of scenario fields at the top level, got " + Describe(root));
  CheckMap(doc, root, "", {"name", "description", "robot", "initial_joints", "tolerances", "solvers", "task", "outputs"});
  Scenario s;
  s.file = doc.file();
  s.name = Has(root, "name") ? Name(doc, Child(root, "name"), "name") : fs::path(doc.file()).stem().string();
  if (Has(root, "description")) s.description = Text(doc, Child(root, "description"), "description");

  // The robot.
  if (Has(root, "robot")) {
    const YAML::Node r = Child(root, "robot");
    CheckMap(doc, r, "robot", {"urdf", "base_link", "tip_link", "package_path"});
    if (Has(r, "urdf")) s.robot.urdf = ResolvePath(doc, Text(doc, Child(r, "urdf"), "robot.urdf"));
    if (Has(r, "base_link")) s.robot.base_link = Text(doc, Child(r, "base_link"), "robot.base_link");
    if (Has(r, "tip_link")) s.robot.tip_link = Text(doc, Child(r, "tip_link"), "robot.tip_link");
    if (Has(r, "package_path")) {
      const YAML::Node pp = Child(r, "package_path");
      if (!pp.IsSequence()) doc.Fail("robot.package_path", "expected a list of folders, got " + Describe(pp));
      std::vector<std::string> dirs;
      for (std::size_t i = 0; i < pp.size(); ++i) dirs.push_back(ResolvePath(doc, Text(doc, pp[i], Index("robot.package_path", i))));
      s.robot.package_path = Joined(dirs, ":");
    }
  }
  try {
    s.model = std::make_unique<const RobotModel>(LoadRobot(s.robot));
  } catch (const ModelError& e) {
    doc.Fail("robot.urdf", e.what());
  }
  Robot robot;
  robot.model = s.model.get();
  try {
    robot.srs = ExtractSrsStructure(*s.model);
  } catch (const ModelError& e) {
    // Not an SRS arm: KDL and TRAC-IK still run; the paper's convention and the reach check need SRS.
    robot.srs_error = e.what();
  }

  // Tolerances.
  if (Has(root, "tolerances")) {
    const YAML::Node t = Child(root, "tolerances");
    CheckMap(doc, t, "tolerances", {"position_m", "rotation_rad"});
    if (Has(t, "position_m")) s.ik.position_tolerance_m = Positive(doc, Child(t, "position_m"), "tolerances.position_m");
    if (Has(t, "rotation_rad")) s.ik.rotation_tolerance_rad = Positive(doc, Child(t, "rotation_rad"), "tolerances.rotation_rad");
  }
  if (over.position_tolerance_m) s.ik.position_tolerance_m = *over.position_tolerance_m;

  const YAML::Node init = Child(root, "initial_joints");
  if (!init.IsDefined()) doc.Fail("initial_joints", "missing (expected {values: [...], convention: urdf|paper})");
  s.initial_joints = Joints(doc, init, "initial_joints", robot, true);

  if (over.solvers) {
    s.solvers = Solvers(*over.solvers_doc, *over.solvers, robot, s.ik, options.solvers);
  } else {
    s.solvers = Solvers(doc, Child(root, "solvers"), robot, s.ik, options.solvers);
  }

  s.task = Task(doc, Child(root, "task"), robot, s.initial_joints);

  if (Has(root, "outputs")) {
    const YAML::Node o = Child(root, "outputs");
    CheckMap(doc, o, "outputs", {"plots"});
    if (Has(o, "plots")) s.plots = Bool(doc, Child(o, "plots"), "outputs.plots");
  }

  try {
    s.path = planner::GeneratePath(*s.model, s.task, s.initial_joints);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(doc.file() + ": task." + e.what());
  }
  if (robot.srs) {
    if (const auto v = planner::FindPointOutOfReach(*s.model, *robot.srs, s.path)) {
      const Eigen::Vector3d p = s.path.X_BT[static_cast<std::size_t>(v->point)].translation();
      doc.Fail("task", "path point " + std::to_string(v->point) + " at (" + Fmt(p.x()) + ", " + Fmt(p.y()) + ", " +
                           Fmt(p.z()) + ") m is out of the arm's reach: its wrist point would be " + Fmt(v->distance_m) +
                           " m from the shoulder, the arm spans " + Fmt(v->min_m) + " to " + Fmt(v->max_m) + " m");
    }
  }
  return s;
}

std::string ToleranceTag(double tol) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0e", tol);
  return buf;
}

}  // namespace

ScenarioPlan LoadScenarioPlan(const std::string& path, const LoadOptions& options) {
  const Doc doc(path);
  YAML::Node root = ReadYaml(path);
  ScenarioPlan plan;
  plan.file = path;
  if (!root.IsMap()) doc.Fail("", "expected a map of scenario fields at the top level, got " + Describe(root));

  if (!Has(root, "sweep")) {
    for (const auto& spec : options.set) ApplyOverride(root, spec);
    plan.runs.push_back(BuildScenario(doc, root, options, {}));
    plan.name = plan.runs.front().name;
    return plan;
  }

  CheckMap(doc, root, "", {"name", "description", "sweep", "solvers"});
  plan.sweep = true;
  plan.name = Has(root, "name") ? Name(doc, Child(root, "name"), "name") : fs::path(path).stem().string();
  if (Has(root, "description")) Text(doc, Child(root, "description"), "description");
  const YAML::Node sweep = Child(root, "sweep");
  CheckMap(doc, sweep, "sweep", {"scenarios", "position_tolerance_m"});
  const YAML::Node files = Required(doc, sweep, "sweep", "scenarios", "a list of scenario files");
  if (!files.IsSequence() || files.size() == 0) {
    doc.Fail("sweep.scenarios", "expected a non-empty list of scenario files, got " + Describe(files));
  }
  const YAML::Node tols = Required(doc, sweep, "sweep", "position_tolerance_m", "a list of positive numbers");
  if (!tols.IsSequence() || tols.size() == 0) {
    doc.Fail("sweep.position_tolerance_m", "expected a non-empty list of positive numbers, got " + Describe(tols));
  }
  std::vector<double> tolerances;
  for (std::size_t i = 0; i < tols.size(); ++i) tolerances.push_back(Positive(doc, tols[i], Index("sweep.position_tolerance_m", i)));
  const YAML::Node solvers = Child(root, "solvers");
  std::set<std::string> run_names;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string file = ResolvePath(doc, Text(doc, files[i], Index("sweep.scenarios", i)));
    if (fs::path(file).lexically_normal() == fs::path(path).lexically_normal()) {
      doc.Fail(Index("sweep.scenarios", i), "a sweep cannot include itself");
    }
    for (const double tol : tolerances) {
      const Doc run_doc(file);
      YAML::Node run_root = ReadYaml(file);
      if (run_root.IsMap() && Has(run_root, "sweep")) run_doc.Fail("sweep", "a sweep cannot include another sweep");
      if (run_root.IsMap()) {
        for (const auto& spec : options.set) ApplyOverride(run_root, spec);
      }
      RunOverrides over;
      over.position_tolerance_m = tol;
      if (solvers.IsDefined()) {
        over.solvers = &solvers;
        over.solvers_doc = &doc;
      }
      Scenario s = BuildScenario(run_doc, run_root, options, over);
      s.run_name = s.name + "_tol_" + ToleranceTag(tol);
      if (!run_names.insert(s.run_name).second) {
        doc.Fail("sweep", "two runs would be called '" + s.run_name + "' (scenario names and tolerances must differ)");
      }
      plan.runs.push_back(std::move(s));
    }
  }
  return plan;
}

}  // namespace srsplan::app
