run: {duration: 10, warmup: 2}
outputs:
  trajectory: {every: 0.00001}
