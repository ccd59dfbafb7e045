name: unclosed
sweep: {parameter: hopper.angle, values: [26, 30
