# Tolerances of suspension_2d (ci size), written by `demcheck golden regen` on 2026-12-13T18:50:13Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  c_mu:
    abs: 0.021107194114198275
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00528), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.0055128344006525453
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00138), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.024610161325619207
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00615), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 0
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 0
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.031456168752646035
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00786), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.0030000000000000001
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.000472), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.041337081998755999
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0103), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
