# Barriere-Fouchet, Gonzalez, Murray, Humble & Maddison 2005, A&A 443, 185
# ("Dust distribution in protoplanetary disks: vertical settling and radial
# migration"), as the pipeline uses it. Every value carries its source in the
# paper (section, equation or Table 1) and, where the OCR copy of the paper
# is garbled or the text is silent, `ocr` or `reading` says what was read and
# which reading is used. The project's reading of the paper, with every
# reading below and the config key of its alternative: reference/paper_reading.md
# (sect. 1 the model, sect. 2 the readings, sect. 4 the claims).
# Code units: mass 1 Msun, length 100 AU, G = 1, time 1000/(2 pi) yr.

units:
  mass_msun: 1.0
  length_au: 100.0
  time_yr: "1000 / (2 pi)"
  source: "sect. 4: 'mass unit is one solar mass, the length unit 100 AU and the time unit is the orbital period of a particle at 100 AU around a 1 Msun object divided by 2 pi (1000 yr / 2 pi)'"

star:
  mass_msun: 1.0
  source: "Table 1 (M_* = 1 M_sun), sect. 4"
  accretion_radius_code: 0.004
  reading: "not given; an accretion radius just inside the inner edge (0.4 AU against r_in = 0.5 AU), reference/paper_reading.md sect. 2.21. The mass accreted is reported per phase."

disk:
  gas_mass_msun: 0.01
  source_gas_mass: "Table 1 (M_gas = 0.01 M_*), sect. 4 ('disk of mass 0.01 Msun')"
  dust_to_gas: 0.01
  source_dust_to_gas: "Table 1 (M_dust = 0.01 M_gas), sect. 4 ('with 1% of dust by mass')"
  r_in_au: 0.5
  r_out_au: 300.0
  source_radii: "abstract and sect. 4 (0.5 to 300 AU; Table 1 R_disk = 300 AU)"
  sigma_index: 1.5
  source_sigma: "sect. 4: Sigma = Sigma_0 r^-3/2 (Minimum Mass Solar Nebula, Hayashi 1985)"
  temperature_index: 0.75
  source_temperature: "sect. 4: T proportional to r^-3/4, vertically isothermal; so c_s = c_0 r^-3/8"
  c0_code: 0.1
  ocr: "Table 1 reads 'Cs =Cyr 28 Cy = 0.1 code units'"
  reading_c0: "c_s = c_0 r^(-3/8) with c_0 = 0.1 code units at r = 1 (100 AU): H/r = 0.1 at 100 AU. Radius is cylindrical (vertically isothermal disk)."
  scale_height: "H = c_s / Omega_K, vertically Gaussian (sect. 4)"
  initial_velocity: "Keplerian, v = sqrt(G M / r) (sect. 4); the pressure-corrected v_phi is an option, off by default"

grains:
  density_g_cm3: 1.0
  source_density: "Table 1 (rho_d = 1.0 g cm^-3), sect. 2"
  low_resolution_sizes_m: [10.0, 1.0, 0.1, 0.01, 1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6]
  source_low: "Table 1 (s = 10, 1, 10^-1 ... 10^-6 m, OCR garbled as '10,1,10%,102,10°3,10%,10°10°%m'), sect. 4 (1 um to 10 m)"
  high_resolution_sizes_m: [0.1, 0.01, 1.0e-3, 1.0e-4]
  source_high: "sect. 4: 'intermediate sizes (10 cm to 100 um) ... high resolution simulations'"
  size_is: "radius (s enters F = (4 pi/3) rho_g s^2 c_s v)"
  reading_size: "the paper calls s the grain size; its Epstein force (eq. 7) is written with s as the radius, so s is a radius"

resolution:
  low_particles: 25000
  high_particles: 160000
  source: "sect. 4 ('~25 000 SPH particles', '~160 000 SPH particles')"
  reading: "the count is read as gas particles; one dust particle is added per gas particle (sect. 4, 'add the dust particles on top of the gas particles with the same velocity'), so a run holds twice the count. Both counts are configurable."

protocol:
  gas_relaxation_yr: 8000
  dust_evolution_yr: 8000
  source: "sect. 4: 'we let the disk relax for ~8000 years, i.e. 8 orbits at 100 AU' then 'add the dust particles on top of the gas particles with the same velocity and let the disk evolve for a further 8 000 years'"
  relaxed_disk_reused: "one relaxed gas disk per resolution, reused for every grain size (not stated; the natural reading of one relaxation followed by one run per size)"

hydrodynamics:
  kernel: "cubic spline (M4), sect. 3.1"
  viscosity_alpha: 0.1
  viscosity_beta: 0.0
  ocr: "Table 1 reads 'aspH = Z =0.1' and 'Bgpy=0.0'; sect. 3.4 calls alpha_SPH 'zeta'"
  reading_viscosity: "Monaghan (1992) viscosity with alpha_SPH (zeta) = 0.1, beta_SPH = 0"
  smoothing_length: "h = eta (1/n)^(1/3) with the number density n of gas plus dust neighbours (sect. 3.2, eq. 9)"
  eta: 1.2
  reading_eta: "not given; 1.2 gives ~58 neighbours with the cubic spline. With dust laid on gas, counting both phases halves each phase's neighbours (the dusty-wave test measures what that does to the gas: 31% excess lattice stiffness on a lattice; `physics.h_from` chooses)"
  h_floor: "OCR of sect. 3.5 ('Limitations'): 'h_code = Max(?, h)' with the first argument lost; the paper introduces it for the small radii where H < h"
  reading_h_floor: "NO floor in the paper experiments (physics.h_floor_scale_height: false): h from the number density alone. A literal global h_code = max(H, h) changes nothing where H < h (the zone the paper introduces it for) and binds only where h < H, the outer disk the paper calls resolved; there it would hold h = H, so the paper's resolution condition (H > h) would fail everywhere and its 'unresolved only inside 6 AU / 20-40 AU' would be empty. The paper's unresolved radii fit the natural h (h = H at ~26 AU for 25 000 particles on the initial profile). The floor also costs (H/h)^3 ~ 3x (low) and ~18x (high resolution) in neighbours and removes the vertical resolution at the radii of Figs. 3 and 5 (reference/paper_reading.md sect. 2.7). The floor stays an option (h_floor_scale_height: true) for the sensitivity measurement (issue 11)."
  trusted_radii_au: { high_resolution: 6, low_resolution: "20-40" }
  reading_dust_limiter: "block steps: a dust particle's bin at least every neighbour's (integrator.timesteps.dust_limiter_bins: 0, the default and the paper profile). Measured at the paper's low resolution, 400 yr after the dust was added, against dust_limiter_bins: 2 and a second seed (reports/dust_limiter_400yr.txt): slack 2 cuts the dust phase's updates by 44% (1 mm 4.60 M -> 2.56 M, 1 um 4.37 M -> 2.50 M) and leaves 1 mm within the seed scatter in z_rms,d (ratios 0.1-1.0), but 1 um settles further at 40-190 AU (z_rms,d/R 0.099 against 0.124 at 40-60 AU, 11x the seed scatter; 5-23x out to 190 AU). So the limiter is kept for every size; a per-size slack (2 for >= 1 mm) is a possible saving not yet measured over 8000 yr"
  reading_dust_mode: "the paper's reading (physics.dust_mode: paper): the dust is a particle set like the gas; with h from all phases the gas's h shrinks by 2^(1/3) once the dust is added (0.76-0.78 of the dust-free h at 40-300 AU on the 25 000-gas disk), the dust limits and wakes the gas's bins, and the live star is pulled by it and accretes it. Passive dust (dust_mode: passive, h_from: own_phase) leaves the gas the dust-free gas (tests/suite/passive_dust.rs). Measured at the paper's low resolution, 400 yr after 1 mm and 1 um grains were added (reports/passive_vs_paper_400yr.txt; scripts/passive_vs_paper.py): beyond 130 AU the two agree within the two-seed scatter (z_rms,d/R of 1 mm 0.0858 vs 0.0855, seed scatter 0.0021); at 40-90 AU they do not: z_rms,d/R of 1 mm 0.043 (paper) vs 0.027 (passive), seed scatter 0.0015 (ratio 11), of 1 um 0.124 vs 0.108 at 40-60 AU (ratio 7). The paper's reading puffs the inner dust layer (its gas, resolved by half as many gas neighbours, is noisier). After 8000 yr (reports/passive_vs_paper_8000yr.txt, no second seed at that time) the passive 1 mm layer is thinner at every radius (z_rms,d/R 0.024 against 0.041 at 40-60 AU, 0.012 against 0.020 at 130-190 AU) and keeps more grains beyond 40 AU (1413 against 1233 at 40-60 AU, 1526 against 1149 at 130-190 AU). So the paper profile keeps dust_mode: paper and solo runs; passive dust and fused species stay an option"
  source_trusted: "sect. 3.5: the disk is unresolved for r < 6 AU (high) and r < 20-40 AU (low)"

drag:
  regime_switch: "Epstein when lambda > 4 s / 9, else Stokes (sect. 2, eqs. 5-7)"
  mean_free_path: "lambda = mu m_H / (rho_g sigma_H2), hydrogen molecular and the cross-section geometric (sect. 4, eq. 18, after Stepinski & Valageas 1996)"
  mean_molecular_weight: 2.0
  reading_mu: "'hydrogen is considered as molecular': mu = 2"
  cross_section_cm2: 2.0e-15
  reading_cross_section: "geometric H2 cross-section ~2e-15 cm^2 (reference/paper_reading.md sect. 2.10); the OCR loses the value"
  stopping_time: "t_s = rho_grain s / (rho_g c_s) (eq. 20, Epstein)"
  sph_drag_sigma: 3.0
  ocr_sigma: "eq. 16's prefactor reads 'sigma = 1/D, D being the number of dimensions'"
  reading_sigma: "sigma = D = 3: the angular average of (dv.rhat) rhat is dv/D; DUSTYBOX measures sigma = 1/D as 9x too slow (tests/suite/dust_box.rs)"
  regulariser_eta: 0.01
  reading_regulariser: "eq. 16 has (r^2 + eta^2 h^2); eta not given. 0.01 (the drag sum on a lattice changes by < 1e-4)"
  implicit_scheme: "Monaghan (1997) pairwise implicit update, Appendix A, eqs. A.11-A.16"
  one_way_denominator: "eq. A.16 keeps (m_a + m_j) with the gas kick dropped; the default uses m_gas (the consistent one-way solution), 2.7x more accurate at dt = t_s in DUSTYBOX; `paper` restores the print"
  back_reaction: "implemented, off in the paper's runs (sect. 3.3)"
  drag_subcycles: { "1 mm and larger": 1, "100 um": 5, "10 um": 25, "1 um": 100 }
  source_subcycles: "sect. 3.4: 'down to 1 mm, we just need to run it once and then 5 times for 100 um, 25 times for 10 um and 100 times for 1 um grains'"

timestep:
  courant: "dt_p from the Courant condition with the viscosity term (eq. 17, after Maddison 1998)"
  factor: 0.46
  ocr_factor: "'such that t = 0.46 tp': read as dt = 0.46 dt_p? unclear; the code uses a Courant factor of 0.3 and records this as unresolved"
  gravity: "operator split, sub-cycled several times per pressure step (sect. 3.4)"

analytic_comparisons:
  garaud_mu: "mu = rho_g c_s / (Omega rho_grain s) = 1/(Omega t_s) (eq. 21); mu = 1 contours in Fig. 3"
  settling: "v_z = -z Omega / mu for mu >~ 2 (Garaud et al. 2004)"
  radial_drift: "v_r = -2 eta v_K / (St + 1/St) (Weidenschilling 1977; Nakagawa et al. 1986); fastest migration found for 1 cm grains (sect. 4)"

# Beside the paper's method (issue 12): options for a calmer relaxed disk.
# None is the paper's; the paper experiments keep alpha 0.1, beta 0, random
# sampling and no damping. Measured in reports/disk_noise_sources_n2500.txt.
calm_disk:
  sampling: "setup.sampling: quasi_random (Halton in the cumulative mass coordinates): 30x less annulus noise at t = 0, but the gas's velocity noise reaches the random start's level by 1900 yr, so the ICs are not the noise source"
  damping: "physics.disk_damping_orbits: 0.1 (v_R and v_z about the star damped on 0.1 local orbit, the reaction on the star; gas-only relaxation only): sigma_vz/c_s 0.06-0.09 at 1900 yr (2500 gas), but z_rms/H falls to 0.81-0.94 there and the noise returns to the undamped level (sigma_vz 0.69-0.91) within 8000 undamped years"
  viscosity_beta: "beta 2 (Phantom's default, not the paper's 0) halves the noise with the global step; with block steps the 2500 disk blows up between 318 and 1900 yr (also before issue 10), so it is not usable yet"
  neighbours: "eta 1.5 (about 2x the neighbours) lowers the noise by about 30%; the cubic spline's pairing instability limits how far this can go (a Wendland kernel would not be limited that way; not implemented)"
  variant: "experiments/paper/disk_lowres_relax_calm.yaml (quasi-random + damping): at 25 000 gas the relaxed disk has sigma_vz/c_s 0.081-0.084 and z_rms/H 1.005-1.034 beyond 40 AU (reports/relax_n25000_calm.txt), but 400 yr into the undamped dust phase sigma_vz is back to 0.28-0.62: NOT yet a calm disk for the matrix"
