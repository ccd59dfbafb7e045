# The optimum against the hopper angle (N = 414): for each theta, the
# flowrate without obstacle, the best flowrate over the obstacle diameter D
# at H = 3 m and the best over its height H at D = 2 m, with where each lies
# and the aperture A/d there (bootstrap errors over samples). One union axis
# holds both scans and the no-obstacle point, so the angle multiplies
# 22 + 15 points, not 22 x 15. The D and H values are those of
# flowrate_vs_diameter.yaml and flowrate_vs_height.yaml (D = 2 m, H = 3 m
# is in both scans, run twice with its own seeds). Full fidelity:
# 7 angles x 37 points x 32 samples of 60 s.
name: study_optimum_vs_angle
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
run: {duration: 60, warmup: 5, samples: 32, seed: 3}
sweep:
  - {parameter: hopper.angle, values: [26, 30, 35, 40, 45, 50, 55]}
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0,
                                                2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0]}
      - {parameter: obstacle.height, values: [1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.25, 3.5, 3.75,
                                              4.0, 4.5, 5.0, 5.5, 6.0]}
outputs:
  plots:
    - {type: optimum_vs_parameter, x: hopper.angle, size: [1200, 800]}
    - {type: flowrate_vs_parameter, x: obstacle.diameter, curves: hopper.angle, size: [1200, 800]}
    - {type: flowrate_vs_parameter, x: obstacle.height, curves: hopper.angle, size: [1200, 800]}
