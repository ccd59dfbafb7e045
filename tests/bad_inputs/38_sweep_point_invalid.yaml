sweep:
  - {parameter: obstacle.diameter, values: [2, 7]}
