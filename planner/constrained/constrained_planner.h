#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"
#include "planner/constrained/srs_chart.h"
#include "planner/constrained/srs_projection.h"
#include "planner/constrained/tool_constraint.h"
#include "scene/collision_world.h"

namespace srsplan::planner {

/** How states are brought onto the constraint manifold. */
enum class Projection {
  kSrs,            ///< ProjectedStateSpace, project() = the SRS IK (SrsProjection), the SRS state sampler
  kNewton,         ///< ProjectedStateSpace with OMPL's own Newton project() at OMPL's tolerance 1e-4
  kNewtonTight,    ///< the same at the constraint's tolerance
  kAtlas,          ///< AtlasStateSpace, OMPL's defaults
  kTangentBundle,  ///< TangentBundleStateSpace, OMPL's defaults
  kSrsChart,       ///< planning in the SRS chart (SrsChart): free task coordinates and swivel, joints by the SRS IK
};
/** "srs", "newton", "newton_tight", "atlas", "tangent_bundle", "srs_chart". */
const char* to_string(Projection projection);
std::optional<Projection> ParseProjection(const std::string& name);
/** Every projection, in the order above. */
const std::vector<Projection>& AllProjections();

/** The OMPL planners offered, by OMPL's names: the feasibility planners, then the optimal one. */
const std::vector<std::string>& ConstrainedPlannerNames();
/** "RRTConnect" (the default), "BiTRRT", "KPIECE1", "PRM": stop at the first solution. */
const std::vector<std::string>& FeasibilityPlannerNames();
/** "AITstar" (OMPL's AIT*, asymptotically optimal, joint-space path length as the objective): improves
 *  its solution until the time limit or the iteration cap. */
const std::vector<std::string>& OptimalPlannerNames();
bool IsOptimalPlanner(const std::string& name);

/** The linked OMPL's version, "1.5.2". */
std::string OmplVersion();
/** The names of OMPL's PlannerStatus values, by value (as ompl::tools::Benchmark logs its enum). */
const std::vector<std::string>& OmplPlannerStatusNames();

/** OMPL's step of its constrained spaces (ompl::magic::CONSTRAINED_STATE_SPACE_DELTA), the default
 *  motion step of a plan. */
double OmplDefaultConstrainedDelta();

/** OMPL's projection-time tolerance (ompl::magic::CONSTRAINT_PROJECTION_TOLERANCE). */
double OmplDefaultProjectionTolerance();

/** One planning query. */
struct PlanRequest {
  ToolConstraintSpec constraint;
  /** Start and goal joints (URDF convention, rad); both must satisfy the constraint and be valid. */
  Eigen::VectorXd start;
  Eigen::VectorXd goal;
  Projection projection{Projection::kSrs};
  std::string planner{"RRTConnect"};
  /** Generous termination: wall time (s) and, when set, the planner's iterations (calls of the
   *  termination condition). */
  double time_limit_s{10.0};
  std::optional<int> max_iterations;
  /** Seed of OMPL's generator (ompl::RNG::setSeed), 0 is replaced by 1 as OMPL does. */
  std::uint32_t seed{1};
  /** Valid states keep every link farther than this from every obstacle (m); 0 = no contact. */
  double clearance_margin_m{0.0};
  /** Where the SRS sampler draws tool points; unset = SrsProjection::DefaultRegion(). */
  std::optional<ToolRegion> sample_region;
  SrsProjectionOptions srs;
  /** Simplify the solution on the constrained space before interpolating it. */
  bool simplify{true};
  /** Largest joint change between two checked states of a motion (rad, every joint): the resolution
   *  of every space's motion checks (OMPL's constrained spaces take it as their delta, so their steps
   *  are at most this in the Euclidean norm), and of the reported path: consecutive states are at most
   *  this apart on every joint. Default: OMPL's delta 0.05. */
  double motion_step_rad{0.05};
  /** The srs_chart space. */
  SrsChartOptions chart;
  /** The srs projection's sampler: swivels drawn within this of the interval between the start's and
   *  the goal's swivel (rad). */
  double srs_sample_swivel_margin_rad{0.5};
  /** Projection call timings kept per run for percentiles (the first this many calls). */
  int max_timed_calls{200000};
  /** Cancellation hook (planner/cancel.h): once the flag is true the search ends at its next check of the
   *  termination condition and Plan returns kCancelled. Null = never. */
  const std::atomic<bool>* cancel{nullptr};
};

enum class PlanStatus {
  kSolved,        ///< an exact solution, re-checked at every interpolated state
  kNotSolved,     ///< the termination condition ended the search without a solution (or only an approximate one)
  kInvalidPath,   ///< a solution was found but the reported path failed the re-check (CheckPlanPath)
  kInvalidStart,  ///< the start violates the constraint, the limits or is in collision
  kInvalidGoal,   ///< the same for the goal
  kInvalidInput,  ///< bad sizes, an unknown planner, a constraint ValidateToolConstraint rejects
  kCancelled,     ///< the request's cancel flag ended the search (no path)
};
const char* to_string(PlanStatus status);

/** Wall-clock times of one plan (s). */
struct PlanTimings {
  double setup_s{0.0};
  double planning_s{0.0};
  double simplify_s{0.0};
  double interpolate_s{0.0};  ///< interpolation and the re-check of every state
  double total_s{0.0};
};

/** Figures of the projection operator during one plan. */
struct ProjectionStats {
  long calls{0};
  long successes{0};
  /** Successful projections whose tool z points along a held axis (z . d > 0); = successes without one. */
  long on_held_branch{0};
  double total_s{0.0};
  /** Per-call wall time (us) of the first PlanRequest::max_timed_calls calls. */
  std::vector<double> call_us;
  /** Samples drawn by the SRS sampler and the IK draws they took. */
  long samples{0};
  long sample_attempts{0};
  /** States checked for validity (joint limits, collision, clearance) while planning and simplifying:
   *  the cost of a plan. */
  long checked_states{0};
  /** Of those, the states whose collision was queried (the others were certified collision-free by the
   *  clearance of the last query, Validity in constrained_planner_internal.h). */
  long collision_queries{0};
};

struct PlanResult {
  PlanStatus status{PlanStatus::kInvalidInput};
  /** One-line reason for a status other than kSolved, or a note on a solved plan (srs_chart: the goal
   *  solved again on the start's branch). */
  std::string message;
  /** The interpolated path (URDF joints, rad), start first; empty when not solved. */
  std::vector<Eigen::VectorXd> path;
  PlanTimings timings;
  ProjectionStats projection;
  /** Over every interpolated state: the largest ||F||, the smallest obstacle clearance (m; +inf without
   *  obstacles), the largest joint step between neighbours (rad, infinity norm). */
  double max_violation{0.0};
  double min_clearance_m{0.0};
  double max_joint_step_rad{0.0};
  /** The largest ||F|| at the midpoint of a straight joint segment between neighbours. */
  double max_segment_violation{0.0};
  /** Path lengths: joint space (rad, Euclidean), tool point (m), and the elbow's swivel travel (rad,
   *  sum of |change| of SrsSolver::SwivelAngle). */
  double joint_length_rad{0.0};
  double tool_length_m{0.0};
  double elbow_travel_rad{0.0};
  /** The OMPL planner's own status (a value of OmplPlannerStatusNames; 0 when no planner ran). */
  int ompl_status{0};
  /** States of the planner's raw solution and after simplification. */
  int raw_states{0};
  int simplified_states{0};

  bool solved() const { return status == PlanStatus::kSolved; }
};

/**
 * Cartesian-constrained planning with OMPL (the OMPL adapter: OMPL types stay in the .cpp file).
 * Validity: joint limits, the world's obstacle and self-collision, the request's clearance margin.
 * Every call builds its OMPL objects afresh after ompl::RNG::setSeed, so the same request gives the
 * same path bits (for planners that plan in one thread: RRTConnect, BiTRRT, KPIECE1; OMPL's PRM grows
 * its roadmap while a second thread looks for a solution).
 */
class ConstrainedPlanner {
 public:
  /** `world` may be null (no obstacles, no self-collision). Both must outlive the planner. Throws
   *  ModelError when the model is not a 7-joint SRS arm. */
  ConstrainedPlanner(const RobotModel& model, const CollisionWorld* world);

  PlanResult Plan(const PlanRequest& request) const;

  /** Re-checks `path` as Plan() checks the path it reports, with this planner's world and the request's
   *  tolerance (OMPL's for newton), motion step and clearance margin (CheckPlanPath), and measures it:
   *  status kSolved, or kInvalidPath with the first failure in the message (kInvalidInput for a
   *  constraint ValidateToolConstraint rejects). */
  PlanResult CheckPath(const PlanRequest& request, std::vector<Eigen::VectorXd> path) const;

  /** Joint limits, collision and clearance at q (the validity used in planning). */
  bool IsValid(const Eigen::Ref<const Eigen::VectorXd>& q, double clearance_margin_m) const;

  const RobotModel& model() const { return model_; }

 private:
  const RobotModel& model_;
  const CollisionWorld* world_;
};

}  // namespace srsplan::planner
