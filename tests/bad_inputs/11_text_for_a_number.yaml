scene:
  box: {width: wide, height: 32}
