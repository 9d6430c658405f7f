# The benchmark of `dustsph bench`: the paper's disk (reference/paper.yaml)
# with one 1 mm dust particle laid on each gas particle, Epstein/Stokes
# drag with the paper's sub-cycles, the h floor, and the block timesteps of
# the paper experiments. `dustsph bench --sizes` replaces n_gas.
name: bench_disk
description: paper disk with 1 mm dust, for dustsph bench
seed: 2005
setup:
  kind: disk
  n_gas: 12500
  r_in: 0.5 AU
  r_out: 300 AU
  sigma_index: 1.5
  disk_mass: 0.01 Msun
add_dust: { grains: { size: 0.1 cm, density: 1.0 g/cm3 }, dust_to_gas: 0.01, per_gas: 1 }
physics:
  eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375 }
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1.0 Msun, accretion_radius: 0.4 AU }
  h_floor_scale_height: false  # no floor: reference/paper.yaml reading_h_floor
  drag: { law: { kind: physical }, subcycles: { kind: paper } }
integrator:
  t_end: 0.05 code
  courant: 0.3
  timesteps: { kind: block, limiter_bins: 2 }
