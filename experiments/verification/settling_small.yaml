# Small grains settling in a disk column at 50 AU, stepped as coarsely as
# the paper's disk steps them: 8 gas particles per column (h ~ 0.4 H at the
# midplane) and Courant factor 0.6, so Omega dt = 0.13, against grains
# with Omega t_s = 2e-3 (9.5 um of 1 g/cm3; tests/suite/dust_settling.rs
# also runs 1e-4 and 1e-5), i.e. dt / t_s = 70 to 1.3e4. The drag is then
# far stiffer than the step, and the grains must settle at the terminal
# velocity v_z = -Omega^2 t_s z relative to the gas (Garaud et al. 2004;
# reference/paper_reading.md sect. 5.2), which the report measures against tracer grains 1000 times
# smaller laid beside them (src/verification/dust.rs).
name: settling_small
description: 9.5 um grains (Omega t_s = 2e-3) settling at the disk's Omega dt vs terminal velocity
setup:
  kind: settling_column
  radius: 50.0 AU
  star_mass: 1.0 Msun
  aspect_ratio: 0.05
  surface_density: 1.2 g/cm2
  nxy: 6
  nz: 8
  z_max_h: 3.0
  grains: { size: 9.537434430138293e-4 cm, density: 1.0 g/cm3 }
  dust_to_gas: 0.01
physics:
  eos: { kind: isothermal, sound_speed: 0.07071067811865475 code }
  viscosity: { alpha: 0.1, beta: 0.0 }
  h_from: own_phase
  drag:
    law: { kind: physical }
    # one drag step per hydro step: the integrated coupling needs no more
    subcycles: { kind: fixed, count: 1 }
integrator:
  t_end: 3.0 code
  courant: 0.6
