# Golden regime drum_3d_lubricated, CI size: the paper's lubricated rotating drum (physics.md 4.1-4.3) shrunk to
# radius 10 d and width 5 d: 640 monodisperse spheres (about 35 % fill) in a closed cylinder whose
# wall and end caps turn rigidly at omega about the y axis. Hertz contacts with constant e = 0.5
# (LIGGGHTS mapping), k_H = 17000 m g / d^{3/2} = 8901 rho_p g d^{3/2} (m = pi/6), nu = 0.3,
# mu_c = 0.5 against grains and walls. Units d, rho_p, g.
# omega is not given in the paper: Fr = omega^2 R / g = 0.01 (rolling regime), omega = 0.0316.
# The domain is the drum's bounding box; grains start at random inside the cylinder, fall, and are
# carried up the rising side until the surface avalanches at the dynamic angle of repose.
scene: golden-drum-3d-lubricated-ci
units: {length: d, density: rho_p, acceleration: g}
dimension: 3
domain: {size: [21, 5, 21]}
particles:
  count: 640
  diameter: {mean: 1.0}
  seed: 11
contact:
  normal: {law: hertz, stiffness: 8901, restitution: 0.5, poisson_ratio: 0.3}
  tangential: {law: history, friction: 0.5}
# Density-matched liquid (rho_f = rho_p), eta_f / (rho_f omega d^2) = 3/16: eta_f = 0.005925. Ness & Sun
# squeeze, shear and pump lubrication between grains, h_min = 0.001 a, h_max = 0.05 a; gravity
# only, no buoyancy or Stokes drag (physics.md 4.2: with buoyancy at s = 1 nothing would flow).
forces: [{gravity: [0, 0, -1]}, {lubrication: {viscosity: 0.005925, h_min: 0.001, h_max: 0.05}}]
walls:
  - {type: cylinder, name: drum, axis: [0, 1, 0], point: [10.5, 0, 10.5], radius: 10, rotation_rate: 0.0316}
  - {type: plane, name: cap_front, normal: [0, 1, 0], point: [10.5, 0, 10.5], rotation_rate: 0.0316}
  - {type: plane, name: cap_back, normal: [0, -1, 0], point: [10.5, 5, 10.5], rotation_rate: -0.0316}
time: {dt_over_tc: 0.05, duration: 70, impact_speed: 1.0}
output: {every: 0.5, contacts: true}
