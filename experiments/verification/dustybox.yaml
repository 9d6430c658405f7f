# DUSTYBOX (Laibe & Price 2011): uniform gas and dust in a periodic box, the
# dust moving at 1 through still gas; drag with a constant K. Exact answer:
# the relative velocity decays as exp(-t/t_s), 1/t_s = K (1/rho_g + 1/rho_d)
# with back-reaction, the barycentre velocity constant (src/analytic/dustybox.rs).
# Here rho_g = rho_d = 1, K = 0.5: t_s = 1, dt = t_s / 10, run to 5 t_s.
# tests/suite/dust_box.rs sweeps dust-to-gas 0.01 and 1, t_s/dt 0.1 to 1000,
# back-reaction off and on, and both pair schemes.
name: dustybox
description: DUSTYBOX, dust-to-gas 1, back-reaction on, t_s/dt = 10
setup:
  kind: dusty_box
  cells: 5
  rho_gas: 1.0 code
  dust_to_gas: 1.0
  v_gas: [0.0 code, 0.0 code, 0.0 code]
  v_dust: [1.0e-3 code, 0.0 code, 0.0 code]
physics:
  eos: { kind: isothermal, sound_speed: 1.0e-3 code }
  drag:
    law: { kind: constant_k, k: 0.5 code }
    back_reaction: true
    scheme: monaghan1997
    # sub-steps of at most t_s/200 (one implicit step per half step errs 4e-3 here)
    subcycles: { kind: auto, max_dt_over_ts: 0.005 }
integrator:
  t_end: 5.0 code
  dt_max: 0.1 code
