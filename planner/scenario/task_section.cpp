// The `task` section of the path kinds: circle, square, screw, joint_line, waypoints.
#include "planner/scenario/field_table_internal.h"

#include <algorithm>
#include <cmath>

namespace srsplan::scenario::internal {

// The task being read: its variant, and the initial joints (the screw's range starts there).
struct TaskBuild {
  planner::CartesianTask task;
  const Eigen::VectorXd* q_init{nullptr};
};

namespace {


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
      Ranged(planner::kPathSizeRange,
             Field<TaskBuild>{"radius_m", "required", "the circle's radius",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
                                As<T>(b).radius_m = internal::NumberIn(c.doc, n, f, planner::kPathSizeRange);
                              },
                              "a positive number"}),
      PlaneField<T>("`xy`, `yz` or `zx` (normal +z, +x, +y)"),
      {"center_direction", "e2 of the plane (+y for xy)", "direction from the start to the centre, in the plane (normalised)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
         const Eigen::Vector3d d = internal::Direction(c.doc, n, f);
         const planner::PlaneAxes axes = planner::AxesOf(As<T>(b).plane);
         if (std::abs(d.dot(axes.n)) > 1e-9) {
           c.doc.Fail(f, std::string("expected a non-zero vector in the ") + planner::to_string(As<T>(b).plane) +
                             " plane, got " + internal::Written(n));
         }
         As<T>(b).center_direction = d;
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
      Ranged(planner::kPathSizeRange,
             Field<TaskBuild>{"side_m", "required", "starts at a corner; ccw edges +e1, +e2, −e1, −e2 (+x, +y, −x, −y)",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
                                As<T>(b).side_m = internal::NumberIn(c.doc, n, f, planner::kPathSizeRange);
                              },
                              "a positive number"}),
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
      Ranged(planner::kLengthRange,
             Field<TaskBuild>{"pitch_m", Num(T{}.pitch_m), "descent per full turn (2π) of the tool",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
                                As<T>(b).pitch_m = internal::NumberIn(c.doc, n, f, planner::kLengthRange);
                              }}),
      Ranged(planner::kLengthRange,
             Field<TaskBuild>{"lift_m", Num(T{}.lift_m), "rise while θ7 is reset between strokes",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, TaskBuild* b) {
                                As<T>(b).lift_m = internal::NumberIn(c.doc, n, f, planner::kLengthRange);
                              }}),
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
      Ranged(planner::kPositionRange, Field<TaskBuild>{"poses", "required",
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
           As<T>(b).p_BT.push_back(
               internal::Vector3In(c.doc, Child(pose, "position_m"), Join(pf, "position_m"), planner::kPositionRange));
           bool given = false;
           const Eigen::Quaterniond q = internal::Orientation(c.doc, pose, pf, &given);
           As<T>(b).R_BT.push_back(given ? std::optional<Eigen::Quaterniond>(q) : std::nullopt);
         }
       },
       "a list of poses"}),
      CyclesField<T>("the list is visited `cycles` times; the path closes at the first pose"),
  }};
  return s;
}

}  // namespace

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
  return b.task;
}

}  // namespace srsplan::scenario::internal
