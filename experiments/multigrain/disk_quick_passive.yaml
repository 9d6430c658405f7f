# The twin of disk_quick_coupled.yaml (issue 35 item 4): the same eight
# grain sizes in one disk, each at 1% of the gas mass, as passive test
# particles (no back-reaction, the dust's pull on the star recorded, not
# applied), on the same global steps: each size moves as its solo passive
# run would (tests/suite/passive_dust.rs). From the quick relaxed gas:
#
#   dustsph run experiments/paper/lowres.yaml --profile quick --only stage=relax
#   dustsph run experiments/multigrain/disk_quick_passive.yaml
#
# scripts/multigrain_compare.py sets each size beside its coupled twin.
name: multigrain_quick_passive
description: the eight sizes in one quick disk as passive test particles, 400 yr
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
  # test particles: each size's density and h from its own grains
  dust_mode: passive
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
