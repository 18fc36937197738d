#include "app/bench_ik_command.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/interrupt.h"
#include "planner/scenario/atomic_file.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/srs_approximation.h"
#include "ik/solver_registry.h"
#include "bench/ik_benchmark.h"
#include "ik/srs_solver.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

namespace {

SeedPolicy ParseSeedPolicy(const std::string& s) {
  if (s == "zeros") return SeedPolicy::kZeros;
  if (s == "mid") return SeedPolicy::kMid;
  if (s == "random") return SeedPolicy::kRandom;
  throw std::invalid_argument("--seed-policy: expected zeros, mid or random, got '" + s + "'");
}

}  // namespace

int RunBenchIk(const BenchIkArgs& args) {
  if (args.samples <= 0) throw std::invalid_argument("--samples: expected a positive number");
  if (!(args.tol > 0)) throw std::invalid_argument("--tol: expected a positive number");
  if (args.srs_refine != "auto" && args.srs_refine != "on" && args.srs_refine != "off") {
    throw std::invalid_argument("--srs-refine: expected auto, on or off, got '" + args.srs_refine + "'");
  }
  const RobotModel model = LoadRobot(args.robot);
  const auto names = args.solvers.empty() ? DefaultBenchmarkSolvers() : ParseSolverList(args.solvers);
  std::vector<std::unique_ptr<IkSolver>> solvers;
  std::vector<const IkSolver*> pointers;
  for (const auto& name : names) {
    SolverConfig config;
    config.name = name;
    config.srs.structure_tolerance_m = 1e-3 * args.robot.srs_tolerance_mm;
    if (args.srs_refine != "auto") config.srs.refine_on_model = args.srs_refine == "on";
    try {
      solvers.push_back(MakeSolver(config, model));
    } catch (const ModelError& e) {
      throw ModelError(std::string(e.what()) + RobotAdvice(e.kind(), RobotArgsContext::kCommandLine), e.kind());
    }
    pointers.push_back(solvers.back().get());
  }
  // The SRS idealisation of this arm at the tolerance in use, and which SRS solvers refine.
  std::optional<SrsStructure> srs;
  try {
    srs = ExtractSrsStructure(model, 1e-3 * args.robot.srs_tolerance_mm);
  } catch (const ModelError&) {
  }
  SrsSolverLabels srs_labels;
  for (const IkSolver* s : pointers) {
    if (const auto* srs_solver = dynamic_cast<const SrsSolver*>(s)) {
      (srs_solver->refines_on_model() ? srs_labels.refined : srs_labels.unrefined).push_back(s->name());
    }
  }

  IkBenchmarkConfig config;
  config.samples = args.samples;
  config.tol = args.tol;
  config.seed = args.seed;
  config.seed_policy = ParseSeedPolicy(args.seed_policy);
  if (args.max_iterations > 0) config.options.max_iterations = args.max_iterations;
  if (args.timeout_ms > 0) config.options.timeout_s = args.timeout_ms * 1e-3;
  const bool show_progress = !args.quiet && ::isatty(STDERR_FILENO);
  if (show_progress) {
    config.progress = [](const std::string& solver, int done, int total) {
      if (done % 250 == 0 || done == total) {
        std::fprintf(stderr, "\r%-8s %6d / %d%s", solver.c_str(), done, total, done == total ? "\n" : "");
      }
    };
  }
  // Where the SRS IK's time goes: counters of h and g per solver (issue 3's profile).
  struct SrsProfile {
    long solves{0}, h_iterations{0}, candidates{0}, accepted{0}, slsqp{0}, attempts{0};
    long refined{0}, refine_steps{0};
    int refine_steps_max{0};
    std::vector<int> h_its;
    std::map<int, long> cases;
  };
  std::map<std::string, SrsProfile> profiles;
  config.observe = [&profiles](const IkSolver& solver, const IkWorkspace& ws, const Eigen::Isometry3d&,
                                   const IkResult&) {
    if (!dynamic_cast<const SrsSolver*>(&solver)) return;
    const SrsSolveStats& st = SrsSolver::Stats(ws);
    SrsProfile& p = profiles[solver.name()];
    ++p.solves;
    p.h_iterations += st.h_iterations;
    p.h_its.push_back(st.h_iterations);
    p.candidates += st.candidates;
    p.accepted += st.accepted;
    p.slsqp += st.slsqp_calls;
    p.attempts += st.q0_attempts;
    ++p.cases[st.g_case];
    if (st.refined) {
      ++p.refined;
      p.refine_steps += st.refine_steps;
      p.refine_steps_max = std::max(p.refine_steps_max, st.refine_steps);
    }
  };
  config.cancel = InterruptFlag();
  const IkBenchmarkReport report = RunIkBenchmark(model, pointers, config);
  if (report.cancelled) throw Interrupted{};
  const std::string machine = MachineDescription();

  std::printf("machine: %s\n", machine.c_str());
  std::printf("robot: %s (%s), %d joints, tip '%s'\n", model.name().c_str(), model.source_name().c_str(),
              model.num_joints(), model.tip_link().c_str());
  std::printf("samples %d, tol %g (position m and rotation rad), seeds %s, rng seed %llu\n", report.samples,
              report.tol, to_string(config.seed_policy), args.seed);
  if (srs) {
    for (const auto& line : SrsToleranceLines(*srs, args.robot.srs_tolerance_mm, args.tol, srs_labels)) {
      std::printf("%s\n", line.c_str());
    }
  }
  std::printf("FK floor: %.3f us per call\n", report.fk_us);
  int width = 6;
  for (const auto& s : report.solvers) width = std::max(width, static_cast<int>(s.name.size()));
  std::printf("%-*s %10s %10s %10s %10s %10s %10s %9s\n", width, "solver", "solve_rate", "own_rate", "mean_us",
              "median_us", "p99_us", "max_us", "mean_it");
  for (const auto& s : report.solvers) {
    std::printf("%-*s %9.2f%% %9.2f%% %10.2f %10.2f %10.2f %10.2f %9.1f\n", width, s.name.c_str(),
                100 * s.solve_rate(), 100 * s.own_success_rate(), s.mean_us, s.median_us, s.p99_us, s.max_us,
                s.mean_iterations);
  }

  for (auto& [name, p] : profiles) {
    std::sort(p.h_its.begin(), p.h_its.end());
    const auto n = static_cast<double>(std::max(1L, p.solves));
    std::printf("%s profile: h iterations mean %.1f median %d p99 %d max %d; g candidates mean %.2f, in E %.2f; "
                "SLSQP runs %ld; q0 attempts mean %.3f; cases", name.c_str(), p.h_iterations / n,
                p.h_its[p.h_its.size() / 2], p.h_its[static_cast<std::size_t>(0.99 * (p.h_its.size() - 1))],
                p.h_its.back(), p.candidates / n, p.accepted / n, p.slsqp, p.attempts / n);
    for (const auto& [c, k] : p.cases) std::printf(" %d:%ld", c, k);
    if (p.refined > 0) {
      std::printf("; refined on the URDF's kinematics %ld, Newton steps mean %.2f max %d", p.refined,
                  static_cast<double>(p.refine_steps) / static_cast<double>(p.refined), p.refine_steps_max);
    }
    std::printf("\n");
  }

  if (!args.json_path.empty()) {
    nlohmann::json j;
    j["machine"] = machine;
    j["robot"] = model.source_name();
    j["srs_tolerance_mm"] = args.robot.srs_tolerance_mm;
    if (srs) AddSrsToleranceJson(*srs, args.tol, srs_labels, &j);
    j["samples"] = report.samples;
    j["tol"] = report.tol;
    j["seed"] = args.seed;
    j["seed_policy"] = to_string(config.seed_policy);
    j["fk_us"] = report.fk_us;
    j["solvers"] = nlohmann::json::array();
    for (const auto& s : report.solvers) {
      nlohmann::json statuses = nlohmann::json::object();
      for (const auto& [status, count] : s.status_counts) statuses[to_string(status)] = count;
      j["solvers"].push_back({{"name", s.name},
                              {"solve_rate", s.solve_rate()},
                              {"own_success_rate", s.own_success_rate()},
                              {"mean_us", s.mean_us},
                              {"median_us", s.median_us},
                              {"p99_us", s.p99_us},
                              {"max_us", s.max_us},
                              {"mean_iterations", s.mean_iterations},
                              {"statuses", statuses}});
    }
    WriteFileAtomically(args.json_path, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace srsplan::app
