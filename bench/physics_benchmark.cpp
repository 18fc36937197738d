// The physics check of a screw scenario, measured: the scenario's run with its simulate: section (the
// same validated request as `srsplan run --simulate`), every solver's trajectory in a fresh, identical
// world with the shipped constraint solver and with the other one; the step cost against a plain
// Bullet arm + gripper in the same run; with --study, the thread and pad experiments for each option
// of the world. A plain timing program (wall-clock figures are printed, never asserted).
#include <cstdio>
#include <cstring>
#include <string>

#include <time.h>

#include "app/scenario_error.h"
#include "app/scenario_loader.h"
#include "bench/physics_study.h"
#include "bench/plain_bullet_arm.h"
#include "planner/simulation_step.h"

using namespace srsplan;

namespace {

constexpr const char* kUsage =
    "usage: srsplan_physics_benchmark [SCENARIO.yaml] [--study] [--help]\n"
    "  SCENARIO.yaml  a screw scenario (default: scenarios/screw_sim.yaml); its simulate: section sets the\n"
    "                 physics world (the simulate defaults when it has none), as `srsplan run --simulate`\n"
    "  --study        also run the thread and pad experiments for each option of the world (minutes)\n"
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
  std::printf("%-36s %-22s %9s %9s %6s %9s %9s %7s %8s %9s %8s %8s %8s\n", "solver / constraint solver", "status",
              "depth_mm", "cmd_mm", "depth%", "slip_deg", "pen_mm", "seated", "grip_N", "contacts", "fallback", "us/step",
              "x_real");
}

void Print(const std::string& label, const planner::ScrewSimulationResult& r) {
  std::printf("%-36s %-22s %9.4f %9.4f %6.1f %9.3f %9.4f %7s %8.2f %9zu %8d %8.1f %8.2f\n", label.c_str(),
              planner::to_string(r.status), 1e3 * r.depth_m, 1e3 * r.commanded_depth_m,
              r.commanded_depth_m > 0 ? 100.0 * r.depth_m / r.commanded_depth_m : 0.0, r.max_slip_deg_per_stroke,
              1e3 * r.max_penetration_m, r.seated ? "yes" : "no", r.max_grip_force_n, r.robot_scene_contacts.size(),
              r.mlcp_fallbacks, r.us_per_step, r.real_time_factor);
  if (!r.message.empty()) std::printf("    %s\n", r.message.c_str());
  for (const auto& c : r.robot_scene_contacts) {
    std::printf("    contact %s - %s from %.3f to %.3f s, depth %.4f mm, force %.1f N\n", c.robot_link.c_str(),
                c.obstacle.c_str(), c.begin_s, c.end_s, 1e3 * c.max_depth_m, c.max_force_n);
  }
  std::fflush(stdout);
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

}  // namespace

int main(int argc, char** argv) {
  std::string path = SRSPLAN_SOURCE_DIR "/scenarios/screw_sim.yaml";
  bool study = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (a == "--study") {
      study = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "srsplan_physics_benchmark: unknown option '%s'\n%s", a.c_str(), kUsage);
      return 2;
    } else {
      path = a;
    }
  }
  try {
    app::LoadOptions load;
    load.simulate = true;
    app::ScenarioPlan plan = app::LoadScenarioPlan(path, load);
    const app::Scenario& scenario = plan.runs.front();
    const planner::SimulationSpec& sim = *scenario.spec.simulate;
    const planner::RunResults results = planner::RunPipeline(scenario.spec, planner::DefaultRunSteps());
    const physics::PartModel gripper = physics::LoadPartModel(sim.gripper_urdf);
    const physics::PartModel bolt = physics::LoadPartModel(sim.bolt_urdf);
    const RobotGeometry geometry = results.geometry ? *results.geometry : RobotGeometry::FromModel(*scenario.spec.model);
    const physics::SolverKind shipped = sim.settings.solver;
    const physics::SolverKind other = shipped == physics::SolverKind::kMlcpDantzig ? physics::SolverKind::kSequentialImpulse
                                                                                   : physics::SolverKind::kMlcpDantzig;
    std::printf("scenario %s: %d path points; world: %s, time step %.4f s, %d iterations (sequential impulse), grip %.1f N, "
                "thread %.3f N m, seating %.1f N m, friction %.2f per collider\n",
                path.c_str(), static_cast<int>(results.path.size()), physics::to_string(shipped), sim.settings.time_step_s,
                sim.settings.solver_iterations, sim.grip_force_n, sim.thread_friction_torque_nm, sim.seating_torque_nm,
                sim.settings.friction);
    PrintHeader();
    const planner::SolverOutcome* first = nullptr;
    for (const auto& outcome : results.solvers) {
      if (!outcome.simulation) continue;
      if (!first || outcome.label == "srs") first = &outcome;
      Print(outcome.label + " " + physics::to_string(shipped), *outcome.simulation);
      planner::SimulationSpec s = sim;
      s.settings.solver = other;
      const auto input = planner::MakeScrewSimulationInput(scenario.spec, s, gripper, bolt, geometry, outcome.solution);
      Print(outcome.label + " " + physics::to_string(other), planner::SimulateScrewTask(input));
    }
    if (first) {
      // The step cost against plain Bullet: the same joint points, 20 steps each, nothing gripped.
      std::vector<Eigen::VectorXd> q;
      for (const auto& p : first->solution.points) q.push_back(p.q);
      const int per_point = 20;
      const bench::PlainBulletRun plain = bench::RunPlainBulletArm(*scenario.spec.model, geometry, gripper, q, per_point,
                                                                   sim.settings.time_step_s, sim.settings.solver_iterations);
      const double ours = OurArmUsPerStep(scenario.spec, sim, geometry, gripper, q, per_point);
      std::printf("\nstep cost (CPU time per step, %s's %zu points x %d steps):\n", first->label.c_str(), q.size(), per_point);
      std::printf("  plain Bullet arm + gripper (sequential impulse, %d it)  %8.1f us/step  (%d steps, tracking max %.2e rad)\n",
                  sim.settings.solver_iterations, plain.us_per_step, plain.steps, plain.max_tracking_error_rad);
      std::printf("  our world, arm + gripper, no bolt (%s)        %8.1f us/step  (%.2fx plain)\n", physics::to_string(shipped),
                  ours, plain.us_per_step > 0 ? ours / plain.us_per_step : 0.0);
      std::printf("  our world, the whole screw task (%s)          %8.1f us/step  (%.2fx plain), %.2fx real time\n",
                  physics::to_string(shipped), first->simulation->us_per_step,
                  plain.us_per_step > 0 ? first->simulation->us_per_step / plain.us_per_step : 0.0,
                  first->simulation->real_time_factor);
    }
    if (study) {
      std::printf("\nthread and pad experiments (grip 40 N, pads 0.81, head r 5 mm: 2 mu F r = 0.324 N m; 270 deg at 1.18 "
                  "rad/s; see bench/physics_study.h):\n");
      std::printf("%-42s %10s %10s %9s %11s %8s %10s %10s %8s %8s\n", "world", "slip@0.85", "slip@1.15", "mu0_deg",
                  "adv_err_%", "push_mm", "seat_deg", "helix_mm", "fallback", "us/step");
      for (const auto& config : bench::StudyConfigs()) {
        const bench::StudyFigures f = bench::RunStudy(*scenario.spec.model, geometry, gripper, bolt, config);
        std::printf("%-42s %10.3f %10.3f %9.3f %11.3f %8.4f %10.3f %10.4f %8d %8.1f\n", config.label, f.slip_deg_below,
                    f.slip_deg_above, f.mu0_turn_deg, f.mismatch_advance_error_pct, f.push_mm, f.seated_turn_deg,
                    f.max_off_helix_mm, f.mlcp_fallbacks, f.us_per_step);
        std::fflush(stdout);
      }
    }
  } catch (const app::ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (const planner::RunSpecError& e) {
    std::fprintf(stderr, "error: %s: %s\n", e.field().c_str(), e.what());
    return 1;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
