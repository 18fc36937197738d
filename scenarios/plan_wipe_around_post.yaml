# A plane task around an object on the table (task kind plan): the tool point held on the plane
# z = 0.15 m and pointing down (axis + plane, roll free; 0.05 m below the flange), from one side of a
# post standing on the table to the other. The post (radius 0.08 m, 0.5 m tall) is taller than the
# plane, so the tool goes round it within the plane. Start and goal were solved by the SRS IK at swivel
# 0 for the tool at (0.55, -0.3, 0.15) and (0.55, 0.3, 0.15) m, roll -1.57 rad.
name: plan_wipe_around_post
description: "Tool on a plane above the table, pointing down, around a post"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.49934672168013006, 0.94576657590423052, 0.0, -1.3995559024816082, 0.0, 0.7962701752039546, 1.0722459319096631]
task:
  kind: plan
  goal_joints: [0.49934672168013006, 0.94576657590423052, 0.0, -1.3995559024816082, 0.0, 0.7962701752039546, 2.0709393752699232]
  constraint:
    axis: [0, 0, -1]
    plane: {point_m: [0, 0, 0.15], normal: [0, 0, 1]}
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.05]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton, atlas, tangent_bundle]
  time_limit_s: 30
  seed: 1
scene:
  obstacles:
    - name: table
      box: {size_m: [0.6, 1.2, 0.04]}
      position_m: [0.6, 0.0, 0.02]
    - name: post
      cylinder: {radius_m: 0.08, length_m: 0.5}
      position_m: [0.6, 0.0, 0.29]
