# Isothermal sound wave travelling in +x through a periodic 3D box.
# Exact answer: phase speed = sound_speed (here 1). Measured in
# tests/sound_wave.rs from the phase of the v_x Fourier mode.
name: soundwave
description: travelling isothermal sound wave, one wavelength, periodic box
setup:
  kind: sound_wave
  cells_per_wavelength: 64
  lattice: cubic
  cross_section: 8
  amplitude: 1.0e-3
  density: 1.0 code
physics:
  eos: { kind: isothermal, sound_speed: 1.0 code }
  viscosity: { alpha: 0.1, beta: 0.0 }
  eta: 1.2
  h_tolerance: 1.0e-8
integrator:
  t_end: 1.0 code
  courant: 0.3
