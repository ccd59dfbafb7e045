run: {samples: true}
