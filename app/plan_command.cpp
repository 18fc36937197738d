#include "app/plan_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/atomic_file.h"
#include "app/gnuplot_plots.h"
#include "app/machine_info.h"
#include "app/report.h"
#include "app/run_results.h"
#include "app/staged_directory.h"
#include "bench/plan_benchmark.h"
#include "planner/constrained/constrained_planner.h"
#include "ik/statistics.h"
#include "scene/collision_world.h"
#include "scene/robot_geometry.h"

namespace srsplan::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// The obstacles and the world of a scenario (null without a scene).
struct SceneWorld {
  std::unique_ptr<RobotGeometry> geometry;
  std::unique_ptr<CollisionWorld> world;
};
SceneWorld MakeWorld(const Scenario& s) {
  SceneWorld w;
  if (!s.spec.scene) return w;
  w.geometry = std::make_unique<RobotGeometry>(RobotGeometry::FromModel(*s.model));
  w.world = std::make_unique<CollisionWorld>(*s.model, *w.geometry, s.spec.scene->obstacles, s.spec.scene->world);
  return w;
}

// The goal joints of the plan task (a pose goal solved by the SRS IK); errors name the file and field.
planner::PlanTaskSpec ResolvedTask(const Scenario& s) {
  planner::PlanTaskSpec task = *s.plan;
  if (auto bad = planner::ResolvePlanGoal(*s.model, &task)) throw ScenarioError(s.file + ": task.goal_pose: " + *bad);
  return task;
}

// A refused start or goal as the file's error.
void ThrowIfBadEnds(const Scenario& s, const planner::PlanResult& r) {
  const std::string goal_field = s.plan->goal_pose ? "task.goal_pose" : "task.goal_joints";
  // The planner's "start: ..." / "goal: ..." -> the field's name instead of the word.
  if (r.status == planner::PlanStatus::kInvalidStart) {
    throw ScenarioError(s.file + ": initial_joints" + r.message.substr(std::string("start").size()));
  }
  if (r.status == planner::PlanStatus::kInvalidGoal) {
    throw ScenarioError(s.file + ": " + goal_field + r.message.substr(std::string("goal").size()));
  }
  if (r.status == planner::PlanStatus::kInvalidInput) throw ScenarioError(s.file + ": task: " + r.message);
}

std::string TrajectoryCsv(const planner::ToolConstraintFunction& f, const planner::PlanResult& r) {
  std::string out = "index";
  const int n = f.model().num_joints();
  for (int i = 0; i < n; ++i) out += ",q" + std::to_string(i + 1) + "_rad";
  out += ",x_m,y_m,z_m,violation\n";
  char buf[64];
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    out += std::to_string(k);
    for (int i = 0; i < n; ++i) {
      std::snprintf(buf, sizeof buf, ",%.17g", r.path[k][i]);
      out += buf;
    }
    const Eigen::Vector3d p = f.ToolPose(r.path[k]).translation();
    std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.3e\n", p.x(), p.y(), p.z(), f.Violation(r.path[k]));
    out += buf;
  }
  return out;
}

// The 12 edges of each obstacle's box (boxes exactly, other shapes by their bounding box in their frame;
// planes are left out), projected onto the coordinates (a, b) of the base frame.
std::string ObstacleEdgesCsv(const std::vector<Obstacle>& obstacles, int a, int b, const char* header) {
  std::string out = std::string(header) + "\n";
  char buf[64];
  for (const Obstacle& o : obstacles) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    switch (o.shape) {
      case ObstacleShape::kBox: h = 0.5 * o.size_m; break;
      case ObstacleShape::kSphere: h.setConstant(o.radius_m); break;
      case ObstacleShape::kCylinder: h = Eigen::Vector3d(o.radius_m, o.radius_m, 0.5 * o.length_m); break;
      case ObstacleShape::kCapsule: h = Eigen::Vector3d(o.radius_m, o.radius_m, 0.5 * o.length_m + o.radius_m); break;
      case ObstacleShape::kMesh: {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const auto& v : o.mesh.vertices) {
          lo = lo.cwiseMin(v);
          hi = hi.cwiseMax(v);
        }
        h = 0.5 * (hi - lo);
        break;
      }
      case ObstacleShape::kPlane: continue;
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (int s1 : {-1, 1}) {
        for (int s2 : {-1, 1}) {
          Eigen::Vector3d p0, p1;
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          p0[axis] = -h[axis];
          p1[axis] = h[axis];
          p0[u] = p1[u] = s1 * h[u];
          p0[w] = p1[w] = s2 * h[w];
          for (const Eigen::Vector3d& p : {Eigen::Vector3d(o.X_BO * p0), Eigen::Vector3d(o.X_BO * p1)}) {
            std::snprintf(buf, sizeof buf, "%.9g,%.9g\n", p[a], p[b]);
            out += buf;
          }
          out += "\n";
        }
      }
    }
  }
  return out;
}

std::string PlanPlotScript(const std::string& title, const std::vector<std::string>& labels) {
  std::ostringstream gp;
  gp << "# srsplan plan plots: run `gnuplot plan_plots.gp` in this folder.\n"
     << "set datafile separator ','\n"
     << "set key outside right\n"
     << "set grid\n";
  auto term = [&](const std::string& name, bool svg) {
    gp << (svg ? "set terminal svg size 900,600 noenhanced\n" : "set terminal pngcairo size 900,600 noenhanced\n")
       << "set output '" << name << (svg ? ".svg" : ".png") << "'\n";
  };
  const struct {
    const char* name;
    const char* obstacles;
    int col;
    const char* ylabel;
  } views[] = {{"tool_top", "obstacles_xy.csv", 10, "y (m)"}, {"tool_side", "obstacles_xz.csv", 11, "z (m)"}};
  for (const auto& v : views) {
    for (bool svg : {false, true}) {
      term(v.name, svg);
      gp << "set title '" << title << ": tool path, " << (v.col == 10 ? "top" : "side") << " view'\n"
         << "set xlabel 'x (m)'\nset ylabel '" << v.ylabel << "'\nset size ratio -1\nunset logscale y\n"
         << "plot '" << v.obstacles << "' using 1:2 skip 1 with lines lc rgb 'gray40' title 'obstacles'";
      for (const auto& l : labels) {
        gp << ", 'trajectory_" << l << ".csv' using 9:" << v.col << " skip 1 with linespoints pt 7 ps 0.3 title '" << l << "'";
      }
      gp << "\n";
    }
  }
  for (bool svg : {false, true}) {
    term("violation", svg);
    gp << "set title '" << title << ": constraint violation along the path'\n"
       << "set xlabel 'interpolated state'\nset ylabel '|F|'\nset size noratio\nset logscale y\n"
       << "plot ";
    for (std::size_t i = 0; i < labels.size(); ++i) {
      gp << (i ? ", " : "") << "'trajectory_" << labels[i] << ".csv' using 1:($12 > 0 ? $12 : 1e-17) skip 1 with lines title '"
         << labels[i] << "'";
    }
    gp << "\n";
  }
  return gp.str();
}

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return Percentile(v, p);
}

}  // namespace

PlanRun ExecutePlanRun(const Scenario& s, const RunRequest& request) {
  PlanRun run;
  run.task = ResolvedTask(s);
  const planner::PlanTaskSpec& task = run.task;
  const SceneWorld w = MakeWorld(s);
  const planner::ConstrainedPlanner cp(*s.model, w.world.get());
  const planner::ToolConstraintFunction f(*s.model, task.request.constraint);

  auto& results = run.results;
  for (planner::Projection p : task.projections) {
    planner::PlanRequest plan_request = task.request;
    plan_request.projection = p;
    if (request.progress) std::fprintf(stderr, "planning with %s ...\n", planner::to_string(p));
    planner::PlanResult r = cp.Plan(plan_request);
    ThrowIfBadEnds(s, r);
    results.emplace_back(planner::to_string(p), std::move(r));
  }

  std::optional<StagedDirectory> staged;
  if (!request.out.empty()) staged.emplace(request.out, request.force);
  nlohmann::json j;
  j["scenario"] = s.name;
  j["description"] = s.description;
  j["file"] = s.file;
  j["task"] = "plan";
  j["planner"] = task.request.planner;
  j["seed"] = task.request.seed;
  j["time_limit_s"] = task.request.time_limit_s;
  j["tolerance"] = task.request.constraint.tolerance;
  j["newton_tolerance"] = planner::OmplDefaultProjectionTolerance();
  j["machine"] = MachineDescription();
  j["robot"] = {{"urdf", fs::absolute(s.robot.urdf).lexically_normal().string()},
                {"base_link", s.model->base_link()},
                {"tip_link", s.model->tip_link()}};
  j["start_joints"] = std::vector<double>(task.request.start.data(), task.request.start.data() + task.request.start.size());
  j["goal_joints"] = std::vector<double>(task.request.goal.data(), task.request.goal.data() + task.request.goal.size());
  nlohmann::json runs = nlohmann::json::object();
  std::vector<std::string> labels;
  for (const auto& [label, r] : results) {
    if (staged) WriteFileAtomically((staged->path() / ("trajectory_" + label + ".csv")).string(), TrajectoryCsv(f, r));
    if (r.solved()) labels.push_back(label);
    runs[label] = {
        {"status", planner::to_string(r.status)},
        {"message", r.message},
        {"solved", r.solved()},
        {"planning_time_s", r.timings.planning_s},
        {"timings_s", {{"setup", r.timings.setup_s}, {"planning", r.timings.planning_s}, {"simplify", r.timings.simplify_s},
                       {"interpolate_and_check", r.timings.interpolate_s}, {"total", r.timings.total_s}}},
        {"states", r.path.size()},
        {"raw_states", r.raw_states},
        {"simplified_states", r.simplified_states},
        {"path_length_joint_rad", r.joint_length_rad},
        {"path_length_tool_m", r.tool_length_m},
        {"max_violation", r.max_violation},
        {"min_clearance_m", Finite(r.min_clearance_m)},
        {"elbow_travel_rad", r.elbow_travel_rad},
        {"max_joint_step_rad", r.max_joint_step_rad},
        {"projection", {{"calls", r.projection.calls},
                        {"successes", r.projection.successes},
                        {"on_held_branch", r.projection.on_held_branch},
                        {"median_us", r.projection.call_us.empty() ? nlohmann::json(nullptr) : nlohmann::json(Quantile(r.projection.call_us, 0.5))},
                        {"p99_us", r.projection.call_us.empty() ? nlohmann::json(nullptr) : nlohmann::json(Quantile(r.projection.call_us, 0.99))},
                        {"samples", r.projection.samples},
                        {"sample_draws", r.projection.sample_attempts}}},
    };
  }
  j["projections"] = runs;
  if (s.spec.scene) j["scene"] = SceneJson(*s.spec.scene, *w.geometry);  // as a run's: the report draws it
  run.json = j;
  if (!staged) return run;
  const fs::path dir = staged->path();
  WriteFileAtomically((dir / "metrics.json").string(), j.dump(2) + "\n");
  const std::vector<Obstacle> none;
  const auto& obstacles = s.spec.scene ? s.spec.scene->obstacles : none;
  WriteFileAtomically((dir / "obstacles_xy.csv").string(), ObstacleEdgesCsv(obstacles, 0, 1, "x_m,y_m"));
  WriteFileAtomically((dir / "obstacles_xz.csv").string(), ObstacleEdgesCsv(obstacles, 0, 2, "x_m,z_m"));
  if (s.plots && !labels.empty()) {
    WriteFileAtomically((dir / "plots.gp").string(), PlanPlotScript(s.name, labels));
    const PlotRun p = RunGnuplot(dir);
    if (!p.ok) run.warnings.push_back(p.message);
  }
  // report.html last, so that it inlines the plots; a report that cannot be made does not fail the run.
  try {
    WriteReport(dir);
  } catch (const std::exception& e) {
    run.warnings.push_back(std::string("no report.html: ") + e.what());
  }
  staged->Commit();
  run.target = staged->target().string();
  return run;
}

void PrintPlanRun(const Scenario& s, const PlanRun& run) {
  const planner::PlanTaskSpec& task = run.task;
  std::printf("scenario %s (%s): plan, %s, seed %u, tolerance %g\n", s.name.c_str(), s.file.c_str(),
              task.request.planner.c_str(), task.request.seed, task.request.constraint.tolerance);
  std::printf("%-15s %-12s %10s %7s %10s %11s %10s %12s %10s\n", "projection", "status", "plan_s", "states",
              "max_|F|", "min_clear_m", "elbow_rad", "proj_med_us", "joint_rad");
  for (const auto& [label, r] : run.results) {
    std::printf("%-15s %-12s %10.4f %7zu %10.2e %11.4f %10.3f %12.2f %10.3f\n", label.c_str(), planner::to_string(r.status),
                r.timings.planning_s, r.path.size(), r.max_violation, r.solved() ? r.min_clearance_m : 0.0,
                r.elbow_travel_rad, r.projection.call_us.empty() ? 0.0 : Quantile(r.projection.call_us, 0.5),
                r.joint_length_rad);
  }
  std::printf("results: %s\n", run.target.c_str());
  for (const auto& w : run.warnings) std::fprintf(stderr, "srsplan: warning: %s\n", w.c_str());
}

int RunBenchPlan(const BenchPlanArgs& args) {
  const ScenarioPlan plan = LoadScenarioPlan(args.scenario);
  if (plan.sweep || !plan.runs.front().plan) {
    throw ScenarioError(args.scenario + ": task.kind: bench plan needs a scenario with task kind plan");
  }
  const Scenario& s = plan.runs.front();
  const planner::PlanTaskSpec task = ResolvedTask(s);
  const SceneWorld w = MakeWorld(s);
  bench::PlanCase c;
  c.name = s.name;
  c.constraint = task.request.constraint;
  c.start = task.request.start;
  c.goal = task.request.goal;
  c.region = task.request.sample_region;
  // Refuse bad ends before running (the same checks the planner makes).
  {
    const planner::ConstrainedPlanner cp(*s.model, w.world.get());
    planner::PlanRequest r = task.request;
    r.max_iterations = 1;
    ThrowIfBadEnds(s, cp.Plan(r));
  }
  bench::PlanBenchmarkOptions o;
  o.runs = args.runs;
  if (args.rrtconnect_runs > 0) o.rrtconnect_runs = args.rrtconnect_runs;
  o.time_limit_s = args.time_limit_s > 0 ? args.time_limit_s : task.request.time_limit_s;
  o.first_seed = task.request.seed;
  for (const auto& name : Split(args.projections)) {
    const auto p = planner::ParseProjection(name);
    if (!p) throw std::invalid_argument("--projections: unknown projection '" + name + "'");
    o.projections.push_back(*p);
  }
  for (const auto& name : Split(args.planners)) {
    const auto& names = planner::ConstrainedPlannerNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw std::invalid_argument("--planners: unknown planner '" + name + "'");
    }
    o.planners.push_back(name);
  }
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  std::printf("bench plan %s: runs %d", s.name.c_str(), o.runs);
  if (o.rrtconnect_runs) std::printf(" (RRTConnect %d)", *o.rrtconnect_runs);
  std::printf(", time limit %g s, tolerance %g (newton at OMPL's %g), seeds from %u\n", o.time_limit_s,
              c.constraint.tolerance, planner::OmplDefaultProjectionTolerance(), o.first_seed);
  const auto cells = bench::RunPlanBenchmark(*s.model, w.world.get(), c, o, progress ? &std::cerr : nullptr);
  std::ostringstream table;
  bench::PrintPlanTable(cells, table);
  std::fputs(table.str().c_str(), stdout);
  if (!args.json_path.empty()) {
    nlohmann::json j;
    j["scenario"] = s.name;
    j["runs"] = o.runs;
    j["time_limit_s"] = o.time_limit_s;
    nlohmann::json arr = nlohmann::json::array();
    std::map<std::string, std::vector<double>> calls;
    for (const auto& cell : cells) {
      std::vector<double> lengths = cell.path_lengths_rad;
      double mean = 0;
      for (double t : cell.times_s) mean += t;
      mean /= std::max<std::size_t>(1, cell.times_s.size());
      arr.push_back({{"projection", planner::to_string(cell.projection)},
                     {"planner", cell.planner},
                     {"runs", cell.runs},
                     {"success_rate", cell.runs ? static_cast<double>(cell.solved) / cell.runs : 0.0},
                     {"median_time_s", Quantile(cell.times_s, 0.5)},
                     {"mean_time_s", mean},
                     {"median_path_length_rad", lengths.empty() ? nlohmann::json(nullptr) : nlohmann::json(Quantile(lengths, 0.5))},
                     {"max_violation", cell.max_violation}});
      auto& v = calls[planner::to_string(cell.projection)];
      v.insert(v.end(), cell.call_us.begin(), cell.call_us.end());
    }
    j["cells"] = arr;
    nlohmann::json pc = nlohmann::json::object();
    for (const auto& [name, v] : calls) {
      if (!v.empty()) pc[name] = {{"median", Quantile(v, 0.5)}, {"p99", Quantile(v, 0.99)}};
    }
    j["projection_call_us"] = pc;
    WriteFileAtomically(args.json_path, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace srsplan::app
