# Tolerances of transport_viscous_bedload (ci size), written by `demcheck golden regen` on 2026-12-21T11:56:21Z; moved under ci: on 2026-12-22 (values unchanged).
ci:
  c_mu:
    abs: 0.066363787686081657
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0166), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  flux:
    abs: 0.063619078351354635
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0159), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  i_mean:
    abs: 0.10794267056703606
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.027), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  mu_mean:
    abs: 0.049379705838629058
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0123), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_closed:
    abs: 2.3094010767585034
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  n_valid:
    abs: 2.3094010767585034
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pe_mean:
    abs: 0.046017087987840488
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0115), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  phi_mean:
    abs: 0.017711574837514975
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00443), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  pzz_mean:
    abs: 0.084654630805405306
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0212), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  shear_balance_error:
    abs: 0.040218982525648359
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0101), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.16167220354511391
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0404), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
  weight_balance_error:
    abs: 0.09875252019614994
    rel: 0.01
    reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0247), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
