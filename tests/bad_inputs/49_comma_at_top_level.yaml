name: x
, run: {samples: 2}
