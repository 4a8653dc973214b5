# Golden regime dry_shear_2d, CI size: the paper's 2D dry shear cell (physics.md 3.2, 3.6) at
# I = gdot d / sqrt(P / rho_p) = 0.1: 1000 polydisperse disks (d in [0.8, 1.2]) between two rough
# walls of glued grains, periodic in x, the top wall held at P = 1, the mean shear rate held at 0.1
# as the gap changes. Linear contacts k = 2000 P d, e = 0.1, mu_c = 0.4. Units d, rho_p, P.
# The top wall's z motion is lightly damped (damping 40 = P L_x / (1 sqrt(P/rho_p))): it lands on
# the loose initial packing at most at sqrt(P/rho_p). Undamped it reaches about 1.1 and the jamming
# column then overlaps grains past 0.2 of a radius at mu_c = 100 or dt/t_c >= 0.05 (golden/README.md).
scene: golden-dry-shear-2d-ci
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
time: {dt_over_tc: 0.02, duration: 100}
output: {every: 0.5, contacts: true}
