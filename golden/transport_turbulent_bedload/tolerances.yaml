# Tolerances of transport_turbulent_bedload, per size; the ci section was written by `demcheck golden regen` on 2026-12-22T06:50:38Z. An entry with by_hand: true is kept by regen; write its reason.
ci:
  c_mu:
    abs: 0.063381007694615729
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00917 x sqrt(1 + 1/10) = 0.0634; at least 0.01 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  flux:
    abs: 0.52033409473580516
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0752 x sqrt(1 + 1/10) = 0.52; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  i_mean:
    abs: 0.13654811183659751
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0197 x sqrt(1 + 1/10) = 0.137; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_mean:
    abs: 0.029269914063995574
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00423 x sqrt(1 + 1/10) = 0.0293; at least 0.005 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_min:
    abs: 0.079240895270886
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0115 x sqrt(1 + 1/10) = 0.0792; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_closed:
    abs: 8.6559089758022001
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 1.25 x sqrt(1 + 1/10) = 8.66; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_valid:
    abs: 3.5711553693298326
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.516 x sqrt(1 + 1/10) = 3.57; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pe_mean:
    abs: 0.21234535368051932
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0307 x sqrt(1 + 1/10) = 0.212; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  phi_mean:
    abs: 0.021225236193490378
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00307 x sqrt(1 + 1/10) = 0.0212; at least 0.003 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pzz_mean:
    abs: 0.15027145783763782
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0217 x sqrt(1 + 1/10) = 0.15; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  shear_balance_error:
    abs: 0.090684709085869147
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0131 x sqrt(1 + 1/10) = 0.0907; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.12482184684589032
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.018 x sqrt(1 + 1/10) = 0.125; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  weight_balance_error:
    abs: 0.16537044662268199
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0239 x sqrt(1 + 1/10) = 0.165; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
