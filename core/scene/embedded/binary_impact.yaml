# Head-on impact of two unit spheres (d = 1, rho such that m = 1): the restitution test case.
scene: binary-impact
units: {length: d, density: m/d^3, time: arbitrary}
dimension: 3
domain: {size: [6, 6, 6], origin: [-3, -3, -3]}
particles:
  density: 1.909859317102744   # m = rho pi d^3 / 6 = 1
  list:
    - {position: [-0.55, 0, 0], velocity: [0.5, 0, 0], radius: 0.5}
    - {position: [0.55, 0, 0], velocity: [-0.5, 0, 0], radius: 0.5}
contact:
  normal: {law: linear, stiffness: 10000, restitution: 0.9}
time: {dt_over_tc: 0.01, duration: 0.4}
output: {file: impact.h5, every: 0.01}
