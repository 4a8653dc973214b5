# Tolerances of transport_bedload_saltation_transition (ci size), written by `demcheck golden regen` on 2026-12-21T15:07:04Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  c_mu:
    abs: 0.039772889635225468
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00994), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  flux:
    abs: 0.17885733511706081
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0447), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.063574585616632262
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0159), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.023399474617574145
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00585), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_min:
    abs: 0.0060099171114225249
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0015), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 2
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 2 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 2.3094010767585034
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 2 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.027203848936137014
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0068), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.0096299705000017517
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00241), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.065323637747127739
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0163), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  shear_balance_error:
    abs: 0.10798217614366888
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.027), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.052848203554644015
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0132), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  weight_balance_error:
    abs: 0.048115639591179822
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.012), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
