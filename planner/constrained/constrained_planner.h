#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"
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
};
/** "srs", "newton", "newton_tight", "atlas", "tangent_bundle". */
const char* to_string(Projection projection);
std::optional<Projection> ParseProjection(const std::string& name);
/** Every projection, in the order above. */
const std::vector<Projection>& AllProjections();

/** The OMPL planners offered, by OMPL's names: "RRTConnect" (the default), "BiTRRT", "KPIECE1", "PRM". */
const std::vector<std::string>& ConstrainedPlannerNames();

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
  /** Projection call timings kept per run for percentiles (the first this many calls). */
  int max_timed_calls{200000};
  /** Cancellation hook (planner/cancel.h): once the flag is true the search ends at its next check of the
   *  termination condition and Plan returns kCancelled. Null = never. */
  const std::atomic<bool>* cancel{nullptr};
};

enum class PlanStatus {
  kSolved,        ///< an exact solution, re-checked at every interpolated state
  kNotSolved,     ///< the termination condition ended the search without a solution (or only an approximate one)
  kInvalidPath,   ///< a solution was found but an interpolated state failed the re-check (collision or |F|)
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
};

struct PlanResult {
  PlanStatus status{PlanStatus::kInvalidInput};
  /** One-line reason for a status other than kSolved. */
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
  /** Path lengths: joint space (rad, Euclidean), tool point (m), and the elbow's swivel travel (rad,
   *  sum of |change| of SrsSolver::SwivelAngle). */
  double joint_length_rad{0.0};
  double tool_length_m{0.0};
  double elbow_travel_rad{0.0};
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

  /** Joint limits, collision and clearance at q (the validity used in planning). */
  bool IsValid(const Eigen::Ref<const Eigen::VectorXd>& q, double clearance_margin_m) const;

  const RobotModel& model() const { return model_; }

 private:
  const RobotModel& model_;
  const CollisionWorld* world_;
};

}  // namespace srsplan::planner
