#pragma once
// The field table of scenario files: one Section per map of keys, each Field with its key, default,
// meaning (the reference tables are generated from them) and reader. Internal to planner/scenario; one
// file per section (solvers, task, plan, scene, simulate; the top level in scenario_loader.cpp).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/robot_model.h"
#include "ik/srs_structure.h"
#include "planner/cartesian_task.h"
#include "planner/constrained/plan_task.h"
#include "planner/run_pipeline.h"
#include "planner/scenario/yaml_reader_internal.h"
#include "planner/simulation_spec.h"
#include "planner/value_range.h"
#include "scene/collision_world.h"

namespace srsplan::scenario::internal {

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
  /** The range its reader checks (planner/value_range.h), shown in the reference; null = none stated. */
  const planner::ValueRange* range{nullptr};
};

/** `field` with the range its reader checks, for the reference (the reader names the same constant). */
template <class T>
Field<T> Ranged(const planner::ValueRange& range, Field<T> field) {
  field.range = &range;
  return field;
}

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
    CheckMap(ctx.doc, node, field, Keys());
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
  std::string field, default_text, range, meaning;
};

/** A field's range column: its range, or "". */
template <class T>
std::string RangeText(const Field<T>& f) {
  return f.range ? f.range->Text() : std::string();
}

// Rows "label `path.key`" for every field of a section (the first skipped when it is a shared key).
template <class T>
void AddRows(const Section<T>& section, const std::string& label, const std::string& path, std::vector<Row>* rows,
             bool skip_first = false) {
  for (std::size_t i = skip_first ? 1 : 0; i < section.fields.size(); ++i) {
    const Field<T>& f = section.fields[i];
    rows->push_back({label + "`" + path + f.key + "`", f.default_text, RangeText(f), f.meaning});
  }
}

inline std::string Num(double v) { return Fmt(v); }
inline std::string Int(long long v) { return std::to_string(v); }
inline std::string YesNo(bool v) { return v ? "true" : "false"; }

// --- joints (joint_fields.cpp) ---------------------------------------------------------------------

/** A joint list: `[..]` (URDF) or `{values: [..], convention: urdf|paper}`. Returned in the URDF
 *  convention; with `check_limits`, every value inside its joint's limits. */
Eigen::VectorXd Joints(const Ctx& ctx, const YAML::Node& node, const std::string& field, bool check_limits);

// --- solvers (solvers_section.cpp) -----------------------------------------------------------------

struct SolverBuild;
const Section<SolverBuild>& KdlSection();
const Section<SolverBuild>& TracIkSection();
const Section<SolverBuild>& SrsSection();
/** One entry of the `solvers` map (`options` its map, `field` its place for the messages), labelled
 *  `label`; the name is the entry's `solver` key or else the label. */
planner::SolverRunSpec ParseSolver(Ctx& ctx, const std::string& label, const YAML::Node& options,
                                   const std::string& field, const IkOptions& ik, double srs_tolerance_m);
/** The `solvers` map, in the file's order or the order of `selection` (labels; a registered name the
 *  file does not list runs with its defaults). */
std::vector<planner::SolverRunSpec> Solvers(Ctx& ctx, const YAML::Node& node, const IkOptions& ik,
                                            double srs_tolerance_m, const std::vector<std::string>& selection);

// --- task (task_section.cpp) -----------------------------------------------------------------------

struct TaskBuild;
struct TaskKindEntry {
  const char* kind;
  std::function<planner::CartesianTask()> make;
  const Section<TaskBuild>& (*section)();
};
/** The path task kinds, in the reference's order. */
const std::vector<TaskKindEntry>& TaskKinds();
std::vector<std::string> TaskKindNames();
/** The path task kinds and `plan` (a planning query, read by PlanSection). */
std::vector<std::string> AllTaskKindNames();
planner::CartesianTask ReadTask(Ctx& ctx, const YAML::Node& node, const Eigen::VectorXd& q_init);

// --- plan task (plan_section.cpp) ------------------------------------------------------------------

struct PlanBuild;
const Section<PlanBuild>& PlanConstraintSection();
const Section<PlanBuild>& PlanSection();
planner::PlanTaskSpec ReadPlanTask(Ctx& ctx, const YAML::Node& node, const Eigen::VectorXd& start);

// --- scene (scene_section.cpp) ---------------------------------------------------------------------

struct ObstacleBuild;
const Section<ObstacleBuild>& ObstacleSection();
const Section<planner::SceneSpec>& SelfCollisionSection();
const Section<planner::SceneSpec>& SceneSection();
planner::SceneSpec ReadScene(Ctx& ctx, const YAML::Node& node, const std::string& field, CollisionModel model);

// --- simulate (simulate_section.cpp) ---------------------------------------------------------------

// The physics world's fields (issue 11): the defaults are read off the option structs.
struct SimulateBuild {
  bool enabled{false};
  planner::SimulationSpec spec;
};
const Section<SimulateBuild>& SimulateSection();

// --- the top level (scenario_loader.cpp) -----------------------------------------------------------

struct RunBuild;
const Section<RunBuild>& RobotSection();
const Section<RunBuild>& TolerancesSection();
const Section<RunBuild>& OutputsSection();
const Section<RunBuild>& TopSection();
const Section<RunBuild>& SweepSection();
const Section<RunBuild>& SweepTopSection();

}  // namespace srsplan::scenario::internal
