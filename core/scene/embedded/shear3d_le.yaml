# 3D Lees-Edwards shear of 4000 polydisperse spheres (linear contacts, e = 0.9, mu_c = 0.5).
scene: shear-3d-lees-edwards
units: {length: d, density: rho_p, stress: k_n/d}
dimension: 3
domain:
  size: [18, 18, 18]
  periodic: [x, y, z]
  lees_edwards: {shear_rate: 0.1}
particles:
  shape: sphere
  count: 4000
  diameter: {mean: 1.0, spread: 0.1}
  seed: 3
  packing: {method: lattice}
  initial_velocity: {affine_shear: true, temperature: 0.01}
contact:
  normal: {law: linear, stiffness: 200000, restitution: 0.9}
  tangential: {law: history, friction: 0.5, stiffness_ratio: 0.2857142857142857}
time: {dt_over_tc: 0.02, duration: 5.0}
neighbor: {skin: 0.3}
output: {file: shear3d.h5, every: 0.5, contacts: true}
