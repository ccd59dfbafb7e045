sweep:
  - union:
      - {parameter: obstacle.diameter, values: [1.5, 2]}
      - union:
          - {parameter: obstacle.height, values: [2, 4]}
