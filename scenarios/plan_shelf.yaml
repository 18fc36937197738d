# A shelf with a low ceiling (task kind plan): the tool held pointing forward (+x, roll free; 0.1 m
# beyond the flange) is brought from beside the shelf into its compartment, whose boards leave 0.2 m
# between the bottom (top face at 0.30 m) and the ceiling (underside at 0.50 m) for the wrist's capsules
# (diameters 0.12-0.13 m). Start and goal were solved by the SRS IK at swivel 0 for the tool at
# (0.45, -0.35, 0.4) and (0.75, 0, 0.4) m, on the same branch.
name: plan_shelf
description: "Tool pointing forward, into a shelf compartment under a low ceiling"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-1.0014831356942344, 0.47893308322415384, 0.0, -2.0743166145629961, -1.081572681200957, -1.2669780019361185, 2.0827514978520276]
task:
  kind: plan
  goal_joints: [0.0, 0.64833109325195681, 0.0, -1.7510082769620028, 0.0, -0.82854304341906282, 1.5707963267948966]
  constraint:
    axis: [1, 0, 0]
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.1]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton, atlas, tangent_bundle]
  time_limit_s: 30
  seed: 1
scene:
  obstacles:
    - name: bottom
      box: {size_m: [0.4, 0.6, 0.04]}
      position_m: [0.75, 0.0, 0.28]
    - name: ceiling
      box: {size_m: [0.4, 0.6, 0.04]}
      position_m: [0.75, 0.0, 0.52]
    - name: back
      box: {size_m: [0.04, 0.6, 0.6]}
      position_m: [0.97, 0.0, 0.4]
    - name: side_left
      box: {size_m: [0.4, 0.04, 0.28]}
      position_m: [0.75, -0.32, 0.4]
    - name: side_right
      box: {size_m: [0.4, 0.04, 0.28]}
      position_m: [0.75, 0.32, 0.4]
