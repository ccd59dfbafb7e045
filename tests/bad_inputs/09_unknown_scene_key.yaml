scene:
  hoper: {angle: 30}
