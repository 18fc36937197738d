#pragma once

#include <string>

#include "scene/physics/screw_simulation.h"

namespace srsplan::planner {

/** The physics check of a screw run (issue 11): every solver's trajectory in a fresh, identical world. */
struct SimulationSpec {
  physics::PhysicsSettings settings;
  physics::ScrewSimulationOptions options;
  /** The gripper's and the bolt's URDFs (resolved paths). */
  std::string gripper_urdf;
  std::string bolt_urdf;
  /** Force of each finger's closing motor (N) and finger speed (m/s). */
  double grip_force_n{40.0};
  double finger_speed_m_s{0.05};
  /** Thread friction torque (N m); the pitch is the screw task's. */
  double thread_friction_torque_nm{0.05};
  /** Gap between each pad and the head when the gripper opens between strokes (m). */
  double open_clearance_m{0.003};
};

}  // namespace srsplan::planner
