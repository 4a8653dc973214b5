# Tolerances of dry_shear_2d_le (ci size), written by `demcheck golden regen` on 2026-12-13T19:36:37Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  c_mu:
    abs: 0.039259630391417451
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00981), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.12506311822835489
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0313), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.10526611838149445
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0263), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 0
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 0
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.30410120191118989
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.076), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.018086145183322657
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00452), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 1.1614061003623961
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.29), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
