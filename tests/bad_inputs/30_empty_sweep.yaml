sweep: {parameter: hopper.angle, values: []}
