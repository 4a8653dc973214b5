# Benchmark scene: a 3D rotating drum for the side-by-side timing against LAMMPS
# (benchmarks/vs_lammps_scene.sh), with physics LAMMPS expresses exactly: linear contacts with
# LAMMPS's damping (gamman, gammat) and sliding rule, scheme lammps. Radius 20 d, periodic width
# 5 d along the axis (the drum lammps.md timed), 3000 spheres (d = 1, about 35 % fill), gravity,
# turning at Fr = omega^2 R / g = 0.01. Units d, rho_p, g.
scene: bench-drum-3d-linear
units: {length: d, density: rho_p, acceleration: g}
dimension: 3
domain: {size: [41, 5, 41], periodic: [y]}
particles:
  count: 3000
  diameter: {mean: 1.0}
  seed: 3
contact:
  normal: {law: linear, stiffness: 100000, damping: lammps_gamman, gamman: 200}
  tangential: {law: history, friction: 0.5, stiffness_ratio: 0.2857142857142857, damping: lammps_gammat, gammat: 100, convention: lammps}
forces: [{gravity: [0, 0, -1]}]
walls:
  - {type: cylinder, name: drum, axis: [0, 1, 0], point: [20.5, 0, 20.5], radius: 20, rotation_rate: 0.02236}
time: {dt: 0.00025, duration: 10, scheme: lammps}
neighbor: {skin: 0.2}
