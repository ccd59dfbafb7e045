scene: {obstacle: {diameter: 2, height: 3}}
sweep:
  - {parameter: hopper.angle, values: [30, 40]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.5, 5]}
      - {parameter: obstacle.height, values: [3, 4]}
