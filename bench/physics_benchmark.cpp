// The physics check of the screw scenario, measured: every solver's trajectory played in a fresh,
// identical Bullet world with each constraint solver (depth, slip, penetration, tracking, contacts,
// time per step, real-time factor), then the SRS trajectory in world variants that show where the
// step time goes. A plain timing program (wall-clock figures are printed, never asserted).
//
//   srsplan_physics_benchmark [scenario.yaml]     (default: scenarios/screw.yaml)
#include <cstdio>
#include <string>

#include "planner/scenario/scenario_loader.h"
#include "planner/simulation_step.h"

using namespace srsplan;

namespace {

void Print(const std::string& label, const physics::ScrewSimulationResult& r) {
  std::printf("%-34s %-14s depth %.4f / %.4f mm (%5.1f%%)  slip/stroke max %6.3f deg  penetration %.4f mm  "
              "contact max %8.1f N  grip max %6.1f N  tracking max %.2e rad  robot-scene contacts %zu  "
              "%6d steps (%d MLCP fallbacks)  %6.1f us/step CPU  %5.2fx real time (CPU), %5.2fx (wall)\n",
              label.c_str(), physics::to_string(r.status), 1e3 * r.depth_m, 1e3 * r.commanded_depth_m,
              r.commanded_depth_m > 0 ? 100.0 * r.depth_m / r.commanded_depth_m : 0.0, r.max_slip_deg_per_stroke,
              1e3 * r.max_penetration_m, r.max_contact_force_n, r.max_grip_force_n, r.max_tracking_error_rad,
              r.robot_scene_contacts.size(), r.steps, r.mlcp_fallbacks, r.us_per_step, r.real_time_factor, r.wall_real_time_factor);
  for (const auto& c : r.robot_scene_contacts) {
    std::printf("    contact %s - %s from %.3f to %.3f s, depth %.4f mm, force %.1f N\n", c.robot_link.c_str(),
                c.obstacle.c_str(), c.begin_s, c.end_s, 1e3 * c.max_depth_m, c.max_force_n);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : SRSPLAN_SOURCE_DIR "/scenarios/screw.yaml";
  scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(path);
  const scenario::Scenario& scenario = plan.runs.front();
  planner::RunResults results = planner::RunPipeline(scenario.spec, planner::DefaultRunSteps());
  planner::SimulationSpec sim;
  sim.gripper_urdf = SRSPLAN_SOURCE_DIR "/meshes/gripper_2f85/urdf/gripper_2f85.urdf";
  sim.bolt_urdf = SRSPLAN_SOURCE_DIR "/meshes/m6_bolt/urdf/m6_bolt.urdf";
  const physics::PartModel gripper = physics::LoadPartModel(sim.gripper_urdf);
  const physics::PartModel bolt = physics::LoadPartModel(sim.bolt_urdf);
  const RobotGeometry geometry = RobotGeometry::FromModel(*scenario.spec.model);
  std::printf("scenario %s: %d path points, time step %.4f s, %d iterations\n", path.c_str(), results.path.size(),
              sim.settings.time_step_s, sim.settings.solver_iterations);

  const planner::SolverOutcome* srs = nullptr;
  for (const auto& outcome : results.solvers) {
    if (outcome.label == "srs") srs = &outcome;
    for (physics::SolverKind kind : {physics::SolverKind::kSequentialImpulse, physics::SolverKind::kMlcpDantzig}) {
      planner::SimulationSpec s = sim;
      s.settings.solver = kind;
      const auto input = planner::MakeScrewSimulationInput(scenario.spec, s, gripper, bolt, geometry, outcome.solution);
      Print(outcome.label + " " + physics::to_string(kind), physics::SimulateScrewTask(input));
    }
  }
  if (!srs) return 0;

  // Where the time goes: the SRS trajectory with parts of the world taken away or changed.
  std::printf("\nSRS trajectory, sequential impulse, world variants:\n");
  struct Variant {
    const char* name;
    int iterations;
    physics::LinkCollider collider;
    double residual;
    bool warm;
  };
  const auto capsule = physics::LinkCollider::kCapsule;
  for (const Variant& v : {Variant{"full world, 100 iterations", 100, capsule, 0.0, false},
                           Variant{"50 iterations", 50, capsule, 0.0, false},
                           Variant{"20 iterations", 20, capsule, 0.0, false},
                           Variant{"10 iterations", 10, capsule, 0.0, false},
                           Variant{"convex hull links", 100, physics::LinkCollider::kConvexHull, 0.0, false},
                           Variant{"articulated warm start", 100, capsule, 0.0, true},
                           Variant{"residual threshold 1e-9", 100, capsule, 1e-9, false},
                           Variant{"residual threshold 1e-12", 100, capsule, 1e-12, false},
                           Variant{"warm start + residual 1e-9", 100, capsule, 1e-9, true},
                           Variant{"warm start + residual 1e-12", 100, capsule, 1e-12, true}}) {
    planner::SimulationSpec s = sim;
    s.settings.solver_iterations = v.iterations;
    s.settings.link_collider = v.collider;
    s.settings.residual_threshold = v.residual;
    s.settings.articulated_warm_start = v.warm;
    const auto input = planner::MakeScrewSimulationInput(scenario.spec, s, gripper, bolt, geometry, srs->solution);
    Print(v.name, physics::SimulateScrewTask(input));
  }
  return 0;
}
