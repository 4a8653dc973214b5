# Golden regime: the dry 3D rotating drum (paper scene S6).
regime: drum_3d_dry
description: >-
  Paper scene S6 (dry rotating drum, 3D): monodisperse spheres in a closed cylinder turning about
  its horizontal axis at Fr = omega^2 R / g = 0.01, Hertz contacts with constant e = 0.5
  (k = 17000 m g / d^{3/2}), mu_c = 0.5 on grains and walls, about 35 % fill. CI: R = 10 d, width
  5 d, 640 spheres; paper: R = W = 20 d, 10 000 spheres.
# Closed cells on the law: their rms relative scatter about mu = c_mu sqrt(Pe) may reach 0.3 (the
# default 0.15 is the shear cell's). The reference core's own CI drum scatters 0.21 (dry, seed 11)
# and 0.14 (lubricated at 3/16): the fields vary steeply across a flowing layer only ~3 d deep, and
# a cell of the surface or of the wall boundary layer sits off the bulk law.
law_max_scatter: 0.3
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20], check: 5}
  paper: {scene: scene_paper.yaml, seeds: [11, 12, 13]}
# Reading (a) of the paper's 3d x 3d x 20d kernel (physics.md 4.4): full in-plane width 3 d
# (sd 0.5 d, cut at 3 sd), averaged over the whole drum width. From t = 40, after the surface has
# reached its dynamic angle (it stays within a degree of it from t ~ 25 on at CI size).
analysis: {from: 40, axes: xz, width: 0.5, blocks: 10, resamples: 200, drum: scene}
