# Wiping (task kind plan): the tool point held on the plane z = 0.2 m and pointing down (axis + plane),
# around a box standing on the table between start and goal; the box is taller than the plane, so the
# tool must go round it within the plane. Start and goal were solved by the SRS IK at swivel 0 for the
# tool at (0.6, -0.35, 0.2) and (0.6, 0.35, 0.2) m (tool offset 0.05 m).
name: plan_wipe_plane
description: "Tool on the table plane, pointing down, around a box: srs vs newton"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.528074, 1.003003, 0.0, -1.120110, 0.0, 1.018479, 2.613518]
task:
  kind: plan
  goal_joints: [0.528074, 1.003003, 0.0, -1.120110, 0.0, 1.018479, -2.613518]
  constraint:
    axis: [0, 0, -1]
    plane: {point_m: [0, 0, 0.2], normal: [0, 0, 1]}
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.05]}
  planner: RRTConnect
  projections: [srs, newton]
  time_limit_s: 30
  seed: 1
  region: {min_m: [0.2, -0.8, 0.15], max_m: [0.9, 0.8, 0.25]}
scene:
  obstacles:
    - name: box
      box: {size_m: [0.2, 0.15, 0.3]}
      position_m: [0.6, 0.0, 0.15]
