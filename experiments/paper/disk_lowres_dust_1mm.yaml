# The paper's protocol, second half, at low resolution: the relaxed 25 000-
# particle gas disk (the final snapshot of disk_lowres_relax.yaml, run with
# --out runs/relax25k) plus one 1 mm dust particle per gas particle laid on
# top with its velocity (1% of the mass), 8000 yr more with Epstein/Stokes
# drag and the paper's sub-cycles. t_end is absolute (16 000 yr).
name: disk_lowres_dust_1mm
description: relaxed 25k gas disk + 1 mm dust, 8000 yr
seed: 2005
setup: { kind: snapshot, path: "runs/relax25k/disk_lowres_relax_final.h5" }
add_dust: { grains: { size_cm: 0.1, density_g_cm3: 1.0 }, dust_to_gas: 0.01, per_gas: 1 }
physics:
  eos: { kind: locally_isothermal, c0: 0.1, q: 0.375 }
  viscosity: { alpha: 0.1, beta: 0.0 }
  star: { mass: 1.0, accretion_radius: 0.004 }
  h_floor_scale_height: false  # no floor: reference/paper.yaml reading_h_floor
  drag: { law: { kind: physical }, subcycles: { kind: paper } }
integrator:
  t_end: 100.53096491487338
  courant: 0.3
  timesteps: { kind: block, limiter_bins: 2 }
  # a block cycle (between checkpoints) is the longest step unless capped:
  # uncapped, the first cycle here is ~280 yr and wrote nothing in 13 min
  dt_max: 0.1
  checkpoint_every_wall_s: 60
