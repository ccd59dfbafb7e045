# The built-in default experiment: the study's default hopper (theta = 30 deg,
# N = 414 discs of d = 0.317 m) with the default obstacle (D = 2 m, H = 3 m)
# and without one, 8 samples of 40 s each (about 1.5 minutes on 2 cores),
# with a snapshot panel at t = 20 s, two snapshots and the flowrate plot.
name: default
description: default hopper with and without the D = 2 m obstacle
scene:
  box: {width: 12, height: 32}
  hopper: {neck_width: 2, angle: 30}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414, diameter: 0.317, mass: 7.89}
  contact: {kn: 1.0e8, kt_over_kn: 0.1, friction: 0.2, gamma_n: 800, gamma_t: 80}
  gravity: 10
  refill: keep
run:
  duration: 40
  warmup: 5
  dt: auto
  samples: 8
  seed: 1
  band: {half_height: 0.05, snapshots: 800}
sweep:
  - parameter: obstacle.diameter
    values: [none, 2.0]
outputs:
  results: results.h5
  snapshots: {times: [10, 20], samples: [0], points: [1], size: [700, 1400]}
  panels:
    - {time: 20, sample: 0, size: [1400, 1200]}
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter}
    - {type: velocity_density}
