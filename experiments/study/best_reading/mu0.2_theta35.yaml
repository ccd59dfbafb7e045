# The reading at study fidelity (experiments/study/README.md, "The best
# reading at study fidelity"): the same reading with the published disc friction 0.2, for comparison
# (walls r_w = 0.1585 m (d/2), wall friction as the discs', refill at rest,
# disc friction 0.2, particle damping mass), at theta = 35 deg. No obstacle,
# the D scan 1.5-2.5 m (step 0.1) at H = 3 m and the H scan 2.2-3.4 m (step
# 0.1) at D = 2 m, 16 samples of 60 s (5 s warm-up): 25 points x 16
# samples, about 2.2 core-hours (1 h 10 min on 2 cores with the
# confirmation). The H scan is centred where the nominal aperture is
# A/d = 4.1 at D = 2 m, the aperture of both peaks of the verdict
# factorial's best cell at theta = 26 deg; the flowrate plots say
# whether its peak lies inside. bash run.sh mu0.2_theta35 runs it (resumable).
name: best_reading_mu0.2_theta35
scene:
  hopper: {angle: 35, wall_thickness: 0.1585}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
  contact: {friction: 0.2, damping_mass: particle}
  refill: rest
run: {duration: 60, warmup: 5, samples: 16, seed: 235}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.5]}
      - {parameter: obstacle.height, values: [2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0, 3.1, 3.2, 3.3, 3.4]}
outputs:
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter, size: [1100, 750]}
    - {type: flowrate_vs_parameter, x: obstacle.height, size: [1100, 750]}
    - {type: flowrate_vs_aperture, size: [1100, 750]}
