# Turbulent saltation (s = 2000, Ga = 5) at three Shields numbers, sqrt(Theta) = 0.3, 0.4, 0.5
# (inside the paper's [0.3, 0.6]), pooled: whether the closed points of all three collapse on
# mu = c_mu sqrt(Pe), and mu_s* from their open points (paper Figs. 3 and S3-S4).
# demcheck sweep golden/transport_turbulent_saltation/sweep_theta.yaml (golden/README.md: figures).
sweep: turbulent_saltation_theta
label: turbulent saltation, s = 2000, Ga = 5, Theta = 0.09, 0.16, 0.25
scene: scene_ci.yaml
vary:
  forces.1.fluid.flow.shields: [0.09, 0.16, 0.25]
analysis: {from: 200, axes: z, width: 0.5, blocks: 10, resamples: 200}
jobs: 2
