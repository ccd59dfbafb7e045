outputs:
  snapshots: {every: 1e-300}
