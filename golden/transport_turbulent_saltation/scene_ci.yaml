# Golden regime transport_turbulent_saltation, CI size: the paper's turbulent saltation (Table S1,
# s = 2000, Ga = 5, the flagship case of its Figs. 3, S3 and S4; physics.md §2) in a quasi-2D cell
# 40 d long. Units d (mean diameter), rho_p, g.
#   rho_f = 1/s = 0.0005; nu = sqrt(s - 1)/Ga = 8.942; eta_f = rho_f nu = 0.0044710 (air);
#   Theta = 0.16 (sqrt(Theta) = 0.4, inside the paper's [0.3, 0.6]): tau = Theta (1 - 1/s) = 0.15992,
#   u* = sqrt(tau / rho_f) = 17.9 sqrt(g d), u* d / nu = 2.0.
#   Regime: sqrt(s) Ga = 224 >= 80, s >= 10 and s^(1/4) Ga = 33.4 >= 32: turbulent saltation (Table II).
# Spheres move in x-z and turn about y (dimension 2, shape sphere), diameters uniform in [0.8, 1.2] d
# (physics.md §2.5 CHOICE); e = 0.9, mu_c = 0.5 (the paper's).
# The stiffness is 4 times the paper's (k = 20000 m g/d = 10472, m = pi/6) [CHOICE]: with the
# paper's k = 5000 m g/d the first hops (grains at up to 126 sqrt(g d)) overlapped by 1.02 r at
# t = 71 and stopped the run (a trial of seed 11; so did a start from rest, at t = 302). At 4 k the
# deepest overlaps, 0.58, 0.73 and 0.70 r (seeds 11-13), come in that start-up transient
# (t = 49-65); the linear law's contact time does not depend on the overlap, so each contact stays
# resolved at dt/t_c = 0.02. The guard is r (max_overlap_fraction 1), so that another machine's
# sample of the transient does not stop the check. golden/README.md has the stiffness study.
# The bed: the glued lattice base of the other fluid regimes, 390 grains settled on it in the air
# at rest, then the wind starts at t = 15 from its steady clear-water profile over the bed; the
# grains' drag takes it to the feedback-limited state by t ~ 180 (the flux rises to 9.8 at t ~ 80
# and settles near 4.3; the wind 10 d above the bed falls from 92 to about 20 sqrt(g d)).
# The box and the fluid grid are 200 d tall; hops reach 100-170 d (the top is open). The skin is
# 1 d: saltating grains cross up to 0.03 d a step, and the default 0.2 d skin rebuilt the list every
# 7 steps in a trial (every 31 with 1 d).
scene: golden-transport-turbulent-saltation-ci
units: {length: d, density: rho_p, acceleration: g}
dimension: 2
domain: {size: [40, 200], periodic: [x]}
particles: {shape: sphere, count: 390, diameter: {mean: 1.0, spread: 0.2}, seed: 11,
            packing: {method: lattice, region: {lo: [0, 2.6], hi: [40, 18]}}}
contact:
  normal: {law: linear, stiffness: 10472, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, name: base, side: bottom, thickness: 2.5, packing: lattice}]
forces:
  - {gravity: [0, -1]}
  - {fluid: {density: 0.0005, viscosity: 0.0044710,
             flow: {shields: 0.16, mixing_length: van_driest, spacing: 0.1, every: 20, from: 15}}}
neighbor: {skin: 1.0}
time: {dt_over_tc: 0.02, duration: 600}
stability: {max_overlap_fraction: 1.0}
# The contact stress is sampled in the run every t_c/10 and averaged between frames
# (output.contact_stress): a frame's contact list sees an impact only while it lasts (about t_c),
# and frames far apart missed the momentum balance by 5-35 % (golden/README.md, "Sampling the
# contacts"). Frames every 0.1 still sample the kinetic stress of the grains in flight: turbulent
# saltation, seed 11, -P_xz + tau_f = tau within 0.179 with frames every 1.0, 0.017 every 0.1.
output: {every: 0.1, contacts: true, contact_stress: {}}
