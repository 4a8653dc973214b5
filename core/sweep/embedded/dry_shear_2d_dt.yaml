# Error against run time for the bulk mu of the 2D dry shear cell: the CI-size cell at I = 0.1
# (golden/dry_shear_2d/scene_ci.yaml) at dt/t_c = 0.005 (the reference), 0.01, 0.02 and 0.05.
# Not beyond: at dt/t_c = 0.1 (dt * omega_max = 0.48, inside the core's guard of 0.5) the steady
# shear stops at t ~ 50 with two grains overlapping by more than 0.2 of a radius, the stability
# check's limit: several lasting contacts per grain raise the pack's highest frequency above the
# single contact's (the stability map shows the same edge).
sweep: dry_shear_2d_dt
label: 2D dry shear, I = 0.1, against dt/t_c
scene: embedded:golden_dry_shear_2d_ci
vary:
  time.dt_over_tc: [0.005, 0.01, 0.02, 0.05]
analysis: {from: 50, axes: z, width: 1.0, blocks: 10, resamples: 200}
