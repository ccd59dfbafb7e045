# The published study's values (32 samples of 60 s, N = 414; the table of
# experiments/study/README.md, "Against the published study"), marked on
# the figures of `hopperlab angles --references`. It gives numbers at
# theta = 26 deg only; its verdict at the other angles is that the best
# obstacle beats the open hopper below 40 deg and not above. The gains are
# the differences of its flowrates, their errors combined.
optimum:
  - {label: "published, θ = 26°: no obstacle, 74.2", flowrate: 74.2, error: 0.1, x: 26}
  - {label: "published, θ = 26°: best over D, 77.8", flowrate: 77.8, error: 0.3, x: 26}
  - {label: "published, θ = 26°: best over H, 85.7", flowrate: 85.7, error: 0.1, x: 26}
gain:
  - {label: "published, θ = 26°: G_D = +3.6", flowrate: 3.6, error: 0.32, x: 26}
  - {label: "published, θ = 26°: G_H = +11.5", flowrate: 11.5, error: 0.14, x: 26}
aperture:
  - {label: "published, θ = 26°: no obstacle, 74.2", flowrate: 74.2, error: 0.1}
  - {label: "published, θ = 26°: best over H, 85.7", flowrate: 85.7, error: 0.1}
