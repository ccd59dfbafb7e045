scene:
  hopper:
    angle: 30
   neck_width: 2
