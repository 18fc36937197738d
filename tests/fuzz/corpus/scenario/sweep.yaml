name: sweep
description: "two runs"
sweep:
  scenarios: [circle.yaml]
  position_tolerance_m: [1.0e-3, 1.0e-5]
solvers:
  srs: {exact_fixed_point: true}
