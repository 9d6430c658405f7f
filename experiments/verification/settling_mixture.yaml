# The settling column with back-reaction: 9.5 um grains (Omega t_s = 2e-3
# at the midplane) at dust-to-gas 1 in a disk column at 50 AU, stepped as
# coarsely as the paper's disk steps them (Omega dt = 0.13, dt / t_s ~ 70),
# with the integrated coupling's back-reaction: each gas particle and the
# dust it carries integrated exactly together. Each grain's slip against a
# massless tracer 1000 times smaller is measured against the mixture's
# two-body slip, which tends to its terminal velocity -t_s a_p / (1 + eps)
# (src/verification/settling_mixture.rs). tests/suite/multigrain.rs runs
# it at dust-to-gas 0.01 and 1, 10 um and 1 mm.
name: settling_mixture
description: 9.5 um grains at dust-to-gas 1 with back-reaction vs the mixture's terminal velocity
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
  dust_to_gas: 1.0
physics:
  eos: { kind: isothermal, sound_speed: 0.07071067811865475 code }
  viscosity: { alpha: 0.1, beta: 0.0 }
  h_from: own_phase
  drag:
    law: { kind: physical }
    back_reaction: true
    coupling: integrated
    scheme: exponential
integrator:
  t_end: 3.0 code
  courant: 0.6
