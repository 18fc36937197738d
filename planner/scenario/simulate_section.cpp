// The `simulate` section: the physics world's settings and the screw task's timing in it.
#include "planner/scenario/field_table_internal.h"


namespace srsplan::scenario::internal {

namespace {

// Physical ranges of the physics world's lengths, times and accelerations.
constexpr planner::ValueRange kGravityRange{-100.0, 100.0, false, false, "m/s²"};
constexpr planner::ValueRange kApproachLiftRange{0.0, 1.0, false, false, "m"};
constexpr planner::ValueRange kOpenClearanceRange{0.0, 0.05, false, false, "m"};
constexpr planner::ValueRange kGripperTimeRange{0.0, 60.0, true, false, "s"};

}  // namespace

const Section<SimulateBuild>& SimulateSection() {
  using P = physics::PhysicsSettings;
  using O = planner::ScrewSimulationOptions;
  using S = planner::SimulationSpec;
  static const Section<SimulateBuild> s{{
      {"enabled", "false", "play every solver's trajectory in the Bullet world (also `srsplan run --simulate`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) { b->enabled = internal::Bool(c.doc, n, f); }},
      {"solver", physics::to_string(P{}.solver), "constraint solver: sequential_impulse or mlcp_dantzig",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.solver =
             *physics::ParseSolverKind(internal::Choice(c.doc, n, f, {"sequential_impulse", "mlcp_dantzig"}));
       }},
      {"time_step_s", Num(P{}.time_step_s),
       "fixed step (s), at most " + Num(physics::kMaxStableTimeStep_s) + " (above it the gripped bolt is not stable)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::Positive(c.doc, n, f);
         if (v > physics::kMaxStableTimeStep_s) {
           c.doc.Fail(f, "expected a step of at most " + Num(physics::kMaxStableTimeStep_s) +
                             " s (above it the gripped bolt is not integrated stably), got " + Num(v));
         }
         b->spec.settings.time_step_s = v;
       }},
      {"iterations", Int(P{}.solver_iterations), "constraint solver iterations per step",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.solver_iterations = static_cast<int>(internal::Integer(c.doc, n, f, 1, 100000));
       }},
      Ranged(kGravityRange, Field<SimulateBuild>{"gravity_m_s2", "[0, 0, -9.81]", "gravity in the base frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.gravity_m_s2 = internal::Vector3In(c.doc, n, f, kGravityRange);
       }}),
      {"friction", Num(P{}.friction), "Coulomb coefficient of every collider (a pair uses the product)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.friction = internal::NonNegative(c.doc, n, f);
       }},
      {"restitution", Num(P{}.restitution), "restitution of every collider, in [0, 1]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::NonNegative(c.doc, n, f);
         if (v > 1.0) c.doc.Fail(f, "expected a number in [0, 1], got " + Num(v));
         b->spec.settings.restitution = v;
       }},
      {"collision_margin_m", Num(P{}.collision_margin_m), "margin of boxes, cylinders and hulls (m, at most 0.001)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::Positive(c.doc, n, f);
         if (v > 1e-3) c.doc.Fail(f, "expected a margin of at most 0.001 m (smaller than the parts), got " + Num(v));
         b->spec.settings.collision_margin_m = v;
       }},
      {"link_collider", physics::to_string(P{}.link_collider), "the arm's colliders from the scene geometry: capsule or convex_hull",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.link_collider = *physics::ParseLinkCollider(internal::Choice(c.doc, n, f, {"capsule", "convex_hull"}));
       }},
      {"residual_threshold", Num(P{}.residual_threshold), "the solver stops early below this squared residual (0 = never)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.settings.residual_threshold = internal::NonNegative(c.doc, n, f);
       }},
      {"grip_force_n", Num(S{}.grip_force_n), "force of each finger's closing motor (N), in (0, the finger joint's effort]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) { b->spec.grip_force_n = internal::Positive(c.doc, n, f); }},
      {"finger_speed_m_s", Num(S{}.finger_speed_m_s), "closing and opening speed of each finger (m/s)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.finger_speed_m_s = internal::Positive(c.doc, n, f);
       }},
      {"thread_friction_torque_nm", Num(S{}.thread_friction_torque_nm), "friction torque of the thread (N m); the pitch is the task's",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.thread_friction_torque_nm = internal::NonNegative(c.doc, n, f);
       }},
      {"seating_torque_nm", Num(S{}.seating_torque_nm), "torque that turns the bolt further once its head bears on the plate (N m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.seating_torque_nm = internal::NonNegative(c.doc, n, f);
       }},
      Ranged(kOpenClearanceRange, Field<SimulateBuild>{"open_clearance_m", Num(S{}.open_clearance_m), "gap between each pad and the head when the gripper opens between strokes",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.open_clearance_m = internal::NumberIn(c.doc, n, f, kOpenClearanceRange);
       }}),
      {"speed_fraction", Num(O{}.speed_fraction), "joints move at most this fraction of their velocity limits, in (0, 1]",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         const double v = internal::Positive(c.doc, n, f);
         if (v > 1.0) c.doc.Fail(f, "expected a fraction in (0, 1], got " + Num(v));
         b->spec.options.speed_fraction = v;
       }},
      Ranged(kApproachLiftRange, Field<SimulateBuild>{"approach_lift_m", Num(O{}.approach_lift_m), "the approach starts this far above the grip pose (m)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.options.approach_lift_m = internal::NumberIn(c.doc, n, f, kApproachLiftRange);
       }}),
      Ranged(kGripperTimeRange, Field<SimulateBuild>{"close_timeout_s", Num(O{}.close_timeout_s),
       "most time given to the gripper to close: a stroke starts once both pads press with the grip force (s)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.options.close_timeout_s = internal::NumberIn(c.doc, n, f, kGripperTimeRange);
       }}),
      Ranged(kGripperTimeRange, Field<SimulateBuild>{"open_timeout_s", Num(O{}.open_timeout_s),
       "most time given to the gripper to open: a reset starts once both fingers are open and clear of the head (s)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.options.open_timeout_s = internal::NumberIn(c.doc, n, f, kGripperTimeRange);
       }}),
      {"gripper_urdf", "the bundled gripper_2f85 URDF", "the gripper (relative to the scenario file)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.gripper_urdf = c.doc.Resolve(internal::Text(c.doc, n, f));
       }},
      {"bolt_urdf", "the bundled m6_bolt URDF", "the bolt and its plate (relative to the scenario file)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, SimulateBuild* b) {
         b->spec.bolt_urdf = c.doc.Resolve(internal::Text(c.doc, n, f));
       }},
  }};
  return s;
}

}  // namespace srsplan::scenario::internal
