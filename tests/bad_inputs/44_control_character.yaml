scene:
  gravity: 10
