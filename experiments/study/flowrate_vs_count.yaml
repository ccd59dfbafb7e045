# Flowrate against obstacle diameter for five particle counts from 207 to
# 2185 (theta = 30 deg, H = 3 m), 8 samples each.
name: study_flowrate_vs_count
scene:
  obstacle: {diameter: 2, height: 3}
run: {duration: 60, warmup: 5, samples: 8, seed: 3}
sweep:
  - {parameter: particles.count, values: [207, 414, 828, 1500, 2185]}
  - {parameter: obstacle.diameter, values: [none, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0]}
outputs:
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter, curves: particles.count, size: [1200, 800]}
