# Golden regime gravity_flow_air, paper size: the paper's rapid gravity flow in ambient air (Table S1,
# s = 2000, Ga = 5, alpha inside the paper's [48, 60] degrees; physics.md §2) in a quasi-2D cell
# 1000 d long (about 1e4 grains, the paper's size). Units d (mean diameter), rho_p, g; bed-aligned
# axes, x down the slope.
#   rho_f = 1/s = 0.0005; eta_f = sqrt(s - 1)/(s Ga) = 0.0044710; the air is at rest (u_f = 0).
#   alpha = 54 degrees: g = (sin alpha, -cos alpha) = (0.80902, -0.58779); tan alpha = 1.38 is far
#   above the bed's friction, so the flow accelerates until the air's drag carries the rest of the
#   weight along the slope (a grain alone would settle at 0.211 sqrt((s - 1) g d) = 9.4 sqrt(g d)).
# Spheres move in x-z and turn about y (dimension 2, shape sphere), diameters uniform in [0.8, 1.2] d
# (physics.md §2.5 CHOICE); linear contacts k = 5000 m g / d = 2618 (m = pi/6), e = 0.9, mu_c = 0.5
# (the paper's).
# The base: two rows of glued grains on a lattice (walls[0].packing: lattice; no opening wider than
# 0.41 d, so no grain falls through, which a random base 1.5 or 3 d thick let happen in this flow).
# 390 grains start on a lattice above it. The flow is steady from t ~ 80 (mean v_x 4.7 sqrt(g d),
# flat to 2 % from t = 80 to 1200 in a trial of seed 11); the box top is open, the grains stay
# below z = 17.
scene: golden-gravity-flow-air-paper
units: {length: d, density: rho_p, acceleration: g}
dimension: 2
domain: {size: [1000, 40], periodic: [x]}
particles: {shape: sphere, count: 9750, diameter: {mean: 1.0, spread: 0.2}, seed: 11,
            packing: {method: lattice, region: {lo: [0, 2.6], hi: [1000, 18]}}}
contact:
  normal: {law: linear, stiffness: 2618, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, name: base, side: bottom, thickness: 2.5, packing: lattice}]
forces:
  - {gravity: [0.80902, -0.58779]}
  - {fluid: {density: 0.0005, viscosity: 0.0044710}}
time: {dt_over_tc: 0.02, duration: 600}
# The contact stress sampled in the run every t_c/10 and averaged between frames (golden/README.md,
# "Sampling the contacts"): frames 2.0 apart alone sampled the impacts' stress too rarely.
output: {every: 2.0, contacts: true, contact_stress: {}}
# The paper's soft k = 5000 m g/d meets collisions at several sqrt(g d) here: a grain hitting the
# glued base at 7 sqrt(g d) overlaps by 0.2 r (delta = v sqrt(m/k)), and seed 11 on a first base passed 0.2 r at
# t = 85. The linear law's contact time does not depend on the overlap, so each contact stays
# resolved (dt/t_c = 0.02): the guard is raised to 0.35, not the stiffness changed from the paper's.
stability: {max_overlap_fraction: 0.35}
