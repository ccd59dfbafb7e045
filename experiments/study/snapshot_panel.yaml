# The study's picture: theta = 30 deg, no obstacle and D = 1.8, 2, 3 m
# (H = 3 m), side by side at t = 20 s. One sample per scene is the figure;
# the flowrates of the same run are a by-product.
name: study_snapshot_panel
scene:
  hopper: {angle: 30}
  obstacle: {diameter: 2, height: 3}
run: {duration: 20, warmup: 5, samples: 1, seed: 1}
sweep:
  - {parameter: obstacle.diameter, values: [none, 1.8, 2.0, 3.0]}
outputs:
  panels:
    - {time: 20, sample: 0, size: [2400, 1400]}
