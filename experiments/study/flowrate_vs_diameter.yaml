# Flowrate against obstacle diameter D (H = 3 m, N = 414) for each hopper
# angle, with the no-obstacle flowrate of each angle as its reference line,
# and the same data against the normalised aperture A/d. Full fidelity:
# 7 angles x 22 points x 32 samples of 60 s.
name: study_flowrate_vs_diameter
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
run: {duration: 60, warmup: 5, samples: 32, seed: 1}
sweep:
  - {parameter: hopper.angle, values: [26, 30, 35, 40, 45, 50, 55]}
  - {parameter: obstacle.diameter, values: [none, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0,
                                            2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0]}
outputs:
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.diameter, curves: hopper.angle, size: [1200, 800]}
    - {type: flowrate_vs_aperture, curves: hopper.angle, size: [1200, 800]}
