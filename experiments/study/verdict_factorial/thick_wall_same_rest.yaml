# One eighth of the verdict factorial (README, "Against the published
# study"): walls of thickness r_w = 0.1585 m, wall friction as the discs', refill rest.
# The eight files of this folder are the full 2^5 design over wall
# thickness (0, d/2), wall friction (as the discs', 0.5), refill (keep,
# rest), disc friction (0.2, 0.3) and damping mass (effective, particle), at
# theta = 26 deg. Each of this file's 4 cells: no obstacle, the D scan
# 1.6-2.3 m at H = 3 m and the H scan 2.8-3.6 m (step 0.1) plus 4, 5 and 6 m
# at D = 2 m, 8 samples of 20 s (5 s warm-up): 84 points x 8 samples, about
# 1.1 core-hours. `hopperlab factorial` combines the files' results.
name: verdict_factorial_thick_wall_same_rest
scene:
  hopper: {angle: 26, wall_thickness: 0.1585}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
  contact: {wall_friction: same}
  refill: rest
run: {duration: 20, warmup: 5, samples: 8, seed: 1}
sweep:
  - {parameter: contact.friction, values: [0.2, 0.3]}
  - {parameter: contact.damping_mass, values: [effective, particle]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3]}
      - {parameter: obstacle.height, values: [2.8, 2.9, 3.0, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 4.0, 5.0, 6.0]}
