scene:
  particles: {count: [414]}
