# `hopperlab optimize experiments/optimize_default.yaml`: the study's default
# hopper (theta = 30 deg, neck W = 2 m, N = 414 discs of d = 0.317 m) with
# the obstacle at H = 3 m above the neck; optimize searches its diameter
# (or, with --over height, its height at D = 2 m) for the highest flowrate
# and compares the best with no obstacle. Samples of 20 s (5 s warm-up):
# a budget of 96 samples took 20 min on one thread of the shared 2-core
# development machine (experiments/README.md, "hopperlab optimize").
name: optimize_default
description: the default hopper, obstacle at H = 3 m, for hopperlab optimize
scene:
  box: {width: 12, height: 32}
  hopper: {neck_width: 2, angle: 30}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414, diameter: 0.317, mass: 7.89}
run:
  duration: 20
  warmup: 5
  seed: 1
