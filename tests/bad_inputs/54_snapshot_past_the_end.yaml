run: {duration: 10, warmup: 2}
outputs:
  snapshots: {times: [5, 20]}
