run:
  samples: 0
