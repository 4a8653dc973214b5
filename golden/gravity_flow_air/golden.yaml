# Golden regime: a rapid gravity flow in ambient air (the paper's Table S1 row s = 2000, Ga = 5).
regime: gravity_flow_air
description: >-
  Paper scene S2 (rapid gravity flows in static air): quasi-2D spheres (s = 2000, Ga = 5) flowing
  down a glued base inclined at 54 degrees, under gravity, buoyancy and the drag of the air at rest;
  k = 5000 m g/d, e = 0.9, mu_c = 0.5. The reference holds the rheology of the flowing layer, the
  steady-state momentum balance (P_xz = the load along the slope of the grains above, gravity less
  drag; P_zz = the buoyant overburden) and the flux.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20], check: 3}
  paper: {scene: scene_paper.yaml, seeds: [11]}
# From t = 100: the flow is steady from about t = 80.
analysis: {from: 100, axes: z, width: 0.5, blocks: 10, resamples: 200}
