scene:
  ? {box: 1}
  : 2
