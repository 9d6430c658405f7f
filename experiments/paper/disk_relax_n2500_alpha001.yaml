# The paper's gas disk at low resolution (reference/paper.yaml): 1 Msun star,
# 0.01 Msun of gas from 0.5 to 300 AU, Sigma ∝ r^-3/2, c_s = 0.1 r^-3/8
# (H/r = 0.1 at 100 AU), Keplerian velocities, alpha_SPH 0.1, beta 0,
# relaxed for 8000 yr (8 orbits at 100 AU = 50.27 code units).
name: disk_relax_n2500_alpha001
description: sensitivity check of the 2500-particle relaxation with alpha_SPH = 0.01 instead of the paper's 0.1 (how much of the inner-disk drain is artificial viscosity)
seed: 2005
setup:
  kind: disk
  n_gas: 2500
  r_in: 0.5 AU
  r_out: 300 AU
  sigma_index: 1.5
  disk_mass: 0.01 Msun
physics:
  eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375 }
  viscosity: { alpha: 0.01, beta: 0.0 }
  star: { mass: 1.0 Msun, accretion_radius: 0.4 AU }
  h_floor_scale_height: false  # no floor: reference/paper.yaml reading_h_floor
integrator:
  t_end: 8000 yr
  courant: 0.3
