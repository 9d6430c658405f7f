# Dust settling in a vertical disk column (after DUSTSETTLE, Price & Laibe
# 2015): R = 50 AU around 1 Msun, H/R = 0.05, isothermal gas in hydrostatic
# equilibrium under g_z = -Omega^2 z, Sigma = 1.2 g/cm^2 (the paper's disk
# at 50 AU), 1 mm grains of 1 g/cm^3 laid on the gas (dust-to-gas 0.01).
# Midplane Stokes number Omega t_s ~ 0.2 (Epstein). Compared with the
# terminal-velocity settling dz/dt = -Omega^2 t_s(z) z of the same grains
# (reference/paper_reading.md sect. 5.2; src/verification/dust.rs), for grains starting at |z| < 1.5 H.
name: settling
description: 1 mm dust settling in a disk column at 50 AU vs terminal-velocity settling
setup:
  kind: settling_column
  radius: 50.0 AU
  star_mass: 1.0 Msun
  aspect_ratio: 0.05
  surface_density: 1.2 g/cm2
  nxy: 8
  nz: 32
  z_max_h: 3.0
  grains: { size: 0.1 cm, density: 1.0 g/cm3 }
  dust_to_gas: 0.01
physics:
  eos: { kind: isothermal, sound_speed: 0.07071067811865475 code }
  viscosity: { alpha: 0.1, beta: 0.0 }
  h_from: own_phase
  drag:
    law: { kind: physical }
    subcycles: { kind: auto, max_dt_over_ts: 0.05 }
integrator:
  t_end: 3.0 code
