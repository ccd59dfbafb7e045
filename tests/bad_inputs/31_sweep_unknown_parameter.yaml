sweep: {parameter: hopper.colour, values: [1, 2]}
