# disk_quick_coupled.yaml with back_reaction: false and nothing else
# changed (issue 35 item 4): the dust still pulls on the star, is accreted
# and enters the gas's pressure through its volume fraction, so that the
# difference between the two runs is the dust's drag on the gas alone.
# disk_quick_passive.yaml is the solo-equivalent twin (test particles).
#
#   dustsph run experiments/paper/lowres.yaml --profile quick --only stage=relax
#   dustsph run experiments/multigrain/disk_quick_uncoupled.yaml
name: multigrain_quick_uncoupled
description: the eight sizes in one quick disk, back-reaction off (the dust otherwise as in the coupled run), 400 yr
seed: 2005
setup: { kind: snapshot, path: "run:8a539c27a4cd6e26" }
add_dust:
  grains: { size: 10 m, density: 1 g/cm3 }
  dust_to_gas: 0.01
  more_species:
    - { grains: { size: 1 m, density: 1 g/cm3 }, dust_to_gas: 0.01 }
    - { grains: { size: 10 cm, density: 1 g/cm3 }, dust_to_gas: 0.01 }
    - { grains: { size: 1 cm, density: 1 g/cm3 }, dust_to_gas: 0.01 }
    - { grains: { size: 1 mm, density: 1 g/cm3 }, dust_to_gas: 0.01 }
    - { grains: { size: 100 um, density: 1 g/cm3 }, dust_to_gas: 0.01 }
    - { grains: { size: 10 um, density: 1 g/cm3 }, dust_to_gas: 0.01 }
    - { grains: { size: 1 um, density: 1 g/cm3 }, dust_to_gas: 0.01 }
physics:
  eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375, r0: 100 AU }
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1 Msun, accretion_radius: 0.4 AU }
  h_floor_scale_height: false
  # the gas's h from the gas alone, as in a passive run, so that the two
  # runs differ only by the dust's drag on the gas
  h_from: own_phase
  # each grain size its own fluid: its density and h from its own grains
  dust_density: per_species
  drag:
    law: { kind: physical }
    back_reaction: false
    coupling: integrated
    scheme: exponential
    subcycles: { kind: fixed, count: 1 }
integrator:
  t_end: 8400 yr
  courant: 0.3
  checkpoint_every_wall_s: 120
outputs: { at: [100 yr, 200 yr, 300 yr] }
