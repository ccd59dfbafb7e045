sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - union: []
