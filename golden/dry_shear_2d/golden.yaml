# Golden regime: 2D dry shear between rough walls at constant pressure and mean shear rate.
regime: dry_shear_2d
description: >-
  Paper scene S4 (dry uniform shear, 2D): 1000 disks, k = 2000 P d, e = 0.1, mu_c = 0.4, I = 0.1,
  walls of glued grains, top wall at constant P, constant mean shear rate.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20], check: 5}
  paper: {scene: scene_paper.yaml, seeds: [11, 12, 13]}
analysis: {from: 50, axes: z, width: 1.0, blocks: 10, resamples: 200}
