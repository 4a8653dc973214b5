# Golden regime: sediment transport, viscous saltation (the paper's Table S1 row
# s = 100, Ga = 10).
regime: transport_viscous_saltation
description: >-
  Paper scene S1 (sediment transport) in its viscous saltation regime: quasi-2D spheres
  (s = 100, Ga = 10, Theta = 0.25) on a glued base, driven by a 1D RANS fluid (van Driest mixing
  length) at the Shields stress; k = 5000 m g/d, e = 0.9, mu_c = 0.5. The reference holds the
  rheology of the bed surface and the transport layer, the momentum balance and the flux.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  paper: {scene: scene_paper.yaml, seeds: [11]}
# From t = 100: the flux settles by t ~ 50.
analysis: {from: 100, axes: z, width: 0.5, blocks: 10, resamples: 200}
