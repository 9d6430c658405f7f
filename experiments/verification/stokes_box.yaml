# A Stokes-regime grain slowing down in still gas (the paper's eqs. 5-7):
# 10 m grains in gas of 5.9e-11 g/cm3 (100 code), mean free path 28 cm
# < 4 s / 9, sound speed 0.3 km/s; the slip starts at Re ~ 20, on the
# C_D = 24 Re^-0.6 branch, and crosses Re = 1 onto C_D = 24 / Re at ~0.4 of
# the run. Exact answer: src/analytic/stokes_decay.rs (back-reaction off,
# so the gas stays still). tests/suite/dust_box.rs runs it.
name: stokes_box
description: a 10 m grain slowing from Re 20 through Re 1 in still gas, Stokes drag, back-reaction off
setup:
  kind: dusty_box
  cells: 5
  rho_gas: 100.0 code
  dust_to_gas: 0.01
  v_gas: [0.0 code, 0.0 code, 0.0 code]
  v_dust: [1.4e-2 code, 0.0 code, 0.0 code]
  grains: { size: 10 m, density: 1 g/cm3 }
physics:
  eos: { kind: isothermal, sound_speed: 0.3 km/s }
  drag:
    law: { kind: physical }
    back_reaction: false
integrator:
  t_end: 8.0 code
  dt_max: 0.05 code
