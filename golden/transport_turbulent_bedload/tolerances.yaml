# Tolerances of transport_turbulent_bedload (ci size), written by `demcheck golden regen` on 2026-12-21T09:02:07Z; edit the reasons freely, regen keeps this file.
c_mu:
  abs: 0.017929510156531676
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00448), at least 0.01 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
flux:
  abs: 0.29143960970554528
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0729), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
i_mean:
  abs: 0.10284179798873075
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0257), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
mu_mean:
  abs: 0.046281166601454107
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0116), at least 0.005 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
n_closed:
  abs: 4
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 1), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
n_valid:
  abs: 2.3094010767585034
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.577), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
pe_mean:
  abs: 0.13546993433997051
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0339), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
phi_mean:
  abs: 0.0077065250641636385
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00193), at least 0.003 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
pzz_mean:
  abs: 0.14092093184076809
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0352), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
shear_balance_error:
  abs: 0.014439962289494573
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.00361), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
vertical_balance_error:
  abs: 0.089452619543482575
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0224), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
weight_balance_error:
  abs: 0.07099877873917243
  rel: 0.01
  reason: "4 sigma of the spread over seeds 11, 12, 13 (sigma = 0.0177), at least 0 absolute and 0.01 of the reference: another seed, compiler or machine is another sample of the same statistics"
