# screw_near_pillar.yaml played in the physics world (issue 11): the pillar is a static body, so an elbow
# that swings into it is stopped by contact (reported with link, obstacle and time) and the bolt feels it.
name: screw_near_pillar_sim
description: "screw_near_pillar played in the Bullet world: does a swinging elbow hit the pillar, and what happens to the bolt"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints:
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
scene:
  obstacles:
    - name: pillar
      cylinder: {radius_m: 0.04, length_m: 1.2}
      position_m: [-0.142, -0.267, 0.6]
  margin_m: 0.0
simulate:
  enabled: true
  solver: sequential_impulse
  time_step_s: 0.001
  iterations: 100
  friction: 0.9
  grip_force_n: 40
  thread_friction_torque_nm: 0.05
