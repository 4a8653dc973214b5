# Golden regime: 2D sheared suspension (eta_f = 0.1) between rough walls at constant pressure and mean shear rate.
regime: suspension_2d
description: >-
  Paper scene S3 (sheared suspension, 2D) at eta_f / sqrt(rho_p P d^2) = 0.1: the dry_shear_2d cell
  (1000 disks, k = 2000 P d, e = 0.1, mu_c = 0.4, I = 0.1) with Stokes drag and torque against the
  imposed affine flow.
sizes:
  ci: {scene: scene_ci.yaml, seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  paper: {scene: scene_paper.yaml, seeds: [11, 12, 13]}
# From t = 120: 70 time units after the drag is switched on, once phi has settled (the analysis
# warns when the bulk phi of the two halves of the window differ).
analysis: {from: 120, axes: z, width: 1.0, blocks: 10, resamples: 200}
