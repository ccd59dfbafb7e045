scene:
  particles: {count: 1e12}
