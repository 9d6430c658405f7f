# DUSTYSHOCK (Laibe & Price 2012a): the isothermal shock tube (rho_L/rho_R = 8,
# c_s = 1) with dust of equal density beside every gas particle, K = 1000.
# At this coupling gas and dust move together: the exact answer is the
# isothermal Riemann solution for a gas of density rho_g + rho_d and sound
# speed c_s / sqrt(1 + eps) (eps = 1 here), compared in |x| < 0.4 at t = 0.2.
# The isothermal tube stands in for Sod's adiabatic one: this engine is
# isothermal, as the paper's disk is.
#
# The drag is the parcel scheme: each grain relaxes exactly to the SPH gas
# velocity at its position, the gas taking the opposite impulse. The pair
# schemes (monaghan1997, exponential) relax each pair's velocity difference
# along r_ij, which in a smooth flow is h |grad v|, and at t_s = 5e-4 << h/c_s
# act as a viscosity ~ h^2/t_s: with them this tube scores L1 0.143 at
# resolution 32, worse than a state that does not move (0.126).
# `dustsph verify experiments/verification/dustyshock.yaml --resolutions 16,32,64`
# prints the convergence (tests/suite/dust_shock.rs).
name: dustyshock
description: DUSTYSHOCK, K = 1000, dust-to-gas 1, against the strong-drag limit
setup:
  kind: dusty_shock
  resolution: 32
  cross_section: 12
  rho_left: 1.0 code
  dust_to_gas: 1.0
physics:
  eos: { kind: isothermal, sound_speed: 1.0 code }
  viscosity: { alpha: 1.0, beta: 2.0 }
  h_from: own_phase
  drag:
    law: { kind: constant_k, k: 1000.0 code }
    back_reaction: true
    scheme: parcel
    subcycles: { kind: fixed, count: 1 }
integrator:
  t_end: 0.2 code
  courant: 0.3
