# The main job's sweep: the CI-size 2D dry shear cell (golden/dry_shear_2d/scene_ci.yaml: 1000
# polydisperse disks between rough walls, P = 1, k = 2000 P d, e = 0.1, mu_c = 0.4) at five mean
# shear rates, i.e. inertial numbers I = gdot d / sqrt(P/rho_p) from 0.01 to 0.2. Slower members run
# longer, so that each accumulates a few strain units after the transient (the top wall lands by
# t ~ 45; the shear profile then needs a strain of about 1-2 to settle), and write frames less often.
sweep: dry_shear_2d_rates
label: 2D dry shear (mu_c = 0.4, e = 0.1) at I = 0.01 ... 0.2
scene: embedded:golden_dry_shear_2d_ci
members:
  - {name: I0.20, set: {drive.mean_shear_rate: 0.2, time.duration: 100, output.every: 0.5}, analysis: {from: 50}}
  - {name: I0.10, set: {drive.mean_shear_rate: 0.1, time.duration: 100, output.every: 0.5}, analysis: {from: 50}}
  - {name: I0.05, set: {drive.mean_shear_rate: 0.05, time.duration: 160, output.every: 1.0}, analysis: {from: 70}}
  - {name: I0.02, set: {drive.mean_shear_rate: 0.02, time.duration: 300, output.every: 2.0}, analysis: {from: 110}}
  - {name: I0.01, set: {drive.mean_shear_rate: 0.01, time.duration: 500, output.every: 2.0}, analysis: {from: 160}}
analysis: {axes: z, width: 1.0, blocks: 10, resamples: 200}
