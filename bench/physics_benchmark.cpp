// The physics check of a screw scenario, measured: the scenario's run (its validated spec, the physics
// check enabled as `srsplan run --simulate` enables it, with the file's simulate: settings) plays every
// solver's trajectory in a fresh, identical Bullet world; then the same solutions with the other
// constraint solver, and the SRS solution in world variants that show where the step time goes (the
// simulation step again on the run's results; nothing is solved twice). A plain timing program
// (wall-clock figures are printed, never asserted).
//
//   srsplan_physics_benchmark [--help] [scenario.yaml]     (default: scenarios/screw.yaml)
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "planner/run_steps.h"
#include "planner/scenario/scenario_loader.h"
#include "planner/scenario/scenario_run.h"
#include "planner/simulation_spec.h"
#include "scene/physics/screw_simulation.h"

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

constexpr const char* kUsage =
    "usage: srsplan_physics_benchmark [SCENARIO]\n"
    "  plays the screw scenario's solutions in the Bullet world (default: scenarios/screw.yaml) with each\n"
    "  constraint solver, then the SRS solution in world variants; prints the figures and the step times\n";

// The simulation step on `results` with `sim`'s settings (every outcome's simulation replaced).
void Simulate(const planner::RunSpec& spec, const planner::SimulationSpec& sim, planner::RunResults* results) {
  planner::RunSpec variant = spec;
  variant.simulate = sim;
  planner::MakeSimulationStep()->Run(variant, results, {});
}

int Benchmark(const std::string& path) {
  scenario::LoadOptions load;
  load.simulate = true;  // as `srsplan run --simulate`: the file's simulate: settings, enabled
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(path, load);
  if (plan.sweep) throw scenario::ScenarioError(path + ": sweep: the physics benchmark takes one scenario, not a sweep");
  const scenario::Scenario& s = plan.runs.front();
  planner::RunResults results = scenario::Execute(s);  // path, solvers and the physics check
  const planner::SimulationSpec& sim = *s.spec.simulate;
  std::printf("scenario %s: %d path points, time step %.4f s, %d iterations\n", path.c_str(), results.path.size(),
              sim.settings.time_step_s, sim.settings.solver_iterations);
  for (const auto& outcome : results.solvers) {
    Print(outcome.label + " " + physics::to_string(sim.settings.solver), *outcome.simulation);
  }
  // The same solutions with the other constraint solver.
  planner::SimulationSpec other = sim;
  other.settings.solver = sim.settings.solver == physics::SolverKind::kSequentialImpulse ? physics::SolverKind::kMlcpDantzig
                                                                                        : physics::SolverKind::kSequentialImpulse;
  Simulate(s.spec, other, &results);
  for (const auto& outcome : results.solvers) {
    Print(outcome.label + " " + physics::to_string(other.settings.solver), *outcome.simulation);
  }
  const planner::SolverOutcome* srs = nullptr;
  for (const auto& outcome : results.solvers) {
    if (outcome.label == "srs") srs = &outcome;
  }
  if (!srs) return 0;

  // Where the time goes: the SRS trajectory with parts of the world taken away or changed.
  planner::RunResults srs_only;
  srs_only.solvers.push_back(*srs);
  if (results.geometry) srs_only.geometry = std::make_unique<const RobotGeometry>(*results.geometry);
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
    planner::SimulationSpec variant = sim;
    variant.settings.solver = physics::SolverKind::kSequentialImpulse;
    variant.settings.solver_iterations = v.iterations;
    variant.settings.link_collider = v.collider;
    variant.settings.residual_threshold = v.residual;
    variant.settings.articulated_warm_start = v.warm;
    Simulate(s.spec, variant, &srs_only);
    Print(v.name, *srs_only.solvers.front().simulation);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = SRSPLAN_SOURCE_DIR "/scenarios/screw.yaml";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    std::fprintf(stderr, "srsplan_physics_benchmark: expected at most one scenario file\n%s", kUsage);
    return 2;
  }
  if (argc == 2) path = argv[1];
  try {
    return Benchmark(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srsplan_physics_benchmark: error: %s\n", e.what());
    return 1;
  }
}

