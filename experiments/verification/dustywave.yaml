# DUSTYWAVE (Laibe & Price 2011): a linear sound wave in gas + dust coupled by
# a constant K, rho_g = rho_d = 1, c_s = 1, one wavelength in x. The setup is
# the least-damped travelling eigenmode of the cubic dispersion relation
# (src/analytic/dustywave.rs); the test fits the decay and the phase of the
# gas-velocity mode. K = 1 is intermediate coupling (t_s = 1/(2K) = 0.5,
# omega t_s ~ 2); tests/suite/dust_wave.rs also runs K = 0.1 and K = 10.
name: dustywave
description: DUSTYWAVE, K = 1 (intermediate coupling), 32 cells per wavelength
setup:
  kind: dusty_wave
  cells_per_wavelength: 32
  cross_section: 6
  amplitude: 1.0e-4
  rho_gas: 1.0 code
  dust_to_gas: 1.0
physics:
  eos: { kind: isothermal, sound_speed: 1.0 code }
  viscosity: { alpha: 0.0, beta: 0.0 }
  h_tolerance: 1.0e-8
  # h from each phase's own neighbours: with h from gas + dust (the paper's
  # reading) the gas has h = 0.95 of its lattice spacing and the SPH pressure
  # stiffness is 1.31 x the continuum (phase speed 14% fast); own_phase: 1.06.
  h_from: own_phase
  drag:
    law: { kind: constant_k, k: 1.0 code }
    back_reaction: true
    scheme: monaghan1997
    subcycles: { kind: auto, max_dt_over_ts: 0.01 }
integrator:
  t_end: 1.0 code
