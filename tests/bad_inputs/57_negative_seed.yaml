run: {seed: -1}
