// Scenario files: the field table and the loader that reads it. Every yaml-cpp type stays in app/.
#include "app/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include "app/yaml_reader_internal.h"
#include "ik/srs_structure.h"
#include "planner/simulation_spec.h"
#include "scene/collision_world.h"
#include "scene/motion_check.h"
#include "scene/obstacle.h"

namespace srsplan::app {

namespace {

namespace fs = std::filesystem;
using internal::Child;
using internal::Doc;
using internal::Fmt;
using internal::Has;
using internal::Index;
using internal::Join;
using internal::Joined;

constexpr long long kMaxPathPoints = 10'000'000;

// --- the field table machinery ----------------------------------------------------------------------

// What the readers of one file share: the file, and the robot once it is loaded.
struct Ctx {
  const Doc& doc;
  const RobotModel* model{nullptr};
  std::optional<SrsStructure> srs;
  std::string srs_error;  // why the chain is not SRS, when srs is unset
};

// One key of a map: its name, its default and meaning for the reference, and how it is read into T.
template <class T>
struct Field {
  std::string key;
  std::string default_text;  // "required" for required keys
  std::string meaning;
  std::function<void(Ctx&, const YAML::Node&, const std::string& field, T*)> read;
  /** What a missing required key should have been, for the message; empty = optional. */
  std::string required{};
};

// A map of keys read into T: the allow-list of the map is exactly its fields' keys.
template <class T>
struct Section {
  std::vector<Field<T>> fields;

  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const auto& f : fields) keys.push_back(f.key);
    return keys;
  }

  // Reads every field present, in table order (so later fields may use earlier ones).
  void Read(Ctx& ctx, const YAML::Node& node, const std::string& field, T* target) const {
    internal::CheckMap(ctx.doc, node, field, Keys());
    for (const auto& f : fields) {
      const YAML::Node value = Child(node, f.key);
      if (value.IsDefined()) {
        if (f.read) f.read(ctx, value, Join(field, f.key), target);
      } else if (!f.required.empty()) {
        ctx.doc.Fail(Join(field, f.key), "missing (expected " + f.required + ")");
      }
    }
  }
};

// A row of the reference tables.
struct Row {
  std::string field, default_text, meaning;
};

// Rows "label `path.key`" for every field of a section (the first skipped when it is a shared key).
template <class T>
void AddRows(const Section<T>& section, const std::string& label, const std::string& path, std::vector<Row>* rows,
             bool skip_first = false) {
  for (std::size_t i = skip_first ? 1 : 0; i < section.fields.size(); ++i) {
    const Field<T>& f = section.fields[i];
    rows->push_back({label + "`" + path + f.key + "`", f.default_text, f.meaning});
  }
}

std::string Num(double v) { return Fmt(v); }
std::string Int(long long v) { return std::to_string(v); }
std::string YesNo(bool v) { return v ? "true" : "false"; }

// --- joints -------------------------------------------------------------------------------------

// A joint list: `[..]` (URDF) or `{values: [..], convention: urdf|paper}`. Returned in the URDF convention.
Eigen::VectorXd Joints(const Ctx& ctx, const YAML::Node& node, const std::string& field, bool check_limits) {
  const Doc& doc = ctx.doc;
  const int n = ctx.model->num_joints();
  YAML::Node values = node;
  std::string values_field = field;
  bool paper = false;
  if (node.IsMap()) {
    internal::CheckMap(doc, node, field, {"values", "convention"});
    values.reset(Child(node, "values"));
    values_field = Join(field, "values");
    if (!values.IsDefined()) doc.Fail(values_field, "missing (expected a list of " + std::to_string(n) + " numbers)");
    if (Has(node, "convention")) {
      paper = internal::Choice(doc, Child(node, "convention"), Join(field, "convention"), {"urdf", "paper"}) == "paper";
    }
  } else if (!node.IsSequence()) {
    doc.Fail(field, "expected a list of " + std::to_string(n) +
                        " numbers or {values: [...], convention: urdf|paper}, got " + internal::Describe(node));
  }
  const auto v = internal::Numbers(doc, values, values_field, static_cast<std::size_t>(n));
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  if (paper) {
    if (!ctx.srs) doc.Fail(Join(field, "convention"), "the paper's convention needs an SRS arm: " + ctx.srs_error);
    q = ctx.srs->FromPaper(q);
  }
  if (check_limits) {
    for (int i = 0; i < n; ++i) {
      const Joint& j = ctx.model->joint(i);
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

// A solver entry being read: the config and the name the entry asked for.
struct SolverBuild {
  SolverConfig config;
  bool q0_auto{false};
  std::string requested;
  std::optional<bool> exact, fallback;  // SRS flags given explicitly
  std::optional<TracIkSolveType> tracik_type;
  std::string solve_type_field;
};

Field<SolverBuild> SolverNameField() {
  return {"solver", "the label", "the registered solver: " + SolverNameList(), nullptr};
}

const Section<SolverBuild>& KdlSection() {
  static const Section<SolverBuild> s{{
      SolverNameField(),
      {"max_iterations", Int(KdlSolverOptions{}.max_iterations), "KDL's Newton iterations",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.kdl.max_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1));
       }},
      {"eps", "min(position_m, rotation_rad)", "KDL's eps on each twist component",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.kdl.eps = internal::Positive(c.doc, n, f);
       }},
  }};
  return s;
}

const Section<SolverBuild>& TracIkSection() {
  static const Section<SolverBuild> s{{
      SolverNameField(),
      {"timeout_ms", Num(1e3 * TracIkOptions{}.timeout_s), "time budget per point",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.tracik.timeout_s = 1e-3 * internal::Positive(c.doc, n, f);
       }},
      {"max_work", "none", "cap on a solve's work (Newton steps + SQP evaluations): a budget independent of the "
                           "machine's speed (with `workers: 1`, bit-reproducible)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.tracik.max_work = static_cast<int>(internal::Integer(c.doc, n, f, 1, 1'000'000'000));
       }},
      {"solve_type", "from the name (`tracik` = speed)", "`speed`, `distance`, `manip1`, `manip2`; must agree with the name",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         const std::string type = internal::Choice(c.doc, n, f, {"speed", "distance", "manip1", "manip2"});
         b->tracik_type = type == "speed" ? TracIkSolveType::kSpeed
                          : type == "distance" ? TracIkSolveType::kDistance
                          : type == "manip1" ? TracIkSolveType::kManip1
                                             : TracIkSolveType::kManip2;
         b->solve_type_field = f;
       }},
      {"seed", Int(static_cast<long long>(TracIkOptions{}.seed)) + " (0x7AC1C0DE)", "seed of the random restarts (re-seeded every solve)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.tracik.seed = static_cast<std::uint64_t>(internal::Integer(c.doc, n, f, 0, 0x7FFFFFFFFFFFFFFFLL));
       }},
      {"workers", Int(TracIkOptions{}.workers), "1 = one thread, deterministic; 2 = one helper thread",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         const long long w = internal::Integer(c.doc, n, f, 1);
         if (w > 2) c.doc.Fail(f, "expected 1 or 2, got " + internal::Describe(n));
         b->config.tracik.workers = static_cast<int>(w);
       }},
  }};
  return s;
}

const Section<SolverBuild>& SrsSection() {
  static const Section<SolverBuild> s{{
      SolverNameField(),
      {"q0", "zeros",
       "q0 of the first mapping (a joint list like `initial_joints`), or `auto`: the q0 whose path keeps the largest "
       "minimum clearance to the scene (a search over the elbow's swivel; needs `scene`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         if (n.IsScalar() && n.Scalar() == "auto") {
           b->q0_auto = true;
         } else {
           b->config.srs.q0 = Joints(c, n, f, true);
         }
       }},
      {"eps1", Num(SrsSolverOptions{}.eps1), "ε1 of Eq. (14)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.eps1 = internal::Positive(c.doc, n, f);
       }},
      {"epsilon_tol_m", "`tolerances.position_m`", "ε_tol of h and the bound of E (Eq. 39)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.epsilon_tol_m = internal::Positive(c.doc, n, f);
       }},
      {"fixed_point_tol_m", Num(SrsSolverOptions{}.fixed_point_tol_m) + " (the paper's rule)",
       "keep iterating h until the elbow moves less than this",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.fixed_point_tol_m = internal::NonNegative(c.doc, n, f);
       }},
      {"exact_fixed_point", YesNo(SrsSolverOptions{}.exact_fixed_point) + " (true for `srs_exact*`)",
       "take h's limit point in closed form",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) { b->exact = internal::Bool(c.doc, n, f); }},
      {"max_iterations", "4 l2 l3 / (2 (l2 + l3) ε_tol) + 2,000,000", "iteration cap of h (2,409,757 on the iiwa 14 at 1e-6)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.max_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1, 1'000'000'000));
       }},
      {"omit_from_distance", "[]", "joint numbers (1..7) left out of Eq. (41)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of joint numbers 1..7, got " + internal::Describe(n));
         for (std::size_t i = 0; i < n.size(); ++i) {
           const long long j = internal::Integer(c.doc, n[i], Index(f, i), 1);
           if (j > 7) c.doc.Fail(Index(f, i), "expected a joint number 1..7, got " + internal::Describe(n[i]));
           b->config.srs.omit_from_distance[static_cast<std::size_t>(j - 1)] = true;
         }
       }},
      {"coupled_sum_2pi_shifts", YesNo(SrsSolverOptions{}.coupled_sum_2pi_shifts),
       "beyond the paper: g also tries the 2π shifts of a coupled sum (Eqs. 22-37); false = the paper's principal value, sum in [-π, π]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) {
         b->config.srs.coupled_sum_2pi_shifts = internal::Bool(c.doc, n, f);
       }},
      {"fallback", "false (true for `srs*_fallback`)", "retry from the default fallback q0s when q0 fails",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SolverBuild* b) { b->fallback = internal::Bool(c.doc, n, f); }},
  }};
  return s;
}

const Section<SolverBuild>& FamilySection(SolverFamily family) {
  switch (family) {
    case SolverFamily::kKdl: return KdlSection();
    case SolverFamily::kTracIk: return TracIkSection();
    case SolverFamily::kSrs: break;
  }
  return SrsSection();
}

struct Robot {
  std::string srs_tolerance_field;
  double srs_tolerance_m{1e-4};
};

planner::SolverRunSpec ParseSolver(Ctx& ctx, const std::string& label, const YAML::Node& options,
                                   const std::string& field, const IkOptions& ik, double srs_tolerance_m) {
  const Doc& doc = ctx.doc;
  const YAML::Node opts = options.IsDefined() && !options.IsNull() ? options : YAML::Node(YAML::NodeType::Map);
  if (!opts.IsMap()) doc.Fail(field, "expected a map of solver options ({} for the defaults), got " + internal::Describe(opts));
  SolverBuild b;
  b.requested = label;
  std::string name_field = field;
  if (Has(opts, "solver")) {
    name_field = Join(field, "solver");
    b.requested = internal::Text(doc, Child(opts, "solver"), name_field);
  }
  const SolverSpec* spec = FindSolver(b.requested);
  if (!spec) doc.Fail(name_field, "unknown solver '" + b.requested + "' (expected one of: " + SolverNameList() + ")");
  FamilySection(spec->family).Read(ctx, opts, field, &b);
  SolverConfig c = b.config;
  switch (spec->family) {
    case SolverFamily::kKdl: c.name = spec->name; break;
    case SolverFamily::kTracIk: {
      const TracIkSolveType type = b.tracik_type.value_or(spec->tracik_type);
      if (b.tracik_type && spec->tracik_type != TracIkSolveType::kSpeed && type != spec->tracik_type) {
        doc.Fail(b.solve_type_field, "expected " + std::string(to_string(spec->tracik_type)) + " (the solve type of " +
                                         spec->name + "), got " + to_string(type));
      }
      c.name = TracIkSolverName(type);
      break;
    }
    case SolverFamily::kSrs: {
      if (!ctx.srs) doc.Fail(name_field, "the SRS IK needs an SRS arm: " + ctx.srs_error);
      if (!c.srs.epsilon_tol_m) c.srs.epsilon_tol_m = ik.position_tolerance_m;
      const bool exact = b.exact.value_or(spec->srs_exact);
      const bool fallback = b.fallback.value_or(spec->srs_fallback);
      c.srs.exact_fixed_point = exact;
      c.srs.structure_tolerance_m = srs_tolerance_m;
      c.name = SrsSolverName(exact, fallback);
      break;
    }
  }
  return {label, c, b.q0_auto};
}

bool IsLabel(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

std::vector<planner::SolverRunSpec> Solvers(Ctx& ctx, const YAML::Node& node, const IkOptions& ik,
                                            double srs_tolerance_m, const std::vector<std::string>& selection) {
  const Doc& doc = ctx.doc;
  if (!node.IsDefined()) doc.Fail("solvers", "missing (expected a map of solver labels to options, e.g. {kdl: {}, srs: {}})");
  if (!node.IsMap() || node.size() == 0) {
    doc.Fail("solvers", "expected a map of solver labels to options, e.g. {kdl: {}, srs: {}}, got " + internal::Describe(node));
  }
  std::vector<planner::SolverRunSpec> all;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string label = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (!IsLabel(label)) {
      doc.Fail("solvers", "expected labels of lower-case letters, digits and '_', got " + internal::Describe(kv.first));
    }
    if (!seen.insert(label).second) doc.Fail("solvers." + label, "duplicate key");
    all.push_back(ParseSolver(ctx, label, kv.second, "solvers." + label, ik, srs_tolerance_m));
  }
  if (selection.empty()) return all;
  std::vector<planner::SolverRunSpec> chosen;
  std::vector<std::string> labels;
  for (const auto& e : all) labels.push_back(e.label);
  for (const auto& name : selection) {
    auto it = std::find_if(all.begin(), all.end(), [&](const planner::SolverRunSpec& e) { return e.label == name; });
    if (it != all.end()) {
      chosen.push_back(*it);
    } else if (FindSolver(name)) {
      chosen.push_back(ParseSolver(ctx, name, YAML::Node(), "solvers." + name, ik, srs_tolerance_m));
    } else {
      throw ScenarioError("--solvers: '" + name + "' is neither a solver of " + doc.file() + " (" + Joined(labels) +
                          ") nor a known solver (" + SolverNameList() + ")");
    }
  }
  return chosen;
}

// --- task ---------------------------------------------------------------------------------------

// The task being read: its variant, and the initial joints (the screw's range starts there).
struct TaskBuild {
  planner::CartesianTask task;
  const Eigen::VectorXd* q_init{nullptr};
};

template <class K>
K& As(TaskBuild* b) {
  return std::get<K>(b->task);
}

planner::Plane ReadPlane(const Doc& doc, const YAML::Node& n, const std::string& f) {
  const std::string p = internal::Choice(doc, n, f, {"xy", "yz", "zx"});
  return p == "xy" ? planner::Plane::kXY : p == "yz" ? planner::Plane::kYZ : planner::Plane::kZX;
}

planner::Turn ReadTurn(const Doc& doc, const YAML::Node& n, const std::string& f) {
  return internal::Choice(doc, n, f, {"ccw", "cw"}) == "ccw" ? planner::Turn::kCounterClockwise : planner::Turn::kClockwise;
}

Field<TaskBuild> KindField() { return {"kind", "required", "", nullptr, "a task kind"}; }

// Fields shared by the closed planar paths (circle, square).
template <class T>
Field<TaskBuild> PlaneField(const char* meaning) {
  return {"plane", planner::to_string(T{}.plane), meaning,
          [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).plane = ReadPlane(c.doc, n, f); }};
}
template <class T>
Field<TaskBuild> DirectionField(const char* meaning) {
  return {"direction", planner::to_string(T{}.direction), meaning,
          [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).direction = ReadTurn(c.doc, n, f); }};
}
template <class T>
Field<TaskBuild> CyclesField(const char* meaning) {
  return {"cycles", Int(T{}.cycles), meaning, [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
            As<T>(b).cycles = static_cast<int>(internal::Integer(c.doc, n, f, 1));
          }};
}

const Section<TaskBuild>& CircleSection() {
  using T = planner::CircleTask;
  static const Section<TaskBuild> s{{
      KindField(),
      {"radius_m", "required", "> 0",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).radius_m = internal::Positive(c.doc, n, f); },
       "a positive number"},
      PlaneField<T>("`xy`, `yz` or `zx` (normal +z, +x, +y)"),
      {"center_direction", "e2 of the plane (+y for xy)", "unit vector from the start to the centre, in the plane",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         const Eigen::Vector3d d = internal::Vector3(c.doc, n, f);
         const planner::PlaneAxes axes = planner::AxesOf(As<T>(b).plane);
         if (d.norm() == 0 || std::abs(d.normalized().dot(axes.n)) > 1e-9) {
           c.doc.Fail(f, std::string("expected a non-zero vector in the ") + planner::to_string(As<T>(b).plane) +
                             " plane, got [" + Fmt(d.x()) + ", " + Fmt(d.y()) + ", " + Fmt(d.z()) + "]");
         }
         As<T>(b).center_direction = d.normalized();
       }},
      DirectionField<T>("`ccw` or `cw`, seen from the normal's tip (from above for xy)"),
      {"points_per_cycle", Int(T{}.points_per_cycle), "≥ 3",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         As<T>(b).points_per_cycle = static_cast<int>(internal::Integer(c.doc, n, f, 3));
       }},
      CyclesField<T>("≥ 1"),
  }};
  return s;
}

const Section<TaskBuild>& SquareSection() {
  using T = planner::SquareTask;
  static const Section<TaskBuild> s{{
      KindField(),
      {"side_m", "required", "> 0; starts at a corner; ccw edges +e1, +e2, −e1, −e2 (+x, +y, −x, −y)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).side_m = internal::Positive(c.doc, n, f); },
       "a positive number"},
      PlaneField<T>("as for the circle"),
      DirectionField<T>("as for the circle"),
      {"points_per_cycle", Int(T{}.points_per_cycle), "a multiple of 4 (every corner is a point)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         const long long p = internal::Integer(c.doc, n, f, 4);
         if (p % 4 != 0) c.doc.Fail(f, "expected a multiple of 4, got " + internal::Describe(n));
         As<T>(b).points_per_cycle = static_cast<int>(p);
       }},
      CyclesField<T>("≥ 1"),
  }};
  return s;
}

const Section<TaskBuild>& ScrewSection() {
  using T = planner::ScrewTask;
  static const Section<TaskBuild> s{{
      KindField(),
      {"theta7_range_rad", "required", "[from, to]: from = Θ_init's θ7; both inside joint 7's limits",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         const auto range = internal::Numbers(c.doc, n, f, 2);
         const int last = c.model->num_joints() - 1;
         const Joint& j7 = c.model->joint(last);
         if (range[0] == range[1]) c.doc.Fail(f, "expected two different angles, got " + Fmt(range[0]) + " twice");
         for (std::size_t i = 0; i < 2; ++i) {
           if (range[i] < j7.lower_rad || range[i] > j7.upper_rad) {
             c.doc.Fail(Index(f, i), "expected a value inside the limits of joint " + std::to_string(last + 1) + " [" +
                                         Fmt(j7.lower_rad) + ", " + Fmt(j7.upper_rad) + "] rad, got " + Fmt(range[i]));
           }
         }
         const double start = (*b->q_init)[last];
         if (std::abs(range[0] - start) > 1e-6) {
           c.doc.Fail(Index(f, 0), "expected the initial joints' theta7 (" + Fmt(start) + "), got " + Fmt(range[0]));
         }
         As<T>(b).theta7_from_rad = range[0];
         As<T>(b).theta7_to_rad = range[1];
       },
       "[from, to]"},
      {"pitch_m", Num(T{}.pitch_m), "descent per full turn (2π) of the tool",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).pitch_m = internal::NonNegative(c.doc, n, f); }},
      {"lift_m", Num(T{}.lift_m), "rise while θ7 is reset between strokes",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).lift_m = internal::NonNegative(c.doc, n, f); }},
      {"strokes", Int(T{}.strokes), "screwing strokes",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         As<T>(b).strokes = static_cast<int>(internal::Integer(c.doc, n, f, 1));
       }},
      {"screw_points", Int(T{}.screw_points), "points per stroke (≥ 2), its ends exactly at from and to",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         As<T>(b).screw_points = static_cast<int>(internal::Integer(c.doc, n, f, 2));
       }},
      {"reset_points", Int(T{}.reset_points), "points per reset (≥ 2): half rising and turning back, half descending",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         As<T>(b).reset_points = static_cast<int>(internal::Integer(c.doc, n, f, 2));
       }},
  }};
  return s;
}

const Section<TaskBuild>& JointLineSection() {
  using T = planner::JointLineTask;
  static const Section<TaskBuild> s{{
      KindField(),
      {"to", "required", "joints at the end of the line (a joint list like `initial_joints`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) { As<T>(b).q_to = Joints(c, n, f, true); },
       "a joint list"},
      {"points", Int(T{}.points), "≥ 2, both ends included",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         As<T>(b).points = static_cast<int>(internal::Integer(c.doc, n, f, 2));
       }},
  }};
  return s;
}

const Section<TaskBuild>& WaypointsSection() {
  using T = planner::WaypointsTask;
  static const Section<TaskBuild> s{{
      KindField(),
      {"poses", "required",
       "list of `{position_m: [x, y, z], rpy_rad: [r, p, y]}` or `quaternion_wxyz: [w, x, y, z]`; no orientation = Θ_init's",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         if (!n.IsSequence() || n.size() == 0) {
           c.doc.Fail(f, "expected a non-empty list of {position_m: [x, y, z], rpy_rad: [r, p, y]}, got " +
                             internal::Describe(n));
         }
         for (std::size_t i = 0; i < n.size(); ++i) {
           const std::string pf = Index(f, i);
           const YAML::Node pose = n[i];
           internal::CheckMap(c.doc, pose, pf, {"position_m", "rpy_rad", "quaternion_wxyz"});
           if (!Has(pose, "position_m")) c.doc.Fail(Join(pf, "position_m"), "missing (expected [x, y, z])");
           As<T>(b).p_BT.push_back(internal::Vector3(c.doc, Child(pose, "position_m"), Join(pf, "position_m")));
           bool given = false;
           const Eigen::Quaterniond q = internal::Orientation(c.doc, pose, pf, &given);
           As<T>(b).R_BT.push_back(given ? std::optional<Eigen::Quaterniond>(q) : std::nullopt);
         }
       },
       "a list of poses"},
      CyclesField<T>("the list is visited `cycles` times; the path closes at the first pose"),
  }};
  return s;
}

struct TaskKindEntry {
  const char* kind;
  std::function<planner::CartesianTask()> make;
  const Section<TaskBuild>& (*section)();
};

const std::vector<TaskKindEntry>& TaskKinds() {
  static const std::vector<TaskKindEntry> kinds = {
      {"circle", [] { return planner::CartesianTask(planner::CircleTask{}); }, CircleSection},
      {"square", [] { return planner::CartesianTask(planner::SquareTask{}); }, SquareSection},
      {"screw", [] { return planner::CartesianTask(planner::ScrewTask{}); }, ScrewSection},
      {"joint_line", [] { return planner::CartesianTask(planner::JointLineTask{}); }, JointLineSection},
      {"waypoints", [] { return planner::CartesianTask(planner::WaypointsTask{}); }, WaypointsSection},
  };
  return kinds;
}

std::vector<std::string> TaskKindNames() {
  std::vector<std::string> names;
  for (const auto& k : TaskKinds()) names.emplace_back(k.kind);
  return names;
}

// The path task kinds and `plan` (a planning query, read by PlanSection).
std::vector<std::string> AllTaskKindNames() {
  std::vector<std::string> names = TaskKindNames();
  names.emplace_back("plan");
  return names;
}

long long PathPoints(const planner::CartesianTask& task) {
  struct Visitor {
    long long operator()(const planner::CircleTask& t) const { return 1LL * t.points_per_cycle * t.cycles; }
    long long operator()(const planner::SquareTask& t) const { return 1LL * t.points_per_cycle * t.cycles; }
    long long operator()(const planner::ScrewTask& t) const { return 1LL * t.strokes * (t.screw_points + t.reset_points); }
    long long operator()(const planner::JointLineTask& t) const { return t.points; }
    long long operator()(const planner::WaypointsTask& t) const { return 1LL * static_cast<long long>(t.p_BT.size()) * t.cycles; }
  };
  return std::visit(Visitor{}, task);
}

planner::CartesianTask ReadTask(Ctx& ctx, const YAML::Node& node, const Eigen::VectorXd& q_init) {
  const Doc& doc = ctx.doc;
  const std::string kinds = Joined(TaskKindNames());
  if (!node.IsMap()) doc.Fail("task", "expected a map, got " + internal::Describe(node));
  if (!Has(node, "kind")) doc.Fail("task.kind", "missing (expected " + internal::Joined(AllTaskKindNames(), ", ") + ")");
  const std::string kind = internal::Choice(doc, Child(node, "kind"), "task.kind", AllTaskKindNames());
  const auto& entry = *std::find_if(TaskKinds().begin(), TaskKinds().end(), [&](const auto& e) { return kind == e.kind; });
  TaskBuild b;
  b.task = entry.make();
  b.q_init = &q_init;
  entry.section().Read(ctx, node, "task", &b);
  const long long points = PathPoints(b.task);
  if (points > kMaxPathPoints) {
    doc.Fail("task", "the path would have " + std::to_string(points) + " points (at most " + std::to_string(kMaxPathPoints) + ")");
  }
  return b.task;
}


// --- plan task (kind: plan) ----------------------------------------------------------------------

// A `kind: plan` task being read.
struct PlanBuild {
  planner::PlanTaskSpec task;
  bool goal_joints{false};
};

Eigen::Isometry3d PoseFields(Ctx& c, const YAML::Node& n, const std::string& f) {
  internal::CheckMap(c.doc, n, f, {"position_m", "rpy_rad", "quaternion_wxyz"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (Has(n, "position_m")) X.translation() = internal::Vector3(c.doc, Child(n, "position_m"), Join(f, "position_m"));
  X.linear() = internal::Orientation(c.doc, n, f).toRotationMatrix();
  return X;
}

// A point and a direction ({point_m, KEY}); the direction must be nonzero.
std::pair<Eigen::Vector3d, Eigen::Vector3d> PointAndDirection(Ctx& c, const YAML::Node& n, const std::string& f,
                                                              const std::string& key) {
  internal::CheckMap(c.doc, n, f, {"point_m", key});
  if (!Has(n, "point_m")) c.doc.Fail(Join(f, "point_m"), "missing (expected [x, y, z])");
  if (!Has(n, key)) c.doc.Fail(Join(f, key), "missing (expected a nonzero vector [x, y, z])");
  const Eigen::Vector3d p = internal::Vector3(c.doc, Child(n, "point_m"), Join(f, "point_m"));
  const Eigen::Vector3d d = internal::Vector3(c.doc, Child(n, key), Join(f, key));
  if (!(d.norm() > 1e-9)) c.doc.Fail(Join(f, key), "expected a nonzero vector, got [0, 0, 0]");
  return {p, d};
}

const Section<PlanBuild>& PlanConstraintSection() {
  using S = planner::ToolConstraintSpec;
  static const Section<PlanBuild> s{{
      {"axis", "none", "`[x, y, z]`: the tool's z axis held along this direction, roll free (e.g. `[0, 0, -1]` pointing down)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         const Eigen::Vector3d d = internal::Vector3(c.doc, n, f);
         if (!(d.norm() > 1e-9)) c.doc.Fail(f, "expected a nonzero vector, got [0, 0, 0]");
         b->task.request.constraint.axis_B = d;
       }},
      {"orientation", "none", "`{rpy_rad: [r, p, y]}` or `{quaternion_wxyz: [...]}`: the whole tool rotation held",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         internal::CheckMap(c.doc, n, f, {"rpy_rad", "quaternion_wxyz"});
         bool given = false;
         const Eigen::Quaterniond q = internal::Orientation(c.doc, n, f, &given);
         if (!given) c.doc.Fail(f, "expected rpy_rad or quaternion_wxyz");
         b->task.request.constraint.orientation_B = q.toRotationMatrix();
       }},
      {"plane", "none", "`{point_m, normal}`: the tool point on this plane",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         const auto pd = PointAndDirection(c, n, f, "normal");
         b->task.request.constraint.plane = S::Plane{pd.first, pd.second};
       }},
      {"line", "none", "`{point_m, direction}`: the tool point on this line",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         const auto pd = PointAndDirection(c, n, f, "direction");
         b->task.request.constraint.line = S::Line{pd.first, pd.second};
       }},
      {"tolerance", Num(S{}.tolerance), "‖F‖ at which a state satisfies the constraint (rad and m rows)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.constraint.tolerance = internal::Positive(c.doc, n, f);
       }},
      {"tool_offset", "identity", "`{position_m, rpy_rad}`: the tool frame in the tip link's frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.constraint.X_TE = PoseFields(c, n, f);
       }},
  }};
  return s;
}

std::vector<std::string> ProjectionNames() {
  std::vector<std::string> names;
  for (auto p : planner::AllProjections()) names.emplace_back(planner::to_string(p));
  return names;
}

const Section<PlanBuild>& PlanSection() {
  using R = planner::PlanRequest;
  static const Section<PlanBuild> s{{
      {"kind", "required", "", nullptr, "a task kind"},
      {"goal_joints", "goal_joints or goal_pose", "the goal (a joint list like `initial_joints`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.goal = Joints(c, n, f, true);
         b->goal_joints = true;
       }},
      {"goal_pose", "goal_joints or goal_pose",
       "`{position_m, rpy_rad, swivel_rad}`: the goal tool pose, solved by the SRS IK on the start's branch at this "
       "swivel (default: the start's)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         if (b->goal_joints) c.doc.Fail(f, "expected goal_joints or goal_pose, not both");
         internal::CheckMap(c.doc, n, f, {"position_m", "rpy_rad", "quaternion_wxyz", "swivel_rad"});
         if (!Has(n, "position_m")) c.doc.Fail(Join(f, "position_m"), "missing (expected [x, y, z])");
         planner::PlanGoalPose goal;
         YAML::Node pose = YAML::Clone(n);
         pose.remove("swivel_rad");
         goal.X_BE = PoseFields(c, pose, f);
         if (Has(n, "swivel_rad")) goal.swivel_rad = internal::Number(c.doc, Child(n, "swivel_rad"), Join(f, "swivel_rad"));
         b->task.goal_pose = goal;
       }},
      {"constraint", "required", "the Cartesian constraint on the tool (fields below; at most one of axis / "
                                 "orientation and one of plane / line)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         PlanConstraintSection().Read(c, n, f, b);
         if (auto bad = planner::ValidateToolConstraint(b->task.request.constraint)) c.doc.Fail(f, *bad);
       },
       "a map with axis, orientation, plane or line"},
      {"planner", R{}.planner, "OMPL planner: RRTConnect, BiTRRT, KPIECE1, PRM",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.planner = internal::Choice(c.doc, n, f, planner::ConstrainedPlannerNames());
       }},
      {"projections", "[srs, newton]",
       "the runs, one per projection: srs (the SRS IK), newton (OMPL's at its 1e-4), newton_tight (at `tolerance`), "
       "atlas, tangent_bundle",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         if (!n.IsSequence() || n.size() == 0) c.doc.Fail(f, "expected a non-empty list of projections, got " + internal::Describe(n));
         b->task.projections.clear();
         for (std::size_t i = 0; i < n.size(); ++i) {
           const auto p = *planner::ParseProjection(internal::Choice(c.doc, n[i], Index(f, i), ProjectionNames()));
           if (std::find(b->task.projections.begin(), b->task.projections.end(), p) != b->task.projections.end()) {
             c.doc.Fail(Index(f, i), std::string("duplicate projection '") + planner::to_string(p) + "'");
           }
           b->task.projections.push_back(p);
         }
       }},
      {"time_limit_s", Num(R{}.time_limit_s), "the planner's wall-time budget per projection",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.time_limit_s = internal::Positive(c.doc, n, f);
       }},
      {"max_iterations", "none", "also stop after this many planner iterations (a budget independent of speed)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.max_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1, 1'000'000'000));
       }},
      {"seed", Int(R{}.seed), "OMPL's seed (ompl::RNG::setSeed): the same seed gives the same path",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.seed = static_cast<std::uint32_t>(internal::Integer(c.doc, n, f, 1, 0xFFFFFFFFLL));
       }},
      {"clearance_margin_m", Num(R{}.clearance_margin_m), "valid states keep every link farther than this from the obstacles",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.clearance_margin_m = internal::NonNegative(c.doc, n, f);
       }},
      {"region", "a cube of the arm's reach around the shoulder",
       "`{min_m: [x, y, z], max_m: [x, y, z]}`: where the SRS sampler draws tool points",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         internal::CheckMap(c.doc, n, f, {"min_m", "max_m"});
         if (!Has(n, "min_m") || !Has(n, "max_m")) c.doc.Fail(f, "expected {min_m: [x, y, z], max_m: [x, y, z]}");
         planner::ToolRegion r{internal::Vector3(c.doc, Child(n, "min_m"), Join(f, "min_m")),
                               internal::Vector3(c.doc, Child(n, "max_m"), Join(f, "max_m"))};
         for (int i = 0; i < 3; ++i) {
           if (!(r.max_B[i] > r.min_B[i])) c.doc.Fail(Join(f, "max_m"), "expected every coordinate above min_m's");
         }
         b->task.request.sample_region = r;
       }},
      {"simplify", YesNo(R{}.simplify), "simplify the solution on the constrained space before interpolating it",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.simplify = internal::Bool(c.doc, n, f);
       }},
  }};
  return s;
}

planner::PlanTaskSpec ReadPlanTask(Ctx& ctx, const YAML::Node& node, const Eigen::VectorXd& start) {
  PlanBuild b;
  b.task.request.start = start;
  PlanSection().Read(ctx, node, "task", &b);
  if (!b.goal_joints && !b.task.goal_pose) ctx.doc.Fail("task", "missing goal_joints or goal_pose (expected one of them)");
  return b.task;
}

// --- scene --------------------------------------------------------------------------------------

// An obstacle being read.
struct ObstacleBuild {
  Obstacle obstacle;
  int shapes{0};  // shape keys given (exactly one is allowed)
  std::string shape_field;
};

template <ObstacleShape kShape>
void SetShape(Ctx& c, const std::string& f, ObstacleBuild* b) {
  if (++b->shapes > 1) {
    c.doc.Fail(f, "expected one shape per obstacle, but " + b->shape_field + " was given too");
  }
  b->shape_field = f;
  b->obstacle.shape = kShape;
}

const Section<ObstacleBuild>& RadiusLengthSection(bool with_length) {
  static const Section<ObstacleBuild> radius{{
      {"radius_m", "required", "> 0",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) { b->obstacle.radius_m = internal::Positive(c.doc, n, f); },
       "a positive number"},
  }};
  static const Section<ObstacleBuild> radius_length{{
      radius.fields[0],
      {"length_m", "required", "> 0, along the obstacle's z axis (a capsule's segment; its caps add the radius)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) { b->obstacle.length_m = internal::Positive(c.doc, n, f); },
       "a positive number"},
  }};
  return with_length ? radius_length : radius;
}

const Section<ObstacleBuild>& ObstacleSection() {
  static const Section<ObstacleBuild> s{{
      {"name", "required", "names the obstacle in results and messages (unique)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) { b->obstacle.name = internal::Name(c.doc, n, f); },
       "a name"},
      {"position_m", "[0, 0, 0]", "the obstacle frame's origin in the base frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         b->obstacle.X_BO.translation() = internal::Vector3(c.doc, n, f);
       }},
      {"rpy_rad", "[0, 0, 0]", "its orientation, URDF's R = Rz(yaw) Ry(pitch) Rx(roll) (or `quaternion_wxyz`)", nullptr},
      {"quaternion_wxyz", "[1, 0, 0, 0]", "its orientation as a quaternion (or `rpy_rad`)", nullptr},
      {"box", "", "`{size_m: [x, y, z]}`: full edge lengths, centred on the frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kBox>(c, f, b);
         internal::CheckMap(c.doc, n, f, {"size_m"});
         if (!Has(n, "size_m")) c.doc.Fail(Join(f, "size_m"), "missing (expected [x, y, z])");
         const Eigen::Vector3d size = internal::Vector3(c.doc, Child(n, "size_m"), Join(f, "size_m"));
         for (int i = 0; i < 3; ++i) {
           if (!(size[i] > 0)) c.doc.Fail(Index(Join(f, "size_m"), static_cast<std::size_t>(i)), "expected a positive number, got " + Fmt(size[i]));
         }
         b->obstacle.size_m = size;
       }},
      {"sphere", "", "`{radius_m}`",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kSphere>(c, f, b);
         RadiusLengthSection(false).Read(c, n, f, b);
       }},
      {"cylinder", "", "`{radius_m, length_m}` along the frame's z axis",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kCylinder>(c, f, b);
         RadiusLengthSection(true).Read(c, n, f, b);
       }},
      {"capsule", "", "`{radius_m, length_m}` along the frame's z axis",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kCapsule>(c, f, b);
         RadiusLengthSection(true).Read(c, n, f, b);
       }},
      {"plane", "", "`{}`: the half-space below the frame's x-y plane (normal +z), e.g. a table top",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kPlane>(c, f, b);
         if (!n.IsNull()) internal::CheckMap(c.doc, n, f, {});
       }},
      {"mesh", "", "`{file, scale: [sx, sy, sz]}`: STL, OBJ or DAE through assimp, the file relative to the scenario",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kMesh>(c, f, b);
         internal::CheckMap(c.doc, n, f, {"file", "scale"});
         if (!Has(n, "file")) c.doc.Fail(Join(f, "file"), "missing (expected a mesh file)");
         b->obstacle.mesh_file = c.doc.Resolve(internal::Text(c.doc, Child(n, "file"), Join(f, "file")));
         if (Has(n, "scale")) {
           const Eigen::Vector3d scale = internal::Vector3(c.doc, Child(n, "scale"), Join(f, "scale"));
           for (int i = 0; i < 3; ++i) {
             if (!(scale[i] > 0)) c.doc.Fail(Index(Join(f, "scale"), static_cast<std::size_t>(i)), "expected a positive number, got " + Fmt(scale[i]));
           }
           b->obstacle.scale = scale;
         }
         try {
           LoadObstacleMesh(&b->obstacle);
         } catch (const ModelError& e) {
           c.doc.Fail(Join(f, "file"), e.what());
         }
       }},
  }};
  return s;
}

std::vector<std::string> ShapeKeys() { return {"box", "sphere", "cylinder", "capsule", "plane", "mesh"}; }

Obstacle ReadObstacle(Ctx& ctx, const YAML::Node& node, const std::string& field) {
  ObstacleBuild b;
  ObstacleSection().Read(ctx, node, field, &b);
  if (b.shapes == 0) ctx.doc.Fail(field, "expected a shape: one of " + Joined(ShapeKeys()));
  b.obstacle.X_BO.linear() = internal::Orientation(ctx.doc, node, field).toRotationMatrix();
  if (const auto problem = ValidateObstacle(b.obstacle)) ctx.doc.Fail(b.shape_field, *problem);
  return b.obstacle;
}

std::pair<std::string, std::string> NamePair(Ctx& c, const YAML::Node& n, const std::string& f) {
  const auto names = n.IsSequence() && n.size() == 2 ? std::vector<std::string>{internal::Text(c.doc, n[0], Index(f, 0)),
                                                                                 internal::Text(c.doc, n[1], Index(f, 1))}
                                                     : std::vector<std::string>{};
  if (names.empty()) c.doc.Fail(f, "expected a pair of link names [a, b], got " + internal::Describe(n));
  return {names[0], names[1]};
}

std::vector<std::pair<std::string, std::string>> NamePairs(Ctx& c, const YAML::Node& n, const std::string& f) {
  if (!n.IsSequence()) c.doc.Fail(f, "expected a list of link-name pairs [[a, b], ...], got " + internal::Describe(n));
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(NamePair(c, n[i], Index(f, i)));
  return out;
}

const Section<planner::SceneSpec>& SelfCollisionSection() {
  using S = SelfCollisionOptions;
  static const Section<planner::SceneSpec> s{{
      {"enabled", YesNo(S{}.enabled), "check the robot against itself",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.enabled = internal::Bool(c.doc, n, f);
       }},
      {"samples", Int(S{}.samples), "random configurations that find the pairs never or always in contact (skipped)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.samples = static_cast<int>(internal::Integer(c.doc, n, f, 0, 10'000'000));
       }},
      {"seed", Int(static_cast<long long>(S{}.seed)), "seed of those samples",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.seed = static_cast<std::uint64_t>(internal::Integer(c.doc, n, f, 0, 0x7FFFFFFFFFFFFFFFLL));
       }},
      {"skip", "[]", "link pairs `[[a, b], ...]` never checked",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.skip = NamePairs(c, n, f);
       }},
      {"check", "[]", "link pairs always checked (adjacent ones included)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.check = NamePairs(c, n, f);
       }},
  }};
  return s;
}

const Section<planner::SceneSpec>& SceneSection() {
  static const Section<planner::SceneSpec> s{{
      {"obstacles", "[]", "obstacles (fields below), in the base frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of obstacles, got " + internal::Describe(n));
         for (std::size_t i = 0; i < n.size(); ++i) b->obstacles.push_back(ReadObstacle(c, n[i], Index(f, i)));
       }},
      {"margin_m", Num(CollisionWorldOptions{}.clearance_margin_m),
       "a link within this of an obstacle counts as a collision (and is drawn red in the report)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.clearance_margin_m = internal::NonNegative(c.doc, n, f);
       }},
      {"ignore", "[]", "link-obstacle pairs `[{link, obstacle}, ...]` never checked (e.g. the base on the table)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of {link, obstacle}, got " + internal::Describe(n));
         for (std::size_t i = 0; i < n.size(); ++i) {
           const std::string pf = Index(f, i);
           internal::CheckMap(c.doc, n[i], pf, {"link", "obstacle"});
           if (!Has(n[i], "link") || !Has(n[i], "obstacle")) c.doc.Fail(pf, "expected {link, obstacle}");
           b->world.ignored_pairs.push_back({internal::Text(c.doc, Child(n[i], "link"), Join(pf, "link")),
                                             internal::Text(c.doc, Child(n[i], "obstacle"), Join(pf, "obstacle"))});
         }
       }},
      {"self_collision", "", "self-collision (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) { SelfCollisionSection().Read(c, n, f, b); }},
      {"motion_step_rad", Num(MotionCheckOptions{}.max_step_rad),
       "between path points the motion is checked at this largest joint step, so a collision between two samples "
       "is not missed",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->check.motion.max_step_rad = internal::Positive(c.doc, n, f);
       }},
      {"mesh_at_closest", YesNo(TrajectoryCheckOptions{}.mesh_at_closest),
       "also report the exact mesh distance at each path's closest point (`mesh_min_clearance_m`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->check.mesh_at_closest = internal::Bool(c.doc, n, f);
       }},
      {"q0_coarse_samples", Int(planner::Q0SearchOptions{}.coarse_samples), "`q0: auto`: swivel angles tried around the turn",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->q0_search.coarse_samples = static_cast<int>(internal::Integer(c.doc, n, f, 1, 3600));
       }},
      {"q0_refine_steps", Int(planner::Q0SearchOptions{}.refine_steps), "`q0: auto`: golden-section steps around the best",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->q0_search.refine_steps = static_cast<int>(internal::Integer(c.doc, n, f, 0, 1000));
       }},
  }};
  return s;
}

planner::SceneSpec ReadScene(Ctx& ctx, const YAML::Node& node, const std::string& field, CollisionModel model) {
  planner::SceneSpec scene;
  scene.world.model = model;
  SceneSection().Read(ctx, node, field, &scene);
  std::set<std::string> names;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    if (!names.insert(scene.obstacles[i].name).second) {
      ctx.doc.Fail(Join(Index(Join(field, "obstacles"), i), "name"), "duplicate obstacle name '" + scene.obstacles[i].name + "'");
    }
  }
  return scene;
}

// --- the top level ------------------------------------------------------------------------------

// A run being read.
// --- simulate ---------------------------------------------------------------------------------

// The physics world's fields (issue 11): the defaults are read off the option structs.
struct SimulateBuild {
  bool enabled{false};
  planner::SimulationSpec spec;
};

const Section<SimulateBuild>& SimulateSection() {
  using P = physics::PhysicsSettings;
  using O = planner::ScrewSimulationOptions;
  using S = planner::SimulationSpec;
  static const Section<SimulateBuild> s{{
      {"enabled", "false", "play every solver's trajectory in the Bullet world (also `srsplan run --simulate`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) { b->enabled = internal::Bool(c.doc, n, f); }},
      {"solver", physics::to_string(P{}.solver), "constraint solver: sequential_impulse or mlcp_dantzig",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.solver =
             *physics::ParseSolverKind(internal::Choice(c.doc, n, f, {"sequential_impulse", "mlcp_dantzig"}));
       }},
      {"time_step_s", Num(P{}.time_step_s),
       "fixed step (s), at most " + Num(physics::kMaxStableTimeStep_s) + " (above it the gripped bolt is not stable)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::Positive(c.doc, n, f);
         if (v > physics::kMaxStableTimeStep_s) {
           c.doc.Fail(f, "expected a step of at most " + Num(physics::kMaxStableTimeStep_s) +
                             " s (above it the gripped bolt is not integrated stably), got " + Num(v));
         }
         b->spec.settings.time_step_s = v;
       }},
      {"iterations", Int(P{}.solver_iterations), "constraint solver iterations per step",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.solver_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1, 100000));
       }},
      {"gravity_m_s2", "[0, 0, -9.81]", "gravity in the base frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const auto v = internal::Numbers(c.doc, n, f, 3);
         b->spec.settings.gravity_m_s2 = Eigen::Vector3d(v[0], v[1], v[2]);
       }},
      {"friction", Num(P{}.friction), "Coulomb coefficient of every collider (a pair uses the product)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.friction = internal::NonNegative(c.doc, n, f);
       }},
      {"restitution", Num(P{}.restitution), "restitution of every collider, in [0, 1]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::NonNegative(c.doc, n, f);
         if (v > 1.0) c.doc.Fail(f, "expected a number in [0, 1], got " + Num(v));
         b->spec.settings.restitution = v;
       }},
      {"collision_margin_m", Num(P{}.collision_margin_m), "margin of boxes, cylinders and hulls (m, at most 0.001)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::Positive(c.doc, n, f);
         if (v > 1e-3) c.doc.Fail(f, "expected a margin of at most 0.001 m (smaller than the parts), got " + Num(v));
         b->spec.settings.collision_margin_m = v;
       }},
      {"link_collider", physics::to_string(P{}.link_collider), "the arm's colliders from the scene geometry: capsule or convex_hull",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.link_collider = *physics::ParseLinkCollider(internal::Choice(c.doc, n, f, {"capsule", "convex_hull"}));
       }},
      {"residual_threshold", Num(P{}.residual_threshold), "the solver stops early below this squared residual (0 = never)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.residual_threshold = internal::NonNegative(c.doc, n, f);
       }},
      {"grip_force_n", Num(S{}.grip_force_n), "force of each finger's closing motor (N), in (0, the finger joint's effort]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) { b->spec.grip_force_n = internal::Positive(c.doc, n, f); }},
      {"finger_speed_m_s", Num(S{}.finger_speed_m_s), "closing and opening speed of each finger (m/s)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.finger_speed_m_s = internal::Positive(c.doc, n, f);
       }},
      {"thread_friction_torque_nm", Num(S{}.thread_friction_torque_nm), "friction torque of the thread (N m); the pitch is the task's",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.thread_friction_torque_nm = internal::NonNegative(c.doc, n, f);
       }},
      {"seating_torque_nm", Num(S{}.seating_torque_nm), "torque that turns the bolt further once its head bears on the plate (N m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.seating_torque_nm = internal::NonNegative(c.doc, n, f);
       }},
      {"open_clearance_m", Num(S{}.open_clearance_m), "gap between each pad and the head when the gripper opens between strokes",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.open_clearance_m = internal::NonNegative(c.doc, n, f);
       }},
      {"speed_fraction", Num(O{}.speed_fraction), "joints move at most this fraction of their velocity limits, in (0, 1]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::Positive(c.doc, n, f);
         if (v > 1.0) c.doc.Fail(f, "expected a fraction in (0, 1], got " + Num(v));
         b->spec.options.speed_fraction = v;
       }},
      {"approach_lift_m", Num(O{}.approach_lift_m), "the approach starts this far above the grip pose (m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.options.approach_lift_m = internal::NonNegative(c.doc, n, f);
       }},
      {"close_timeout_s", Num(O{}.close_timeout_s),
       "most time given to the gripper to close: a stroke starts once both pads press with the grip force (s)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.options.close_timeout_s = internal::Positive(c.doc, n, f);
       }},
      {"open_timeout_s", Num(O{}.open_timeout_s),
       "most time given to the gripper to open: a reset starts once both fingers are open and clear of the head (s)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.options.open_timeout_s = internal::Positive(c.doc, n, f);
       }},
      {"gripper_urdf", "the bundled gripper_2f85 URDF", "the gripper (relative to the scenario file)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.gripper_urdf = c.doc.Resolve(internal::Text(c.doc, n, f));
       }},
      {"bolt_urdf", "the bundled m6_bolt URDF", "the bolt and its plate (relative to the scenario file)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.bolt_urdf = c.doc.Resolve(internal::Text(c.doc, n, f));
       }},
  }};
  return s;
}

struct RunBuild {
  Scenario* s{nullptr};
  CollisionModel collision{CollisionWorldOptions{}.model};
  const LoadOptions* options{nullptr};
  double srs_tolerance_m{1e-4};
  const YAML::Node* sweep_solvers{nullptr};  // a sweep file's solvers replace the run's
  const Doc* sweep_doc{nullptr};
  std::optional<double> sweep_tolerance_m;
  SimulateBuild simulate;
};

const Section<RunBuild>& RobotSection() {
  static const Section<RunBuild> s{{
      {"urdf", "the bundled LBR iiwa 14 URDF", "relative to the scenario file",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->robot.urdf = c.doc.Resolve(internal::Text(c.doc, n, f));
       }},
      {"base_link", "the URDF's root link", "",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { b->s->robot.base_link = internal::Text(c.doc, n, f); }},
      {"tip_link", "the single leaf below the base", "",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { b->s->robot.tip_link = internal::Text(c.doc, n, f); }},
      {"package_path", "[]", "folders for `package://` URIs (relative to the file), searched before ROS_PACKAGE_PATH",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of folders, got " + internal::Describe(n));
         std::vector<std::string> dirs;
         for (std::size_t i = 0; i < n.size(); ++i) dirs.push_back(c.doc.Resolve(internal::Text(c.doc, n[i], Index(f, i))));
         b->s->robot.package_path = Joined(dirs, ":");
       }},
      {"collision", to_string(CollisionWorldOptions{}.model),
       "the links' shape in clearance queries: `capsules` (fitted to the collision meshes), `convex` (their hulls) or "
       "`mesh` (the meshes); the mesh distance is also reported at each path's closest point",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->collision = *ParseCollisionModel(internal::Choice(c.doc, n, f, {"capsules", "convex", "mesh"}));
       }},
      {"srs_tolerance_mm", Num(RobotArgs{}.srs_tolerance_mm),
       "how far axes that must meet may miss each other for the arm to count as SRS (answers are FK-checked)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->robot.srs_tolerance_mm = internal::Positive(c.doc, n, f);
       }},
  }};
  return s;
}

const Section<RunBuild>& TolerancesSection() {
  static const Section<RunBuild> s{{
      {"position_m", Num(IkOptions{}.position_tolerance_m), "position tolerance of every solve and of the strict check",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->spec.ik.position_tolerance_m = internal::Positive(c.doc, n, f);
       }},
      {"rotation_rad", Num(IkOptions{}.rotation_tolerance_rad), "rotation tolerance of every solve and of the strict check",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->spec.ik.rotation_tolerance_rad = internal::Positive(c.doc, n, f);
       }},
  }};
  return s;
}

const Section<RunBuild>& OutputsSection() {
  static const Section<RunBuild> s{{
      {"plots", YesNo(Scenario{}.plots), "gnuplot PNG + SVG",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { b->s->plots = internal::Bool(c.doc, n, f); }},
  }};
  return s;
}

void LoadTheRobot(Ctx& ctx, RunBuild* b) {
  Scenario& s = *b->s;
  try {
    s.model = std::make_unique<const RobotModel>(LoadRobot(s.robot, RobotArgsContext::kScenarioFile));
  } catch (const ModelError& e) {
    ctx.doc.Fail("robot.urdf", e.what());
  }
  ctx.model = s.model.get();
  s.spec.model = s.model.get();
  s.spec.srs_tolerance_m = 1e-3 * s.robot.srs_tolerance_mm;
  try {
    ctx.srs = ExtractSrsStructure(*s.model, s.spec.srs_tolerance_m);
  } catch (const ModelError& e) {
    // Not an SRS arm: KDL and TRAC-IK still run; the SRS IK, the paper's convention and the reach check
    // need SRS.
    ctx.srs_error = e.what() + RobotAdvice(e.kind(), RobotArgsContext::kScenarioFile);
  }
}

const Section<RunBuild>& TopSection() {
  static const Section<RunBuild> s{{
      {"name", "file name without extension", "names the results; letters, digits, `_`, `-`, `.`",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { b->s->name = internal::Name(c.doc, n, f); }},
      {"description", "\"\"", "free text",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { b->s->description = internal::Text(c.doc, n, f); }},
      {"robot", "", "the robot (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { RobotSection().Read(c, n, f, b); }},
      {"tolerances", "", "tolerances (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { TolerancesSection().Read(c, n, f, b); }},
      {"initial_joints", "required",
       "Θ_init: `{values: [q1..q7], convention: urdf}` (or `paper`; default `urdf`) or a plain list (URDF). `paper` "
       "maps through SrsStructure::FromPaper (θ4's sign flips on the iiwa). Must lie inside the joint limits",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { b->s->spec.initial_joints = Joints(c, n, f, true); },
       "{values: [...], convention: urdf|paper}"},
      {"solvers", "required",
       "map LABEL → options (`{}` for defaults); LABEL names the results and is the solver's name unless `solver:` says "
       "otherwise",
       nullptr, "a map of solver labels to options, e.g. {kdl: {}, srs: {}}"},
      {"task", "required", "the task (kinds below)", nullptr, "a map with kind: circle, square, screw, joint_line, waypoints or plan"},
      {"scene", "none", "obstacles and how the robot is checked against them (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->spec.scene = ReadScene(c, n, f, b->collision);
       }},
      {"scene_file", "none", "a YAML file holding a `scene` section's fields, shared by several scenarios (relative to "
                             "this file; its mesh files relative to it)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         if (b->s->spec.scene) c.doc.Fail(f, "expected scene or scene_file, not both");
         const std::string file = c.doc.Resolve(internal::Text(c.doc, n, f));
         const Doc scene_doc(file);
         Ctx scene_ctx{scene_doc, c.model, c.srs, c.srs_error};
         b->s->spec.scene = ReadScene(scene_ctx, internal::ReadYaml(file), "", b->collision);
       }},
      {"simulate", "", "the physics check of a screw task (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { SimulateSection().Read(c, n, f, &b->simulate); }},
      {"outputs", "", "outputs (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) { OutputsSection().Read(c, n, f, b); }},
  }};
  return s;
}

Scenario BuildScenario(const Doc& doc, const YAML::Node& root, RunBuild* b) {
  if (!root.IsMap()) doc.Fail("", "expected a map of scenario fields at the top level, got " + internal::Describe(root));
  Scenario s;
  b->s = &s;
  s.file = doc.file();
  s.name = fs::path(doc.file()).stem().string();
  Ctx ctx{doc, nullptr, std::nullopt, ""};
  // The robot comes first: joint lists need it. The top section's own reader then skips the keys read
  // here (their readers are idempotent: reading robot twice gives the same values).
  internal::CheckMap(doc, root, "", TopSection().Keys());
  if (Has(root, "robot")) RobotSection().Read(ctx, Child(root, "robot"), "robot", b);
  LoadTheRobot(ctx, b);
  const YAML::Node task = Child(root, "task");
  const bool plan_task = task.IsMap() && Has(task, "kind") && Child(task, "kind").IsScalar() &&
                         Child(task, "kind").Scalar() == "plan";
  Section<RunBuild> rest = TopSection();
  for (auto& f : rest.fields) {
    if (f.key == "robot") f.read = nullptr;
    if (plan_task && f.key == "solvers") f.required.clear();
  }
  rest.Read(ctx, root, "", b);
  if (plan_task) {
    if (Has(root, "solvers")) doc.Fail("solvers", "not used by task kind plan (its runs are task.projections)");
    if (!ctx.srs) doc.Fail("task.kind", "plan needs an SRS arm (its projection and sampler are the SRS IK): " + ctx.srs_error);
    s.plan = ReadPlanTask(ctx, task, s.spec.initial_joints);
    s.spec.name = s.name;
    return s;
  }
  if (b->sweep_tolerance_m) s.spec.ik.position_tolerance_m = *b->sweep_tolerance_m;
  if (b->sweep_solvers) {
    Ctx sweep_ctx{*b->sweep_doc, ctx.model, ctx.srs, ctx.srs_error};
    s.spec.solvers = Solvers(sweep_ctx, *b->sweep_solvers, s.spec.ik, s.spec.srs_tolerance_m, b->options->solvers);
  } else {
    s.spec.solvers = Solvers(ctx, Child(root, "solvers"), s.spec.ik, s.spec.srs_tolerance_m, b->options->solvers);
  }
  s.spec.task = ReadTask(ctx, Child(root, "task"), s.spec.initial_joints);
  s.spec.name = s.name;
  if (b->simulate.enabled || (b->options && b->options->simulate)) {
    if (!std::holds_alternative<planner::ScrewTask>(s.spec.task)) {
      doc.Fail(Has(root, "simulate") ? "simulate.enabled" : "task.kind",
               "the physics world plays screw tasks only (task.kind: screw)");
    }
    planner::SimulationSpec sim = b->simulate.spec;
    if (sim.gripper_urdf.empty()) sim.gripper_urdf = SRSPLAN_SOURCE_DIR "/meshes/gripper_2f85/urdf/gripper_2f85.urdf";
    if (sim.bolt_urdf.empty()) sim.bolt_urdf = SRSPLAN_SOURCE_DIR "/meshes/m6_bolt/urdf/m6_bolt.urdf";
    // grip_force_n's range is the gripper's: up to its finger joint's effort.
    double effort = 0.0;
    try {
      for (const auto& link : physics::LoadPartModel(sim.gripper_urdf).links) {
        if (link.joint == physics::PartJointKind::kPrismatic) {
          effort = link.effort;
          break;
        }
      }
    } catch (const ModelError& e) {
      doc.Fail("simulate.gripper_urdf", e.what());
    }
    if (!(sim.grip_force_n <= effort)) {
      doc.Fail("simulate.grip_force_n", "expected a force in (0, " + Num(effort) + "] N (the finger joint's effort in " +
                                            fs::path(sim.gripper_urdf).filename().string() + "), got " + Num(sim.grip_force_n));
    }
    s.spec.simulate = sim;
  }
  for (const auto& entry : s.spec.solvers) {
    if (entry.q0_auto && !s.spec.scene) {
      doc.Fail("solvers." + entry.label + ".q0", "auto needs a scene (a scene or scene_file section): it maximises the "
                                                 "clearance to its obstacles");
    }
  }
  return s;
}

const Section<RunBuild>& SweepSection() {
  // Read by LoadScenarioPlan itself; the table gives the allow-list and the reference.
  static const Section<RunBuild> s{{
      {"scenarios", "required", "scenario files, relative to the sweep file", nullptr, "a list of scenario files"},
      {"position_tolerance_m", "required", "values of `tolerances.position_m` (each > 0); one run per scenario and value",
       nullptr, "a list of positive numbers"},
  }};
  return s;
}

const Section<RunBuild>& SweepTopSection() {
  static const Section<RunBuild> s{{
      {"name", "as above", "", nullptr},
      {"description", "as above", "", nullptr},
      {"sweep", "required", "the runs (fields below)", nullptr, "a map with scenarios and position_tolerance_m"},
      {"solvers", "unset", "when given, replaces every scenario's solvers", nullptr},
  }};
  return s;
}

std::string ToleranceTag(double tol) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0e", tol);
  return buf;
}

std::string Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream os;
  os << "|";
  for (const auto& h : header) os << " " << h << " |";
  os << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& r : rows) {
    os << "|";
    for (const auto& cell : r) os << " " << cell << " |";
    os << "\n";
  }
  return os.str();
}

}  // namespace

ScenarioPlan LoadScenarioPlan(const std::string& path, const LoadOptions& options) {
  const Doc doc(path);
  YAML::Node root = internal::ReadYaml(path);
  ScenarioPlan plan;
  plan.file = path;
  if (!root.IsMap()) doc.Fail("", "expected a map of scenario fields at the top level, got " + internal::Describe(root));

  if (!Has(root, "sweep")) {
    for (const auto& spec : options.set) internal::ApplyOverride(root, spec);
    RunBuild b;
    b.options = &options;
    plan.runs.push_back(BuildScenario(doc, root, &b));
    plan.name = plan.runs.front().name;
    return plan;
  }

  internal::CheckMap(doc, root, "", SweepTopSection().Keys());
  plan.sweep = true;
  plan.name = Has(root, "name") ? internal::Name(doc, Child(root, "name"), "name") : fs::path(path).stem().string();
  if (Has(root, "description")) internal::Text(doc, Child(root, "description"), "description");
  const YAML::Node sweep = Child(root, "sweep");
  internal::CheckMap(doc, sweep, "sweep", SweepSection().Keys());
  const YAML::Node files = Child(sweep, "scenarios");
  if (!files.IsDefined()) doc.Fail("sweep.scenarios", "missing (expected a list of scenario files)");
  if (!files.IsSequence() || files.size() == 0) {
    doc.Fail("sweep.scenarios", "expected a non-empty list of scenario files, got " + internal::Describe(files));
  }
  const YAML::Node tols = Child(sweep, "position_tolerance_m");
  if (!tols.IsDefined()) doc.Fail("sweep.position_tolerance_m", "missing (expected a list of positive numbers)");
  if (!tols.IsSequence() || tols.size() == 0) {
    doc.Fail("sweep.position_tolerance_m", "expected a non-empty list of positive numbers, got " + internal::Describe(tols));
  }
  std::vector<double> tolerances;
  for (std::size_t i = 0; i < tols.size(); ++i) {
    tolerances.push_back(internal::Positive(doc, tols[i], Index("sweep.position_tolerance_m", i)));
  }
  const YAML::Node solvers = Child(root, "solvers");
  std::set<std::string> run_names;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string file = doc.Resolve(internal::Text(doc, files[i], Index("sweep.scenarios", i)));
    if (fs::path(file).lexically_normal() == fs::path(path).lexically_normal()) {
      doc.Fail(Index("sweep.scenarios", i), "a sweep cannot include itself");
    }
    for (const double tol : tolerances) {
      const Doc run_doc(file);
      YAML::Node run_root = internal::ReadYaml(file);
      if (run_root.IsMap() && Has(run_root, "sweep")) run_doc.Fail("sweep", "a sweep cannot include another sweep");
      if (run_root.IsMap()) {
        for (const auto& spec : options.set) internal::ApplyOverride(run_root, spec);
      }
      RunBuild b;
      b.options = &options;
      b.sweep_tolerance_m = tol;
      if (solvers.IsDefined()) {
        b.sweep_solvers = &solvers;
        b.sweep_doc = &doc;
      }
      Scenario s = BuildScenario(run_doc, run_root, &b);
      s.run_name = s.name + "_tol_" + ToleranceTag(tol);
      if (!run_names.insert(s.run_name).second) {
        doc.Fail("sweep", "two runs would be called '" + s.run_name + "' (scenario names and tolerances must differ)");
      }
      plan.runs.push_back(std::move(s));
    }
  }
  return plan;
}

std::string ScenarioReferenceMarkdown() {
  std::vector<Row> rows;
  for (const auto& f : TopSection().fields) {
    if (f.key == "robot") {
      AddRows(RobotSection(), "", "robot.", &rows);
    } else if (f.key == "tolerances") {
      AddRows(TolerancesSection(), "", "tolerances.", &rows);
    } else if (f.key == "scene") {
      rows.push_back({"`scene`", f.default_text, f.meaning});
      for (const auto& g : SceneSection().fields) {
        if (g.key == "self_collision") {
          AddRows(SelfCollisionSection(), "", "scene.self_collision.", &rows);
        } else if (g.key == "obstacles") {
          rows.push_back({"`scene.obstacles`", g.default_text, g.meaning});
          AddRows(ObstacleSection(), "obstacle: ", "", &rows);
        } else {
          rows.push_back({"`scene." + g.key + "`", g.default_text, g.meaning});
        }
      }
    } else if (f.key == "outputs") {
      AddRows(OutputsSection(), "", "outputs.", &rows);
    } else if (f.key == "simulate") {
      AddRows(SimulateSection(), "", "simulate.", &rows);
    } else if (f.key == "solvers") {
      rows.push_back({"`solvers`", f.default_text, f.meaning});
      rows.push_back({"`solvers.L.solver`", "L", "the registered solver: " + SolverNameList()});
      AddRows(KdlSection(), "kdl: ", "", &rows, true);
      AddRows(TracIkSection(), "tracik*: ", "", &rows, true);
      AddRows(SrsSection(), "srs*: ", "", &rows, true);
    } else if (f.key == "task") {
      rows.push_back({"`task.kind`", "required", Joined(AllTaskKindNames(), ", ")});
    } else {
      rows.push_back({"`" + f.key + "`", f.default_text, f.meaning});
    }
  }
  std::vector<std::vector<std::string>> top;
  for (const auto& r : rows) top.push_back({r.field, r.default_text, r.meaning});

  std::vector<std::vector<std::string>> tasks;
  for (const auto& k : TaskKinds()) {
    bool first = true;
    for (std::size_t i = 1; i < k.section().fields.size(); ++i) {
      const auto& f = k.section().fields[i];
      tasks.push_back({first ? k.kind : "", "`" + f.key + "`", f.default_text, f.meaning});
      first = false;
    }
  }
  {
    bool first = true;
    for (std::size_t i = 1; i < PlanSection().fields.size(); ++i) {
      const auto& f = PlanSection().fields[i];
      tasks.push_back({first ? "plan" : "", "`" + f.key + "`", f.default_text, f.meaning});
      first = false;
      if (f.key == "constraint") {
        for (const auto& g : PlanConstraintSection().fields) {
          tasks.push_back({"", "`constraint." + g.key + "`", g.default_text, g.meaning});
        }
      }
    }
  }
  std::vector<std::vector<std::string>> sweep;
  for (const auto& f : SweepTopSection().fields) {
    if (f.key == "sweep") {
      for (const auto& g : SweepSection().fields) sweep.push_back({"`sweep." + g.key + "`", g.default_text, g.meaning});
    } else {
      sweep.push_back({"`" + f.key + "`", f.default_text, f.meaning});
    }
  }
  return Table({"field", "default", "meaning"}, top) + "\n" + Table({"kind", "field", "default", "meaning"}, tasks) +
         "\nA sweep file runs other scenario files at several values instead (Table IV):\n\n" +
         Table({"field", "default", "meaning"}, sweep);
}

}  // namespace srsplan::app
