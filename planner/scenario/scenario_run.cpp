#include "planner/scenario/scenario_run.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "planner/cancel.h"
#include "planner/scenario/gnuplot_plots.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/results_writer.h"
#include "planner/scenario/run_inputs.h"
#include "planner/scenario/staged_directory.h"

namespace srsplan::scenario {

namespace fs = std::filesystem;

namespace {

planner::RunProgress Progress(const Scenario& s, bool show) {
  if (!show) return {};
  const std::string run = s.run_name.empty() ? s.name : s.run_name;
  return [run](const std::string& step, const std::string& label, int done, int total) {
    const int every = std::max(1, total / 200);
    if (done % every == 0 || done == total) {
      std::fprintf(stderr, "\r  %s  %-9s %-16s %7d / %d", run.c_str(), step.c_str(), label.c_str(), done, total);
      if (done == total) std::fprintf(stderr, "\r\033[K");
      std::fflush(stderr);
    }
  };
}

// A warning that names the staging folder names the results folder it became.
std::string InTarget(std::string message, const StagedDirectory& staged) {
  const std::string from = staged.path().string(), to = staged.target().string();
  for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
    message.replace(at, from.size(), to);
  }
  return message;
}

}  // namespace

planner::RunResults Execute(const Scenario& s, const planner::RunProgress& progress) {
  try {
    return planner::RunPipeline(s.spec, progress);
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file, e.field(), e.what());
  }
}

LoadOptions ToLoadOptions(const RunRequest& request) {
  LoadOptions load;
  load.set = request.set;
  load.solvers = request.solvers;
  load.simulate = request.simulate;
  return load;
}

RunOutput RunPlan(ScenarioPlan plan, const RunRequest& request) {
  RunOutput out;
  out.plan = std::move(plan);
  for (Scenario& s : out.plan.runs) s.spec.cancel = request.cancel;
  const ScenarioPlan& p = out.plan;
  const auto stop_if_cancelled = [&] {
    if (!planner::CancelRequested(request.cancel)) return;
    if (request.stop_if_cancelled) request.stop_if_cancelled();
    throw std::runtime_error("the run was cancelled");
  };
  stop_if_cancelled();
  // An existing folder is refused here, before any solving or planning: one without srsplan's marker, or
  // one that is or holds an input of this run (RunInputs).
  std::optional<StagedDirectory> staged;
  if (!request.out.empty()) {
    staged.emplace(request.out, request.force, RunInputs(p), request.command_line, request.force_option);
  }
  const std::string machine = MachineDescription();

  std::vector<nlohmann::json> metrics;
  std::vector<fs::path> run_dirs;
  for (const Scenario& s : p.runs) {
    out.results.push_back(Execute(s, Progress(s, request.progress)));
    if (out.results.back().cancelled) stop_if_cancelled();  // partial: nothing of it is written
    stop_if_cancelled();
    if (staged) {
      const fs::path dir = p.sweep ? staged->path() / s.run_name : staged->path();
      metrics.push_back(WriteRunFiles(s, out.results.back(), dir, machine));
      run_dirs.push_back(dir);
    } else {
      metrics.push_back(RunMetricsJson(s, out.results.back(), machine));
    }
  }
  out.json = p.sweep ? SweepJson(p, metrics, machine) : metrics.front();
  if (!staged) return out;
  if (p.sweep) WriteSweepFile(p, metrics, staged->path(), machine);

  for (const auto& dir : run_dirs) {
    if (!fs::exists(dir / "plots.gp")) continue;  // outputs.plots: false, or a plan without a path
    const PlotRun plot = RunGnuplot(dir);
    if (!plot.ok) {
      const std::string where = p.sweep ? " (" + dir.filename().string() + ")" : "";
      out.warnings.push_back(plot.message + (plot.ran ? where : ""));
      if (!plot.ran) break;  // not installed: one warning is enough
    }
  }
  if (request.finish_folder) {
    for (std::size_t i = 0; i < run_dirs.size(); ++i) {
      try {
        request.finish_folder(run_dirs[i], out.results[i]);
      } catch (const std::exception& e) {
        out.warnings.push_back(e.what());
      }
    }
  }
  stop_if_cancelled();  // gnuplot and the reports take a while: the last point to stop before the commit
  if (request.around_commit) {
    request.around_commit([&] { staged->Commit(); });
  } else {
    staged->Commit();
  }
  for (auto& w : out.warnings) w = InTarget(w, *staged);
  out.folder = staged->target().string();
  return out;
}

RunOutput RunScenarioFile(const RunRequest& request) {
  return RunPlan(LoadScenarioPlan(request.scenario, ToLoadOptions(request)), request);
}

}  // namespace srsplan::scenario
