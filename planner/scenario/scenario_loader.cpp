// Scenario files: the top level of the field table (name, robot, tolerances, initial_joints, solvers,
// task, scene, simulate, outputs) and of sweep files, and the loader that reads a file with it. Every
// yaml-cpp type stays in planner/scenario.
#include "planner/scenario/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "planner/scenario/field_table_internal.h"

namespace srsplan::scenario {

namespace internal {

namespace fs = std::filesystem;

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
      Ranged(planner::kSrsToleranceMmRange, Field<RunBuild>{"srs_tolerance_mm", Num(RobotArgs{}.srs_tolerance_mm),
       "how far axes that must meet may miss each other for the arm to count as SRS (answers are FK-checked)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->robot.srs_tolerance_mm = internal::NumberIn(c.doc, n, f, planner::kSrsToleranceMmRange);
       }}),
  }};
  return s;
}

const Section<RunBuild>& TolerancesSection() {
  static const Section<RunBuild> s{{
      Ranged(planner::kToleranceRange, Field<RunBuild>{"position_m", Num(IkOptions{}.position_tolerance_m), "position tolerance of every solve and of the strict check",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->spec.ik.position_tolerance_m = internal::NumberIn(c.doc, n, f, planner::kToleranceRange);
       }}),
      Ranged(planner::kToleranceRange, Field<RunBuild>{"rotation_rad", Num(IkOptions{}.rotation_tolerance_rad), "rotation tolerance of every solve and of the strict check",
       [](Ctx& c, const YAML::Node& n, const std::string& f, RunBuild* b) {
         b->s->spec.ik.rotation_tolerance_rad = internal::NumberIn(c.doc, n, f, planner::kToleranceRange);
       }}),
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

namespace {

void LoadTheRobot(Ctx& ctx, RunBuild* b) {
  Scenario& s = *b->s;
  try {
    s.model = std::make_unique<const RobotModel>(b->options && b->options->load_robot
                                                     ? b->options->load_robot(s.robot)
                                                     : LoadRobot(s.robot, RobotArgsContext::kScenarioFile));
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

}  // namespace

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
         b->s->scene_file = file;  // an input of the run: a results folder holding it is never replaced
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
    if (b->options && !b->options->solvers.empty()) {
      throw ScenarioError("--solvers: " + doc.file() + " is a plan (task kind plan): its runs are task.projections");
    }
    if (b->sweep_tolerance_m) doc.Fail("task.kind", "a sweep runs path tasks only, not a plan");
    s.spec.plan = ReadPlanTask(ctx, task, s.spec.initial_joints);
  } else {
    if (b->sweep_tolerance_m) s.spec.ik.position_tolerance_m = *b->sweep_tolerance_m;
    if (b->sweep_solvers) {
      Ctx sweep_ctx{*b->sweep_doc, ctx.model, ctx.srs, ctx.srs_error};
      s.spec.solvers = Solvers(sweep_ctx, *b->sweep_solvers, s.spec.ik, s.spec.srs_tolerance_m, b->options->solvers);
    } else {
      s.spec.solvers = Solvers(ctx, Child(root, "solvers"), s.spec.ik, s.spec.srs_tolerance_m, b->options->solvers);
    }
    s.spec.task = ReadTask(ctx, Child(root, "task"), s.spec.initial_joints);
  }
  s.spec.name = s.name;
  if (b->simulate.enabled || (b->options && b->options->simulate)) {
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
  // The checks of the run as a whole (planner::Validate), in the file's terms.
  if (const auto problem = planner::Validate(s.spec)) {
    std::string field = problem->field;
    // `--simulate` asked for the physics check the task does not allow: the task's kind is to blame.
    if (field == "simulate.enabled" && !Has(root, "simulate")) field = "task.kind";
    const std::string advice =
        problem->model_error ? RobotAdvice(*problem->model_error, RobotArgsContext::kScenarioFile) : std::string();
    doc.Fail(field, problem->message + advice);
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

}  // namespace internal

namespace {

namespace fs = std::filesystem;
using internal::Child;
using internal::Doc;
using internal::Has;
using internal::Index;
using internal::BuildScenario;
using internal::RunBuild;
using internal::SweepSection;
using internal::SweepTopSection;
using internal::ToleranceTag;

}  // namespace

ScenarioPlan LoadScenarioPlan(const std::string& path, const LoadOptions& options) {
  // The file's name ends up in metrics.json, which holds UTF-8 only.
  if (!internal::IsUtf8(path)) throw ScenarioError("the scenario file's name is not UTF-8 text");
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

SolverOptions ParseSolverOptions(const RobotModel& model, double srs_tolerance_m, const std::string& name,
                                 const std::string& options_yaml, const std::string& tolerances_yaml,
                                 const std::string& source) {
  using namespace internal;
  const Doc doc(source);
  auto load = [&](const std::string& text, const std::string& field) {
    try {
      return YAML::Load(text);
    } catch (const YAML::Exception& e) {
      doc.Fail(field, "malformed: " + e.msg);
    }
  };
  const YAML::Node options = load(options_yaml, "");
  const YAML::Node tolerances = load(tolerances_yaml, "tolerances");
  if (!FindSolver(name)) doc.Fail("", "unknown solver '" + name + "' (expected one of: " + SolverNameList() + ")");
  if (Has(options, "solver")) doc.Fail("solver", "not an option here (the solver is named by its name)");
  Ctx ctx{doc, &model, std::nullopt, ""};
  try {
    ctx.srs = ExtractSrsStructure(model, srs_tolerance_m);
  } catch (const ModelError& e) {
    ctx.srs_error = e.what();
  }
  Scenario s;
  RunBuild b;
  b.s = &s;
  if (!tolerances.IsNull()) TolerancesSection().Read(ctx, tolerances, "tolerances", &b);
  SolverOptions out{ParseSolver(ctx, name, options, "", s.spec.ik, srs_tolerance_m), s.spec.ik};
  if (out.entry.q0_auto) doc.Fail("q0", "auto needs a scene (it maximises the clearance of a scenario's path); give a joint list");
  return out;
}

}  // namespace srsplan::scenario
