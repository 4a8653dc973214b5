# Golden regime: sediment transport, turbulent bedload (the paper's Table S1 row s = 2.65, Ga = 20).
regime: transport_turbulent_bedload
description: >-
  Paper scene S1 (sediment transport) in its turbulent bedload regime: quasi-2D spheres (s = 2.65,
  Ga = 20, Theta = 0.8) on a glued base, driven by a 1D RANS fluid (van Driest mixing length) at
  the Shields stress; k = 5000 m g/d, e = 0.9, mu_c = 0.5. The reference holds the rheology of the
  transport layer and the steady-state momentum balance (-P_xz + tau_f = tau, P_zz = the
  overburden) with the flux.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  paper: {scene: scene_paper.yaml, seeds: [11]}
# From t = 100: the flux reaches its level (0.7-0.9, fluctuating) by t = 40.
analysis: {from: 100, axes: z, width: 0.5, blocks: 10, resamples: 200}
