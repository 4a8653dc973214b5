# Benchmark scene: dense 3D Lees-Edwards shear at phi = 0.055 (lammps.md's speed case), for the
# side-by-side timing against LAMMPS (benchmarks/vs_lammps_scene.sh --settle 30000). 4000 spheres,
# d uniform in [0.9, 1.1], start on a lattice in an 18^3 box (phi = 0.36) and compressed to
# 15.668^3 over t = 1.5 while shearing at gdot = 0.1, so that phi = 4000 (pi/6) E[d^3] / L^3 = 0.055
# (E[d^3] = 1.01). Linear contacts k_n = 2e5 with LAMMPS's damping (gamman = 58.59: e = 0.9 for the
# mean pair) and sliding rule, mu = 0.5, scheme lammps, dt = t_c/50, skin 0.3: the physics LAMMPS's
# gran/hooke/history expresses exactly. Units d, rho_p, k_n/d.
scene: bench-shear3d-dense-055
units: {length: d, density: rho_p, stress: k_n/d}
dimension: 3
domain:
  size: [18, 18, 18]
  periodic: [x, y, z]
  lees_edwards: {shear_rate: 0.1}
  compress: {to: [15.668, 15.668, 15.668], duration: 1.5}
particles:
  shape: sphere
  count: 4000
  diameter: {mean: 1.0, spread: 0.1}
  seed: 3
  packing: {method: lattice}
  initial_velocity: {affine_shear: true, temperature: 0.01}
contact:
  normal: {law: linear, stiffness: 200000, damping: lammps_gamman, gamman: 58.59284634605952}
  tangential: {law: history, friction: 0.5, stiffness_ratio: 0.2857142857142857, damping: lammps_gammat, gammat: 58.59284634605952, convention: lammps}
time: {dt_over_tc: 0.02, duration: 5.0, scheme: lammps}
neighbor: {skin: 0.3}
