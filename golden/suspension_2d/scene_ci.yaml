# Golden regime suspension_2d, CI size: the paper's 2D sheared suspension (physics.md 3.1-3.3):
# the dry_shear_2d cell (its walls, pressure wall with damping, drive, contacts and grains) in a
# density-matched viscous fluid, eta_f / sqrt(rho_p P d^2) = 0.1, with Stokes drag and torque of
# each grain against the imposed affine flow (forces: viscous_drag). I = 0.1, so
# I_nu = eta_f gdot / P = 0.01 and K = sqrt(I^2 + 5 I_nu) = 0.245: between the inertial and the
# viscous regime, where mu(I) and mu(K) part. Units d, rho_p, P.
# The drag acts from t = 50: the cell compacts dry under its wall first (by t ~ 45), then dilates
# to its suspension state; started in the fluid from the loose packing, the drag would hold the
# pack far from its steady gap for hundreds of time units (golden/README.md).
scene: golden-suspension-2d-ci
units: {length: d, density: rho_p, stress: P}
dimension: 2
domain: {size: [40, 46], periodic: [x]}
particles:
  shape: disk
  count: 1000
  diameter: {mean: 1.0, spread: 0.2}
  seed: 11
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
walls:
  - {type: glued, name: bottom, side: bottom, thickness: 3.0}
  - {type: glued, name: top, side: top, thickness: 3.0, pressure: 1.0, damping: 40}
drive: {mean_shear_rate: 0.1}
forces: [{viscous_drag: {viscosity: 0.1, from: 50}}]
time: {dt_over_tc: 0.02, duration: 200}
output: {every: 0.5, contacts: true}
