run: {duration: 10, warmup: 10}
