# Sheared suspensions (issue 5): the CI-size shear cell with Stokes drag and torque against the
# imposed affine flow (forces: viscous_drag) at eta_f / sqrt(rho_p P d^2) = 1e-3 ... 10. The shear
# rate falls at the high viscosities so that the viscous number I_nu = eta_f gdot / P stays <= 0.1
# (mu < 1, a compressive contact stress). eta_f = 10 is the largest the explicit drag allows at
# dt/t_c = 0.02 (dt gamma = 0.48 for the lightest disk's spin, against the 0.5 guard); the
# eta_f -> infinity member runs overdamped dynamics instead (time.scheme: overdamped).
# The drag acts from t = 50 (viscous_drag.from): the cell first compacts dry under its wall, as
# the dry cell does by t ~ 45. Against the drag every volume change of the pack is slow (the
# grains' z motion is resisted like a Darcy flow): started in the fluid from the loose random
# packing, the wall was still descending at t = 100 for eta_f >= 0.1, 5 to 15 d above its
# steady gap, and the contact stress carried a third or less of the wall's load. From the dry
# steady state the pack dilates to its suspension state instead, over ~100 time units at eta_f = 1.
#   demcheck sweep golden/dry_shear_2d/sweep_suspension.yaml -o out/sweep/suspension   (~5 min, 2 cores)
sweep: dry_shear_2d_suspension
label: 2D sheared suspension, eta_f = 1e-3 ... 10
scene: scene_ci.yaml
members:
  - {name: eta0.001, set: {forces: [{viscous_drag: {viscosity: 0.001, from: 50}}], drive.mean_shear_rate: 0.1, time.duration: 150}, analysis: {from: 100}}
  - {name: eta0.01, set: {forces: [{viscous_drag: {viscosity: 0.01, from: 50}}], drive.mean_shear_rate: 0.1, time.duration: 150}, analysis: {from: 100}}
  - {name: eta0.1, set: {forces: [{viscous_drag: {viscosity: 0.1, from: 50}}], drive.mean_shear_rate: 0.1, time.duration: 200}, analysis: {from: 120}}
  - {name: eta1, set: {forces: [{viscous_drag: {viscosity: 1.0, from: 50}}], drive.mean_shear_rate: 0.05, time.duration: 300, output.every: 1.0}, analysis: {from: 180}}
  - {name: eta10, set: {forces: [{viscous_drag: {viscosity: 10.0, from: 50}}], drive.mean_shear_rate: 0.01, time.duration: 500, output.every: 2.0}, analysis: {from: 250}}
  # eta_f -> infinity (physics.md 3.4): overdamped dynamics, no grain inertia, from the loose start
  # (the drag cannot be switched on later: it is the dynamics). eta_f = 1 sets the time unit
  # eta_f / P; gdot = 0.1 gives I_nu = 0.1, K = sqrt(5 I_nu) = 0.71, I = St = 0.
  - {name: eta_inf, set: {forces: [{viscous_drag: {viscosity: 1.0}}], time.scheme: overdamped, drive.mean_shear_rate: 0.1, time.duration: 400, output.every: 1.0}, analysis: {from: 250}}
analysis: {from: 50, axes: z, width: 1.0, blocks: 10, resamples: 200}
