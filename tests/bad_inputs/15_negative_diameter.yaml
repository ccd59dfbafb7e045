scene:
  particles: {diameter: -0.317}
