# Does a finer step move a peak? The cell with the largest gains in the
# record (walls r_w = 0.1585 m (d/2), wall friction as the discs', refill at
# rest, disc friction 0.3, particle damping mass: best D 1.8 m, best H
# 3.2 m on the 0.1 m grid) scanned again at a 0.05 m step around both
# peaks, with its own seeds: no obstacle, D 1.65-1.95 m at H = 3 m, H
# 3.05-3.35 m at D = 2 m, 8 samples of 20 s (5 s warm-up): 15 points x 8
# samples, about 0.2 core-hours. `hopperlab run finer_step.yaml --resume`;
# report.md's "Local flowrate peaks" names the peaks of each scan.
name: verdict_factorial_finer_step
scene:
  hopper: {angle: 26, wall_thickness: 0.1585}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
  contact: {friction: 0.3, damping_mass: particle}
  refill: rest
run: {duration: 20, warmup: 5, samples: 8, seed: 2}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.65, 1.7, 1.75, 1.8, 1.85, 1.9, 1.95]}
      - {parameter: obstacle.height, values: [3.05, 3.1, 3.15, 3.2, 3.25, 3.3, 3.35]}
