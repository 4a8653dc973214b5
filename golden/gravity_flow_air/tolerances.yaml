# Tolerances of gravity_flow_air (ci size), written by `demcheck golden regen` on 2026-12-21T08:51:53Z; edit the reasons freely, regen keeps this file.
c_mu:
  abs: 0.038382314069274934
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0096), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
flux:
  abs: 1.8213812117038102
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.455), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
i_mean:
  abs: 0.038266717947994799
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00957), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
mu_mean:
  abs: 0.063216861980322211
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0158), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
n_closed:
  abs: 2.3094010767585029
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
n_valid:
  abs: 2.3094010767585034
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
pe_mean:
  abs: 0.058070261147155876
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0145), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
phi_mean:
  abs: 0.0037487589810301179
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.000937), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
pzz_mean:
  abs: 0.073465830195666951
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0184), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
shear_balance_error:
  abs: 0.045392806727671917
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0113), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
vertical_balance_error:
  abs: 0.068417728572945979
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0171), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
weight_balance_error:
  abs: 0.06825106808642685
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0171), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
