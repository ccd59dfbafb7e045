sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.5, 2]}
      - {parameter: obstacle.height, values: [2, 4]}
outputs:
  plots:
    - {type: optimum_vs_parameter, x: obstacle.height}
