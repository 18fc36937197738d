#include "app/run_command.h"
#include "app/plan_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/atomic_file.h"
#include "app/gnuplot_plots.h"
#include "app/machine_info.h"
#include "app/report.h"
#include "app/run_results.h"
#include "app/scenario_loader.h"
#include "app/staged_directory.h"
#include "planner/path_runner.h"

namespace srsplan::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDriftMeasuredAt =
    "the first point of every cycle: drift_per_cycle_rad[k-1] = ||q(k * points_per_cycle) - q(0)||_2, k = 1..cycles "
    "(the last at the closing point)";


std::string Describe(const Scenario& s, const planner::CartesianPath& p) {
  char buf[256];
  if (p.closed) {
    std::snprintf(buf, sizeof buf, "%d points (%d cycles of %d + the closing point)", p.size(), p.cycles,
                  p.points_per_cycle);
  } else {
    std::snprintf(buf, sizeof buf, "%d points (open path: no drift)", p.size());
  }
  char tol[128];
  std::snprintf(tol, sizeof tol, ", tolerances %g m / %g rad", s.spec.ik.position_tolerance_m,
                s.spec.ik.rotation_tolerance_rad);
  return std::string(planner::TaskKind(s.spec.task)) + ", " + buf + tol;
}

void PrintTable(const std::string& heading, const std::vector<SolverOutcome>& outcomes) {
  std::printf("%s\n", heading.c_str());
  std::printf("  %-16s %11s %10s %11s %5s %6s %12s %13s %10s %9s %9s %9s\n", "solver", "drift_rad", "max_pos_m",
              "max_rot_rad", "fail", "strict", "elbow_max_mm", "elbow_path_mm", "w_avg", "mean_us", "median_us", "p99_us");
  for (const auto& o : outcomes) {
    const auto& m = o.metrics;
    char drift[32] = "-";
    if (m.final_drift_rad) std::snprintf(drift, sizeof drift, "%.3e", *m.final_drift_rad);
    std::printf("  %-16s %11s %10.2e %11.2e %5d %6d %12.3f %13.1f %10.4e %9.1f %9.1f %9.1f\n", o.label.c_str(), drift,
                m.max_position_error_m, m.max_rotation_error_rad, m.failures, m.strict_failures,
                m.elbow_max_displacement_mm, m.elbow_path_length_mm, m.w_avg, m.solve_time.mean_us,
                m.solve_time.median_us, m.solve_time.p99_us);
  }
}

// Runs one scenario through the pipeline; input errors only the run can find name the file and field.
planner::RunResults Solve(const Scenario& s, bool show_progress) {
  const std::string run = s.run_name.empty() ? s.name : s.run_name;
  planner::RunProgress progress;
  if (show_progress) {
    progress = [&run](const std::string&, const std::string& label, int done, int total) {
      const int step = std::max(1, total / 200);
      if (done % step == 0 || done == total) {
        std::fprintf(stderr, "\r  %s  %-16s %7d / %d", run.c_str(), label.c_str(), done, total);
        if (done == total) std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
      }
    };
  }
  try {
    return planner::RunPipeline(s.spec, planner::DefaultRunSteps(), progress);
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
}

nlohmann::json SolversJson(const planner::RunResults& results) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& o : results.solvers) j[o.label] = SolverMetricsJson(o, results);
  return j;
}

std::string Mm(double m) {
  char buf[32];
  if (!std::isfinite(m)) return "-";
  std::snprintf(buf, sizeof buf, "%.1f", 1e3 * m);
  return buf;
}

void PrintClearanceTable(const planner::RunResults& results) {
  if (!results.world) return;
  std::printf("  clearance to the scene (%zu obstacles, %s links):\n", results.world->obstacles().size(),
              to_string(results.world->options().model).c_str());
  std::printf("  %-16s %13s %15s %10s %14s  %s\n", "solver", "min_clear_mm", "elbow_clear_mm", "collisions",
              "mesh_min_mm", "first collision / q0");
  for (const auto& o : results.solvers) {
    const TrajectoryClearance& c = *o.clearance;
    std::string note;
    if (c.first_collision) {
      note = "point " + std::to_string(c.first_collision->point) + (c.first_collision->between ? " (between points)" : "") +
             ": " + c.first_collision->link + " / " + c.first_collision->obstacle;
    }
    if (o.start_motion && o.start_motion->status == MotionStatus::kCollision) {
      const auto [link, other] = CollidingPair(results, o.start_motion->at);
      note += (note.empty() ? "" : "; ") + std::string("the move from the start collides: ") + link + " / " + other;
    }
    if (o.metrics.failures > 0) {
      note += (note.empty() ? "" : "; ") + std::to_string(o.metrics.failures) + " unsolved point(s) kept the last joints";
    }
    if (o.q0_search) {
      char buf[160];
      const auto& q = *o.q0_search;
      if (q.improved && !std::isfinite(q.baseline_min_clearance_m)) {
        std::snprintf(buf, sizeof buf, "q0: auto, swivel %.1f deg (q0 = 0 gives no free path)", q.swivel_rad * 180 / M_PI);
      } else if (q.improved) {
        std::snprintf(buf, sizeof buf, "q0: auto, swivel %.1f deg, +%.1f mm over q0 = 0", q.swivel_rad * 180 / M_PI,
                      1e3 * (q.min_clearance_m - q.baseline_min_clearance_m));
      } else {
        std::snprintf(buf, sizeof buf, "q0: auto kept q0 = 0 (no swivel did better)");
      }
      note += (note.empty() ? "" : "; ") + std::string(buf);
    }
    std::printf("  %-16s %13s %15s %10d %14s  %s\n", o.label.c_str(), Mm(c.min_clearance_m).c_str(),
                Mm(c.min_elbow_clearance_m).c_str(), c.collision_points, Mm(c.mesh_min_clearance_m).c_str(), note.c_str());
  }
}

void PrintSimulationTable(const planner::RunResults& results) {
  bool any = false;
  for (const auto& o : results.solvers) any = any || o.simulation.has_value();
  if (!any) return;
  std::printf("  physics (Bullet): bolt depth against commanded, slip, penetration, tracking, contacts, speed:\n");
  std::printf("  %-16s %-10s %9s %9s %10s %9s %10s %9s %8s %9s\n", "solver", "status", "depth_mm", "cmd_mm", "slip_deg",
              "pen_mm", "track_rad", "contacts", "us/step", "x_realtime");
  for (const auto& o : results.solvers) {
    if (!o.simulation) continue;
    const planner::ScrewSimulationResult& r = *o.simulation;
    std::printf("  %-16s %-10s %9.4f %9.4f %10.3f %9.4f %10.2e %9zu %8.1f %9.2f\n", o.label.c_str(),
                planner::to_string(r.status), 1e3 * r.depth_m, 1e3 * r.commanded_depth_m, r.max_slip_deg_per_stroke,
                1e3 * r.max_penetration_m, r.max_tracking_error_rad, r.robot_scene_contacts.size(), r.us_per_step,
                r.real_time_factor);
    for (const auto& c : r.robot_scene_contacts) {
      std::printf("  %-16s   contact %s / %s from %.3f to %.3f s, depth %.4f mm, force %.1f N\n", "", c.robot_link.c_str(),
                  c.obstacle.c_str(), c.begin_s, c.end_s, 1e3 * c.max_depth_m, c.max_force_n);
    }
  }
}

// Writes one run's files into `dir` and returns its metrics.json object.
nlohmann::json WriteRun(const Scenario& s, const planner::RunResults& results, const fs::path& dir,
                        const std::string& machine) {
  const auto& outcomes = results.solvers;
  const planner::CartesianPath& path = results.path;
  fs::create_directories(dir);
  for (const auto& o : outcomes) {
    WriteFileAtomically((dir / ("trajectory_" + o.label + ".csv")).string(), TrajectoryCsv(*s.model, path, o));
    if (o.clearance) WriteFileAtomically((dir / ("clearance_" + o.label + ".csv")).string(), ClearanceCsv(results, o));
    if (o.simulation) WriteFileAtomically((dir / ("simulation_" + o.label + ".csv")).string(), SimulationCsv(*o.simulation));
  }
  if (s.spec.scene) WriteFileAtomically((dir / "scene_topview.csv").string(), SceneTopViewCsv(*s.spec.scene));
  if (path.closed) WriteFileAtomically((dir / "drift.csv").string(), DriftCsv(outcomes));
  nlohmann::json j;
  j["scenario"] = s.name;
  j["description"] = s.description;
  j["file"] = s.file;
  j["task"] = planner::TaskKind(s.spec.task);
  j["points"] = path.size();
  j["points_per_cycle"] = path.points_per_cycle;
  j["cycles"] = path.cycles;
  j["closed"] = path.closed;
  j["drift_measured_at"] = path.closed ? kDriftMeasuredAt : "not measured: the path is open";
  j["tolerances"] = {{"position_m", s.spec.ik.position_tolerance_m}, {"rotation_rad", s.spec.ik.rotation_tolerance_rad}};
  const Eigen::VectorXd& q_init = s.spec.initial_joints;
  j["initial_joints_urdf"] = std::vector<double>(q_init.data(), q_init.data() + q_init.size());
  j["machine"] = machine;
  // The robot as loaded, so that results can be re-read with the same model (srsplan report).
  j["robot"] = {{"urdf", fs::absolute(s.robot.urdf).lexically_normal().string()},
                {"base_link", s.model->base_link()},
                {"tip_link", s.model->tip_link()},
                {"package_path", s.robot.package_path},
                {"srs_tolerance_mm", s.robot.srs_tolerance_mm}};
  // The registered name of the solver that ran under each label (its name(), from the registry).
  nlohmann::json names = nlohmann::json::object();
  for (const auto& o : outcomes) names[o.label] = o.solver_name;
  j["solver_names"] = names;
  if (s.spec.scene) j["scene"] = SceneJson(*s.spec.scene, *results.geometry);
  j["solvers"] = SolversJson(results);
  if (s.spec.simulate) {
    j["simulation_settings"] = SimulationSettingsJson(*s.spec.simulate);
    nlohmann::json sim = nlohmann::json::object();
    for (const auto& o : outcomes) {
      if (o.simulation) sim[o.label] = SimulationJson(*o.simulation);
    }
    j["simulation"] = sim;
  }
  WriteFileAtomically((dir / "metrics.json").string(), j.dump(2) + "\n");
  if (s.plots) {
    PlotSpec spec;
    spec.title = s.run_name.empty() ? s.name : s.run_name;
    for (const auto& o : outcomes) spec.labels.push_back(o.label);
    spec.num_joints = s.model->num_joints();
    spec.closed = path.closed;
    spec.tip_height = std::holds_alternative<planner::ScrewTask>(s.spec.task);
    spec.scene = s.spec.scene.has_value();
    if (s.spec.scene) spec.clearance_margin_m = s.spec.scene->world.clearance_margin_m;
    spec.simulation = s.spec.simulate.has_value();
    WriteFileAtomically((dir / "plots.gp").string(), PlotScript(spec));
  }
  return j;
}

}  // namespace

int RunScenario(const RunArgs& args) {
  LoadOptions load;
  load.set = args.set;
  load.solvers = SplitSolverLabels(args.solvers);
  load.simulate = args.simulate;
  const ScenarioPlan plan = LoadScenarioPlan(args.scenario, load);
  if (!plan.sweep && plan.runs.front().plan) return RunPlanScenario(plan.runs.front(), args);
  for (const Scenario& s : plan.runs) {
    if (s.plan) throw ScenarioError(s.file + ": task.kind: a sweep cannot run plan scenarios");
  }
  const std::string out = args.out.empty() ? (fs::path("results") / plan.name).string() : args.out;
  StagedDirectory staged(out, args.force);
  const bool show_progress = !args.quiet && ::isatty(STDERR_FILENO);
  const std::string machine = MachineDescription();

  std::vector<planner::RunResults> results;
  nlohmann::json sweep_runs = nlohmann::json::array();
  std::vector<fs::path> plot_dirs;
  std::vector<fs::path> run_dirs;
  for (const Scenario& s : plan.runs) {
    results.push_back(Solve(s, show_progress));
    const fs::path dir = plan.sweep ? staged.path() / s.run_name : staged.path();
    nlohmann::json metrics = WriteRun(s, results.back(), dir, machine);
    if (s.plots) plot_dirs.push_back(dir);
    run_dirs.push_back(dir);
    if (plan.sweep) {
      sweep_runs.push_back({{"dir", s.run_name},
                            {"scenario", s.name},
                            {"position_tolerance_m", s.spec.ik.position_tolerance_m},
                            {"solvers", metrics["solvers"]}});
    }
  }
  if (plan.sweep) {
    nlohmann::json j;
    j["scenario"] = plan.name;
    j["file"] = plan.file;
    j["machine"] = machine;
    j["runs"] = sweep_runs;
    WriteFileAtomically((staged.path() / "sweep.json").string(), j.dump(2) + "\n");
  }

  std::vector<std::string> warnings;
  for (const auto& dir : plot_dirs) {
    const PlotRun p = RunGnuplot(dir);
    if (!p.ok) {
      const std::string where = plan.sweep ? " (" + dir.filename().string() + ")" : "";
      warnings.push_back(p.message + (p.ran ? where : ""));
      if (!p.ran) break;  // not installed: one warning is enough
    }
  }
  // report.html last, so that it inlines the plots; a report that cannot be made does not fail the run.
  for (const auto& dir : run_dirs) {
    try {
      WriteReport(dir);
    } catch (const std::exception& e) {
      warnings.push_back(std::string("no report.html: ") + e.what());
    }
  }
  staged.Commit();

  std::printf("scenario %s (%s)\n", plan.name.c_str(), plan.file.c_str());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const Scenario& s = plan.runs[i];
    const std::string name = s.run_name.empty() ? s.name : s.run_name;
    PrintTable(name + ": " + Describe(s, results[i].path), results[i].solvers);
    PrintClearanceTable(results[i]);
    PrintSimulationTable(results[i]);
  }
  std::printf("results: %s\n", staged.target().string().c_str());
  for (const auto& w : warnings) std::fprintf(stderr, "srsplan: warning: %s\n", w.c_str());
  return 0;
}

}  // namespace srsplan::app
