# Wiping (task kind plan): the tool point held on the plane z = 0.2 m and pointing down (axis + plane),
# around a box standing on the table between start and goal; the box is taller than the plane, so the
# tool must go round it within the plane. Start and goal were solved by the SRS IK at swivel 0 for the
# tool at (0.6, -0.35, 0.2) and (0.6, 0.35, 0.2) m (tool offset 0.05 m).
name: plan_wipe_plane
description: "Tool on the table plane, pointing down, around a box: srs vs newton"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.52807444842635964, 1.0030033707039512, 0.0, -1.1201101102696644, 0.0, 1.0184791726161775, 2.6135182051634334]
task:
  kind: plan
  goal_joints: [0.52807444842635964, 1.0030033707039512, 0.0, -1.1201101102696644, 0.0, 1.0184791726161775, -2.6135182051634334]
  constraint:
    axis: [0, 0, -1]
    plane: {point_m: [0, 0, 0.2], normal: [0, 0, 1]}
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.05]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton]
  time_limit_s: 30
  seed: 1
  region: {min_m: [0.2, -0.8, 0.15], max_m: [0.9, 0.8, 0.25]}
scene:
  obstacles:
    - name: box
      box: {size_m: [0.2, 0.15, 0.3]}
      position_m: [0.6, 0.0, 0.15]
