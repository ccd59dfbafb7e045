run:
  samples: 4294967297
