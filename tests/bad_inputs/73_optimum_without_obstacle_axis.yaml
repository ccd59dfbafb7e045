sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - {parameter: particles.count, values: [200, 400]}
outputs:
  plots:
    - {type: optimum_vs_parameter, x: hopper.angle}
