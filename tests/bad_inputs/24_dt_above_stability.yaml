run: {dt: 0.001}
