# What snapshots store as the velocity of grains with t_s << dt
# (src/verification/stored_slip.rs; tests/suite/dust_settling.rs): the
# paper's disk at 2000 gas particles, relaxed for 1000 yr with its radial
# and vertical velocities damped on 0.05 orbits, so that its gas is nearly
# at rest about its rotation and the terminal slip is Garaud's
# -Omega^2 t_s z; then grains of 2, 0.1 and 0.01 um (Omega t_s ~ 2e-3,
# 1e-4, 1e-5 in 50-300 AU) laid on it, block steps with the star's
# sub-cycles, the gas still damped. The test reads two states 0.5 yr apart
# after 30 yr; as a study it runs with
#
#   dustsph run experiments/verification/stored_slip.yaml
#
# and its snapshots are read the same way by scripts/small_grain_slip.py.
name: stored_slip
description: the stored slip of grains with t_s << dt in a quiet disk, block steps and star sub-cycles
seed: 2005

stages:
  relax:
    description: the gas alone, 1000 yr, damped
    setup:
      kind: disk
      n_gas: 2000
      r_in: 0.5 AU
      r_out: 300 AU
      sigma_index: 1.5
      disk_mass: 0.01 Msun
    physics: &gas
      eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375, r0: 100 AU }
      viscosity: { alpha: 0.1, beta: 0.0 }
      star: { mass: 1 Msun, accretion_radius: 0.4 AU }
      # damping: the gas's random motions would make the terminal slip
      # itself noisy (the relaxed paper disk has sigma_z ~ 0.8 c_s)
      disk_damping_orbits: 0.05
      h_floor_scale_height: false   # as the paper runs (reference/paper.yaml reading_h_floor)
    integrator:
      duration: 1000 yr
      courant: 0.3
      timesteps: { kind: block, limiter_bins: 0 }

  dust:
    description: the damped gas + one grain size, 31 yr
    from: relax
    add_dust:
      grains: { density: 1 g/cm3 }
      dust_to_gas: 0.01
      per_gas: 1
    physics:
      <<: *gas
      drag: { law: { kind: physical }, subcycles: { kind: paper } }
    integrator:
      duration: 31 yr
      courant: 0.3
      timesteps: { kind: block, limiter_bins: 2 }
    outputs: { at: [30 yr, 30.5 yr] }

matrix:
  grain_size: [2 um, 0.1 um, 0.01 um]
