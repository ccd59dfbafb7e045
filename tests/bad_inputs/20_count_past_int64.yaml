scene:
  particles: {count: 9223372036854775808}
