// The physics check of a screw scenario, measured: the scenario's run (its validated spec, the physics
// check enabled as `srsplan run --simulate` enables it, with the file's simulate: settings) plays every
// solver's trajectory in a fresh, identical Bullet world; then the same solutions with the other
// constraint solver; the step cost against a plain Bullet arm + gripper in the same run; with --study,
// the thread and pad experiments for each option of the world; with --variants, the SRS solution in
// world variants that show where the step time goes (the simulation step again on the run's results;
// nothing is solved twice). A plain timing program (wall-clock figures are printed, never asserted).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <time.h>

#include "bench/physics_study.h"
#include "bench/plain_bullet_arm.h"
#include "planner/run_steps.h"
#include "planner/scenario/scenario_loader.h"
#include "planner/scenario/scenario_run.h"
#include "planner/screw_sequence.h"
#include "planner/simulation_spec.h"
#include "planner/simulation_step.h"

using namespace srsplan;

namespace {

constexpr const char* kUsage =
    "usage: srsplan_physics_benchmark [SCENARIO.yaml] [--study] [--variants] [--help]\n"
    "  SCENARIO.yaml  a screw scenario (default: scenarios/screw_sim.yaml); its simulate: section sets the\n"
    "                 physics world (the simulate defaults when it has none), as `srsplan run --simulate`\n"
    "  --study        also run the thread and pad experiments for each option of the world (minutes)\n"
    "  --variants     also play the SRS solution in world variants (iterations, colliders, warm start,\n"
    "                 residual threshold) to show where the step time goes\n"
    "  --help         print this and exit\n"
    "Prints per solver the simulated screw task (bolt depth against commanded, slip per stroke, penetration,\n"
    "seating, robot-scene contacts, MLCP fallbacks, CPU time per step, real-time factor) with the shipped and\n"
    "the other constraint solver, then the CPU time per step of a plain Bullet arm + gripper, of our world\n"
    "without the bolt and of the whole task, in the same run.\n";

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void PrintHeader() {
  std::printf("%-36s %-22s %9s %9s %6s %9s %9s %7s %8s %8s %8s %9s %8s %8s %8s\n", "solver / constraint solver",
              "status", "depth_mm", "cmd_mm", "depth%", "slip_deg", "pen_mm", "seated", "grip_N", "pad_N", "over_N",
              "contacts", "fallback", "us/step", "x_real");
}

void Print(const std::string& label, const planner::ScrewSimulationResult& r) {
  std::printf("%-36s %-22s %9.4f %9.4f %6.1f %9.3f %9.4f %7s %8.2f %8.2f %8.2f %9zu %8d %8.1f %8.2f\n", label.c_str(),
              planner::to_string(r.status), 1e3 * r.depth_m, 1e3 * r.commanded_depth_m,
              r.commanded_depth_m > 0 ? 100.0 * r.depth_m / r.commanded_depth_m : 0.0, r.max_slip_deg_per_stroke,
              1e3 * r.max_penetration_m, r.seated ? "yes" : "no", r.max_grip_force_n, r.max_pad_force_n,
              r.max_pad_overload_n, r.robot_scene_contacts.size(),
              r.mlcp_fallbacks, r.us_per_step, r.real_time_factor);
  if (!r.message.empty()) std::printf("    %s\n", r.message.c_str());
  for (const auto& c : r.robot_scene_contacts) {
    std::printf("    contact %s - %s from %.3f to %.3f s, depth %.4f mm, force %.1f N\n", c.robot_link.c_str(),
                c.obstacle.c_str(), c.begin_s, c.end_s, 1e3 * c.max_depth_m, c.max_force_n);
  }
  std::fflush(stdout);
}

// The simulation step on `results` with `sim`'s settings (every outcome's simulation replaced).
void Simulate(const planner::RunSpec& spec, const planner::SimulationSpec& sim, planner::RunResults* results) {
  planner::RunSpec variant = spec;
  variant.simulate = sim;
  planner::MakeSimulationStep()->Run(variant, results, {});
}

// Our world without the bolt, tracking the same points as the plain reference.
double OurArmUsPerStep(const planner::RunSpec& spec, const planner::SimulationSpec& sim, const RobotGeometry& geometry,
                       const physics::PartModel& gripper, const std::vector<Eigen::VectorXd>& q, int steps_per_point) {
  physics::WorldSpec world;
  world.robot = spec.model;
  world.geometry = &geometry;
  world.settings = sim.settings;
  physics::GripperMount g;
  g.part = gripper;
  g.grip_force_n = sim.grip_force_n;
  world.gripper = g;
  auto built = physics::PhysicsWorld::Build(world);
  if (!built.world) return 0.0;
  physics::PhysicsWorld& w = *built.world;
  w.ResetRobot(q.front(), 0.0);
  const double dt = sim.settings.time_step_s;
  double cpu = 0.0;
  int steps = 0;
  for (std::size_t p = 0; p + 1 < q.size(); ++p) {
    const Eigen::VectorXd qd = (q[p + 1] - q[p]) / (steps_per_point * dt);
    for (int s = 1; s <= steps_per_point; ++s) {
      w.SetJointTargets(q[p] + (static_cast<double>(s) / steps_per_point) * (q[p + 1] - q[p]), qd);
      const double start = ThreadCpuSeconds();
      w.Step();
      cpu += ThreadCpuSeconds() - start;
      ++steps;
    }
  }
  return steps > 0 ? 1e6 * cpu / steps : 0.0;
}

void WorldVariants(const planner::RunSpec& spec, const planner::SimulationSpec& sim, const planner::RunResults& results,
                   const planner::SolverOutcome& srs) {
  planner::RunResults srs_only;
  srs_only.solvers.push_back(srs);
  if (results.geometry) srs_only.geometry = std::make_unique<const RobotGeometry>(*results.geometry);
  std::printf("\nSRS trajectory, sequential impulse, world variants:\n");
  PrintHeader();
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
    Simulate(spec, variant, &srs_only);
    Print(v.name, *srs_only.solvers.front().simulation);
  }
}

int Benchmark(const std::string& path, bool study, bool variants) {
  scenario::LoadOptions load;
  load.simulate = true;  // as `srsplan run --simulate`: the file's simulate: settings, enabled
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(path, load);
  if (plan.sweep) throw scenario::ScenarioError(path + ": sweep: the physics benchmark takes one scenario, not a sweep");
  const scenario::Scenario& s = plan.runs.front();
  planner::RunResults results = scenario::Execute(s);  // path, solvers and the physics check
  const planner::SimulationSpec& sim = *s.spec.simulate;
  const physics::SolverKind shipped = sim.settings.solver;
  std::printf("scenario %s: %d path points; world: %s, time step %.4f s, %d iterations, grip %.1f N, "
              "thread %.3f N m, seating %.1f N m, friction %.2f per collider\n",
              path.c_str(), static_cast<int>(results.path.size()), physics::to_string(shipped), sim.settings.time_step_s,
              sim.settings.solver_iterations, sim.grip_force_n, sim.thread_friction_torque_nm, sim.seating_torque_nm,
              sim.settings.friction);
  PrintHeader();
  for (const auto& outcome : results.solvers) {
    Print(outcome.label + " " + physics::to_string(shipped), *outcome.simulation);
  }
  const planner::SolverOutcome* srs = nullptr;
  for (const auto& outcome : results.solvers) {
    if (outcome.label == "srs" || !srs) srs = &outcome;
  }
  const planner::SolverOutcome first = srs ? *srs : planner::SolverOutcome{};
  const RobotGeometry geometry = results.geometry ? *results.geometry : RobotGeometry::FromModel(*s.spec.model);
  const physics::PartModel gripper = physics::LoadPartModel(sim.gripper_urdf);
  const physics::PartModel bolt = physics::LoadPartModel(sim.bolt_urdf);

  // The same solutions with the other constraint solver.
  planner::SimulationSpec other = sim;
  other.settings.solver = shipped == physics::SolverKind::kSequentialImpulse ? physics::SolverKind::kMlcpDantzig
                                                                             : physics::SolverKind::kSequentialImpulse;
  Simulate(s.spec, other, &results);
  for (const auto& outcome : results.solvers) {
    Print(outcome.label + " " + physics::to_string(other.settings.solver), *outcome.simulation);
  }
  if (!srs) return 0;

  // The step cost against plain Bullet: the same joint points, 20 steps each, nothing gripped.
  std::vector<Eigen::VectorXd> q;
  for (const auto& p : first.solution.points) q.push_back(p.q);
  const int per_point = 20;
  const bench::PlainBulletRun plain = bench::RunPlainBulletArm(*s.spec.model, geometry, gripper, q, per_point,
                                                               sim.settings.time_step_s, sim.settings.solver_iterations);
  const double ours = OurArmUsPerStep(s.spec, sim, geometry, gripper, q, per_point);
  std::printf("\nstep cost (CPU time per step, %s's %zu points x %d steps):\n", first.label.c_str(), q.size(), per_point);
  std::printf("  plain Bullet arm + gripper (sequential impulse, %d it)  %8.1f us/step  (%d steps, tracking max %.2e rad)\n",
              sim.settings.solver_iterations, plain.us_per_step, plain.steps, plain.max_tracking_error_rad);
  std::printf("  our world, arm + gripper, no bolt (%s)        %8.1f us/step  (%.2fx plain)\n", physics::to_string(shipped),
              ours, plain.us_per_step > 0 ? ours / plain.us_per_step : 0.0);
  std::printf("  our world, the whole screw task (%s)          %8.1f us/step  (%.2fx plain), %.2fx real time\n",
              physics::to_string(shipped), first.simulation->us_per_step,
              plain.us_per_step > 0 ? first.simulation->us_per_step / plain.us_per_step : 0.0,
              first.simulation->real_time_factor);

  if (variants) WorldVariants(s.spec, sim, results, first);
  if (study) {
    std::printf("\nthread and pad experiments (grip 40 N, pads 0.81, head r 5 mm: 2 mu F r = 0.324 N m; 270 deg at 1.18 "
                "rad/s; see bench/physics_study.h):\n");
    std::printf("%-42s %10s %10s %9s %11s %8s %10s %10s %8s %8s\n", "world", "slip@0.85", "slip@1.15", "mu0_deg",
                "adv_err_%", "push_mm", "seat_deg", "helix_mm", "fallback", "us/step");
    for (const auto& config : bench::StudyConfigs()) {
      const bench::StudyFigures f = bench::RunStudy(*s.spec.model, geometry, gripper, bolt, config);
      std::printf("%-42s %10.3f %10.3f %9.3f %11.3f %8.4f %10.3f %10.4f %8d %8.1f\n", config.label, f.slip_deg_below,
                  f.slip_deg_above, f.mu0_turn_deg, f.mismatch_advance_error_pct, f.push_mm, f.seated_turn_deg,
                  f.max_off_helix_mm, f.mlcp_fallbacks, f.us_per_step);
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = SRSPLAN_SOURCE_DIR "/scenarios/screw_sim.yaml";
  bool study = false;
  bool variants = false;
  bool have_path = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--study") {
      study = true;
    } else if (a == "--variants") {
      variants = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "srsplan_physics_benchmark: unknown option '%s'\n%s", a.c_str(), kUsage);
      return 2;
    } else if (have_path) {
      std::fprintf(stderr, "srsplan_physics_benchmark: expected at most one scenario file\n%s", kUsage);
      return 2;
    } else {
      path = a;
      have_path = true;
    }
  }
  try {
    return Benchmark(path, study, variants);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srsplan_physics_benchmark: error: %s\n", e.what());
    return 1;
  }
}
