# The paper's circle (scenarios/circle.yaml, Section 3.1) with a wall close to the elbow.
# How the wall was placed: without a scene, the SRS IK (q0 = 0) keeps the elbow point (joint 4's
# origin) above the tool, at x in [-0.29, -0.08] m, y in [-0.12, -0.007] m and z in [0.65, 0.77] m
# over each cycle, nearest the base's x-z plane (y = -0.007 m) at a quarter of the way round; the
# tool's circle stays at y <= -0.02 m and z = 0.398 m. A thin vertical wall (0.02 m thick, 1.0 m long,
# 0.7 m high) is set parallel to that plane just beyond, at y = 0.07 m (its near face at y = 0.06 m),
# from z = 0.45 to 1.15 m: it leaves the tool's circle and the start configuration clear (by 0.13 m),
# while the upper arm and elbow capsules (about 70 mm in radius) reach it once per cycle when the elbow
# stays above the tool as q0 = 0 keeps it (measured: about 9 mm of penetration, and KDL's and TRAC-IK's
# arms about 5 mm); with q0: auto the SRS IK turns the elbow away (swivel about -99 deg) and keeps
# about 19 mm of clearance, still drift-free.
# Compared: the SRS IK with q0 = 0, the SRS IK with `q0: auto` (the q0 whose path keeps the largest
# minimum clearance, still one q0 for the whole path: drift-free), KDL and TRAC-IK (both drift).
name: circle_near_wall
description: "Paper Sec. 3.1 circle beside a wall: srs (q0 = 0) against srs with q0: auto, KDL and TRAC-IK"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints:
  values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526]
  convention: paper
tolerances:
  position_m: 1.0e-6
  rotation_rad: 1.0e-6
solvers:
  kdl: {}
  tracik: {timeout_ms: 5}
  srs: {}
  srs_auto: {solver: srs, q0: auto}
task:
  kind: circle
  radius_m: 0.14
  plane: xy
  center_direction: [0, 1, 0]
  direction: ccw
  points_per_cycle: 100
  cycles: 20
scene:
  obstacles:
    - name: wall
      box: {size_m: [1.0, 0.02, 0.7]}
      position_m: [-0.2, 0.07, 0.8]
  margin_m: 0.0
