run:
  samples: 4
  duration: 20
  samples: 8
