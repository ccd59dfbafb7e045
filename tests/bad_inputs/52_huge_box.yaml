scene:
  box: {width: 1e6, height: 1e6}
