scene:
  particles: {count: 414.5}
