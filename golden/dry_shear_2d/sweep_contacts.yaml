# The supplement's contact variations of the 2D dry shear cell (issue 5 acceptance): c_mu at
# mu_c = 0 (paper ~0.3), mu_c = 100 (~0.55), and e = 0.1 against e = 0.9 (within 0.03), all at
# I = 0.1 in the CI-size cell, two seeds each. About 3 minutes on 2 cores:
#   demcheck sweep golden/dry_shear_2d/sweep_contacts.yaml -o out/sweep/contacts
sweep: dry_shear_2d_contacts
label: 2D dry shear at I = 0.1, contact variations
scene: scene_ci.yaml
members:
  - {name: mu_c0, set: {contact.tangential: {law: none}}}
  - {name: mu_c0.4_e0.1, set: {}}
  # mu_c = 100: grains cannot slide, and while the top wall lands the jamming column briefly
  # overlaps single contacts by up to ~0.3 of a radius; the stop limit is raised from 0.2 to 0.35
  # for this member only (the steady shear stays far below it).
  - {name: mu_c100, set: {contact.tangential.friction: 100, stability.max_overlap_fraction: 0.35}}
  - {name: mu_c0.4_e0.9, set: {contact.normal.restitution: 0.9}}
seeds: [11, 12]
analysis: {from: 50, axes: z, width: 1.0, blocks: 10, resamples: 200}
