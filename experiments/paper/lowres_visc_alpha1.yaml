# lowres.yaml with the standard SPH viscosity (alpha 1, beta 2) in place of
# the paper's Table 1 values (alpha_SPH 0.1, beta 0; reference/paper_reading.md
# sect. 2.9), in the relaxation and the dust phase alike (its own
# relaxation, so its own run ids). Issue 32 item 7: the readings that decide
# a verdict, run both ways for 1 mm and 100 um over the whole dust phase.
#
#   dustsph run experiments/paper/lowres_visc_alpha1.yaml --profile paper
name: lowres_visc_alpha1
description: paper low resolution, 1 mm and 100 um, with the standard SPH viscosity alpha 1, beta 2 in both stages
seed: 2005

stages:
  relax:
    description: the gas alone, 8000 yr (8 orbits at 100 AU)
    setup:
      kind: disk
      n_gas: 25000               # ~25 000 SPH particles (reference/paper_reading.md sect. 1.11, 2.5)
      r_in: 0.5 AU
      r_out: 300 AU
      sigma_index: 1.5           # Sigma ∝ r^-3/2
      disk_mass: 0.01 Msun
    physics: &gas
      # c_s = 0.1 (r / 100 AU)^-3/8 code units: H/r = 0.1 at 100 AU
      eos: { kind: locally_isothermal, c0: 0.1 code, q: 0.375, r0: 100 AU }
      viscosity: { alpha: 1.0, beta: 2.0 }   # the reading under test (paper, Table 1: alpha_SPH 0.1, beta 0; sect. 2.9)
      star: { mass: 1 Msun, accretion_radius: 0.4 AU }
      h_floor_scale_height: false   # no floor at H: reference/paper.yaml reading_h_floor
    integrator:
      duration: 8000 yr
      courant: 0.3
      # limiter_bins 0: the setting of the measured 25 000-particle
      # relaxation (reports/relax_n25000_block_disk.txt)
      timesteps: { kind: block, limiter_bins: 0 }
      # checkpoints by wall time, also inside a block cycle
      checkpoint_every_wall_s: 120

  dust:
    description: relaxed gas + one grain size, 8000 yr more
    from: relax
    add_dust:
      grains: { density: 1 g/cm3 }  # size: from matrix.grain_size
      dust_to_gas: 0.01
      per_gas: 1
    physics:
      <<: *gas
      # Epstein or Stokes per particle; the paper's drag sub-cycles
      # 1 / 5 / 25 / 100 for >= 1 mm / 100 um / 10 um / 1 um; no back-reaction,
      # so the drag is integrated with the gas motion it couples to (coupling:
      # integrated, the default: grains with t_s << dt move at the terminal
      # velocity; coupling: operator_split is the paper's split, which made
      # them settle several times too fast; CHANGELOG, issue 19)
      drag: { law: { kind: physical }, subcycles: { kind: paper } }
    integrator:
      duration: 8000 yr
      courant: 0.3
      timesteps: { kind: block, limiter_bins: 2 }
      checkpoint_every_wall_s: 120
    # Fig. 6 and the Garaud check need 400 yr after the dust is added; the
    # figures need successive times
    outputs: { at: [400 yr], every: 1000 yr }

matrix:
  grain_size: [1 mm, 100 um]

profiles:
  smoke:
    description: CI, the whole matrix in a few minutes on 2 cores
    n_gas: 1000
    stages:
      relax: { duration: 2000 yr, checkpoint_every_wall_s: 2 }
      dust: { duration: 400 yr, outputs: { every: 200 yr }, checkpoint_every_wall_s: 0.2 }
    slurm: { cpus_per_task: 1, time: "00:20:00", mem: 2G }
  mutation:
    description: the audit's mutation matrix (scripts/mutations.py), the smoke disk with the paper's full 8000-yr dust phase, so that the claims on the final state are assessed; shares its relaxation and its runs with the other file's
    n_gas: 1000
    stages:
      relax: { checkpoint_every_wall_s: 2, duration: 2000 yr }
      dust: { duration: 8000 yr, outputs: { at: [400 yr], every: 1000 yr }, checkpoint_every_wall_s: 30 }
    slurm: { cpus_per_task: 2, time: "01:00:00", mem: 2G }
  quick:
    description: the default of make reproduce, sized by measurement to fit its 20 minutes on 2 cores
    n_gas: 2000
    stages:
      relax: { duration: 8000 yr }
      dust: { duration: 4000 yr, outputs: { every: 400 yr } }
    slurm: { cpus_per_task: 2, time: "01:00:00", mem: 4G }
  paper:
    description: the paper's counts and times (the file as written)
    slurm: { cpus_per_task: 16, time: "48:00:00", mem: 16G }
