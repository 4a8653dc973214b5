# Golden regime: sediment transport, turbulent saltation (the paper's Table S1 row s = 2000, Ga = 5).
regime: transport_turbulent_saltation
description: >-
  Paper scene S1 (sediment transport) in its turbulent saltation regime: quasi-2D spheres
  (s = 2000, Ga = 5, Theta = 0.16) on a glued base, driven by a 1D RANS wind (van Driest mixing
  length) at the Shields stress; k = 4 x the paper's 5000 m g/d (the paper's k overlapped past
  r), e = 0.9, mu_c = 0.5. The reference holds the rheology of the bed surface and the transport
  layer (where mu falls below 0.1 at small Pe), the momentum balance and the flux.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  paper: {scene: scene_paper.yaml, seeds: [11]}
# From t = 200: the flux settles by t ~ 180 after the start-up overshoot.
analysis: {from: 200, axes: z, width: 0.5, blocks: 10, resamples: 200}
