# Tolerances of transport_bedload_saltation_transition, per size; the ci section was written by `demcheck golden regen` on 2026-12-22T06:41:25Z. An entry with by_hand: true is kept by regen; write its reason.
ci:
  c_mu:
    abs: 0.059065048426010576
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00854 x sqrt(1 + 1/10) = 0.0591; at least 0.01 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  flux:
    abs: 0.2292388390614315
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0331 x sqrt(1 + 1/10) = 0.229; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  i_mean:
    abs: 0.18163401246411942
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0263 x sqrt(1 + 1/10) = 0.182; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_mean:
    abs: 0.050942565585006684
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00737 x sqrt(1 + 1/10) = 0.0509; at least 0.005 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_min:
    abs: 0.072973733882048961
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0106 x sqrt(1 + 1/10) = 0.073; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_closed:
    abs: 6.5606313352938734
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.949 x sqrt(1 + 1/10) = 6.56; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_valid:
    abs: 3.6447951862743735
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.527 x sqrt(1 + 1/10) = 3.64; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pe_mean:
    abs: 0.13409944627040465
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0194 x sqrt(1 + 1/10) = 0.134; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  phi_mean:
    abs: 0.017717180136759471
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00256 x sqrt(1 + 1/10) = 0.0177; at least 0.003 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pzz_mean:
    abs: 0.34509368507104476
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0499 x sqrt(1 + 1/10) = 0.345; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  shear_balance_error:
    abs: 0.20919135636268443
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0302 x sqrt(1 + 1/10) = 0.209; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.22919570820335727
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0331 x sqrt(1 + 1/10) = 0.229; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  weight_balance_error:
    abs: 0.23999831670563362
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0347 x sqrt(1 + 1/10) = 0.24; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
