scene:
	hopper: {angle: 30}
