# Side by side with the published study (README, "Against the published
# study"), at its fidelity: theta = 26 deg, thin walls (r_w = 0); no obstacle, the
# D scan 1.4-2.8 m (step 0.1) at H = 3 m and the H scan 1.5-6 m (step 0.5)
# at D = 2 m, 8 samples of 60 s (5 s warm-up) per point: 26 points, about
# 1.2 core-hours. The published values at theta = 26 deg (32 samples of
# 60 s, N = 414): no obstacle 74.2 +- 0.1, best over D 77.8 +- 0.3, best
# over H 85.7 +- 0.1 discs/s.
name: published_comparison_thin_theta26
scene:
  hopper: {angle: 26, wall_thickness: 0}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414}
run: {duration: 60, warmup: 5, samples: 8, seed: 7}
sweep:
  - union:
      - {parameter: obstacle.diameter, values: [none, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4,
                                                2.5, 2.6, 2.7, 2.8]}
      - {parameter: obstacle.height, values: [1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0]}
# The published values are marked on the plots: their positions in D and
# H are not given, so they are lines.
outputs:
  plots:
    - type: flowrate_vs_parameter
      x: obstacle.diameter
      size: [1100, 750]
      references:
        - {label: "published: no obstacle, 74.2", flowrate: 74.2, error: 0.1}
        - {label: "published: best over D, 77.8", flowrate: 77.8, error: 0.3}
    - type: flowrate_vs_parameter
      x: obstacle.height
      size: [1100, 750]
      references:
        - {label: "published: no obstacle, 74.2", flowrate: 74.2, error: 0.1}
        - {label: "published: best over H, 85.7", flowrate: 85.7, error: 0.1}
    - type: flowrate_vs_aperture
      size: [1100, 750]
      references:
        - {label: "published: no obstacle, 74.2", flowrate: 74.2, error: 0.1}
        - {label: "published: best over D, 77.8", flowrate: 77.8, error: 0.3}
        - {label: "published: best over H, 85.7", flowrate: 85.7, error: 0.1}
