# Tolerances of suspension_2d, per size; the ci section was written by `demcheck golden regen` on 2026-12-22T06:45:06Z. An entry with by_hand: true is kept by regen; write its reason.
ci:
  c_mu:
    abs: 0.047133015277787287
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00682 x sqrt(1 + 1/10) = 0.0471; at least 0.01 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  i_mean:
    abs: 0.0080049318717833606
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00116 x sqrt(1 + 1/10) = 0.008; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  mu_mean:
    abs: 0.036304163667747164
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.00525 x sqrt(1 + 1/10) = 0.0363; at least 0.005 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_closed:
    abs: 4.3737542235292475
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.632 x sqrt(1 + 1/10) = 4.37; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  n_valid:
    abs: 4.3737542235292475
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.632 x sqrt(1 + 1/10) = 4.37; at least 2 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pe_mean:
    abs: 0.10113867065335101
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0146 x sqrt(1 + 1/10) = 0.101; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  phi_mean:
    abs: 0.0056313221674531237
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.000814 x sqrt(1 + 1/10) = 0.00563; at least 0.003 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
  pzz_mean:
    abs: 0.11670857192521666
    rel: 0.01
    reason: "prediction interval of one new sample from the 10 seeds 11-20: t = 6.59 (Student, 9 degrees of freedom, two-sided 0.0001) x sigma 0.0169 x sqrt(1 + 1/10) = 0.117; at least 0 absolute and 0.01 of the reference. Another seed, compiler, machine or summation order is another sample of the same statistics"
