scene:
  hopper: {angle: .nan}
