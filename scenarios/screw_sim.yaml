# The screw scenario (paper Section 3.2, screw.yaml) played in the physics world (issue 11): the iiwa
# with a parallel two-finger gripper (Robotiq 2F-85 stroke, meshes/gripper_2f85) approaches an ISO 4017
# M6 bolt standing in a tapped plate (meshes/m6_bolt), closes on its head, strokes (tool roll 270 deg and
# 0.75 mm descent), opens, resets, closes and strokes again; every solver's trajectory runs in a fresh,
# identical world. Nothing holds the bolt but the pads' friction; the thread is a helical joint with a
# friction torque. Measured figures: README, "Physics".
name: screw_sim
description: "Paper Sec. 3.2 screwing played in the Bullet world: an M6 bolt turned by a parallel gripper"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
initial_joints:
  # The paper's convention (θ4 < 0); θ4 = +1.430 on the iiwa's URDF (the paper's Section 4.2).
  values: [0.527, -0.609, 0, -1.430, 0, -1.102, -3.0]
  convention: paper
tolerances:
  position_m: 1.0e-6
  rotation_rad: 1.0e-6
solvers:
  kdl: {}
  tracik_distance: {timeout_ms: 15}
  srs: {}
task:
  kind: screw
  theta7_range_rad: [-3.0, 1.714]
  pitch_m: 0.001
  lift_m: 0.002
  strokes: 2
  screw_points: 250
  reset_points: 164
simulate:
  enabled: true
  solver: sequential_impulse
  time_step_s: 0.001
  iterations: 100
  friction: 0.9
  grip_force_n: 40
  thread_friction_torque_nm: 0.05
