name: x
sweep: [{parameter: obstacle.diameter, values: [none, 2]}]
outputs:
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter, references: [{label: published, error: 0.3}]}
