# An insertion beside an obstacle (task kind plan): the tool moves down a vertical line with its whole
# orientation held (pointing down), 0.35 m from z = 0.55 m, 0.14 m beside a vertical plate (the plane
# y = -0.02 m and beyond) that reaches from the table to 1 m. The line and the held orientation leave
# the elbow's self-motion as the only other freedom: the elbow must stay clear of the plate. Start by
# the SRS IK at swivel 1.0 rad (the elbow away from the plate) for the tool at (0.55, -0.16, 0.55) m; the goal is a pose 0.35 m lower
# solved on the start's branch at the start's swivel.
name: plan_insert_beside_plate
description: "Along a line with fixed orientation, beside a plate: the elbow kept clear"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.98119072328209356, 0.79587663653193352, 1.4477982153161399, -1.1875037095199736, -0.80510242260297182, 1.7521471077029382, 1.8008599750550134]
task:
  kind: plan
  goal_pose: {position_m: [0.55, -0.16, 0.2], rpy_rad: [3.141592653589793, 0, 1.57]}
  constraint:
    orientation: {rpy_rad: [3.141592653589793, 0, 1.57]}
    line: {point_m: [0.55, -0.16, 0.0], direction: [0, 0, 1]}
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.05]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton, atlas, tangent_bundle]
  time_limit_s: 30
  seed: 1
  region: {min_m: [0.5, -0.21, 0.15], max_m: [0.6, -0.11, 0.6]}
scene:
  obstacles:
    - name: plate
      box: {size_m: [0.6, 0.04, 1.0]}
      position_m: [0.55, 0.0, 0.5]
