# Error against cost on the default scene (experiments/compare/README.md, "Accuracy and cost"): the flowrate at
# dt = t_c/10 ... t_c/200 for velocity Verlet and Gear's 5th-order
# predictor-corrector, against velocity Verlet at the finest dt with the same
# seeds; the single-collision restitution and contact-time errors at each dt;
# and the standard error against samples and duration.
#   build/experiments/hopperlab accuracy experiments/error_vs_runtime.yaml
name: error_vs_runtime
scene:
  obstacle: {diameter: 2, height: 3}
run:
  duration: 25
  warmup: 5
  samples: 6
  seed: 1
  band: {snapshots: 0}
accuracy:
  dt_fractions: [0.1, 0.05, 0.02, 0.01, 0.005]
  integrators: [velocity_verlet, gear5]
  sample_counts: [2, 4, 6]
  durations: [10, 15, 25]
