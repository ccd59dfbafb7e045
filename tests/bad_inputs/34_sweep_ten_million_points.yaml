sweep: {parameter: particles.count, from: 1, to: 10000000, step: 1}
