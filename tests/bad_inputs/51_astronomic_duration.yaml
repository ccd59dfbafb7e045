run: {duration: 1e300}
