# Golden regime: the lubricated 3D rotating drum (paper scene S5) at eta_f / (rho_f omega d^2) = 3/16.
regime: drum_3d_lubricated
description: >-
  Paper scene S5 (lubricated rotating drum, 3D): the dry drum's grains, walls and contacts in a
  density-matched liquid at eta_f / (rho_f omega d^2) = 3/16, with Ness & Sun squeeze, shear and
  pump lubrication between grains (h_min = 0.001 a, h_max = 0.05 a), gravity only. CI: R = 10 d,
  width 5 d, 640 spheres; paper: R = W = 20 d, 10 000 spheres.
# Closed cells on the law: their rms relative scatter about mu = c_mu sqrt(Pe) may reach 0.3 (the
# default 0.15 is the shear cell's). The reference core's own CI drum scatters 0.21 (dry, seed 11)
# and 0.14 (lubricated at 3/16): the fields vary steeply across a flowing layer only ~3 d deep, and
# a cell of the surface or of the wall boundary layer sits off the bulk law.
law_max_scatter: 0.3
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20], check: 5}
  paper: {scene: scene_paper.yaml, seeds: [11, 12, 13]}
analysis: {from: 40, axes: xz, width: 0.5, blocks: 10, resamples: 200, drum: scene}
