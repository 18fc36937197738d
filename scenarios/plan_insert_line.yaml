# Insertion (task kind plan): the tool moves along a vertical line into a slot with its whole
# orientation fixed (pointing down), 0.3 m down from z = 0.5 m; a pillar stands where the elbow would
# swing if it turned towards +y. Start by the SRS IK at swivel 0 for the tool at (0.55, 0.2, 0.5) m; the
# goal is a pose (0.55, 0.2, 0.2) m solved on the start's branch at the start's swivel. Measured: both
# projections keep the swivel (the line and the fixed rotation leave the elbow's self-motion as the only
# other freedom), so the pillar stays 0.35 m from the arm; it guards against a plan that swings the elbow.
name: plan_insert_line
description: "Along a line into a slot with fixed orientation, a pillar near the elbow: srs vs newton"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [0.34877100358390717, 0.46830561939329068, 0.0, -1.2499758944548538, 0.0, 1.4233111397416489, -2.7928216500058864]
task:
  kind: plan
  goal_pose: {position_m: [0.55, 0.2, 0.2], rpy_rad: [3.141592653589793, 0, 0]}
  constraint:
    orientation: {rpy_rad: [3.141592653589793, 0, 0]}
    line: {point_m: [0.55, 0.2, 0.0], direction: [0, 0, 1]}
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.05]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton]
  time_limit_s: 30
  seed: 1
  region: {min_m: [0.5, 0.15, 0.15], max_m: [0.6, 0.25, 0.55]}
scene:
  obstacles:
    - name: pillar
      cylinder: {radius_m: 0.06, length_m: 0.5}
      position_m: [0.1, 0.55, 0.65]
