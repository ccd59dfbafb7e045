# The hopperlab side of the hopperlab-vs-LAMMPS benchmark (run.sh): the
# study's default scene with the default obstacle, one point.
# theta = 30 deg, W = 2 m, D = 2 m, H = 3 m, N = 414, dt = auto (t_c / 50).
# run.sh overrides the seed, samples and duration per sample.
name: compare_default
description: default hopper with the D = 2 m, H = 3 m obstacle (LAMMPS comparison)
scene:
  box: {width: 12, height: 32}
  hopper: {neck_width: 2, angle: 30}
  obstacle: {diameter: 2, height: 3}
  particles: {count: 414, diameter: 0.317, mass: 7.89}
  contact: {kn: 1.0e8, kt_over_kn: 0.1, friction: 0.2, gamma_n: 800, gamma_t: 80}
  gravity: 10
  refill: keep
run:
  duration: 20
  warmup: 5
  dt: auto
  samples: 4
  seed: 1
  band: {half_height: 0.05, snapshots: 800}
outputs:
  results: results.h5
