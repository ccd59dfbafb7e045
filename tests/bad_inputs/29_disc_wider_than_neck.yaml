scene:
  particles: {diameter: 2.5, mass: 100}
