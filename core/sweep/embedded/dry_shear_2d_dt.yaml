# Error against run time for the bulk mu of the 2D dry shear cell: the CI-size cell at I = 0.1
# (golden/dry_shear_2d/scene_ci.yaml) at four time steps, dt/t_c = 0.005 (the reference) to 0.04.
# Not beyond: at dt/t_c = 0.05 and 0.1 (dt * omega_max = 0.24 and 0.48, inside the core's guard of
# 0.5) the run stops while the top wall lands on the loose initial packing (t ~ 10-20): grains
# overlap by more than 0.2 of a radius, the stability check's limit. The wall's landing, not the
# steady shear, sets this scene's largest usable time step.
sweep: dry_shear_2d_dt
label: 2D dry shear, I = 0.1, against dt/t_c
scene: embedded:golden_dry_shear_2d_ci
vary:
  time.dt_over_tc: [0.005, 0.01, 0.02, 0.04]
analysis: {from: 50, axes: z, width: 1.0, blocks: 10, resamples: 200}
