// srsplan: repeatable, collision-aware motion of 7-DOF SRS arms. Maps errors to exit codes:
// 0 success, 1 bad input (file, field or option), 2 usage, 3 internal error, 4 a plan whose every
// projection found no path (its results are written), 130 / 143 interrupted by SIGINT / SIGTERM
// (app/interrupt.h).
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/bench_clearance_command.h"
#include "app/bench_ik_command.h"
#include "app/interrupt.h"
#include "app/model_command.h"
#include "app/bench_plan_command.h"
#include "app/report.h"
#include "app/run_command.h"
#include "planner/scenario/results_marker.h"
#include "planner/scenario/scenario_loader.h"
#include "ik/solver_registry.h"
#include "ik/robot_model.h"
#include "planner/value_range.h"

namespace {

// A flag checked against the range of the scenario key it stands for (the same message).
CLI::Validator InRange(const srsplan::planner::ValueRange& range) {
  return CLI::Validator(
      [&range](std::string& text) {
        const auto parsed = range.Parse(text);
        return parsed.value ? std::string() : parsed.error;
      },
      range.Text());
}

void AddRobotOptions(CLI::App* cmd, srsplan::scenario::RobotArgs* robot) {
  cmd->add_option("--urdf", robot->urdf, "Robot URDF (default: the bundled LBR iiwa 14 R820)");
  cmd->add_option("--base", robot->base_link, "Base link of the chain (default: the URDF's root)");
  cmd->add_option("--tip", robot->tip_link, "Tip link of the chain (default: the single leaf)");
  cmd->add_option("--package-path", robot->package_path,
                  "Colon-separated folders for package:// URIs, searched before ROS_PACKAGE_PATH");
  cmd->add_option("--srs-tolerance-mm", robot->srs_tolerance_mm,
                  "How far axes that must meet may miss each other for the arm to count as SRS (mm)")
      ->check(InRange(srsplan::planner::kSrsToleranceMmRange))
      ->capture_default_str();
}

std::string DefaultList() {
  std::string out;
  for (const auto& name : srsplan::DefaultBenchmarkSolvers()) out += (out.empty() ? "" : ",") + name;
  return out;
}

}  // namespace

// The exit code of an interrupted command, with a line saying what is left.
int ExitInterrupted(bool finished) {
  std::fprintf(stderr, "srsplan: interrupted (%s) %s\n", srsplan::app::InterruptSignalName(),
               finished ? "after the command had finished: its output is complete"
                        : "and stopped: nothing of this run is left, earlier results are untouched");
  return srsplan::app::InterruptExitCode();
}

int main(int argc, char** argv) {
  srsplan::app::InstallInterruptHandlers();
  CLI::App app{"srsplan: repeatable, collision-aware motion of 7-DOF SRS arms"};
  app.require_subcommand(1);

  CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  srsplan::app::BenchIkArgs bench_ik;
  CLI::App* bench_ik_cmd = bench->add_subcommand("ik", "IK solve rate and time on random reachable targets");
  AddRobotOptions(bench_ik_cmd, &bench_ik.robot);
  bench_ik_cmd->add_option("--samples", bench_ik.samples, "Number of random targets")->capture_default_str();
  bench_ik_cmd->add_option("--tol", bench_ik.tol, "Strict tolerance: position (m) and rotation (rad)")
      ->capture_default_str();
  bench_ik_cmd->add_option("--seed", bench_ik.seed, "Random seed of the targets")->capture_default_str();
  bench_ik_cmd->add_option("--solvers", bench_ik.solvers,
                           "Comma-separated solvers: " + srsplan::SolverNameList() + " (default: " +
                               DefaultList() + ")");
  bench_ik_cmd->add_option("--seed-policy", bench_ik.seed_policy, "Initial joints: zeros, mid or random")
      ->check(CLI::IsMember({"zeros", "mid", "random"}))
      ->capture_default_str();
  bench_ik_cmd->add_option("--json", bench_ik.json_path, "Also write the figures as JSON to this file");
  bench_ik_cmd->add_option("--max-iterations", bench_ik.max_iterations, "Iteration cap (default: per solver)");
  bench_ik_cmd->add_option("--timeout-ms", bench_ik.timeout_ms, "Time budget per solve (default: per solver)");
  bench_ik_cmd->add_option("--srs-refine", bench_ik.srs_refine,
                           "SRS solvers refine on the URDF's kinematics: auto (on for an arm SRS only within "
                           "--srs-tolerance-mm), on or off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  bench_ik_cmd->add_flag("--quiet", bench_ik.quiet, "No progress display");

  srsplan::app::BenchClearanceArgs bench_clearance;
  CLI::App* bench_clearance_cmd =
      bench->add_subcommand("clearance", "Each solver's path in random obstacle scenes around a scenario's task");
  bench_clearance_cmd->add_option("scenario", bench_clearance.scenario, "Scenario file (YAML; not with --merge)");
  bench_clearance_cmd->add_option("--random-obstacles", bench_clearance.scenes, "Random scenes (placements)")
      ->capture_default_str();
  bench_clearance_cmd->add_option("--obstacles-per-scene", bench_clearance.obstacles_per_scene,
                                  "Random obstacles in each scene")
      ->capture_default_str();
  bench_clearance_cmd->add_option("--seed", bench_clearance.seed, "Seed of the placements")->capture_default_str();
  bench_clearance_cmd->add_option("--first-scene", bench_clearance.first_scene,
                                  "Measure scenes FIRST.. of the seed's sequence: a part of a larger run (see --merge)")
      ->capture_default_str();
  bench_clearance_cmd->add_option("--merge", bench_clearance.merge,
                                  "Merge the --json files of parts (--first-scene runs) into the whole run's table")
      ->allow_extra_args(false);
  bench_clearance_cmd->add_option("--solvers", bench_clearance.solvers, "Comma-separated solver labels (default: the file's)");
  bench_clearance_cmd->add_option("--set", bench_clearance.set, "Override a scenario field, FIELD=VALUE in YAML; repeatable")
      ->allow_extra_args(false);
  bench_clearance_cmd->add_option("--json", bench_clearance.json_path, "Also write the figures as JSON to this file");
  bench_clearance_cmd->add_flag("--query-speed", bench_clearance.query_speed,
                                "Also time the clearance queries per configuration (10 random obstacles)");
  bench_clearance_cmd->add_flag("--quiet", bench_clearance.quiet, "No progress display");

  srsplan::app::BenchPlanArgs bench_plan;
  CLI::App* bench_plan_cmd = bench->add_subcommand(
      "plan", "A plan scenario's request, N seeded runs per planner x space (success, times, length, |F|)");
  bench_plan_cmd->add_option("scenario", bench_plan.scenario, "Scenario file with task kind plan")->required();
  bench_plan_cmd->add_option("--runs", bench_plan.runs, "Seeded runs per cell")->capture_default_str();
  bench_plan_cmd->add_option("--rrtconnect-runs", bench_plan.rrtconnect_runs, "RRTConnect's runs (default: --runs)");
  bench_plan_cmd->add_option("--projections", bench_plan.projections,
                             "Comma-separated projections, or all (default: the file's task.projections)");
  bench_plan_cmd->add_option("--planners", bench_plan.planners,
                             "Comma-separated OMPL planners, or all (the feasibility planners and AITstar; default: the file's task.planner)");
  bench_plan_cmd->add_option("--time-limit", bench_plan.time_limit_s,
                             "Time limit per run in s (default: the file's task.time_limit_s)");
  bench_plan_cmd->add_option("--set", bench_plan.set, "Override a scenario field, FIELD=VALUE in YAML; repeatable")
      ->allow_extra_args(false);
  bench_plan_cmd->add_option("--json", bench_plan.json_path, "Also write the figures as JSON to this file");
  bench_plan_cmd->add_option("--optimal-times", bench_plan.optimal_times,
                             "Comma-separated budgets (s) of the optimal planner, one cell each (default: --time-limit)");
  bench_plan_cmd->add_option("--out", bench_plan.out,
                             "Results folder: tables (text, CSV), every run, JSON, OMPL log, box plots");
  bench_plan_cmd->add_flag("--force", bench_plan.force, "Replace an existing results folder");
  bench_plan_cmd->add_option("--ompl-log", bench_plan.ompl_log,
                             "Also write the runs in OMPL's benchmark log format (ompl_benchmark_statistics.py, Planner Arena)");
  bench_plan_cmd->add_flag("--quiet", bench_plan.quiet, "No progress display");

  srsplan::app::RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario file: a repetitive path with every solver, or a plan");
  run_cmd->add_option("scenario", run.scenario, "Scenario file (YAML; see scenarios/)")->required();
  run_cmd->add_option("--out", run.out, "Results folder (default: results/<scenario name>)");
  run_cmd->add_option("--solvers", run.solvers, "Comma-separated solver labels (default: the file's)");
  run_cmd->add_option("--set", run.set, "Override a scenario field, FIELD=VALUE in YAML (e.g. task.cycles=2); repeatable")
      ->allow_extra_args(false);
  run_cmd->add_flag("--force", run.force, "Replace an existing results folder (only once the run succeeded)");
  run_cmd->add_flag("--quiet", run.quiet, "No progress display");
  run_cmd->add_flag("--simulate", run.simulate,
                    "Play every solver's trajectory in the Bullet world (screw tasks; the file's simulate: section)");

  srsplan::app::ModelArgs model;
  CLI::App* model_cmd = app.add_subcommand("model", "Print a robot description: chain, SRS check, meshes");
  model_cmd->add_option("urdf", model.robot.urdf, "The robot's URDF")->required();
  model_cmd->add_option("--base", model.robot.base_link, "Base link of the chain (default: the URDF's root)");
  model_cmd->add_option("--tip", model.robot.tip_link, "Tip link of the chain (default: the single leaf)");
  model_cmd->add_option("--package-path", model.robot.package_path,
                        "Colon-separated folders for package:// URIs, searched before ROS_PACKAGE_PATH");
  model_cmd->add_option("--srs-tolerance-mm", model.robot.srs_tolerance_mm,
                        "How far axes that must meet may miss each other for the arm to count as SRS (mm)")
      ->check(InRange(srsplan::planner::kSrsToleranceMmRange))
      ->capture_default_str();
  model_cmd->add_option("--json", model.json_path, "Write the report as JSON to this file (- for standard output)");

  std::string report_dir;
  CLI::App* report_cmd = app.add_subcommand("report", "Write report.html (summary, plots, 3D replay) from a results folder");
  report_cmd->add_option("results_dir", report_dir, "Results folder of srsplan run (or of a sweep)")->required();

  CLI::App* reference_cmd = app.add_subcommand("reference", "Print the scenario file reference (every field, its default)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  run.command_line = srsplan::scenario::QuotedCommandLine(argc, argv);
  try {
    int code = 0;
    if (bench_ik_cmd->parsed()) code = srsplan::app::RunBenchIk(bench_ik);
    if (bench_clearance_cmd->parsed()) code = srsplan::app::RunBenchClearance(bench_clearance);
    if (bench_plan_cmd->parsed()) code = srsplan::app::RunBenchPlan(bench_plan);
    if (run_cmd->parsed()) code = srsplan::app::RunScenario(run);
    if (model_cmd->parsed()) code = srsplan::app::RunModel(model);
    if (report_cmd->parsed()) code = srsplan::app::RunReport(report_dir);
    if (reference_cmd->parsed()) std::fputs(srsplan::scenario::ScenarioReferenceMarkdown().c_str(), stdout);
    // A signal that arrived once the results were moved into place (the commit holds signals back).
    if (srsplan::app::InterruptRequested()) return ExitInterrupted(true);
    return code;
  } catch (const srsplan::app::Interrupted&) {
    return ExitInterrupted(false);
  } catch (const srsplan::ModelError& e) {
    std::fprintf(stderr, "srsplan: error: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "srsplan: error: %s\n", e.what());
    return 1;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "srsplan: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srsplan: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
