scene:
  box: {width: 0}
