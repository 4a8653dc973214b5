# Tolerances of drum_3d_lubricated (ci size), written by `demcheck golden regen` on 2026-12-13T18:08:01Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  angle_of_repose:
    abs: 5.7142170740146252
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 1.43), at least 0.5 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  c_mu:
    abs: 0.042205424059835732
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0106), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  flowing_layer_depth:
    abs: 0.89571196163820199
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.224), at least 0.25 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.0073579937843770756
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00184), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.041568047170817995
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0104), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 390.9032275811154
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 97.7), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 19.731531449264988
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 4.93), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.1943794756950584
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0486), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.004624985112690082
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00116), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.1209728025756132
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0302), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
