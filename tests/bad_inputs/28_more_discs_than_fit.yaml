scene:
  particles: {count: 100000}
