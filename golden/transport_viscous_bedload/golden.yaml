# Golden regime: sediment transport, viscous bedload (the paper's Table S1 row s = 2.65, Ga = 5).
regime: transport_viscous_bedload
description: >-
  Paper scene S1 (sediment transport) in its viscous bedload regime: quasi-2D spheres (s = 2.65,
  Ga = 5, Theta = 0.8) on a glued base, driven by a 1D RANS fluid at the Shields stress; k = 5000
  m g/d, e = 0.9, mu_c = 0.5. The reference holds the rheology of the transport layer and the
  steady-state momentum balance (-P_xz + tau_f = tau, P_zz = the overburden) with the flux.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  paper: {scene: scene_paper.yaml, seeds: [11]}
# From t = 200: the flux is steady from about t = 220 (it grows from 0.3 at t = 30 to 1.5).
analysis: {from: 200, axes: z, width: 0.5, blocks: 10, resamples: 200}
