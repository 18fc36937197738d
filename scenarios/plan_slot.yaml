# A narrow passage (task kind plan): the tool held pointing down (axis, roll free; a 0.1 m tool below the
# flange) is lowered from above a plate through a slot in it. The plate (0.04 m thick, top at 0.47 m) is
# two boxes with a 0.16 m gap between them, just wider than the wrist's capsules (diameters 0.12-0.13 m);
# at the goal the wrist link stands in the slot. Start and goal were solved by the SRS IK at swivel 0
# for the tool at (0.55, -0.3, 0.55) and (0.6, 0, 0.25) m, roll -1.57 rad (the same branch).
name: plan_slot
description: "Tool pointing down, lowered through a slot in a plate just wider than the wrist"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.49934672168012989, 0.58509779778014326, 0.0, -0.82028622823795849, 0.0, 1.7362086275716915, 1.0722459319096629]
task:
  kind: plan
  goal_joints: [0.0, 0.67150632352783102, 0.0, -1.4602858135267129, 0.0, 1.0098005165352493, 1.5715926535897933]
  constraint:
    axis: [0, 0, -1]
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.1]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton, atlas, tangent_bundle]
  time_limit_s: 30
  seed: 1
scene:
  obstacles:
    - name: plate_left
      box: {size_m: [0.5, 0.52, 0.04]}
      position_m: [0.6, -0.34, 0.45]
    - name: plate_right
      box: {size_m: [0.5, 0.52, 0.04]}
      position_m: [0.6, 0.34, 0.45]
