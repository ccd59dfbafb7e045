outputs:
  snapshots: {times: [1], size: [100000, 100000]}
