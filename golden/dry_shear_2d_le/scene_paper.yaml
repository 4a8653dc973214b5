# Golden regime dry_shear_2d_le, paper size: the Lees-Edwards variant of the paper's 2D dry shear (no
# walls): 1000 polydisperse disks (d in [0.8, 1.2]) in a periodic box sheared at gdot = 0.1 by
# Lees-Edwards images, at the solid fraction of the wall cell's bulk at I = 0.1 (phi = 0.518,
# area fraction 0.777). Sequential addition stops near an area fraction of 0.55, so the grains are
# placed in a 42 x 42 box and the box is compressed affinely to 32 x 32 over the first 20 time
# units while it shears (domain.compress). Linear contacts k = 2000, e = 0.1, mu_c = 0.4. Units
# d, rho_p, and the stress unit of the wall cell (its P = 1): at this phi and gdot the flow
# should carry P ~ 1, I ~ 0.1 and the wall cell's mu, which golden/README.md compares.
scene: golden-dry-shear-2d-le-paper
units: {length: d, density: rho_p, stress: P}
dimension: 2
domain: {size: [42, 42], periodic: [x, z], lees_edwards: {shear_rate: 0.1}, compress: {to: [32, 32], duration: 20}}
particles:
  shape: disk
  count: 1000
  diameter: {mean: 1.0, spread: 0.2}
  seed: 11
  initial_velocity: {affine_shear: true}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
time: {dt_over_tc: 0.02, duration: 1000}
output: {every: 2.0, contacts: true}
