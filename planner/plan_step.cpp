// The pipeline's plan step: the spec's planning query, once per projection, as SolverOutcomes whose
// joints the clearance step checks like any path's.
#include "planner/plan_step.h"

#include "planner/run_steps.h"

namespace srsplan::planner {
namespace {

class PlanStep final : public RunStep {
 public:
  const char* name() const override { return "plan"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const override {
    if (!spec.plan) return;
    std::optional<ConstrainedPlanner> planner;
    try {
      planner.emplace(*spec.model, results->world.get());
    } catch (const ModelError& e) {
      throw RunSpecError("task.kind", e.what());
    }
    for (const Projection p : spec.plan->projections) {
      const std::string label = to_string(p);
      if (progress) progress("plan", label, 0, 1);
      PlanOutcome plan{p, PlanRequestFor(spec, p), {}};
      plan.result = planner->Plan(plan.request);
      ThrowIfRefused(spec, plan.result);
      SolverOutcome o;
      o.label = label;
      o.solver_name = label;
      o.solution.solver = label;
      for (const Eigen::VectorXd& q : plan.result.path) {
        PathPointResult point;
        point.status = IkStatus::kSolved;
        point.q = q;
        o.solution.points.push_back(std::move(point));
      }
      o.plan = std::move(plan);
      results->solvers.push_back(std::move(o));
      if (progress) progress("plan", label, 1, 1);
    }
  }
};

}  // namespace

PlanRequest PlanRequestFor(const RunSpec& spec, Projection projection) {
  PlanTaskSpec task = *spec.plan;
  task.request.start = spec.initial_joints;
  if (auto bad = ResolvePlanGoal(*spec.model, &task)) throw RunSpecError("task.goal_pose", *bad);
  task.request.projection = projection;
  return task.request;
}

void ThrowIfRefused(const RunSpec& spec, const PlanResult& r) {
  // The planner's "start: ..." / "goal: ..." become the field's name instead of the word.
  auto rest = [&](const char* word) { return r.message.substr(std::min(r.message.size(), std::string(word).size())); };
  auto trimmed = [](std::string s) { return s.rfind(": ", 0) == 0 ? s.substr(2) : s; };
  switch (r.status) {
    case PlanStatus::kInvalidStart: throw RunSpecError("initial_joints", trimmed(rest("start")));
    case PlanStatus::kInvalidGoal:
      throw RunSpecError(spec.plan->goal_pose ? "task.goal_pose" : "task.goal_joints", trimmed(rest("goal")));
    case PlanStatus::kInvalidInput: throw RunSpecError("task", r.message);
    case PlanStatus::kSolved:
    case PlanStatus::kNotSolved:
    case PlanStatus::kInvalidPath: break;
  }
}

std::unique_ptr<RunStep> MakePlanStep() { return std::make_unique<PlanStep>(); }

}  // namespace srsplan::planner
