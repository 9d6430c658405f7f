# The paper's gas disk at 2500 gas particles under block timesteps with the
# Saitoh & Makino limiter, a live star and accretion, for 318 yr (2 code
# units): particles sit in many bins, and the pair kicks
# (src/simulation/pair_kicks.rs) give both particles of every pair one
# impulse at one tick, so the total linear momentum (gas, star, accreted)
# is conserved to round-off. Exact answer: |P - P0| = 0 (tolerance
# block_disk_linear_momentum). tests/suite/block_timesteps.rs runs it.
name: block_momentum
description: the paper gas disk at 2500 gas, block steps with the limiter, 318 yr; total momentum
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
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1.0 Msun, accretion_radius: 0.4 AU }
  h_floor_scale_height: false  # no floor: reference/paper.yaml reading_h_floor
integrator:
  t_end: 2.0 code
  courant: 0.3
  timesteps: { kind: block, limiter_bins: 2 }
