sweep: {parameter: obstacle.diameter, from: 1, to: 3, step: 0}
