scene:
  obstacle: {diameter: 7, height: 3}
