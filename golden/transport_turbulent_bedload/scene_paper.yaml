# Golden regime transport_turbulent_bedload, paper size: the paper's turbulent bedload (Table S1,
# s = 2.65, Ga = 20; physics.md §2) in a quasi-2D cell 1000 d long (about 1e4 grains, the paper's
# size). Units d (mean diameter), rho_p, g.
#   rho_f = 1/s = 0.37736; nu = sqrt(s - 1)/Ga = 0.064226; eta_f = rho_f nu = 0.024236;
#   Theta = 0.8 (sqrt(Theta) = 0.894, inside the paper's [0.67, 0.91]): tau = Theta (1 - 1/s) = 0.4981;
#   u* d / nu = sqrt(Theta) Ga = 17.9 (transitionally rough). At Theta = 0.64 a trial of seed 11
#   moved only a few grains at a time (flux 0.2-0.4, halves 6-11 standard errors apart).
#   Regime: sqrt(s) Ga = 32.6 >= 20 and s < 10: turbulent bedload (Table II).
# Spheres move in x-z and turn about y (dimension 2, shape sphere: sphere masses and inertia in a
# slab one mean diameter thick), diameters uniform in [0.8, 1.2] d (physics.md §2.5 CHOICE);
# linear contacts k = 5000 m g / d = 2618 (m = pi/6), e = 0.9, mu_c = 0.5 (the paper's).
# The bed: a glued base of two rows on a lattice (walls[0].packing: lattice: no opening wider than
# 0.41 d; a random base 1.5 d thick had openings a grain fell through, at t = 300 of seed 11), 390
# grains started on a lattice above it settle under buoyancy and drag in the fluid at rest, then
# the fluid flows from t = 15.
# The fluid (core/fluid/rans1d.hpp): van Driest mixing length, the Shields stress at the top of a
# 30 d grid (u = 0 at the bottom, inside the glued base), a fluid step every 20 DEM steps. The box
# top is open: the grains stay well below it (the bedload layer is a few d thick).
scene: golden-transport-turbulent-bedload-paper
units: {length: d, density: rho_p, acceleration: g}
dimension: 2
domain: {size: [1000, 30], periodic: [x]}
particles: {shape: sphere, count: 9750, diameter: {mean: 1.0, spread: 0.2}, seed: 11,
            packing: {method: lattice, region: {lo: [0, 2.6], hi: [1000, 18]}}}
contact:
  normal: {law: linear, stiffness: 2618, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, name: base, side: bottom, thickness: 2.5, packing: lattice}]
forces:
  - {gravity: [0, -1]}
  - {fluid: {density: 0.37736, viscosity: 0.024236,
             flow: {shields: 0.8, mixing_length: van_driest, spacing: 0.1, every: 20, from: 15}}}
time: {dt_over_tc: 0.02, duration: 400}
# The contact stress sampled in the run every t_c/10 and averaged between frames (golden/README.md,
# "Sampling the contacts"): frames 2.0 apart alone sampled the impacts' stress too rarely.
output: {every: 2.0, contacts: true, contact_stress: {}}
