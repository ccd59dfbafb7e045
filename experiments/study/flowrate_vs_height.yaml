# Flowrate against obstacle height H above the neck (D = 2 m, N = 414) for
# each hopper angle, the no-obstacle flowrate as reference, and against A/d.
name: study_flowrate_vs_height
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
run: {duration: 60, warmup: 5, samples: 32, seed: 2}
sweep:
  - {parameter: hopper.angle, values: [26, 30, 35, 40, 45, 50, 55]}
  - {parameter: obstacle.height, values: [none, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.25, 3.5, 3.75,
                                          4.0, 4.5, 5.0, 5.5, 6.0]}
outputs:
  plots:
    - {type: flowrate_vs_parameter, x: obstacle.height, curves: hopper.angle, size: [1200, 800]}
    - {type: flowrate_vs_aperture, curves: hopper.angle, size: [1200, 800]}
