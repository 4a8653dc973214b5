# The embedded default: a short 2D dry shear of 1000 polydisperse disks under Lees-Edwards images,
# the paper's contact parameters (linear, e = 0.1, mu_c = 0.4, k = 2000 P d); units d, rho_p, P.
scene: default-dry-shear-2d
units: {length: d, density: rho_p, stress: P}
dimension: 2
domain:
  size: [42, 42]
  periodic: [x, z]
  lees_edwards: {shear_rate: 0.05}
particles:
  shape: disk
  count: 1000
  diameter: {mean: 1.0, spread: 0.2}
  density: 1.0
  seed: 7
  initial_velocity: {affine_shear: true, temperature: 0.001}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4, stiffness_ratio: 0.5}
time: {dt_over_tc: 0.02, duration: 40}
output: {file: default.h5, every: 2.0, contacts: true}
