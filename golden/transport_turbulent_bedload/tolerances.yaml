# Tolerances of transport_turbulent_bedload (ci size), written by `demcheck golden regen` on 2026-12-21T11:57:44Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  c_mu:
    abs: 0.019050336706161693
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00476), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  flux:
    abs: 0.16058815815829935
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0401), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.0642678880228119
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0161), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.015859267770001698
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00396), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 0
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 2.3094010767585029
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.053533321155865156
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0134), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.0051745026181106218
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00129), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.04363358389004432
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0109), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  shear_balance_error:
    abs: 0.056360303331518438
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0141), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.1561471685500542
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.039), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  weight_balance_error:
    abs: 0.1775236979867614
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0444), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
