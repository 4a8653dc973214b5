# Golden regime transport_bedload_saltation_transition, paper size: the paper's bedload-saltation
# transition (Table S1 row s = 100, Ga = 5; physics.md §2) in a quasi-2D cell 1000 d long (about
# 1e4 grains, the paper's size); everything else is scene_ci.yaml's, whose trial figures below are.
# Units d (mean diameter), rho_p, g.
#   rho_f = 1/s = 0.01; nu = sqrt(s - 1)/Ga = 1.98997; eta_f = rho_f nu = 0.0198997;
#   Theta = 0.25 (sqrt(Theta) = 0.5, inside the paper's [0.4, 0.6]): tau = Theta (1 - 1/s) = 0.2475,
#   u* = sqrt(tau / rho_f) = 4.97 sqrt(g d), u* d / nu = 2.5.
#   Regime: sqrt(s) Ga = 50, in [20, 80), and s >= 10: bedload-saltation transition (Table II).
# Spheres move in x-z and turn about y (dimension 2, shape sphere), diameters uniform in [0.8, 1.2] d
# (physics.md §2.5 CHOICE); the paper's contacts: k = 5000 m g/d = 2618 (m = pi/6), e = 0.9,
# mu_c = 0.5. The deepest overlap of a 600-long trial (seed 11) was 0.21 r; the guard is 0.5 r.
# The bed: the glued lattice base of the other fluid regimes, 390 grains settled on it at rest,
# then the flow starts at t = 15 from its steady clear-water profile over the bed. The flux
# settles near 0.9 by t ~ 50 (a trial of seed 11: 0.72-1.2 in frames 50 apart). Hops reach about
# 8 d above the bed surface (the highest grain of that trial: 20 d above the box's floor); the box
# and the fluid grid are 60 d tall (the top is open). The skin is the saltation regime's 1 d.
scene: golden-transport-bedload-saltation-transition-paper
units: {length: d, density: rho_p, acceleration: g}
dimension: 2
domain: {size: [1000, 60], periodic: [x]}
particles: {shape: sphere, count: 9750, diameter: {mean: 1.0, spread: 0.2}, seed: 11,
            packing: {method: lattice, region: {lo: [0, 2.6], hi: [1000, 18]}}}
contact:
  normal: {law: linear, stiffness: 2618, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, name: base, side: bottom, thickness: 2.5, packing: lattice}]
forces:
  - {gravity: [0, -1]}
  - {fluid: {density: 0.01, viscosity: 0.0198997,
             flow: {shields: 0.25, mixing_length: van_driest, spacing: 0.1, every: 20, from: 15}}}
neighbor: {skin: 1.0}
time: {dt_over_tc: 0.02, duration: 500}
stability: {max_overlap_fraction: 0.5}
# The contact stress sampled in the run every t_c/10 and averaged between frames (golden/README.md,
# "Sampling the contacts"): frames 2.0 apart alone sampled the impacts' stress too rarely.
output: {every: 2.0, contacts: true, contact_stress: {}}
