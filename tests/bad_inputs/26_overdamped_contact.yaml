scene:
  contact: {gamma_n: 1e6}
