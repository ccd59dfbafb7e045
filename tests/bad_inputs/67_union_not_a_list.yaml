sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - union: {parameter: obstacle.diameter, values: [1.5, 2]}
