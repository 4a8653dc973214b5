# Tolerances of transport_viscous_bedload, per size; the ci section was written by `demcheck golden regen` on 2026-12-22T06:48:54Z. An entry with by_hand: true is kept by regen; write its reason.
ci:
  c_mu:
    abs: 0.032378369673160413
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00468 x sqrt(1 + 1/10) = 0.0324; at least 0.01 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  flux:
    abs: 0.2356516536258397
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0341 x sqrt(1 + 1/10) = 0.236; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  i_mean:
    abs: 0.14531022101751137
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.021 x sqrt(1 + 1/10) = 0.145; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_mean:
    abs: 0.045757957657175601
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00662 x sqrt(1 + 1/10) = 0.0458; at least 0.005 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_min:
    abs: 0.12615773040821032
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0182 x sqrt(1 + 1/10) = 0.126; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_closed:
    abs: 3.5711553693298321
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.516 x sqrt(1 + 1/10) = 3.57; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_valid:
    abs: 3.5711553693298321
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.516 x sqrt(1 + 1/10) = 3.57; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pe_mean:
    abs: 0.14725479543976211
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0213 x sqrt(1 + 1/10) = 0.147; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  phi_mean:
    abs: 0.014896250473957753
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00215 x sqrt(1 + 1/10) = 0.0149; at least 0.003 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pzz_mean:
    abs: 0.22051274266619089
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0319 x sqrt(1 + 1/10) = 0.221; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  shear_balance_error:
    abs: 0.085066597842007846
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0123 x sqrt(1 + 1/10) = 0.0851; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.078235863781520157
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0113 x sqrt(1 + 1/10) = 0.0782; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  weight_balance_error:
    abs: 0.14750449160418505
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0213 x sqrt(1 + 1/10) = 0.148; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
