#pragma once

#include <vector>

#include <Eigen/Core>

#include "ik/ik_solver.h"
#include "ik/solver_registry.h"
#include "planner/cartesian_task.h"
#include "scene/collision_world.h"

namespace srsplan::planner {

/** How `q0: auto` searches the arm's self-motion. */
struct Q0SearchOptions {
  /** Swivel angles tried evenly around the full turn first. */
  int coarse_samples{24};
  /** Then golden-section steps around the best coarse angle (each one path solve). */
  int refine_steps{12};
};

/** What the search found, and what it is compared with. */
struct Q0SearchResult {
  /** The chosen q0 (URDF convention): the best candidate, or the configured q0 when no candidate beat
   *  it (so the search never lowers the path's minimum clearance). */
  Eigen::VectorXd q0;
  /** Swivel of the chosen q0's elbow at the path's first pose (rad); NaN when the configured q0 was
   *  kept. */
  double swivel_rad{0.0};
  bool improved{false};
  /** The path's minimum clearance over its points (capsule model, m) with the chosen q0 and with the
   *  configured one (q0 = 0 unless the scenario gives one). */
  double min_clearance_m{0.0};
  double baseline_min_clearance_m{0.0};
  /** Paths solved and checked. */
  int evaluations{0};
};

/**
 * `q0: auto`: one q0 for the whole path (so the SRS IK's answers still depend on the targets alone and a
 * closed path stays drift-free) that maximises the path's minimum clearance. The candidates are the
 * configurations at the path's first pose whose elbow sits at a swivel angle phi about the
 * shoulder-wrist axis (SrsSolver::InitialStateFromSwivel): first `coarse_samples` angles around the
 * turn, then golden-section steps around the best. A candidate whose path has a point the IK does not
 * solve scores -inf. `config` must be of the SRS family; its q0 is the baseline.
 */
Q0SearchResult SearchQ0ForClearance(const SolverConfig& config, const RobotModel& model, const CartesianPath& path,
                                    const Eigen::VectorXd& theta_init, const IkOptions& ik,
                                    const CollisionWorld& world, const Q0SearchOptions& options = {});

}  // namespace srsplan::planner
