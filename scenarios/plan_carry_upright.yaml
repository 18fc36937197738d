# A glass carried upright (task kind plan): the tool's z axis held vertical (pointing down from the
# flange, the glass 0.1 m below it; roll free) from one side of a wall on the table to the other. The
# direct route is blocked by the wall (0.6 m high, 0.04 m thick), so the glass goes over it. Start and
# goal were solved by the SRS IK at swivel 0 for the tool at (0.6, -0.4, 0.35) and (0.6, 0.4, 0.35) m.
# Compared: the SRS projection and sampler against OMPL's Newton projection (at OMPL's 1e-4) and Atlas.
name: plan_carry_upright
description: "Glass held upright over a wall on a table: srs projection vs OMPL's newton and atlas"
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: capsules
initial_joints: [-0.58800260354756728, 0.88240268714224501, 0.0, -0.81580038347695372, 0.0, 1.4433895829705945, 2.5535900500422253]
task:
  kind: plan
  goal_joints: [0.58800260354756728, 0.88240268714224501, 0.0, -0.81580038347695372, 0.0, 1.4433895829705945, -2.5535900500422253]
  constraint:
    axis: [0, 0, -1]
    tolerance: 1.0e-6
    tool_offset: {position_m: [0, 0, 0.1]}
  planner: RRTConnect
  projections: [srs_chart, srs, newton, atlas]
  time_limit_s: 30
  seed: 1
scene:
  obstacles:
    - name: table
      box: {size_m: [0.6, 1.4, 0.05]}
      position_m: [0.65, 0.0, 0.025]
    - name: wall
      box: {size_m: [0.4, 0.04, 0.6]}
      position_m: [0.6, 0.0, 0.35]
