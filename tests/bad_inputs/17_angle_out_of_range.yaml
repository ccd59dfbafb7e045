scene:
  hopper: {angle: 90}
