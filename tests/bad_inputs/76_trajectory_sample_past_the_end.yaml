run: {duration: 10, warmup: 2, samples: 2}
outputs:
  trajectory: {every: 0.1, samples: [0, 5]}
