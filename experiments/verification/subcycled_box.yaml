# DUSTYBOX under the paper's operator-split drag with its sub-cycles (sect.
# 3.4): 100 um grains, whose drag the paper sub-cycles 5 times per pressure
# step, at t_s = dt, dust-to-gas 1, back-reaction on. Each drag half-step
# is n implicit (backward-Euler) sub-steps, so after k steps the relative
# velocity is (1 + dt / (2 n t_s))^(-2 n k) of dv0 against exp(-k dt / t_s):
# with n = 5 each phase's velocity errs by at most
# 0.5 |1.1^-10 - e^-1| = 8.8e-3 of dv0; with one sub-step (n = 1) by
# 0.5 |1.5^-2 - e^-1| = 3.8e-2. The grain size only picks the sub-cycle
# count: the drag is a constant K (t_s = 1/(2K) = 1). tests/suite/dust_box.rs runs it.
name: subcycled_box
description: DUSTYBOX at t_s = dt, operator-split drag with the paper's sub-cycles (5 for 100 um), back-reaction on
setup:
  kind: dusty_box
  cells: 5
  rho_gas: 1.0 code
  dust_to_gas: 1.0
  v_gas: [0.0 code, 0.0 code, 0.0 code]
  v_dust: [1.0e-3 code, 0.0 code, 0.0 code]
  grains: { size: 100 um, density: 1 g/cm3 }
physics:
  eos: { kind: isothermal, sound_speed: 1.0e-3 code }
  drag:
    law: { kind: constant_k, k: 0.5 code }
    back_reaction: true
    coupling: operator_split
    scheme: monaghan1997
    subcycles: { kind: paper }
integrator:
  t_end: 5.0 code
  dt_max: 1.0 code
