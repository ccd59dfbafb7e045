sweep:
  - {parameter: hopper.angle, from: 20, to: 40, step: 0.01}
  - {parameter: gravity, from: 1, to: 20, step: 0.01}
