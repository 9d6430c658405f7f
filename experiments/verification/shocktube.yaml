# Isothermal shock tube, density ratio 8, in a periodic 3D box (x in [-1, 1)).
# Exact answer: the isothermal Riemann solution (src/analytic/isothermal_riemann.rs),
# compared in |x| < 0.4 at t = 0.2 (tests/shock_tube.rs).
name: shocktube
description: isothermal Sod-like shock tube, rho_L / rho_R = 8, c_s = 1
setup:
  kind: shock_tube
  resolution: 64
  cross_section: 12
  rho_left: 1.0 code
physics:
  eos: { kind: isothermal, sound_speed: 1.0 code }
  viscosity: { alpha: 1.0, beta: 2.0 }
  eta: 1.2
integrator:
  t_end: 0.2 code
  courant: 0.3
