# One cell of the verdict factorial (experiments/study/README.md): walls of
# thickness r_w = 0 m, wall friction as the discs', refill keep, disc
# friction 0.3, damping mass effective; in the half fraction I = +ABCDE.
# No obstacle, the D scan 1.6-2.3 m at H = 3 m and the H scan 2.8-3.6 m
# (step 0.1) plus 4, 5 and 6 m at D = 2 m, 8 samples of 20 s (5 s
# warm-up): 21 points x 8 samples, about 0.3 core-hours. It holds the same
# cell as thin_wall_same_keep.yaml, with its own seeds: run one or the other.
name: verdict_factorial_thin_wall_same_keep_mu0.3_effective
scene:
  hopper: {angle: 26, wall_thickness: 0}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
  contact: {friction: 0.3, damping_mass: effective}
  refill: keep
run: {duration: 20, warmup: 5, samples: 8, seed: 1}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3]}
      - {parameter: obstacle.height, values: [2.8, 2.9, 3.0, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 4.0, 5.0, 6.0]}
