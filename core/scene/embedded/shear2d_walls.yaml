# 2D shear of 1000 polydisperse disks between two rough walls of glued grains moving at -V/2 and
# +V/2 (fixed gap; pressure control is a drive of the boundary-driven regimes). Gravity-free.
scene: shear-2d-glued-walls
units: {length: d, density: rho_p, stress: P}
dimension: 2
domain:
  size: [40, 48]
  periodic: [x]
particles:
  shape: disk
  count: 1000
  diameter: {mean: 1.0, spread: 0.2}
  seed: 5
  initial_velocity: {temperature: 0.1}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
walls:
  - {type: glued, side: bottom, thickness: 3.0, velocity: [-1.0, 0.0]}
  - {type: glued, side: top, thickness: 3.0, velocity: [1.0, 0.0]}
time: {dt_over_tc: 0.02, duration: 20}
output: {file: shear2d.h5, every: 1.0}
