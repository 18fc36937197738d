#include "planner/simulation_step.h"

#include "planner/run_steps.h"

#include <stdexcept>
#include <variant>

#include "planner/cancel.h"

namespace srsplan::planner {
namespace {

// Head diameter of the bolt: its widest cylinder collider.
double HeadDiameter(const physics::PartModel& bolt) {
  double d = 0.0;
  if (bolt.links.size() < 3) return d;
  for (const auto& c : bolt.links[2].collisions) {
    if (c.kind == physics::PartCollision::Kind::kCylinder) d = std::max(d, 2.0 * c.dimensions_m.x());
  }
  return d;
}

class SimulationStep final : public RunStep {
 public:
  const char* name() const override { return "simulate"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const override {
    if (!spec.simulate) return;
    const SimulationSpec& sim = *spec.simulate;
    physics::PartModel gripper, bolt;
    try {
      gripper = physics::LoadPartModel(sim.gripper_urdf);
      bolt = physics::LoadPartModel(sim.bolt_urdf);
    } catch (const ModelError& e) {
      throw RunSpecError("simulate", e.what());
    }
    // The scene's collision geometry when there is a scene (the same capsules and hulls), else fitted here.
    std::unique_ptr<const RobotGeometry> own;
    const RobotGeometry* geometry = results->geometry.get();
    if (!geometry) {
      RobotGeometryOptions options;
      options.srs_tolerance_m = spec.srs_tolerance_m;
      own = std::make_unique<const RobotGeometry>(RobotGeometry::FromModel(*spec.model, options));
      geometry = own.get();
    }
    for (SolverOutcome& outcome : results->solvers) {
      if (CancelRequested(spec.cancel)) return;
      if (progress) progress("simulate", outcome.label, 0, 1);
      ScrewSimulationInput input =
          MakeScrewSimulationInput(spec, sim, gripper, bolt, *geometry, outcome.solution);
      outcome.simulation = SimulateScrewTask(input);
      if (outcome.simulation->status == ScrewSimulationStatus::kWorldInvalid) {
        throw RunSpecError("simulate", outcome.simulation->message);
      }
      if (progress) progress("simulate", outcome.label, 1, 1);
    }
  }
};

}  // namespace

ScrewSimulationInput MakeScrewSimulationInput(const RunSpec& spec, const SimulationSpec& sim,
                                                       const physics::PartModel& gripper,
                                                       const physics::PartModel& bolt,
                                                       const RobotGeometry& geometry, const PathSolution& solution) {
  const auto* task = std::get_if<ScrewTask>(&spec.task);
  if (!task) throw std::invalid_argument("MakeScrewSimulationInput: not a screw task (Validate refuses simulate for it)");
  ScrewSimulationInput input;
  input.world.robot = spec.model;
  input.world.geometry = &geometry;
  input.world.settings = sim.settings;
  if (spec.scene) input.world.obstacles = spec.scene->obstacles;
  physics::GripperMount g;
  g.part = gripper;
  g.grip_force_n = sim.grip_force_n;
  g.finger_speed_m_s = sim.finger_speed_m_s;
  // Open between strokes to the head plus the clearance on each side (the closed limit less that).
  const int finger = gripper.links.size() > 1 ? 1 : 0;
  g.open_position_m = std::max(0.0, gripper.links[static_cast<std::size_t>(finger)].upper -
                                        (0.5 * HeadDiameter(bolt) + sim.open_clearance_m));
  input.world.gripper = g;
  physics::BoltMount b;
  b.part = bolt;
  b.pitch_m = task->pitch_m;
  b.friction_torque_nm = sim.thread_friction_torque_nm;
  b.seating_torque_nm = sim.seating_torque_nm;
  input.world.bolt = b;
  for (const auto& p : solution.points) input.q.push_back(p.q);
  input.strokes = task->strokes;
  input.screw_points = task->screw_points;
  input.reset_points = task->reset_points;
  input.roll_per_stroke_rad = task->theta7_to_rad - task->theta7_from_rad;
  input.q_start = spec.initial_joints;
  input.options = sim.options;
  return input;
}

std::unique_ptr<RunStep> MakeSimulationStep() { return std::make_unique<SimulationStep>(); }

}  // namespace srsplan::planner
