# DUSTYWAVE (Laibe & Price 2011) as experiments/verification/dustywave.yaml,
# with the parcel drag (each grain relaxes exactly to the SPH gas velocity at
# its position, the gas taking the opposite impulse): its damping converges at
# second order with resolution, the pair drag's at first
# (tests/suite/convergence.rs; `dustsph verify <this file> --resolutions 16,32,64`).
name: dustywave_parcel
description: DUSTYWAVE, K = 1, the parcel drag, 32 cells per wavelength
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
    scheme: parcel
    subcycles: { kind: auto, max_dt_over_ts: 0.01 }
integrator:
  t_end: 1.0 code
