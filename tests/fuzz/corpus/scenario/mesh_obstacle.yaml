name: mesh_obstacle
robot:
  urdf: ../meshes/iiwa14/urdf/iiwa14.urdf
  collision: convex
initial_joints: {values: [0.526, -0.609, 0, -1.431, 0, -1.102, 0.526], convention: paper}
solvers: {srs: {q0: auto}, kdl: {}}
task: {kind: circle, radius_m: 0.05, points_per_cycle: 8, cycles: 2}
scene:
  obstacles:
    - {name: part, mesh: {file: ../meshes/iiwa14/meshes/collision/link_1.stl, scale: [1, 1, 1]}, position_m: [0.8, 0.8, 0], rpy_rad: [0, 0, 0.5]}
    - {name: floor, plane: {}, position_m: [0, 0, -0.01]}
  ignore: [{link: iiwa_link_0, obstacle: floor}]
  margin_m: 0.01
outputs: {plots: false}
