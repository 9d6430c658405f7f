# CALM VARIANT of disk_lowres_relax.yaml (issue 12): measured to regain the
# undamped noise within 8000 undamped years at 2500 particles
# (reports/disk_noise_sources_n2500.txt), so not yet the calm disk the matrix needs.
# The paper's gas disk at low resolution (reference/paper.yaml): 1 Msun star,
# 0.01 Msun of gas from 0.5 to 300 AU, Sigma ∝ r^-3/2, c_s = 0.1 r^-3/8
# (H/r = 0.1 at 100 AU), Keplerian velocities, alpha_SPH 0.1, beta 0,
# relaxed for 8000 yr (8 orbits at 100 AU = 50.27 code units).
name: disk_lowres_relax_calm
description: paper gas disk, ~25 000 gas particles, 8000 yr of relaxation, calm variant (quasi-random sampling, damping of v_R and v_z about the star)
seed: 2005
setup:
  kind: disk
  n_gas: 25000
  r_in: 0.5 AU
  r_out: 300 AU
  sigma_index: 1.5
  disk_mass: 0.01 Msun
  sampling: quasi_random
physics:
  eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375 }
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1.0 Msun, accretion_radius: 0.4 AU }
  # the calm variant (issue 12; not the paper method): v_R and v_z about the
  # star damped on 0.1 local orbit during this gas-only relaxation (its
  # reaction goes to the star); the dust phase runs undamped
  disk_damping_orbits: 0.1
  h_floor_scale_height: false  # no floor: reference/paper.yaml reading_h_floor
integrator:
  t_end: 8000 yr
  courant: 0.3
  # block timesteps. limiter_bins 0 is the setting of the measured 25 000-
  # particle relaxation (reports/relax_n25000_block_sigma.txt, commit
  # da8bd41); at 2500 particles limiter_bins 2 makes 2.8x fewer updates for
  # an angular-momentum error of the same size (1.1e-3 against 1.9e-3 over
  # 318 yr, tests/suite/block_timesteps.rs)
  timesteps: { kind: block, limiter_bins: 0 }
  checkpoint_every_wall_s: 120
