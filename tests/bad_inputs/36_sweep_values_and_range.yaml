sweep: {parameter: hopper.angle, values: [30], from: 20, to: 40, step: 5}
