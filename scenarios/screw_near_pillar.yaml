# The screw task of scenarios/screw.yaml (paper Section 3.2) with a pillar beside the arm.
# How the pillar was placed: the screw run without a scene puts the elbow point (joint 4's origin) of
# the SRS IK at (-0.208, -0.121, 0.704) m for all 664 points (it moves 0.7 mm), while KDL's and
# TRAC-IK Distance's elbows swing 187 mm towards (-0.135, -0.281, 0.641) m during each stroke. The
# pillar stands on that swing, 0.16 m from the still SRS elbow along the swing's direction
# (0.415, -0.910) in the x-y plane: a vertical cylinder of radius 0.04 m from the floor to 1.2 m.
# The elbow links' capsules (srsplan model) are about 70 mm in radius, so the still SRS arm keeps about
# 50 mm of clearance while the swinging elbows pass through it.
# Expected (tests/scenario_run_test.cpp): SRS clear all along; KDL and TRAC-IK Distance collide.
name: screw_near_pillar
description: "Paper Sec. 3.2 screwing beside a pillar: the SRS elbow stays clear, swinging elbows hit it"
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
