# Tolerances of transport_turbulent_saltation (ci size), written by `demcheck golden regen` on 2026-12-21T12:49:31Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  c_mu:
    abs: 0.23625878327846847
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0591), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  flux:
    abs: 0.61636571583888156
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.154), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.042650797914277561
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0107), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.078261139344776146
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0196), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_min:
    abs: 0.031024062295805208
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00776), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 2
    rel: 0.01
    reason: "the floor of 2 cells (the spread over seeds 11, 12, 13 is 0): a layer at a threshold goes either way in another sample"
  n_valid:
    abs: 2.3094010767585034
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 2 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.021865204782811537
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00547), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.0072883414262671547
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00182), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.20295379819264692
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0507), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  shear_balance_error:
    abs: 0.35249471805813476
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0881), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.0048749802972552162
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00122), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  weight_balance_error:
    abs: 0.022388098028622173
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0056), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
