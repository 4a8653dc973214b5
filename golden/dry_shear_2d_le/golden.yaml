# Golden regime: the Lees-Edwards variant of the 2D dry shear (no walls), at the wall cell's bulk phi.
regime: dry_shear_2d_le
description: >-
  Paper scene S4 without walls: 1000 polydisperse disks, k = 2000, e = 0.1, mu_c = 0.4, sheared at
  gdot = 0.1 by Lees-Edwards images at phi = 0.518 (the wall cell's bulk at I = 0.1), reached by
  compressing the box affinely over the first 20 time units.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20], check: 5}
  paper: {scene: scene_paper.yaml, seeds: [11, 12, 13]}
# From t = 40: 20 time units (a strain of 2) after the compression ends.
analysis: {from: 40, axes: z, width: 1.0, blocks: 10, resamples: 200}
