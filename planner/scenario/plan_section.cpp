// The `task` section of kind plan: the goal, the Cartesian constraint and the planner's options.
#include "planner/scenario/field_table_internal.h"

#include <algorithm>

namespace srsplan::scenario::internal {

// A `kind: plan` task being read.
struct PlanBuild {
  planner::PlanTaskSpec task;
  bool goal_joints{false};
};

namespace {

Eigen::Isometry3d PoseFields(Ctx& c, const YAML::Node& n, const std::string& f) {
  internal::CheckMap(c.doc, n, f, {"position_m", "rpy_rad", "quaternion_wxyz"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (Has(n, "position_m")) {
    X.translation() = internal::Vector3In(c.doc, Child(n, "position_m"), Join(f, "position_m"), planner::kPositionRange);
  }
  X.linear() = internal::Orientation(c.doc, n, f).toRotationMatrix();
  return X;
}

// A point and a direction ({point_m, KEY}); the direction nonzero, normalised.
std::pair<Eigen::Vector3d, Eigen::Vector3d> PointAndDirection(Ctx& c, const YAML::Node& n, const std::string& f,
                                                              const std::string& key) {
  internal::CheckMap(c.doc, n, f, {"point_m", key});
  if (!Has(n, "point_m")) c.doc.Fail(Join(f, "point_m"), "missing (expected [x, y, z])");
  if (!Has(n, key)) c.doc.Fail(Join(f, key), "missing (expected a nonzero vector [x, y, z])");
  const Eigen::Vector3d p = internal::Vector3In(c.doc, Child(n, "point_m"), Join(f, "point_m"), planner::kPositionRange);
  return {p, internal::Direction(c.doc, Child(n, key), Join(f, key))};
}

std::vector<std::string> ProjectionNames() {
  std::vector<std::string> names;
  for (auto p : planner::AllProjections()) names.emplace_back(planner::to_string(p));
  return names;
}

}  // namespace

const Section<PlanBuild>& PlanConstraintSection() {
  using S = planner::ToolConstraintSpec;
  static const Section<PlanBuild> s{{
      {"axis", "none", "`[x, y, z]`: the tool's z axis held along this direction (normalised), roll free (e.g. `[0, 0, -1]` pointing down)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.constraint.axis_B = internal::Direction(c.doc, n, f);
       }},
      {"orientation", "none", "`{rpy_rad: [r, p, y]}` or `{quaternion_wxyz: [...]}`: the whole tool rotation held",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         internal::CheckMap(c.doc, n, f, {"rpy_rad", "quaternion_wxyz"});
         bool given = false;
         const Eigen::Quaterniond q = internal::Orientation(c.doc, n, f, &given);
         if (!given) c.doc.Fail(f, "expected rpy_rad or quaternion_wxyz");
         b->task.request.constraint.orientation_B = q.toRotationMatrix();
       }},
      {"plane", "none", "`{point_m, normal}`: the tool point on this plane (point_m's coordinates in [-100, 100] m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         const auto pd = PointAndDirection(c, n, f, "normal");
         b->task.request.constraint.plane = S::Plane{pd.first, pd.second};
       }},
      {"line", "none", "`{point_m, direction}`: the tool point on this line (point_m's coordinates in [-100, 100] m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         const auto pd = PointAndDirection(c, n, f, "direction");
         b->task.request.constraint.line = S::Line{pd.first, pd.second};
       }},
      Ranged(planner::kToleranceRange,
             Field<PlanBuild>{"tolerance", Num(S{}.tolerance), "‖F‖ at which a state satisfies the constraint (rad and m rows)",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.constraint.tolerance = internal::NumberIn(c.doc, n, f, planner::kToleranceRange);
                              }}),
      {"tool_offset", "identity", "`{position_m, rpy_rad}`: the tool frame in the tip link's frame (position_m's coordinates in [-100, 100] m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.constraint.X_TE = PoseFields(c, n, f);
       }},
  }};
  return s;
}

const Section<PlanBuild>& PlanSection() {
  using R = planner::PlanRequest;
  static const Section<PlanBuild> s{{
      {"kind", "required", "", nullptr, "a task kind"},
      {"goal_joints", "goal_joints or goal_pose", "the goal (a joint list like `initial_joints`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.goal = Joints(c, n, f, true);
         b->goal_joints = true;
       }},
      {"goal_pose", "goal_joints or goal_pose",
       "`{position_m, rpy_rad, swivel_rad}`: the goal tool pose (position_m's coordinates in [-100, 100] m), solved by "
       "the SRS IK on the start's branch at this swivel (default: the start's)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         if (b->goal_joints) c.doc.Fail(f, "expected goal_joints or goal_pose, not both");
         internal::CheckMap(c.doc, n, f, {"position_m", "rpy_rad", "quaternion_wxyz", "swivel_rad"});
         if (!Has(n, "position_m")) c.doc.Fail(Join(f, "position_m"), "missing (expected [x, y, z])");
         planner::PlanGoalPose goal;
         YAML::Node pose = YAML::Clone(n);
         pose.remove("swivel_rad");
         goal.X_BE = PoseFields(c, pose, f);
         if (Has(n, "swivel_rad")) goal.swivel_rad = internal::Number(c.doc, Child(n, "swivel_rad"), Join(f, "swivel_rad"));
         b->task.goal_pose = goal;
       }},
      {"constraint", "required", "the Cartesian constraint on the tool (fields below; at most one of axis / "
                                 "orientation and one of plane / line)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         PlanConstraintSection().Read(c, n, f, b);
         if (auto bad = planner::ValidateToolConstraint(b->task.request.constraint)) c.doc.Fail(f, *bad);
       },
       "a map with axis, orientation, plane or line"},
      {"planner", R{}.planner, "OMPL planner: RRTConnect, BiTRRT, KPIECE1, PRM, or AITstar (asymptotically optimal)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.planner = internal::Choice(c.doc, n, f, planner::ConstrainedPlannerNames());
       }},
      {"projections", "[srs, newton]",
       "the runs, one per projection: srs (the SRS IK), newton (OMPL's at its 1e-4), newton_tight (at `tolerance`), "
       "atlas, tangent_bundle, srs_chart (planning in the SRS chart: free task coordinates and swivel)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         if (!n.IsSequence() || n.size() == 0) c.doc.Fail(f, "expected a non-empty list of projections, got " + internal::Describe(n));
         b->task.projections.clear();
         for (std::size_t i = 0; i < n.size(); ++i) {
           const auto p = *planner::ParseProjection(internal::Choice(c.doc, n[i], Index(f, i), ProjectionNames()));
           if (std::find(b->task.projections.begin(), b->task.projections.end(), p) != b->task.projections.end()) {
             c.doc.Fail(Index(f, i), std::string("duplicate projection '") + planner::to_string(p) + "'");
           }
           b->task.projections.push_back(p);
         }
       }},
      Ranged(planner::kPlanTimeLimitRange,
             Field<PlanBuild>{"time_limit_s", Num(R{}.time_limit_s),
                              "the planner's wall-time budget per projection (also `bench plan --time-limit`)",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.time_limit_s = internal::NumberIn(c.doc, n, f, planner::kPlanTimeLimitRange);
                              }}),
      Ranged(planner::kPlanIterationsRange,
             Field<PlanBuild>{"max_iterations", "none",
                              "also stop after this many planner iterations (a budget independent of speed)",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.max_iterations =
                                    static_cast<int>(internal::NumberIn(c.doc, n, f, planner::kPlanIterationsRange));
                              }}),
      {"seed", Int(R{}.seed), "OMPL's seed (ompl::RNG::setSeed): the same seed gives the same path",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.seed = static_cast<std::uint32_t>(internal::Integer(c.doc, n, f, 1, 0xFFFFFFFFLL));
       }},
      Ranged(planner::kLengthRange,
             Field<PlanBuild>{"clearance_margin_m", Num(R{}.clearance_margin_m),
                              "valid states keep every link farther than this from the obstacles",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.clearance_margin_m = internal::NumberIn(c.doc, n, f, planner::kLengthRange);
                              }}),
      Ranged(planner::kPositionRange, Field<PlanBuild>{"region", "a cube of the arm's reach around the shoulder",
       "`{min_m: [x, y, z], max_m: [x, y, z]}`: where the SRS sampler draws tool points",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         internal::CheckMap(c.doc, n, f, {"min_m", "max_m"});
         if (!Has(n, "min_m") || !Has(n, "max_m")) c.doc.Fail(f, "expected {min_m: [x, y, z], max_m: [x, y, z]}");
         planner::ToolRegion r{internal::Vector3In(c.doc, Child(n, "min_m"), Join(f, "min_m"), planner::kPositionRange),
                               internal::Vector3In(c.doc, Child(n, "max_m"), Join(f, "max_m"), planner::kPositionRange)};
         for (int i = 0; i < 3; ++i) {
           if (!(r.max_B[i] > r.min_B[i])) c.doc.Fail(Join(f, "max_m"), "expected every coordinate above min_m's");
         }
         b->task.request.sample_region = r;
       }}),
      Ranged(planner::kMotionStepRange,
             Field<PlanBuild>{"motion_step_rad", Num(R{}.motion_step_rad),
                              "largest joint change between two checked states of a motion, in every space, and "
                              "between neighbours of the reported path",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.motion_step_rad = internal::NumberIn(c.doc, n, f, planner::kMotionStepRange);
                              }}),
      Ranged(planner::kChartLengthWeightRange,
             Field<PlanBuild>{"chart_length_weight_rad_per_m", Num(R{}.chart.length_weight_rad_per_m),
                              "srs_chart: weight of a metre of tool travel against a radian in the chart's distance",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.chart.length_weight_rad_per_m =
                                    internal::NumberIn(c.doc, n, f, planner::kChartLengthWeightRange);
                              }}),
      Ranged(planner::kChartRelaxPassesRange,
             Field<PlanBuild>{"chart_relax_passes", Int(R{}.chart.relax_passes),
                              "srs_chart: relaxation passes over the simplified solution's waypoints (0 = none)",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.chart.relax_passes =
                                    static_cast<int>(internal::NumberIn(c.doc, n, f, planner::kChartRelaxPassesRange));
                              }}),
      Ranged(planner::kChartRangeRange,
             Field<PlanBuild>{"chart_range", Num(R{}.chart.range),
                              "srs_chart: the longest motion RRTConnect, BiTRRT and KPIECE1 add in one step, in the "
                              "chart's distance (0 = OMPL's default, a fifth of the chart's extent)",
                              [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
                                b->task.request.chart.range = internal::NumberIn(c.doc, n, f, planner::kChartRangeRange);
                              }}),
      {"simplify", YesNo(R{}.simplify), "simplify the solution on the constrained space before interpolating it",
       [](Ctx& c, const YAML::Node& n, const std::string& f, PlanBuild* b) {
         b->task.request.simplify = internal::Bool(c.doc, n, f);
       }},
  }};
  return s;
}

planner::PlanTaskSpec ReadPlanTask(Ctx& ctx, const YAML::Node& node, const Eigen::VectorXd& start) {
  PlanBuild b;
  b.task.request.start = start;
  PlanSection().Read(ctx, node, "task", &b);
  if (!b.goal_joints && !b.task.goal_pose) ctx.doc.Fail("task", "missing goal_joints or goal_pose (expected one of them)");
  return b.task;
}

}  // namespace srsplan::scenario::internal
