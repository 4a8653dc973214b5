# Sheared suspensions (issue 5): the CI-size shear cell with Stokes drag and torque against the
# imposed affine flow (forces: viscous_drag) at eta_f / sqrt(rho_p P d^2) = 1e-3 ... 10. The shear
# rate falls at the high viscosities so that the viscous number I_nu = eta_f gdot / P stays <= 0.1
# (mu < 1, a compressive contact stress). eta_f = 10 is the largest the explicit drag allows at
# dt/t_c = 0.02 (dt gamma = 0.48 for the lightest disk's spin, against the 0.5 guard).
#   demcheck sweep golden/dry_shear_2d/sweep_suspension.yaml -o out/sweep/suspension   (~2 min, 2 cores)
sweep: dry_shear_2d_suspension
label: 2D sheared suspension, eta_f = 1e-3 ... 10
scene: scene_ci.yaml
members:
  - {name: eta0.001, set: {forces: [{viscous_drag: {viscosity: 0.001}}], drive.mean_shear_rate: 0.1}}
  - {name: eta0.01, set: {forces: [{viscous_drag: {viscosity: 0.01}}], drive.mean_shear_rate: 0.1}}
  - {name: eta0.1, set: {forces: [{viscous_drag: {viscosity: 0.1}}], drive.mean_shear_rate: 0.1}}
  - {name: eta1, set: {forces: [{viscous_drag: {viscosity: 1.0}}], drive.mean_shear_rate: 0.05, time.duration: 160, output.every: 1.0}, analysis: {from: 70}}
  - {name: eta10, set: {forces: [{viscous_drag: {viscosity: 10.0}}], drive.mean_shear_rate: 0.01, time.duration: 500, output.every: 2.0}, analysis: {from: 160}}
analysis: {from: 50, axes: z, width: 1.0, blocks: 10, resamples: 200}
