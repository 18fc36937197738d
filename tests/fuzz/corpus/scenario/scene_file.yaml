name: scene_file
robot: {urdf: ../meshes/iiwa14/urdf/iiwa14.urdf, package_path: [../meshes]}
initial_joints: [0.3, 0.5, 0.0, -1.3, 0.0, 0.9, 0.0]
solvers: {tracik: {timeout_ms: 5, workers: 1}}
task: {kind: square, side_m: 0.1, plane: yz, points_per_cycle: 8}
scene_file: circle_near_wall.yaml
