sweep:
  - union:
      - {parameter: obstacle.diameter, values: [1.5, 2]}
    parameter: hopper.angle
