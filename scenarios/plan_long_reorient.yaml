# A long move with roll and swivel changes (task kind plan): the tool held pointing down (axis, roll
# free; 0.1 m below the flange) travels 1.1 m from the robot's right to its left past a pillar, turning
# its roll by 2.5 rad and its elbow from swivel -0.8 to +0.8 rad. Start and goal were solved by the SRS
# IK for the tool at (0.5, -0.5, 0.3) m, roll 0, swivel -0.8 and (0.3, 0.6, 0.5) m, roll 2.5 rad,
# swivel 0.8 (the same branch).
name: plan_long_reorient
description: "A long move past a pillar with a roll and a swivel change"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.39781173390517549, 1.0345040595758825, -0.94830319249159212, -0.96560836319408161, 0.78042631152422304, 1.448995462445124, 2.0053569976089096]
task:
  kind: plan
  goal_joints: [0.76054262675842366, 0.84409443166396614, 1.0020714439622826, -0.74250994396575454, -0.70122126332552803, 1.7899168230611546, 0.74218260034124073]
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
    - name: pillar
      cylinder: {radius_m: 0.07, length_m: 0.9}
      position_m: [0.6, 0.05, 0.45]
