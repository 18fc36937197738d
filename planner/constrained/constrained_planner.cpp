// The OMPL adapter of the constrained planner: OMPL's types stay in this file.
#include "planner/constrained/constrained_planner.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <limits>
#include <memory>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/Constraint.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/config.h>
#include <ompl/util/RandomNumbers.h>

#include "planner/constrained/constrained_planner_internal.h"
#include "planner/constrained/plan_path_check.h"

namespace srsplan::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;

using internal::Clock;
using internal::Seconds;
using internal::Validity;

namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

struct ProjectionTable {
  Projection projection;
  const char* name;
};
constexpr ProjectionTable kProjections[] = {
    {Projection::kSrs, "srs"},
    {Projection::kNewton, "newton"},
    {Projection::kNewtonTight, "newton_tight"},
    {Projection::kAtlas, "atlas"},
    {Projection::kTangentBundle, "tangent_bundle"},
    {Projection::kSrsChart, "srs_chart"},
};

Eigen::Map<Eigen::VectorXd>& Vec(ob::State* s) { return *s->as<ob::ConstrainedStateSpace::StateType>(); }
const Eigen::Map<Eigen::VectorXd>& Vec(const ob::State* s) { return *s->as<ob::ConstrainedStateSpace::StateType>(); }

// The tool constraint as OMPL sees it: F and its analytic Jacobian, and project() either the SRS
// projection or OMPL's own Newton (the base class, unchanged), both timed.
class OmplToolConstraint : public ob::Constraint {
 public:
  OmplToolConstraint(const ToolConstraintFunction& f, const SrsProjection* srs, double tolerance, ProjectionStats* stats,
                     int max_timed)
      : ob::Constraint(static_cast<unsigned>(f.model().num_joints()), static_cast<unsigned>(f.rows()), tolerance),
        f_(f), srs_(srs), stats_(stats), max_timed_(max_timed) {
    if (srs_) ws_ = srs_->MakeWorkspace();
    stats_->call_us.reserve(static_cast<std::size_t>(std::min(max_timed_, 1 << 16)));
  }

  void function(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const override {
    f_.Evaluate(x, out);
  }
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> out) const override {
    f_.EvaluateJacobian(x, out, &scratch_);
  }
  bool project(Eigen::Ref<Eigen::VectorXd> x) const override {
    const auto t0 = Clock::now();
    const bool ok = srs_ ? srs_->Project(x, ws_) == ProjectionStatus::kProjected : ob::Constraint::project(x);
    const double s = Seconds(t0, Clock::now());
    ++stats_->calls;
    stats_->total_s += s;
    if (stats_->calls <= max_timed_) stats_->call_us.push_back(s * 1e6);
    if (ok) {
      ++stats_->successes;
      if (f_.OnHeldBranch(x)) ++stats_->on_held_branch;
    }
    return ok;
  }

 private:
  const ToolConstraintFunction& f_;
  const SrsProjection* srs_;
  ProjectionStats* stats_;
  int max_timed_;
  mutable SrsProjection::Workspace ws_;
  mutable Jacobian scratch_;
};

// Samples straight onto the manifold with the SRS IK (SrsProjection::Sample); near and Gaussian samples
// perturb the joints and project them back. Installed on the ambient joint space: ProjectedStateSpace's
// allocStateSampler wraps the ambient space's sampler in its ProjectedStateSampler (which then calls
// project() once more, a no-op on the manifold), so the states seen here are the ambient space's.
class SrsStateSampler : public ob::StateSampler {
 public:
  SrsStateSampler(const ob::StateSpace* space, const SrsProjection& projection, const ToolRegion& region,
                  const std::optional<SrsSampleBias>& bias, const Eigen::VectorXd& fallback, ProjectionStats* stats)
      : ob::StateSampler(space), projection_(projection), region_(region), bias_(bias), stats_(stats),
        gen_(static_cast<std::uint64_t>(rng_.uniformInt(1, INT_MAX))), ws_(projection.MakeWorkspace()),
        q_(fallback), last_(fallback) {}

  void sampleUniform(ob::State* state) override {
    int attempts = 0;
    const bool ok = bias_ ? projection_.SampleOnBranch(region_, *bias_, gen_, q_, ws_, &attempts)
                          : projection_.Sample(region_, gen_, q_, ws_, &attempts);
    if (ok) last_ = q_;
    ++stats_->samples;
    stats_->sample_attempts += attempts;
    Values(state) = last_;
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    Perturbed(state, near, distance, false);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    Perturbed(state, mean, stdDev, true);
  }

 private:
  Eigen::Map<Eigen::VectorXd> Values(ob::State* s) const {
    return {s->as<ob::RealVectorStateSpace::StateType>()->values, static_cast<Eigen::Index>(q_.size())};
  }
  Eigen::Map<const Eigen::VectorXd> Values(const ob::State* s) const {
    return {s->as<ob::RealVectorStateSpace::StateType>()->values, static_cast<Eigen::Index>(q_.size())};
  }
  void Perturbed(ob::State* state, const ob::State* centre, double size, bool gaussian) {
    const Eigen::Map<const Eigen::VectorXd> c = Values(centre);
    const RobotModel& model = projection_.constraint().model();
    for (int k = 0; k < 10; ++k) {
      for (int i = 0; i < c.size(); ++i) {
        const double d = gaussian ? std::normal_distribution<double>(0.0, size)(gen_)
                                  : std::uniform_real_distribution<double>(-size, size)(gen_);
        q_[i] = std::clamp(c[i] + d, model.joint(i).lower_rad, model.joint(i).upper_rad);
      }
      if (projection_.Project(q_, ws_) == ProjectionStatus::kProjected) {
        Values(state) = q_;
        return;
      }
    }
    Values(state) = c;
  }

  const SrsProjection& projection_;
  ToolRegion region_;
  std::optional<SrsSampleBias> bias_;
  ProjectionStats* stats_;
  std::mt19937_64 gen_;
  SrsProjection::Workspace ws_;
  Eigen::VectorXd q_, last_;
};

// ProjectedStateSpace for the SRS projection. ConstrainedStateSpace::interpolate returns `from` when the
// geodesic fails (a projection refused to jump), and BiTRRT's connectTrees then extends by a zero-length
// motion forever (OMPL 1.5.2). Here a failed interpolation gives a state of NaNs instead, which no motion
// check or validity check accepts, so the planners see a failed extension. Motions the planner validated
// interpolate as before (the projection is deterministic, the same geodesic succeeds again).
class SrsProjectedStateSpace : public ob::ProjectedStateSpace {
 public:
  using ob::ProjectedStateSpace::ProjectedStateSpace;
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    std::vector<ob::State*> geodesic;
    if (discreteGeodesic(from, to, true, &geodesic)) {
      copyState(state, geodesicInterpolate(geodesic, t));
    } else {
      Vec(state).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    for (ob::State* g : geodesic) freeState(g);
  }
};

class OmplValidityChecker : public ob::StateValidityChecker {
 public:
  OmplValidityChecker(const ob::SpaceInformationPtr& si, Validity* validity)
      : ob::StateValidityChecker(si), validity_(validity) {}
  bool isValid(const ob::State* state) const override { return validity_->Check(Vec(state)); }

 private:
  Validity* validity_;
};

}  // namespace

namespace internal {

ob::PlannerPtr MakePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "AITstar") return std::make_shared<og::AITstar>(si);
  return nullptr;
}

ob::PlannerTerminationCondition MakeTermination(const PlanRequest& request) {
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(request.time_limit_s);
  if (request.max_iterations) {
    auto count = std::make_shared<long>(0);
    const long cap = *request.max_iterations;
    ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([count, cap] {
                                              return ++*count > cap;
                                            }));
  }
  if (request.cancel) {
    const std::atomic<bool>* cancel = request.cancel;
    ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([cancel] {
                                              return cancel->load(std::memory_order_relaxed);
                                            }));
  }
  return ptc;
}

}  // namespace internal

const char* to_string(Projection projection) {
  for (const auto& p : kProjections) {
    if (p.projection == projection) return p.name;
  }
  return "unknown";
}

std::optional<Projection> ParseProjection(const std::string& name) {
  for (const auto& p : kProjections) {
    if (name == p.name) return p.projection;
  }
  return std::nullopt;
}

const std::vector<Projection>& AllProjections() {
  static const std::vector<Projection> all = [] {
    std::vector<Projection> v;
    for (const auto& p : kProjections) v.push_back(p.projection);
    return v;
  }();
  return all;
}

const std::vector<std::string>& FeasibilityPlannerNames() {
  static const std::vector<std::string> names = {"RRTConnect", "BiTRRT", "KPIECE1", "PRM"};
  return names;
}

const std::vector<std::string>& OptimalPlannerNames() {
  static const std::vector<std::string> names = {"AITstar"};
  return names;
}

const std::vector<std::string>& ConstrainedPlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v = FeasibilityPlannerNames();
    v.insert(v.end(), OptimalPlannerNames().begin(), OptimalPlannerNames().end());
    return v;
  }();
  return names;
}

bool IsOptimalPlanner(const std::string& name) {
  return std::find(OptimalPlannerNames().begin(), OptimalPlannerNames().end(), name) != OptimalPlannerNames().end();
}

double OmplDefaultProjectionTolerance() { return ompl::magic::CONSTRAINT_PROJECTION_TOLERANCE; }

std::string OmplVersion() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

const std::vector<std::string>& OmplPlannerStatusNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i) {
      v.push_back(ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(i)).asString());
    }
    return v;
  }();
  return names;
}

double OmplDefaultConstrainedDelta() { return ompl::magic::CONSTRAINED_STATE_SPACE_DELTA; }

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kNotSolved: return "not_solved";
    case PlanStatus::kInvalidPath: return "invalid_path";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
    case PlanStatus::kInvalidInput: return "invalid_input";
    case PlanStatus::kCancelled: return "cancelled";
  }
  return "unknown";
}

ConstrainedPlanner::ConstrainedPlanner(const RobotModel& model, const CollisionWorld* world)
    : model_(model), world_(world) {
  SrsSolver check(model_);  // throws ModelError for a model that is not an SRS arm
  (void)check;
}

bool ConstrainedPlanner::IsValid(const Eigen::Ref<const Eigen::VectorXd>& q, double clearance_margin_m) const {
  Validity v(model_, world_, clearance_margin_m);
  return v.Check(q);
}

namespace {

// The path's figures and its re-check (CheckPlanPath) into out; the status solved or invalid_path.
void CheckAndMeasure(const RobotModel& model, const CollisionWorld* world, const ToolConstraintFunction& f,
                     const PlanRequest& request, double tolerance, PlanResult* out) {
  PlanPathCheckOptions o;
  o.tolerance = tolerance;
  o.motion_step_rad = request.motion_step_rad;
  o.clearance_margin_m = request.clearance_margin_m;
  const PlanPathCheck check = CheckPlanPath(f, world, out->path, o);
  out->max_violation = check.max_violation;
  out->max_segment_violation = check.max_segment_violation;
  out->min_clearance_m = check.min_clearance_m;
  out->max_joint_step_rad = check.max_joint_step_rad;
  SrsSolver swivel(model);
  double previous_swivel = 0.0;
  Eigen::Vector3d previous_tool = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < out->path.size(); ++i) {
    const Eigen::VectorXd& q = out->path[i];
    const double s = swivel.SwivelAngle(q);
    const Eigen::Vector3d p = f.ToolPose(q).translation();
    if (i > 0) {
      out->joint_length_rad += (q - out->path[i - 1]).norm();
      out->tool_length_m += (p - previous_tool).norm();
      out->elbow_travel_rad += std::abs(WrapAngle(s - previous_swivel));
    }
    previous_swivel = s;
    previous_tool = p;
  }
  if (!check.valid) {
    out->status = PlanStatus::kInvalidPath;
    out->message = "the reported path fails the re-check at " + check.failure;
    return;
  }
  out->status = PlanStatus::kSolved;
}

}  // namespace

PlanResult ConstrainedPlanner::CheckPath(const PlanRequest& request, std::vector<Eigen::VectorXd> path) const {
  PlanResult out;
  if (auto bad = ValidateToolConstraint(request.constraint)) {
    out.message = *bad;
    return out;
  }
  const ToolConstraintFunction f(model_, request.constraint);
  const double tolerance =
      request.projection == Projection::kNewton ? OmplDefaultProjectionTolerance() : request.constraint.tolerance;
  out.path = std::move(path);
  CheckAndMeasure(model_, world_, f, request, tolerance, &out);
  return out;
}

PlanResult ConstrainedPlanner::Plan(const PlanRequest& request) const {
  const auto t_begin = Clock::now();
  PlanResult out;
  const int n = model_.num_joints();
  if (auto bad = ValidateToolConstraint(request.constraint)) {
    out.message = *bad;
    return out;
  }
  if (request.start.size() != n || request.goal.size() != n) {
    out.message = "start and goal need " + std::to_string(n) + " joints";
    return out;
  }
  if (std::find(ConstrainedPlannerNames().begin(), ConstrainedPlannerNames().end(), request.planner) ==
      ConstrainedPlannerNames().end()) {
    out.message = "planner: unknown planner '" + request.planner + "'";
    return out;
  }
  if (!(request.motion_step_rad > 0.0) || !std::isfinite(request.motion_step_rad)) {
    out.message = "motion_step_rad: expected a positive number";
    return out;
  }
  // OMPL 1.5.2: when a TangentBundle geodesic fails, BiTRRT's connectTrees extends by zero-length motions
  // and never looks at the termination condition (measured: the call does not return). Refused, not hung.
  if (request.planner == "BiTRRT" && request.projection == Projection::kTangentBundle) {
    out.message = "planner: BiTRRT on the tangent_bundle space never returns in OMPL 1.5.2 (its connectTrees loops on "
                  "zero-length motions); use another planner or projection";
    return out;
  }
  const ToolConstraintFunction f(model_, request.constraint);
  const double tolerance = request.constraint.tolerance;
  Validity validity(model_, world_, request.clearance_margin_m);
  auto check_end = [&](const Eigen::VectorXd& q, const char* which, PlanStatus status) {
    const double v = f.Violation(q);
    if (!(v <= tolerance)) {
      out.status = status;
      out.message = std::string(which) + ": violates the constraint, |F| = " + std::to_string(v) + " > tolerance " +
                    std::to_string(tolerance);
      return false;
    }
    if (!validity.Check(q)) {
      out.status = status;
      out.message = std::string(which) + (model_.WithinLimits(q) ? ": in collision or inside the clearance margin"
                                                                 : ": outside the joint limits");
      return false;
    }
    return true;
  };
  if (!check_end(request.start, "start", PlanStatus::kInvalidStart)) return out;
  if (!check_end(request.goal, "goal", PlanStatus::kInvalidGoal)) return out;
  const double ompl_tolerance = request.projection == Projection::kNewton ? OmplDefaultProjectionTolerance() : tolerance;

  if (request.projection == Projection::kSrsChart) {
    const bool have_path = internal::PlanInChart(model_, f, validity, request, &out);
    if (have_path) {
      const auto t_check = Clock::now();
      CheckAndMeasure(model_, world_, f, request, ompl_tolerance, &out);
      out.timings.interpolate_s = Seconds(t_check, Clock::now());
    }
    out.timings.total_s = Seconds(t_begin, Clock::now());
    return out;
  }

  const internal::QuietOmpl quiet;
  ompl::RNG::setSeed(request.seed == 0 ? 1u : request.seed);

  std::unique_ptr<SrsProjection> srs;
  if (request.projection == Projection::kSrs) srs = std::make_unique<SrsProjection>(model_, f, request.srs);
  auto constraint = std::make_shared<OmplToolConstraint>(f, srs.get(), ompl_tolerance, &out.projection,
                                                         request.max_timed_calls);

  auto ambient = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    const Joint& j = model_.joint(i);
    bounds.setLow(static_cast<unsigned>(i), std::isfinite(j.lower_rad) ? j.lower_rad : -M_PI);
    bounds.setHigh(static_cast<unsigned>(i), std::isfinite(j.upper_rad) ? j.upper_rad : M_PI);
  }
  ambient->setBounds(bounds);

  std::shared_ptr<ob::ConstrainedStateSpace> css;
  ob::SpaceInformationPtr si;
  switch (request.projection) {
    case Projection::kSrs:
      css = std::make_shared<SrsProjectedStateSpace>(ambient, constraint);
      si = std::make_shared<ob::ConstrainedSpaceInformation>(css);
      break;
    case Projection::kNewton:
    case Projection::kNewtonTight:
      css = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint);
      si = std::make_shared<ob::ConstrainedSpaceInformation>(css);
      break;
    case Projection::kAtlas:
      css = std::make_shared<ob::AtlasStateSpace>(ambient, constraint);
      si = std::make_shared<ob::ConstrainedSpaceInformation>(css);
      break;
    case Projection::kTangentBundle:
      css = std::make_shared<ob::TangentBundleStateSpace>(ambient, constraint);
      si = std::make_shared<ob::TangentBundleSpaceInformation>(css);
      break;
    case Projection::kSrsChart:
      break;  // planned above
  }
  // Every space checks its motions at the request's step (a geodesic step is at most delta in the
  // Euclidean norm, so at most delta on every joint).
  css->setDelta(request.motion_step_rad);
  if (srs) {
    const ToolRegion region = request.sample_region.value_or(srs->DefaultRegion());
    const SrsProjection* p = srs.get();
    ProjectionStats* stats = &out.projection;
    const Eigen::VectorXd fallback = request.start;
    // The sampler draws on the start's branch, swivels around the start's and the goal's.
    std::optional<SrsSampleBias> bias;
    if (const auto branch = srs->solver().BranchOf(request.start)) {
      const double s0 = srs->solver().SwivelAngle(request.start);
      const double d = WrapAngle(srs->solver().SwivelAngle(request.goal) - s0);
      bias = SrsSampleBias{*branch, s0 + 0.5 * d, 0.5 * std::abs(d) + request.srs_sample_swivel_margin_rad,
                           request.start};
    }
    ambient->setStateSamplerAllocator([p, region, bias, fallback, stats](const ob::StateSpace* space) -> ob::StateSamplerPtr {
      return std::make_shared<SrsStateSampler>(space, *p, region, bias, fallback, stats);
    });
  }

  og::SimpleSetup ss(si);
  ss.setStateValidityChecker(std::make_shared<OmplValidityChecker>(si, &validity));
  ob::ScopedState<> start(css), goal(css);
  Vec(start.get()) = request.start;
  Vec(goal.get()) = request.goal;
  if (request.projection == Projection::kAtlas || request.projection == Projection::kTangentBundle) {
    auto* atlas = css->as<ob::AtlasStateSpace>();
    atlas->anchorChart(start.get());
    atlas->anchorChart(goal.get());
  }
  ss.setStartAndGoalStates(start, goal);
  ob::PlannerPtr planner = internal::MakePlanner(request.planner, si);
  if (request.planner == "PRM" || IsOptimalPlanner(request.planner)) {
    // Joint-space length (the ambient distance). PRM keeps growing its roadmap until the objective is met:
    // any path meets an infinite threshold.
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    if (request.planner == "PRM") objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    ss.setOptimizationObjective(objective);
  }
  ss.setPlanner(planner);
  ss.setup();
  const auto t_setup = Clock::now();
  out.timings.setup_s = Seconds(t_begin, t_setup);

  const ob::PlannerStatus status = ss.solve(internal::MakeTermination(request));
  const auto t_plan = Clock::now();
  out.timings.planning_s = Seconds(t_setup, t_plan);
  out.ompl_status = static_cast<int>(ob::PlannerStatus::StatusType(status));
  // planner/cancel.h's CancelRequested, which this layer below planner/ cannot include.
  if (request.cancel != nullptr && request.cancel->load(std::memory_order_relaxed)) {
    out.status = PlanStatus::kCancelled;
    out.message = "cancelled";
    out.timings.total_s = Seconds(t_begin, Clock::now());
    return out;
  }
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) {
    out.status = PlanStatus::kNotSolved;
    out.message = std::string("the planner ended with ") + status.asString();
    out.projection.checked_states = validity.checks;
  out.projection.collision_queries = validity.queries;
    out.timings.total_s = Seconds(t_begin, Clock::now());
    return out;
  }

  og::PathGeometric path = ss.getSolutionPath();
  out.raw_states = static_cast<int>(path.getStateCount());
  if (request.simplify) {
    og::PathSimplifier simplifier(si);
    simplifier.simplifyMax(path);
  }
  out.simplified_states = static_cast<int>(path.getStateCount());
  const auto t_simplify = Clock::now();
  out.timings.simplify_s = Seconds(t_plan, t_simplify);
  out.projection.checked_states = validity.checks;
  out.projection.collision_queries = validity.queries;

  // The reported path: each motion's discrete geodesic, traced at delta / lambda so that no step exceeds
  // the motion step (a geodesic step may reach lambda delta); a motion whose geodesic fails keeps its two
  // ends, and the re-check below reports it.
  css->setDelta(request.motion_step_rad / css->getLambda());
  out.path.push_back(Vec(path.getState(0)));
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    std::vector<ob::State*> geodesic;
    css->discreteGeodesic(path.getState(i), path.getState(i + 1), true, &geodesic);
    for (std::size_t k = 1; k < geodesic.size(); ++k) {
      // TangentBundle's geodesic walks its charts' tangent spaces and leaves the manifold by up to its
      // epsilon: each state projected as its own interpolation does (one that fails stays, and fails the check).
      if (request.projection == Projection::kTangentBundle) css->as<ob::TangentBundleStateSpace>()->project(geodesic[k]);
      out.path.emplace_back(Vec(geodesic[k]));
    }
    for (ob::State* g : geodesic) css->freeState(g);
    out.path.emplace_back(Vec(path.getState(i + 1)));
  }
  CheckAndMeasure(model_, world_, f, request, ompl_tolerance, &out);
  const auto t_end = Clock::now();
  out.timings.interpolate_s = Seconds(t_simplify, t_end);
  out.timings.total_s = Seconds(t_begin, t_end);
  return out;
}

}  // namespace srsplan::planner
