sweep: {parameter: box.width, from: 3, to: 1e300, step: 1e-300}
