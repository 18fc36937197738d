#pragma once

#include <string>

#include "planner/screw_sequence.h"

namespace srsplan::planner {

/** The physics check of a screw run (issue 11): every solver's trajectory in a fresh, identical world. */
struct SimulationSpec {
  physics::PhysicsSettings settings;
  ScrewSimulationOptions options;
  /** The gripper's and the bolt's URDFs (resolved paths). */
  std::string gripper_urdf;
  std::string bolt_urdf;
  /** Force of each finger's closing motor (N) and finger speed (m/s). */
  double grip_force_n{40.0};
  double finger_speed_m_s{0.05};
  /** Thread friction torque (N m) while the head is off the plate; the pitch is the screw task's. */
  double thread_friction_torque_nm{0.05};
  /** Torque that turns the bolt further once its head bears on the plate (N m): 10 N m, the
   *  tightening torque of an M6 property class 8.8 bolt (VDI 2230, friction 0.12). */
  double seating_torque_nm{10.0};
  /** Gap between each pad and the head when the gripper opens between strokes (m). */
  double open_clearance_m{0.003};
};

}  // namespace srsplan::planner
