# The velocity-density study: N = 2185, theta = 30 deg, 8 samples, 800 band
# snapshots per sample. V and rho at the neck against D with three-zone fits,
# counted Q beside J = rho V W, and the per-snapshot V-rho scatter with its
# bilinear fit and critical density.
name: study_velocity_density
scene:
  obstacle: {diameter: 2, height: 3}
  particles: {count: 2185}
run: {duration: 60, warmup: 5, samples: 8, seed: 4, band: {half_height: 0.05, snapshots: 800}}
sweep:
  - {parameter: obstacle.diameter, values: [none, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0]}
outputs:
  plots:
    - {type: band_vs_parameter, x: obstacle.diameter, size: [1200, 800]}
    - {type: velocity_density, size: [1200, 800]}
