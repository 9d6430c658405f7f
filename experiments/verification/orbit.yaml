# A gas annulus orbiting a live 1 Msun star for 10 orbits at R = 1 (100 AU).
# Exact answer: total angular momentum (gas + star + accreted spin) and
# linear momentum (gas + star, which holds the accreted momentum) are
# conserved (tests/orbit.rs).
name: orbit
description: gas annulus 0.8-1.2 around a live star, 10 orbits at R = 1
seed: 42
setup:
  kind: disk
  n_gas: 2000
  r_in: 80 AU
  r_out: 120 AU
  sigma_index: 1.5
  disk_mass: 0.001 Msun
physics:
  eos: { kind: locally_isothermal, c0: 0.05 code, q: 0.375 }
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1.0 Msun, accretion_radius: 30 AU }
integrator:
  t_end: 62.83185307179586 code
  courant: 0.3
