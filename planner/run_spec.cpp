#include "planner/run_spec.h"

#include <cstdio>
#include <variant>

#include "ik/srs_structure.h"
#include "planner/value_range.h"

namespace srsplan::planner {
namespace {

std::string Index(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

long long PathPoints(const CartesianTask& task) {
  struct Visitor {
    long long operator()(const CircleTask& t) const { return 1LL * t.points_per_cycle * t.cycles; }
    long long operator()(const SquareTask& t) const { return 1LL * t.points_per_cycle * t.cycles; }
    long long operator()(const ScrewTask& t) const { return 1LL * t.strokes * (t.screw_points + t.reset_points); }
    long long operator()(const JointLineTask& t) const { return t.points; }
    long long operator()(const WaypointsTask& t) const { return 1LL * static_cast<long long>(t.p_BT.size()) * t.cycles; }
  };
  return std::visit(Visitor{}, task);
}

// Each component of `v` inside `range`.
std::optional<SpecProblem> CheckVector(const Eigen::Vector3d& v, const ValueRange& range, const std::string& field) {
  for (int i = 0; i < 3; ++i) {
    if (auto bad = range.Check(v[i], Fmt(v[i]))) return SpecProblem{Index(field, static_cast<std::size_t>(i)), *bad, {}};
  }
  return std::nullopt;
}

std::optional<SpecProblem> CheckObstacle(const Obstacle& o, const std::string& field) {
  if (auto bad = CheckVector(o.X_BO.translation(), kPositionRange, field + ".position_m")) return bad;
  auto size = [&](double v, const char* key) -> std::optional<SpecProblem> {
    if (auto bad = kSizeRange.Check(v, Fmt(v))) return SpecProblem{field + "." + key, *bad, {}};
    return std::nullopt;
  };
  switch (o.shape) {
    case ObstacleShape::kBox: return CheckVector(o.size_m, kSizeRange, field + ".box.size_m");
    case ObstacleShape::kSphere: return size(o.radius_m, "sphere.radius_m");
    case ObstacleShape::kCylinder:
    case ObstacleShape::kCapsule:
      if (auto bad = size(o.radius_m, "radius_m")) return bad;
      return size(o.length_m, "length_m");
    case ObstacleShape::kPlane: return std::nullopt;
    case ObstacleShape::kMesh:
      for (const Eigen::Vector3d& v : o.mesh.vertices) {
        if (auto bad = CheckVector(v, kPositionRange, field + ".mesh (a scaled vertex)")) return bad;
      }
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<SpecProblem> NeedsSrs(const RunSpec& spec, const std::string& field, const std::string& what) {
  try {
    ExtractSrsStructure(*spec.model, spec.srs_tolerance_m);
  } catch (const ModelError& e) {
    return SpecProblem{field, what + ": " + e.what(), e.kind()};
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(RunKind kind) { return kind == RunKind::kPlan ? "plan" : "path"; }

std::string TaskName(const RunSpec& spec) { return spec.plan ? "plan" : TaskKind(spec.task); }

std::optional<SpecProblem> Validate(const RunSpec& spec) {
  if (!spec.model) return SpecProblem{"robot", "the run has no robot model", {}};
  if (spec.initial_joints.size() != spec.model->num_joints() || !spec.initial_joints.allFinite()) {
    return SpecProblem{"initial_joints", "expected " + std::to_string(spec.model->num_joints()) + " finite joint values", {}};
  }
  if (spec.scene) {
    for (std::size_t i = 0; i < spec.scene->obstacles.size(); ++i) {
      if (auto bad = CheckObstacle(spec.scene->obstacles[i], Index("scene.obstacles", i))) return bad;
    }
  }
  if (spec.simulate && !std::holds_alternative<ScrewTask>(spec.task)) {
    return SpecProblem{"simulate.enabled", "the physics world plays screw tasks only (task.kind: screw)", {}};
  }
  if (spec.plan) {
    if (spec.simulate) {
      return SpecProblem{"simulate.enabled", "the physics world plays screw tasks only (task.kind: screw), not a plan", {}};
    }
    if (spec.plan->projections.empty()) return SpecProblem{"task.projections", "expected at least one projection", {}};
    return NeedsSrs(spec, "task.kind", "plan needs an SRS arm (its projection and sampler are the SRS IK)");
  }
  if (spec.solvers.empty()) return SpecProblem{"solvers", "expected at least one solver", {}};
  const long long points = PathPoints(spec.task);
  if (points > kMaxPathPoints) {
    return SpecProblem{"task", "the path would have " + std::to_string(points) + " points (at most " +
                                   std::to_string(kMaxPathPoints) + ")", {}};
  }
  for (const SolverRunSpec& s : spec.solvers) {
    const SolverSpec* registered = FindSolver(s.config.name);
    if (registered && registered->family == SolverFamily::kSrs) {
      if (auto bad = NeedsSrs(spec, "solvers." + s.label, "the SRS IK needs an SRS arm")) return bad;
    }
    if (s.q0_auto && !spec.scene) {
      return SpecProblem{"solvers." + s.label + ".q0",
                         "auto needs a scene (a scene or scene_file section): it maximises the clearance to its obstacles", {}};
    }
  }
  return std::nullopt;
}

}  // namespace srsplan::planner
