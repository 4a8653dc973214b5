# Tolerances of drum_3d_dry (ci size), written by `demcheck golden regen` on 2026-12-13T17:53:27Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  angle_of_repose:
    abs: 1.5276650301941335
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.382), at least 0.5 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  c_mu:
    abs: 0.025786384782638463
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00645), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  flowing_layer_depth:
    abs: 0.62963320606133177
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.157), at least 0.25 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.038114874225498391
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00953), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.044864558349699775
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0112), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 318.60529395057659
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 79.7), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 4
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 1), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.087390080616499471
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0218), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.0030000000000000001
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.000213), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.030516291611506634
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00763), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
