# Tolerances of transport_viscous_bedload (ci size), written by `demcheck golden regen` on 2026-12-21T08:53:21Z; edit the reasons freely, regen keeps this file.
c_mu:
  abs: 0.023228880791871152
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00581), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
flux:
  abs: 0.13436925720680004
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0336), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
i_mean:
  abs: 0.082635288980618268
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0207), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
mu_mean:
  abs: 0.029100505666394778
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00728), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
n_closed:
  abs: 2.3094010767585034
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
n_valid:
  abs: 0
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
pe_mean:
  abs: 0.046651058570126067
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0117), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
phi_mean:
  abs: 0.011357322930824035
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00284), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
pzz_mean:
  abs: 0.18657827536391858
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0466), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
shear_balance_error:
  abs: 0.072667188710079503
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0182), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
vertical_balance_error:
  abs: 0.016031360563622338
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00401), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
weight_balance_error:
  abs: 0.093345334125260832
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0233), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
