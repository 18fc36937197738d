#include "bench/ik_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include "ik/joint_sampling.h"
#include "ik/kinematics.h"
#include "ik/statistics.h"
#include "planner/cancel.h"

namespace srsplan {
namespace {

using Clock = std::chrono::steady_clock;


}  // namespace

const char* to_string(SeedPolicy policy) {
  switch (policy) {
    case SeedPolicy::kZeros: return "zeros";
    case SeedPolicy::kMid: return "mid";
    case SeedPolicy::kRandom: return "random";
  }
  return "unknown";
}

IkBenchmarkReport RunIkBenchmark(const RobotModel& model, const std::vector<const IkSolver*>& solvers,
                                 const IkBenchmarkConfig& config) {
  const int n = model.num_joints();
  std::mt19937_64 target_rng(config.seed);
  std::mt19937_64 seed_rng(config.seed ^ 0x9E3779B97F4A7C15ULL);
  std::vector<Eigen::Isometry3d> targets;
  std::vector<Eigen::VectorXd> seeds;
  targets.reserve(static_cast<std::size_t>(config.samples));
  seeds.reserve(static_cast<std::size_t>(config.samples));
  const Eigen::VectorXd mid = MidRangeJoints(model);
  for (int s = 0; s < config.samples; ++s) {
    if (planner::CancelRequested(config.cancel)) {
      IkBenchmarkReport cancelled;
      cancelled.cancelled = true;
      return cancelled;
    }
    targets.push_back(ForwardKinematics(model, SampleJointsUniform(model, target_rng)));
    switch (config.seed_policy) {
      case SeedPolicy::kZeros: seeds.push_back(Eigen::VectorXd::Zero(n)); break;
      case SeedPolicy::kMid: seeds.push_back(mid); break;
      case SeedPolicy::kRandom: seeds.push_back(SampleJointsUniform(model, seed_rng)); break;
    }
  }

  IkBenchmarkReport report;
  report.samples = config.samples;
  report.tol = config.tol;

  // FK floor: every target's joints again, timed in one block so clock overhead does not dominate.
  {
    std::mt19937_64 rng(config.seed);
    std::vector<Eigen::VectorXd> qs;
    for (int s = 0; s < config.samples; ++s) qs.push_back(SampleJointsUniform(model, rng));
    double sink = 0.0;
    const int repeats = 5;
    const auto start = Clock::now();
    for (int r = 0; r < repeats && !planner::CancelRequested(config.cancel); ++r) {
      for (const auto& q : qs) sink += ForwardKinematics(model, q).translation().x();
    }
    const double total_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    volatile double keep = sink;  // keeps the FK calls from being optimised away
    (void)keep;
    report.fk_us = total_us / (repeats * std::max(1, config.samples));
  }

  IkOptions options = config.options;
  options.position_tolerance_m = config.tol;
  options.rotation_tolerance_rad = config.tol;
  for (const IkSolver* solver : solvers) {
    SolverBenchmark b;
    b.name = solver->name();
    b.samples = config.samples;
    auto workspace = solver->MakeWorkspace();
    IkResult result;
    std::vector<double> times_us;
    times_us.reserve(static_cast<std::size_t>(config.samples));
    std::map<IkStatus, int> statuses;
    double iterations = 0.0;
    for (int s = 0; s < config.samples; ++s) {
      if (planner::CancelRequested(config.cancel)) {
        report.cancelled = true;
        return report;
      }
      const auto& X = targets[static_cast<std::size_t>(s)];
      const auto start = Clock::now();
      solver->Solve(X, seeds[static_cast<std::size_t>(s)], options, *workspace, &result);
      times_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
      // Independent re-check: the model's own FK, the tolerance, the limits.
      const PoseError e = ComputePoseError(ForwardKinematics(model, result.q), X);
      const bool strict = result.q.size() == n && result.q.allFinite() && e.position_m <= config.tol &&
                          e.rotation_rad <= config.tol && model.WithinLimits(result.q);
      b.strict_solved += strict ? 1 : 0;
      b.own_solved += result.solved() ? 1 : 0;
      ++statuses[result.status];
      iterations += result.iterations;
      if (config.observe) config.observe(*solver, *workspace, X, result);
      if (config.progress) config.progress(b.name, s + 1, config.samples);
    }
    std::sort(times_us.begin(), times_us.end());
    double sum = 0.0;
    for (double t : times_us) sum += t;
    b.mean_us = times_us.empty() ? 0.0 : sum / static_cast<double>(times_us.size());
    b.median_us = Percentile(times_us, 0.5);
    b.p99_us = Percentile(times_us, 0.99);
    b.max_us = times_us.empty() ? 0.0 : times_us.back();
    b.mean_iterations = config.samples ? iterations / config.samples : 0.0;
    for (const auto& [status, count] : statuses) b.status_counts.emplace_back(status, count);
    report.solvers.push_back(std::move(b));
  }
  return report;
}

}  // namespace srsplan
