sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - {parameter: hopper.angle, values: [35]}
