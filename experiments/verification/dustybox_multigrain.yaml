# Multigrain DUSTYBOX: uniform gas and three dust species in a periodic box,
# each species moving through still gas with its own velocity, Epstein
# grains of 1, 10 and 100 units of size, so that their stopping times span
# 100x; back-reaction on, the integrated coupling (each gas particle with
# the dust of every species it carries, solved exactly over the step).
# Exact answer: the linear (N+1)-velocity system's matrix exponential
# (src/analytic/dustybox_multi.rs). tests/suite/multigrain.rs runs it at
# dt / t_s,min = 0.1, 10 and 1000.
name: dustybox_multigrain
description: DUSTYBOX with three species (t_s over 100x), back-reaction on, integrated coupling
setup:
  kind: dusty_box
  cells: 5
  rho_gas: 1.0 code
  dust_to_gas: 0.5
  v_gas: [0.0 code, 0.0 code, 0.0 code]
  v_dust: [1.0e-6 code, 0.0 code, 0.0 code]
  grains: { size: 1.0e-3 cm, density: 1.0 g/cm3 }
  more_species:
    - grains: { size: 1.0e-2 cm, density: 1.0 g/cm3 }
      dust_to_gas: 0.3
      v_dust: [0.0 code, -1.0e-6 code, 0.0 code]
    - grains: { size: 1.0e-1 cm, density: 1.0 g/cm3 }
      dust_to_gas: 0.2
      v_dust: [-5.0e-7 code, 0.0 code, 5.0e-7 code]
physics:
  eos: { kind: isothermal, sound_speed: 1.0e-3 code }
  drag:
    law: { kind: physical }
    back_reaction: true
    coupling: integrated
    scheme: exponential
integrator:
  t_end: 1.0 code
  dt_max: 0.01 code
