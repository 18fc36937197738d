#include "app/run_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/interrupt.h"
#include "app/report.h"
#include "ik/statistics.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/results_writer.h"
#include "planner/scenario/scenario_loader.h"
#include "planner/scenario/scenario_run.h"
#include "planner/scenario/srs_approximation.h"
#include "planner/scenario/staged_directory.h"
#include "planner/screw_sequence.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, running, results files

namespace fs = std::filesystem;

namespace {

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
    if (!o.clearance) {  // a plan that found no path
      std::printf("  %-16s %13s %15s %10s %14s  %s\n", o.label.c_str(), "-", "-", "-", "-", "no path to check");
      continue;
    }
    const TrajectoryClearance& c = *o.clearance;
    std::string note;
    if (c.first_collision) {
      note = "point " + std::to_string(c.first_collision->point) + (c.first_collision->between ? " (between points)" : "") +
             ": " + c.first_collision->link + " / " + c.first_collision->obstacle;
    }
    if (o.start_motion && o.start_motion->status == MotionStatus::kCollision) {
      const auto [link, other] = planner::CollidingPair(results, o.start_motion->at);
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
  std::printf(
      "  physics (Bullet): bolt depth against commanded, slip, penetration, seating, grip, pad overload, tracking, "
      "contacts, speed:\n");
  std::printf("  %-16s %-10s %9s %9s %10s %9s %6s %7s %8s %10s %9s %8s %9s\n", "solver", "status", "depth_mm", "cmd_mm",
              "slip_deg", "pen_mm", "seated", "grip_N", "over_N", "track_rad", "contacts", "us/step", "x_realtime");
  for (const auto& o : results.solvers) {
    if (!o.simulation) continue;
    const planner::ScrewSimulationResult& r = *o.simulation;
    std::printf("  %-16s %-10s %9.4f %9.4f %10.3f %9.4f %6s %7.2f %8.2f %10.2e %9zu %8.1f %9.2f\n", o.label.c_str(),
                planner::to_string(r.status), 1e3 * r.depth_m, 1e3 * r.commanded_depth_m, r.max_slip_deg_per_stroke,
                1e3 * r.max_penetration_m, r.seated ? "yes" : "no", r.max_grip_force_n, r.max_pad_overload_n,
                r.max_tracking_error_rad, r.robot_scene_contacts.size(), r.us_per_step, r.real_time_factor);
    for (const auto& c : r.robot_scene_contacts) {
      std::printf("  %-16s   contact %s / %s from %.3f to %.3f s, depth %.4f mm, force %.1f N\n", "", c.robot_link.c_str(),
                  c.obstacle.c_str(), c.begin_s, c.end_s, 1e3 * c.max_depth_m, c.max_force_n);
    }
  }
}

double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return Percentile(v, p);
}

void PrintPlanTable(const Scenario& s, const planner::RunResults& results) {
  const planner::PlanRequest& request = s.spec.plan->request;
  std::printf("%s: plan, %s, seed %u, tolerance %g\n", s.name.c_str(), request.planner.c_str(), request.seed,
              request.constraint.tolerance);
  std::printf("  %-15s %-12s %10s %7s %10s %11s %10s %12s %10s\n", "projection", "status", "plan_s", "states",
              "max_|F|", "min_clear_m", "elbow_rad", "proj_med_us", "joint_rad");
  for (const auto& o : results.solvers) {
    const planner::PlanResult& r = o.plan->result;
    std::printf("  %-15s %-12s %10.4f %7zu %10.2e %11.4f %10.3f %12.2f %10.3f\n", o.label.c_str(),
                planner::to_string(r.status), r.timings.planning_s, r.path.size(), r.max_violation,
                r.solved() ? r.min_clearance_m : 0.0, r.elbow_travel_rad,
                r.projection.call_us.empty() ? 0.0 : Quantile(r.projection.call_us, 0.5), r.joint_length_rad);
  }
}

}  // namespace

int RunScenario(const RunArgs& args) {
  RunRequest request;
  request.scenario = args.scenario;
  request.solvers = SplitSolverLabels(args.solvers);
  request.set = args.set;
  request.simulate = args.simulate;
  request.force = args.force;
  request.progress = !args.quiet && ::isatty(STDERR_FILENO);
  request.command_line = args.command_line;
  request.cancel = InterruptFlag();
  request.stop_if_cancelled = ThrowIfInterrupted;
  request.around_commit = [](const std::function<void()>& commit) {
    const HeldInterrupts held;  // no second signal between the commit's renames
    commit();
  };
  ScenarioPlan loaded = LoadScenarioPlan(args.scenario, ToLoadOptions(request));
  ThrowIfInterrupted();
  request.out = args.out.empty() ? (fs::path("results") / loaded.name).string() : args.out;
  // report.html last, so that it inlines the plots; a report that cannot be made does not fail the run.
  request.finish_folder = WriteRunReport;
  const RunOutput run = RunPlan(std::move(loaded), request);
  const ScenarioPlan& plan = run.plan;
  const std::vector<planner::RunResults>& results = run.results;

  std::printf("scenario %s (%s)\n", plan.name.c_str(), plan.file.c_str());
  bool unsolved_plan = false;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const Scenario& s = plan.runs[i];
    if (s.spec.plan) {
      PrintPlanTable(s, results[i]);
      unsolved_plan = unsolved_plan || planner::NoPlanSolved(results[i]);
    } else {
      const std::string name = s.run_name.empty() ? s.name : s.run_name;
      SrsSolverLabels srs_labels;
      if (const auto srs = RunSrsStructure(s, &srs_labels)) {
        for (const auto& line : SrsToleranceLines(*srs, s.robot.srs_tolerance_mm, s.spec.ik.position_tolerance_m,
                                                  srs_labels)) {
          std::printf("%s\n", line.c_str());
        }
      }
      PrintTable(name + ": " + Describe(s, results[i].path), results[i].solvers);
    }
    PrintClearanceTable(results[i]);
    PrintSimulationTable(results[i]);
  }
  std::printf("results: %s\n", run.folder.c_str());
  for (const auto& w : run.warnings) std::fprintf(stderr, "srsplan: warning: %s\n", w.c_str());
  if (unsolved_plan) {
    std::fprintf(stderr, "srsplan: no projection found a path (results written: see metrics.json's status and message)\n");
    return kExitNotSolved;
  }
  return 0;
}

}  // namespace srsplan::app
