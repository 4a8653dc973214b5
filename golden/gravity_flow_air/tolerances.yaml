# Tolerances of gravity_flow_air, per size; the ci section was written by `demcheck golden regen` on 2026-12-22T06:53:19Z. An entry with by_hand: true is kept by regen; write its reason.
ci:
  c_mu:
    abs: 0.063390357173106274
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00917 x sqrt(1 + 1/10) = 0.0634; at least 0.01 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  flux:
    abs: 4.1512031028312748
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.6 x sqrt(1 + 1/10) = 4.15; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  i_mean:
    abs: 0.08101477693169977
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0117 x sqrt(1 + 1/10) = 0.081; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_mean:
    abs: 0.064420912271768146
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00932 x sqrt(1 + 1/10) = 0.0644; at least 0.005 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_min:
    abs: 0.41700485641908425
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0603 x sqrt(1 + 1/10) = 0.417; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_closed:
    abs: 13.121262670587747
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 1.9 x sqrt(1 + 1/10) = 13.1; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_valid:
    abs: 5.6933520844691117
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.823 x sqrt(1 + 1/10) = 5.69; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pe_mean:
    abs: 0.11785101270069266
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.017 x sqrt(1 + 1/10) = 0.118; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  phi_mean:
    abs: 0.01434586564098478
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00207 x sqrt(1 + 1/10) = 0.0143; at least 0.003 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pzz_mean:
    abs: 0.24877224292144123
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.036 x sqrt(1 + 1/10) = 0.249; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  shear_balance_error:
    abs: 0.089014250127877587
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0129 x sqrt(1 + 1/10) = 0.089; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  vertical_balance_error:
    abs: 0.12633072257376141
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0183 x sqrt(1 + 1/10) = 0.126; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  weight_balance_error:
    abs: 0.12546399523840085
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0181 x sqrt(1 + 1/10) = 0.125; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
