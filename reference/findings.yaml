# The measured cause of each check that fails at a profile, for the report
# (`dustsph report` shows it beside the failure; a failure without an entry
# reads "cause not yet measured"). Each entry names the check (or a prefix
# of its name), the study file's stem, the profile, the cause as measured,
# and the command or file that measured it. An entry states a measurement,
# never an excuse: a cause that is not measured is not written here.
- check: claim4.rho_gas_max
  study: lowres
  profile: paper
  cause: >-
    the inner disk drained during the 8000-yr relaxation: after it, 44 gas
    particles lie in 0.5-2 AU and 411 in 2-6 AU, where the initial
    Sigma ∝ r^-3/2 disk of 25 000 puts 1065 and 1558 (4.3% and 6.2% of the
    mass); what is left is unresolved (median h/H 8.3 and 3.1 there), so its
    SPH density is Sigma smeared over h >> H. The highest gas density,
    2.1e-12 g/cm^3, is 24x below the paper's 5e-11 and ~600x below the
    model's midplane density at 0.5 AU (1.2e-9). The drain is the SPH
    artificial viscosity's: with nu = alpha_SPH c_s h / 10 (alpha 0.1,
    beta 0) and each particle's own h and c_s in the initial disk, the
    viscous time R^2 / nu is 2.2e3 yr in 0.5-2 AU (h/H 2.6), 1.5e4 yr in
    2-6 AU and 8.3e4 yr in 6-20 AU, against the 8000-yr relaxation; the
    fraction of particles a band keeps follows it, 0.04, 0.26 and 0.69
    (0.94-0.95 in 20-150 AU, 4.6e5-2.1e6 yr). The densest gas of the
    initial 25 000-particle disk is 8.8e-10 g/cm^3 (at 0.59 AU), and
    4.9e-11 in 2-6 AU: the paper's 5e-11 lies between the initial and the
    relaxed disk's peak at this resolution, so which disk it was read from
    is not decided here (the high-resolution relaxation, whose h is 1.9x
    smaller, drains less)
  measured_by: "the report's table of the gas disk after the relaxation (reports/paper/report.md), from reports/paper/reduced/e251a5b5115967eb.audit.cbor.gz (RESULTS_VERSION 8, bitwise the relaxation 15678f26a0d0ba6d of 5); the initial counts from the model's mass fractions, (sqrt(r2) - sqrt(r1)) / (sqrt(300) - sqrt(0.5)); the viscous times and densities from the relaxation's initial.h5 and final.h5 (run e251a5b5115967eb, RESULTS_VERSION 8, bitwise that of 5): python3 scripts/viscous_drain.py ~/.cache/dustsph/e251a5b5115967eb (reports/issue33/viscous_drain_lowres.txt)"
- check: claim4.rho_gas_max
  study: highres
  profile: paper
  cause: >-
    the inner disk drained during the 8000-yr relaxation at 160 000 gas as
    at 25 000, less: 0.5-2 AU keeps 478 of its 6862 particles (7%, against
    4% at 25 000), 2-6 AU 2949 of 9890 (30%), 6-20 AU 64%, and what is left
    within 2 AU has median h/H 3.05. The highest gas density, 8.5e-12
    g/cm^3 (at 1.4 AU), is 4x the 25 000-gas relaxation's (2.1e-12) and 6x
    below the paper's 5e-11. The SPH viscosity's R^2 / nu in the initial
    disk is 4.5e3 yr in 0.5-2 AU (h/H 1.29), 2.7e4 yr in 2-6 AU and 1.6e5 yr
    in 6-20 AU, against the 8000-yr relaxation (twice the 25 000-gas
    disk's, as h is 1.9x smaller). The initial 160 000-gas disk's densest
    gas is 3.2e-9 g/cm^3 (0.54 AU) and 8.3e-11 in 2-6 AU: at both
    resolutions the paper's 5e-11 lies between the initial and the relaxed
    disk's peak, so it reads as neither relaxed disk's
  measured_by: "python3 scripts/viscous_drain.py ~/.cache/dustsph/be113d823f202124 (reports/issue33/viscous_drain_highres.txt; the relaxation be113d823f202124, RESULTS_VERSION 8, shipped as reference/relaxed/be113d823f202124.h5); the densest gas from the paper report's highres claim4 check (reports/paper/reduced/be113d823f202124.audit.cbor.gz)"
- check: settling_slope[1 mm
  study: lowres
  profile: paper
  cause: >-
    the gas particles' velocity noise stirs the 1 mm layer (St 0.26-0.42
    in 40-150 AU). Followed from their heights at injection, the grains of
    40-60 AU settle as their slow mode for 200 yr and then stall: rms
    height 0.52 and 0.54 of its start at 200 and 400 yr against the slow
    mode's 0.335 and 0.158, while the gas particles there move with
    sigma_z = 0.92-0.96 c_s. With the gas damped during the dust phase
    (sigma_z 0.10-0.11 c_s, all else as the paper's run) the same grains
    follow the slow mode, 0.29 and 0.133 (60-90 AU: 0.44 and 0.136 against
    0.43 and 0.22), and the check passes, 0.85 [0.81, 0.91] against 0.59
    [0.34, 0.82] in the undamped run of the same 400 yr (RESULTS_VERSION
    8; 7 read the same heights and 0.84 against 0.41). The matrix's own
    1 mm run, the same physics with other output times, reads 0.23 [0.08,
    0.43] at 400 yr: in the stirred layer the slope scatters from run to
    run by more than its interval says. The stall follows
    the noise, not the readings (RESULTS_VERSION 6): alpha 1, beta 2 in
    the dust phase (sigma_z 0.22-0.32 c_s) stalls less, 0.34 and 0.28
    (slope 0.70 [0.65, 0.74]); h from the own phase (sigma_z 0.80 c_s)
    still stalls, 0.41 and 0.33 against 0.24 and 0.08 (slope 0.85 [0.66,
    1.08], 272 grains where h < H). A reader of Fig. 6 should take the 1 mm
    layer's settling in the first ~200 yr as Garaud's, and its thickness
    after as set by the SPH gas's velocity noise at this resolution, not by
    the drag
  measured_by: "RESULTS_VERSION 8: dustsph run experiments/paper/lowres_400yr.yaml and lowres_400yr_quiet.yaml --profile paper (runs 55ec463df7347e5c, 25350c3dc81c4756), python3 scripts/settling_followed.py on each (reports/issue31/settling_followed_400yr_r8.jsonl), dustsph audit ... --no-run --report-only (reports/issue31/audit_lowres_400yr*_r8.txt); the viscosity and own-phase-h variants (the dust stage with viscosity { alpha: 1.0, beta: 2.0 } or h_from: own_phase) at RESULTS_VERSION 6"
- check: settling_slope[1 um
  study: lowres
  profile: paper
  cause: >-
    the slip of 1 um grains (Garaud's Omega^2 t_s z, Omega t_s ~ 3e-4) is
    below what the SPH gas's velocity noise lets 9459 grains measure at
    this resolution: the slope reads 1.19, consistent with 1, but its 95%
    interval [0.81, 1.43] is wider than the tolerance (RESULTS_VERSION 8;
    it was 0.32 [-0.36, 0.80] at 6). A grain with t_s << dt stores the gas
    velocity at its position plus t_s (g - DV/dt), DV/dt the change of the
    gas velocity it sits in (the stored-slip test: 1.014-1.031 of it at
    Omega t_s 2e-3 to 1e-5), and in a gas whose particles move with
    sigma_z 0.8-0.9 c_s that change fluctuates about its mean. With the gas
    damped (sigma_z 0.09-0.13 c_s) the interval narrows to [0.12, 0.32],
    but that gas contracts (the followed grains' rms height falls to 0.82
    of its start in 40-60 AU in 400 yr), a vertical flow ~100x the 1 um
    slip, and the slope, 0.23, is no reference either. On positions the
    1 um grains follow tracers laid beside them to 1.5% (0.985-1.000
    against the slow mode's 0.997 in 400 yr), too small an effect to judge
    Garaud's law by. 10 um passes, 0.96 [0.90, 1.01]
  measured_by: "RESULTS_VERSION 8: dustsph run experiments/paper/lowres.yaml --profile paper --only grain_size=1um (run 31cd45e24fe5dd9a) and lowres_400yr_quiet.yaml (f40e3d761a62a20b); dustsph audit ... --no-run --report-only (reports/issue31/audit_lowres_r8.txt, audit_lowres_400yr_quiet_r8.txt); the followed heights in reports/issue31/injection_transient.md"
- check: claim11.inner_pileup[1 m
  study: lowres
  profile: paper
  cause: >-
    no size-1 m pile-up forms at this resolution: Sigma_d(8000 yr) /
    Sigma_d(0) falls monotonically inward, 1.01-1.05 beyond 93 AU, 0.95 in
    39-52 AU, 0.71 in 16-22 AU and 0.38 in 5-7 AU (9% of the bodies
    accreted). Every 1 m body is in the Epstein regime: the relaxed disk's
    densest gas is 2.1e-12 g/cm^3 (claim4.rho_gas_max, the drained inner
    disk), below the 3.8e-11 at which the mean free path of H2 falls to
    4 s / 9 = 44 cm. For St >> 1 in the Epstein regime the drift speed
    2 eta v_K / St of this disk (Sigma ∝ r^-3/2, T ∝ r^-3/8) goes as
    r^-1.375, faster inward: a diverging flow, which depletes the inner disk
    as measured. A converging flow, and so a pile-up, needs the drift to
    slow inward, as it does in the linear Stokes regime (St ∝ r^-1.31,
    drift ∝ r^1.44), which 1 m bodies enter only where the gas is denser
    than 3.8e-11 g/cm^3, as in the paper's inner disk (its peak 5e-11,
    claim 4). Not yet run: a relaxed disk whose inner gas reaches that
    density
  measured_by: "python3 scripts/sigma_ratio_profile.py ~/.cache/dustsph/cb70e2c384ced07b (reports/issue33/sigma_ratio_profiles_r8.txt, run cb70e2c384ced07b, RESULTS_VERSION 8); the Epstein fraction and the densest gas from the paper report's claim4 checks (reports/paper/report.md); the drift exponents from eqs. 19-20 and Nakagawa's drift with the model's power laws (src/analytic/disk_model.rs)"
