# Lubricated drums (issue 5): the CI drum dry and at the paper's eta_f / (rho_f omega d^2) = 1/160,
# 1/16 and 3/16 (omega = 0.0316, rho_f = rho_p = 1), pooled into one c_mu, with each member's
# dynamic angle of repose and flowing layer.
# The main job runs it (core/cli/main_job.cpp); the same sweep as golden/drum_3d_lubricated/sweep_viscosity.yaml.
sweep: drum_3d_viscosity
label: 3D rotating drum, eta_f / (rho_f omega d^2) = 0, 1/160, 1/16, 3/16
scene: embedded:golden_drum_3d_lubricated_ci
members:
  - {name: dry, set: {forces: [{gravity: [0, 0, -1]}]}}
  - {name: eta1_160, set: {forces: [{gravity: [0, 0, -1]}, {lubrication: {viscosity: 0.0001975}}]}}
  - {name: eta1_16, set: {forces: [{gravity: [0, 0, -1]}, {lubrication: {viscosity: 0.001975}}]}}
  - {name: eta3_16, set: {forces: [{gravity: [0, 0, -1]}, {lubrication: {viscosity: 0.005925}}]}}
analysis: {from: 40, axes: xz, width: 0.5, blocks: 10, resamples: 200, drum: scene}
