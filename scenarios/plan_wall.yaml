# The wall case (task kind plan) of srsplan_plan_benchmark: the tool (the flange, no offset) held pointing
# down from one side of a wall 0.6 m high in front of the robot to the other, tolerance 1e-6. Start and
# goal were solved by the SRS IK at swivel 0 for the tool at (0.55, -0.45, 0.30) and (0.55, 0.45, 0.30) m
# from theta_init [0, 0.6, 0, -1.4, 0, 1.1, 0] (tests/plan_fixtures.cpp solves them again and compares).
name: plan_wall
description: "Tool pointing down across a 0.6 m wall: the constrained planning benchmark's case"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.6857295109062862, 0.97695083391194981, -2.5899237181671601e-16, -1.0300803025677066,
                 2.3683106657890604e-16, 1.1345615171101369, 2.4558631426835071]
task:
  kind: plan
  goal_joints: [0.6857295109062862, 0.97695083391194981, 2.5899237181671601e-16, -1.0300803025677066,
                -2.3683106657890604e-16, 1.1345615171101369, -2.4558631426835071]
  constraint:
    axis: [0, 0, -1]
    tolerance: 1.0e-6
  planner: RRTConnect
  projections: [srs_chart, srs, newton, atlas, tangent_bundle]
  time_limit_s: 10
  seed: 1
scene:
  obstacles:
    - name: wall
      box: {size_m: [0.4, 0.04, 0.6]}
      position_m: [0.6, 0.0, 0.3]
