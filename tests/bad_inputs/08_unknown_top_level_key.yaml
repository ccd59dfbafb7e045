name: typo
sweeps: {parameter: hopper.angle, values: [30]}
