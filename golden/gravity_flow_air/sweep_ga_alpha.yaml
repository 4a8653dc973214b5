# Gravity flows in ambient air (s = 2000) across the paper's Table S1 rows: Ga from 2 to 100 and
# inclinations from near each row's flow threshold up to 60 degrees (paper Figs. 2 and S2(b);
# the golden regime itself is Ga = 5 at 54 degrees). Each member sets the air's viscosity
# eta_f = sqrt(s - 1)/(s Ga) = 0.0223551/Ga and gravity (sin alpha, -cos alpha) in the bed-aligned
# axes; everything else is scene_ci.yaml's. The pooled report says whether the closed points of
# all rows collapse on one mu = c_mu sqrt(Pe).
#   demcheck sweep golden/gravity_flow_air/sweep_ga_alpha.yaml -o out/sweep/gravity_ga_alpha
# (golden/README.md has the figures.)
# The rows with little drag (Ga = 50 and 100) flow fast enough that the paper's k = 5000 m g/d
# overlapped past the regime's 0.35 r guard (trials of this sweep: at t = 140, 170 and, at 60
# degrees, 28). Those members run at 4 k (k = 10472, dt following t_c), as the turbulent saltation
# regime does, with the guard at 0.5 r. Their mean speed is steady only from t ~ 175 (a trial to
# t = 300: Ga = 100 at 35 degrees 9.6 at t = 100, 11.1 at 175, 11.5 from 225; at 60 degrees 24.6,
# 25.9, 26.2), against t ~ 80 for Ga <= 20, so they run to t = 500 and are averaged from t = 200.
sweep: gravity_flow_air_ga_alpha
label: gravity flows in air, s = 2000, Ga 2-100, alpha 35-60 degrees
scene: scene_ci.yaml
members:
  - {name: Ga2_a55, set: {forces.1.fluid.viscosity: 0.0111776, forces.0.gravity: [0.819152, -0.573576]}}
  - {name: Ga5_a60, set: {forces.1.fluid.viscosity: 0.0044710, forces.0.gravity: [0.866025, -0.5]}}
  - {name: Ga10_a50, set: {forces.1.fluid.viscosity: 0.00223551, forces.0.gravity: [0.766044, -0.642788]}}
  - {name: Ga20_a45, set: {forces.1.fluid.viscosity: 0.00111776, forces.0.gravity: [0.707107, -0.707107]}}
  - {name: Ga50_a40, set: {forces.1.fluid.viscosity: 0.000447102, forces.0.gravity: [0.642788, -0.766044], contact.normal.stiffness: 10472, stability.max_overlap_fraction: 0.5,
                                time.duration: 500}, analysis: {from: 200}}
  - {name: Ga100_a35, set: {forces.1.fluid.viscosity: 0.000223551, forces.0.gravity: [0.573576, -0.819152], contact.normal.stiffness: 10472, stability.max_overlap_fraction: 0.5,
                                time.duration: 500}, analysis: {from: 200}}
  - {name: Ga100_a60, set: {forces.1.fluid.viscosity: 0.000223551, forces.0.gravity: [0.866025, -0.5], contact.normal.stiffness: 10472, stability.max_overlap_fraction: 0.5,
                                time.duration: 500}, analysis: {from: 200}}
analysis: {from: 100, axes: z, width: 0.5, blocks: 10, resamples: 200}
jobs: 2
