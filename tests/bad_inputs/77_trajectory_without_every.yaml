run: {duration: 10, warmup: 2}
outputs:
  trajectory: {samples: [0]}
