#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ik/ik_solver.h"

namespace srsplan {

/** Initial joints given to every solver: all zero, the middle of each range, or random in the limits. */
enum class SeedPolicy { kZeros, kMid, kRandom };
const char* to_string(SeedPolicy policy);

/** The experiment of `srsplan bench ik`. */
struct IkBenchmarkConfig {
  int samples{10000};
  /** Strict acceptance: position error (m) and rotation angle (rad) both at most tol. */
  double tol{1e-5};
  std::uint64_t seed{42};
  SeedPolicy seed_policy{SeedPolicy::kZeros};
  /** Passed to every solver; its tolerances are set to tol. */
  IkOptions options;
  /** Called after each solver finishes a sample (for progress display); may be empty. */
  std::function<void(const std::string& solver, int done, int total)> progress;
  /** Called after every solve, outside the timed region, with the solver's workspace (for per-solver
   *  counters such as SrsSolver::Stats), the target and the result; may be empty. */
  std::function<void(const IkSolver& solver, const IkWorkspace& workspace, const Eigen::Isometry3d& target,
                     const IkResult& result)>
      observe;
  /** Cancellation hook (planner/cancel.h), checked before every solve; null = never. */
  const std::atomic<bool>* cancel{nullptr};
};

/** Figures of one solver over all samples. Times include failures. */
struct SolverBenchmark {
  std::string name;
  int samples{0};
  int strict_solved{0};  ///< passed the independent FK re-check (errors <= tol, inside the limits)
  int own_solved{0};     ///< the solver said kSolved
  double mean_us{0}, median_us{0}, p99_us{0}, max_us{0};
  double mean_iterations{0};
  std::vector<std::pair<IkStatus, int>> status_counts;
  double solve_rate() const { return samples ? static_cast<double>(strict_solved) / samples : 0.0; }
  double own_success_rate() const { return samples ? static_cast<double>(own_solved) / samples : 0.0; }
};

struct IkBenchmarkReport {
  int samples{0};
  double tol{0};
  /** Mean time of one forward-kinematics call of the model (the floor any solver pays at least once). */
  double fk_us{0};
  std::vector<SolverBenchmark> solvers;
  /** The config's cancel flag stopped the run: the figures are partial and must not be reported. */
  bool cancelled{false};
};

/** Samples `samples` joint vectors uniformly inside the limits (seeded), takes their FK as targets and
 *  has every solver solve every target from the seed policy's initial joints. Continuous joints are
 *  sampled in [-pi, pi]. */
IkBenchmarkReport RunIkBenchmark(const RobotModel& model, const std::vector<const IkSolver*>& solvers,
                                 const IkBenchmarkConfig& config);

}  // namespace srsplan
