#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/ik_solver.h"

namespace srsplan {

/** What TRAC-IK returns once it has solutions (Beeson & Ames 2015, and its README's solve types). */
enum class TracIkSolveType {
  kSpeed,     ///< The first solution either side finds; returns at once.
  kDistance,  ///< Runs the whole timeout; the solution with the smallest sum (q_i - theta_init_i)^2.
  kManip1,    ///< Runs the whole timeout; the solution with the largest sqrt(det(J J^T)) (paper Eq. 4).
  kManip2,    ///< Runs the whole timeout; the solution with the largest sigma_min / sigma_max of J.
};

/** Lower-case name ("speed", "distance", "manip1", "manip2"). */
const char* to_string(TracIkSolveType type);

/** TracIkOptions::max_work's default: the work (FK evaluations) of one solve at most. */
constexpr int kTracIkDefaultMaxWork = 50'000;

/** Options of the TRAC-IK baseline, fixed when the solver is made. */
struct TracIkOptions {
  /** Time budget of one solve in s (TRAC-IK's default 5 ms); IkOptions::timeout_s overrides it. */
  double timeout_s{0.005};
  /** TRAC-IK's eps: the largest error allowed on each twist component (m for x, y, z; rad for the
   *  rotation-vector components). Tightened per solve to the IkOptions tolerances, see TracIkSolver. */
  double eps{1e-5};
  /** How the IkOptions tolerances (a position norm and a rotation angle, Eq. 40) tighten eps per axis:
   *  true = min(eps, tolerance / sqrt(3)), the largest per-axis box inside those norms, so kSolved
   *  implies srsplan's strict check passes; false = TRAC-IK's own reading, min(eps, tolerance) per
   *  axis, which lets the Eq. (40) errors of a kSolved answer reach sqrt(3) times the tolerance. */
  bool fit_eps_to_norms{false};
  /** TRAC-IK's per-axis bounds, a twist (vx, vy, vz in m, wx, wy, wz in rad) in the target frame:
   *  a component may deviate by up to max(bound, eps). All 0 (TRAC-IK's default) = exact within eps;
   *  a large rotation bound about z frees the tool's roll. Each must be >= 0. */
  std::array<double, 6> bounds{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  TracIkSolveType solve_type{TracIkSolveType::kSpeed};
  /** Seed of the random restarts. Both generators are re-seeded from it at the start of every solve,
   *  so each solve is reproducible on its own. */
  std::uint64_t seed{0x7AC1C0DEULL};
  /** 1: both sides interleaved in the calling thread (deterministic). 2: the SQP side on one persistent
   *  helper thread owned by the workspace, the Newton side in the calling thread. */
  int workers{2};
  /** Cap on the work of one solve (Newton steps plus SQP objective evaluations, each one FK of the
   *  chain), a budget that does not depend on the machine's speed; the solve ends at the cap or the
   *  timeout, whichever comes first. Within it each attempt of the Newton side runs at most 30 steps and
   *  each of the SQP side at most 100 evaluations before a random restart. The default, 50,000, is far
   *  above the work the default 5 ms budget allows (docs/solvers.md), so it ends a solve only when the
   *  timeout is long or the machine fast. Unset = none
   *  (the timeout alone). IkOptions::max_iterations overrides it. */
  std::optional<int> max_work{kTracIkDefaultMaxWork};
};

class TracIkSolver;
namespace internal {
struct TracIkData;  // immutable internals (KDL chain, limits), defined in trac_ik_solver.cpp
}  // namespace internal

/**
 * Scratch space of TracIkSolver: both sides' KDL and NLopt objects and, with workers = 2, the one
 * helper thread, started when the workspace is made and joined when it is destroyed. One workspace
 * per calling thread; it must not outlive the solver that made it.
 */
class TracIkWorkspace final : public IkWorkspace {
 public:
  ~TracIkWorkspace() override;
  TracIkWorkspace(const TracIkWorkspace&) = delete;
  TracIkWorkspace& operator=(const TracIkWorkspace&) = delete;

  /** The distinct solutions (each within the limits, meeting the own criterion) the last Solve found,
   *  in the order found; the answer of Distance / Manip1 / Manip2 is the best of these. Copies. */
  std::vector<Eigen::VectorXd> found_solutions() const;

 private:
  friend class TracIkSolver;
  struct Impl;
  explicit TracIkWorkspace(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/**
 * The TRAC-IK baseline, rebuilt from its published description (P. Beeson and B. Ames, "TRAC-IK: An
 * open-source library for improved solving of generic inverse kinematics", IEEE-RAS Humanoids 2015),
 * not from its code. Two local solvers race on the same target until one succeeds (Speed) or the time
 * budget ends (the other solve types):
 *  - KDL-RR: Newton iteration q <- clamp(q + J^+(q) e(q)) on orocos-kdl's ChainFkSolverPos_recursive and
 *    ChainIkSolverVel_pinv, with the paper's fix for KDL's false failures: when a step no longer moves
 *    q by 1e-5 rad (a local minimum, or joints stuck at their limits) or an attempt runs 30 steps,
 *    restart from joints drawn uniformly within the limits.
 *  - SQP-SS: NLopt's SLSQP minimising the sum of squares of the 6-component twist error e(q) within
 *    the joint bounds (the paper's best SQP variant), gradient -2 J^T e (exact for all-zero bounds);
 *    restarted from random joints when it converges to a local minimum or runs 100 evaluations.
 * The first attempt of each side starts from theta_init. Every solution either side finds goes into
 * the workspace's found set (duplicates within 1e-4 rad on every joint dropped).
 *
 * Own success criterion (status kSolved), TRAC-IK's: every component of the twist error e, expressed
 * in the target frame, within max(bound_i, eps_i), with per-axis eps_lin on x, y, z and eps_ang on the
 * rotation vector. IkOptions' position_tolerance_m and rotation_tolerance_rad set them: eps_lin =
 * min(eps, position_tolerance_m / sqrt(3)) and eps_ang = min(eps, rotation_tolerance_rad / sqrt(3)),
 * or without the sqrt(3) when TracIkOptions::fit_eps_to_norms is false. srsplan's strict check (the
 * benchmark's FK re-check) bounds the position norm and the rotation angle of Eq. (40) instead: with
 * zero bounds the per-axis box lies inside those norms when fit_eps_to_norms is true (kSolved implies
 * the strict check at the IkOptions tolerances) and reaches sqrt(3) times them when it is false.
 * position_error_m / rotation_error_rad are always those of Eq. (40).
 *
 * IkOptions: timeout_s overrides TracIkOptions::timeout_s (must be > 0); max_iterations, when set,
 * caps the total work of one solve (Newton steps plus SQP objective evaluations) and the solve ends
 * at the cap or the timeout, whichever comes first; `iterations` reports that total. Status kTimeout
 * when nothing was found before the time budget ran out, kNoConvergence when the cap ran out first,
 * kInvalidInput for bad inputs (see ValidateIkInput) or a workspace made by another solver; q is
 * then the iterate with the smallest twist error seen, always inside the limits.
 *
 * Threads and randomness: the solver is immutable and owns no threads; with workers = 2 each
 * workspace owns one helper thread (not one per call), so one solve uses two cores. The convenience
 * IkSolver::Solve overload makes a workspace per call and so starts and joins that thread per call.
 * Random restarts come from two std::mt19937_64 (one per side) re-seeded from TracIkOptions::seed at
 * every solve; with workers = 1 the same inputs give bit-identical answers as long as the timeout
 * does not cut the search (Speed finding a solution, or a max_iterations cap reached first). Several
 * solvers and workspaces may be used at once. The model must outlive the solver. Throws
 * std::invalid_argument for invalid options and ModelError when the model has no URDF KDL can read.
 */
class TracIkSolver final : public IkSolver {
 public:
  explicit TracIkSolver(const RobotModel& model, TracIkOptions options = {});
  ~TracIkSolver() override;

  /** "tracik" for Speed, else "tracik_distance", "tracik_manip1", "tracik_manip2". */
  std::string name() const override;
  const RobotModel& model() const override { return model_; }
  const TracIkOptions& options() const { return options_; }
  std::unique_ptr<IkWorkspace> MakeWorkspace() const override;
  /** The same as MakeWorkspace, typed, for access to the found set. */
  std::unique_ptr<TracIkWorkspace> MakeTracIkWorkspace() const;
  using IkSolver::Solve;
  void Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
             const IkOptions& options, IkWorkspace& workspace, IkResult* result) const override;

 private:
  const RobotModel& model_;
  TracIkOptions options_;
  std::unique_ptr<const internal::TracIkData> data_;
};

}  // namespace srsplan
