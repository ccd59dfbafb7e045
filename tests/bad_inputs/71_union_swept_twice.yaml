sweep:
  - {parameter: obstacle.diameter, values: [1.5, 2]}
  - union:
      - {parameter: obstacle.height, values: [2, 4]}
      - {parameter: obstacle.diameter, values: [2.5]}
