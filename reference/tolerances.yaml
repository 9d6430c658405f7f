# Every numerical tolerance the tests use, with where it comes from and why.
# tests/suite/tolerances_audit.rs fails if one is unused, undocumented, or
# asked for without being defined here.

kernel_normalisation:
  value: 1.0e-10
  source: "exact: the M4 kernel integrates to 1 in 3D (Monaghan & Lattanzio 1985)"
  reason: "Simpson quadrature with 20000 intervals on a piecewise cubic; error ~1e-14, bound leaves room for round-off at h = 1e-3 and 250"

kernel_derivative_fd:
  value: 1.0e-6
  source: "exact derivatives vs central differences with step 1e-6 h"
  reason: "central-difference truncation ~(1e-6)^2 times the third derivative, plus cancellation ~1e-16/1e-6 = 1e-10; 1e-6 of max|dW/dr| is far above both and far below any wrong factor"

uniform_lattice_density:
  value: 1.5e-3
  source: "exact: density m/dx^3 of a cubic lattice; the M4 kernel sum at h = 1.2 dx over a cubic lattice is 1.000810 x the exact value (independent numpy lattice sum), so the SPH density must be within 8.1e-4 of it"
  reason: "the lattice-sum error of the kernel itself (8.1e-4) plus the h-solve tolerance; a wrong normalisation or a wrong eta moves it by > 1e-2"

sound_wave_speed:
  value: 3.0e-2
  source: "issue 2 asks for 1%; measured 2.69e-2 (32 cells/wavelength) and 2.29e-2 (64), cubic lattice, M4, eta = 1.2"
  reason: "WIDENED from the 1% bar, which is not met: at eta = 1.2 the M4 kernel sums on a lattice give a resolution-independent excess stiffness (static SPH acceleration of the wave / continuum = 1.050 at 64 cells on the cubic lattice, 1.10 on bcc, 0.92 on fcc; an independent numpy sum at fixed h gives 1.024 on the cubic lattice). The error falls towards ~2.2%, not to zero. The test also checks the measured speed against the discrete-SPH speed (next entry), which it meets to 0.2%."

sound_wave_speed_vs_discrete:
  value: 5.0e-3
  source: "exact for the discrete system: c_discrete = c_s sqrt(SPH stiffness), the stiffness measured from the SPH acceleration of the initial displacement"
  reason: "measured 1.6e-3 (32 and 64 cells): what remains is the O((k h)^2) dispersion of the stiffness ratio between the static and travelling mode plus leapfrog phase error; 5e-3 leaves margin, and a wrong pressure factor or a missing grad-h term moves the speed by >1%"

shock_tube_l1_density_res32:
  value: 2.5e-2
  source: "exact isothermal Riemann solution (Toro 2009 ch. 4), mean |rho - rho_exact| / rho_L over |x| < 0.4 at t = 0.2; measured 2.00e-2"
  reason: "SPH smears the shock over ~3 h and the contact-free isothermal rarefaction over ~h; measured value plus 25% margin for legitimate scheme changes; a wrong pressure factor of 2 gives > 0.1"

shock_tube_l1_density_res64:
  value: 1.6e-2
  source: "exact isothermal Riemann solution (Toro 2009 ch. 4), as above at twice the resolution; measured 1.33e-2 (and 1.11e-2 at 128, not run in CI)"
  reason: "measured value plus 20% margin; the test separately requires L1 to fall from 32 to 64"

orbit_angular_momentum:
  value: 1.0e-4
  source: "issue 2 bar: total angular momentum conserved to 1e-4 over 10 orbits"
  reason: "the bar itself; pairwise central forces and KDK conserve L to round-off, so the measured drift is far below"

orbit_linear_momentum:
  value: 1.0e-12
  source: "exact: antisymmetric pair forces and the star's reaction conserve momentum to round-off"
  reason: "~1e4 steps of sums over 2000 terms at 1e-16 relative each; 1e-12 of sum m|v| is round-off, and any missing reaction term is ~1e-3"

force_direct_sum:
  value: 1.0e-10
  source: "exact: the same SPH sums written out independently in the test as an O(N^2) loop over every pair"
  reason: "the two differ only in summation order (round-off ~1e-16 per term on ~60 terms, relative to accelerations ~0.3); 1e-10 of the wave's acceleration amplitude catches any wrong factor, sign or missed neighbour"

# ---- dust (issue 3) ----

drag_law_exact:
  value: 1.0e-12
  source: "exact: t_s = rho_grain s / (rho_g c_s) (paper eq. 20), lambda = mu m_H / (rho_g sigma) (eq. 18), the Stokes C_D of eqs. 5-7, written out in the test"
  reason: "the same closed forms evaluated twice in double precision; a few ulps of round-off, far below any wrong factor"

regime_switch_ts_continuity:
  value: 1.0e-8
  source: "exact: the Epstein force (4 pi/3) rho_g s^2 v_mol and the Stokes (Re < 1) force 3 pi s lambda rho_g v_mol are equal at s = 9 lambda / 4"
  reason: "the test evaluates at s = (9 lambda/4)(1 -+ 1e-9), so t_s differs by ~2e-9 across the switch; a wrong switch point or prefactor gives a jump of order 1"

dustybox_rate_factor_lattice:
  value: 1.0e-4
  source: "exact for the discrete system: on a cubic lattice with the dust lattice offset by half a cell, the SPH drag rate is K/rho_d * S1/S0^2 (S0 the gas density lattice sum, S1 the dust-gas sum, at h/dx = 1.2/2^(1/3)); the test computes S0, S1 independently (0.99660)"
  reason: "the engine's h solve (tolerance 1e-4, rho and h from the same sums) and the eta = 0.01 regulariser shift the factor by < 1e-4; a wrong sigma, kernel or density in the pair factor moves it by > 1e-2"

dustybox_velocity_vs_discrete:
  value: 1.0e-3
  source: "issue 3 bar: velocity error against the exact decay at most 1e-3 of dv0 up to t = 5 t_s; here against the exact decay at the discrete SPH rate (previous entry)"
  reason: "the bar itself, applied to the time integration: implicit steps with automatic sub-steps of at most t_s/250 (t_s/200 before issue 19: one implicit step of a grain's whole 3x3 system, the integrated coupling, errs (ds / 2 t_s)(t / t_s) e^(-t/t_s) <= 7.4e-4, where many small pair updates erred less); measured <= 7.3e-4"

dustybox_velocity_vs_exact:
  value: 1.6e-3
  source: "issue 3 bar (1e-3) against the continuum exact decay exp(-t/t_s) (Laibe & Price 2011)"
  reason: "WIDENED from 1e-3 with this reason: the SPH drag sum on the lattice relaxes at 0.99660 x the continuum rate (lattice sum of the M4 kernel at h = 0.95 dx, computed independently), which alone gives max_t |e^-0.9966t - e^-t| = 0.0034/e = 1.25e-3 of dv0; the time integration adds <= 7e-4 (previous entry). Measured <= 1.6e-3 over the matrix. A wrong sigma gives 0.68."

stokes_box_slip:
  value: 6.0e-3
  source: "exact: the slip of a Stokes-regime grain in still gas under the paper's C_D (eqs. 5-7: 24 Re^-0.6 above Re = 1, 24/Re below), closed form in src/analytic/stokes_decay.rs; experiments/verification/stokes_box.yaml (10 m grain, lambda 28 cm, Re 20 down through 1), max |dv - dv_exact| / |dv0| over grains and steps; measured 3.84e-3 at dt x rate0 = 0.094 (8.31e-3 at 0.19, 2.25e-3 at 0.047)"
  reason: "the integrated coupling takes the law's rate at the slip the step opens with, an error first order in dt on the nonlinear branch; measured value + 55%. The Reynolds number x 1000 (scripts/mutations.py reynolds_x1000: the Stokes branch chosen wrongly) gives 0.61"

subcycled_box_velocity:
  value: 8.832e-3
  source: "analytic: the paper's operator-split drag (sect. 3.4) sub-cycles 100 um grains 5 times per half step, each sub-step implicit (backward Euler), so at t_s = dt, dust-to-gas 1 each phase's velocity errs by 0.5 max_k |(1 + 1/10)^(-10 k) - e^-k| = 0.5 |1.1^-10 - e^-1| = 8.832e-3 of dv0 (k = 1 is the largest); experiments/verification/subcycled_box.yaml; measured 7.58e-3"
  reason: "the bound of the scheme the paper states, not a fit: the pair sweeps of the SPH sum come in just under it. One sub-step instead (scripts/mutations.py subcycles_off) gives the n = 1 bound's 0.5 |1.5^-2 - e^-1| = 3.8e-2; measured 3.15e-2"

drag_momentum_roundoff:
  value: 1.0e-13
  source: "exact: every pair update kicks dust and gas by equal and opposite momenta (Monaghan 1997)"
  reason: "round-off of ~1e3 steps x 1e4 pair updates at 1e-16 relative; a missing gas kick gives ~1"

drag_angular_momentum_roundoff:
  value: 1.0e-13
  source: "exact: each pair's equal and opposite impulses lie along the line of centres r_ij, so r x p is unchanged"
  reason: "round-off over 5 sweeps of ~3e4 pairs, relative to sum m |r x v|; an impulse off the line of centres (e.g. along dv) gives ~1e-2"

drag_stiff_locked:
  value: 1.0e-6
  source: "exact: at dt/t_s = 1e4 the relative velocity is exp(-1e4) ~ 0 after one step; every particle at the barycentre velocity"
  reason: "one pair sweep per half step is a Gauss-Seidel pass: measured residual 0.5, 0.5, 0.1, 1.7e-2, ... 1.9e-7 after 10 steps (contraction ~0.2 per step); the test also requires it never to grow. An explicit or sign-flipped update diverges at this dt"

terminal_velocity:
  value: 6.0e-3
  source: "exact: v = a t_s with t_s = rho_d / K (no back-reaction), steady state of dv/dt = a - v/t_s"
  reason: "the lattice-sum drag rate is 0.99660 x K/rho_d (see dustybox_rate_factor_lattice), so the discrete terminal speed is 3.4e-3 above a t_s, plus the 1.2e-3 of the next entry; measured 4.6e-3; a wrong sigma or a sign error is off by > 1"

terminal_velocity_vs_discrete:
  value: 2.0e-3
  source: "exact for the discrete system: v = a / (discrete drag rate), the rate measured from the initial pair sums; measured 1.23e-3"
  reason: "the Strang split drag(dt/2) kick(dt) drag(dt/2) has the steady state a t_s x/sinh(x), x = dt/(2 t_s) = 0.05, i.e. 4.2e-4 low, and the dust lattice drifts 1.5% of a cell relative to the gas during the run, which moves the lattice drag sum (a full cell of sliding changes it by up to 14%, seen in a fast-moving DUSTYBOX); bound = measured + 60%"

dustywave_speed:
  value: 3.5e-2
  source: "cubic dispersion relation of Laibe & Price 2011 (src/analytic/dustywave.rs), phase speed -Im(s)/k of the least-damped mode; 32 cells per wavelength, h from each phase's own neighbours; measured 2.69e-2 (K = 0.1), 2.79e-2 (K = 1), 3.26e-2 (K = 10)"
  reason: "WIDENED like sound_wave_speed and for the same reason: the M4 lattice stiffness makes the SPH gas 5.8% stiffer than the continuum (measured from the initial SPH acceleration), so the wave runs ~2.9% fast at any coupling; the next entry checks the speed against the dispersion relation with the discrete sound speed"

dustywave_speed_vs_discrete:
  value: 5.0e-3
  source: "cubic dispersion relation with c_s replaced by c_s sqrt(stiffness), the stiffness measured from the initial SPH acceleration; measured 1.5e-3, 1.5e-3, 2.8e-3 (weak, intermediate, strong)"
  reason: "as sound_wave_speed_vs_discrete: leapfrog phase error and the O((kh)^2) difference between the static and the travelling stiffness; a wrong drag sigma moves the strong-coupling speed by ~20%"

dustywave_damping_weak:
  value: 6.5e-2
  source: "cubic dispersion relation, damping rate -Re(s) of the least-damped mode, K = 0.1 (t_s = 5, omega t_s ~ 30); measured 5.0e-2 (same against the discrete-c relation) from a fit over one period"
  reason: "measured + 30%. The fit is over one period because the simple cubic lattice goes transversely unstable within three (amplitude 1e-4; growth seen at t = 3). The excess damping is not explained yet: the lattice drag sum is 0.3% low (would under-damp), viscosity is off; a candidate is the backward mode excited because the setup uses the continuum eigenvector while the discrete gas is 2.9% faster, which modulates |mode| at 2 omega over the short fit. A wrong sigma changes the damping 9x"

dustywave_damping_intermediate:
  value: 1.5e-2
  source: "cubic dispersion relation, K = 1 (t_s = 0.5, omega t_s ~ 3); measured 1.18e-2 (1.03e-2 against the discrete-c relation)"
  reason: "measured + 30%; the damping peaks near omega t_s ~ 1 and is insensitive to the lattice stiffness there"

dustywave_damping_strong:
  value: 2.2e-1
  source: "cubic dispersion relation, K = 10 (t_s = 0.05, h/(c_s t_s) = 0.75); measured 1.87e-1 (1.22e-1 against the discrete-c relation)"
  reason: "the known limit of two-fluid SPH: the drag over-damps unless h << c_s t_s (Laibe & Price 2012a, MNRAS 420, 2345); here h/(c_s t_s) = 0.75. Measured + 20%. A 64-cell check needs a stable lattice: the cubic one goes transversely unstable there within one period (growth seen), as for the gas sound wave at 128"

# DUSTYSHOCK: no L1 tolerance. Measured L1(rho_g + rho_d)/rho_L = 0.143 (res 32), 0.105 (res 64)
# against the strong-drag limit, but a state that does not move scores 0.127 and a run with the
# dust's drag kick dropped scores 0.116: at h/(c_s t_s) = 75 the two-fluid scheme is over-damped
# (Laibe & Price 2012a) and an L1 bound could not fail with the physics broken, so none is
# asserted; tests/suite/dust_shock.rs checks momentum conservation instead.

# ---- units and the disk (issue 4) ----

units_known_constants:
  value: 5.0e-6
  source: "Kepler's third law with the IAU 2015 nominal G Msun and the IAU 2012 au: P(1 AU) = 1 sidereal year (365.256363 d); measured 2 pi t_unit = 1000.0189 Julian yr, 1.5e-6 above 1000 sidereal years"
  reason: "the sidereal year is the period of the Earth, whose mass (3.0e-6 Msun) shortens it by sqrt(1 + 3.0e-6) - 1 = 1.5e-6 against a test particle; 5e-6 holds that and the constants' last digits, while the Julian/sidereal confusion (1.7e-5) or a wrong 2 pi fails"

units_known_constants_4_digits:
  value: 2.0e-4
  source: "textbook values quoted to 4-5 digits: Earth's mean orbital speed 29.785 km/s, Msun = 1.98841e33 g"
  reason: "the comparison values carry 4-5 significant digits; 2e-4 is their rounding, and a wrong length or mass unit is off by orders of magnitude"

disk_sigma_slope:
  value: 5.0e-2
  source: "issue 4 bar: fitted slope of Sigma(r) between 5 and 250 AU is -1.5 +- 0.05 at t = 0"
  reason: "the bar itself; Poisson noise of 25 000 samples in 10 log bins moves the fitted slope by ~0.01"

disk_scale_height:
  value: 5.0e-2
  source: "issue 4 bar: measured H(r) within 5% of c_s/Omega at t = 0"
  reason: "the bar itself; the rms of N Gaussian samples scatters by 1/sqrt(2N) = 2.6% in the sparsest bin (~700 particles at 5-7 AU)"

settling_vs_full_equation:
  value: 2.0e-2
  source: "the vertical equation of motion of each tracked grain from rest, z'' = -Omega^2 z - z'/t_s(z), t_s(z) = t_s0 exp(z^2/2H^2) (Epstein, paper eq. 20), integrated by RK4; rms height of the grains starting below 1.5 H, sampled 8 times over 3 code units (2.2 e-folds); measured max 8.4e-3 with the integrated drag (issue 19; 5.4e-2 with the operator-split drag, the layer settling faster)"
  reason: "TIGHTENED from 7e-2 (issue 19): measured 8.4e-3 x 2.4. What remains is SPH discretisation: t_s from the SPH gas density at the grain against the model's Gaussian, and the gas's pressure acceleration interpolated to the grain. With drag.rate: pair_sum or the operator-split drag the pair sum's rate differs from the law by a few per cent (0.3% on a cubic lattice, up to 14% for a grain falling along a lattice line), and sigma = 1/3 makes the layer settle ~9x slower and fails by > 1; with the default rate (the law's) sigma does not enter the one-way drag"

settling_vs_terminal_velocity:
  value: 1.3e-1
  source: "the terminal-velocity solution (reference/paper_reading.md sect. 5.2), v_z = -Omega^2 t_s(z) z (Garaud et al. 2004), for the same grains; measured max 1.10e-1"
  reason: "the terminal solution is the Omega t_s -> 0 limit: at Omega t_s = 0.21 the slow root of s^2 + s/t_s + Omega^2 = 0 decays 4.7% faster than Omega^2 t_s (8% lower rms after 8.5 / Omega), and grains start from rest (7% higher rms at the first sample, while they accelerate over t_s(z)); the full-equation entry above holds the engine to 5%"
block_orbit_angular_momentum:
  value: 1.0e-8
  source: "tests/suite/block_timesteps.rs: orbit.yaml (2000-particle annulus, live star) with block timesteps, limiter_bins 2, one orbit; measured |dLz/Lz| = 5.7e-10 with pair kicks (simulation/pair_kicks.rs); 1.98e-5 before them"
  reason: "TIGHTENED from 5e-5 (issue 10): every pair is kicked with the same weight at the same tick, so the pair torques cancel; what remains is the star seen on its predicted path by each particle's own sub-cycles (a torque of (x_star,predicted - x_star) x F) and the pair corrections of woken steps; 17x the measured value, far below the 2e-5 of per-particle kicks"
block_orbit_linear_momentum:
  value: 1.0e-12
  source: "exact: pair kicks with one weight per pair and the star's reaction summed from each particle's impulse; same run, measured |dP| / sum m|v| = 6.0e-16 (9.1e-6 before issue 10)"
  reason: "TIGHTENED from 2e-5 (issue 10): round-off, as orbit_linear_momentum for the global step"
block_disk_sigma:
  value: 0.2
  source: "tests/suite/block_timesteps.rs: the paper disk at 2500 gas particles, 318 yr, block (limiter_bins 2) against global; measured max |Sigma_block/Sigma_global - 1| over 8 log annuli 20-250 AU = 0.075 without the h floor (the paper experiments since issue 11; 0.179 before the velocity prediction left out the finer pairs), 0.089 with the floor; before the pair kicks of issue 10, 0.147 (floor)"
  reason: "the annuli hold ~190 particles (one particle = 0.5%) and the innermost is fed by the unresolved inner disk, whose evolution is chaotic: a global run with one particle moved by 1e-10 already differs by 2.9% there at 318 yr while the outer annuli are still identical. The bound is the measured value plus about one Poisson sigma of the ~30-particle difference (5%). It is a coarse check; the angular momentum below is the sharp one."
block_disk_angular_momentum:
  value: 1.0e-5
  source: "tests/suite/block_timesteps.rs: the paper disk at 2500 gas, 318 yr, block (limiter_bins 2) against global (which conserves Lz to 1.4e-11); measured |Lz_block - Lz_global| / Lz = 1.18e-6 with pair kicks; 1.12e-3 with per-particle kicks before issue 10"
  reason: "TIGHTENED from 3e-3 (issue 10): pair kicks cancel the pair torques that per-particle kicks in different bins left; the remainder is the star's predicted path in the particles' sub-cycles and the waking corrections (pair force at the waking tick instead of at the pair's opening). 8.5x the measured value; a per-particle kick gives 1e-3"
block_disk_linear_momentum:
  value: 1.0e-12
  source: "exact: pair kicks (simulation/pair_kicks.rs: both particles of a pair kicked with one weight at one tick) and the star's reaction summed from the impulse each particle received in its own sub-cycles of the star's pull (simulation/block.rs::drift_block) conserve momentum to round-off; tests/suite/block_timesteps.rs, paper disk 2500 gas, 318 yr, live star, 76 particles accreted; measured 1.5e-15 (global step 1.6e-15)"
  reason: "issue 10: round-off relative to sum m|v| (~2000 ticks of sums over 2500 terms at 1e-16 each gives < 1e-13). Measured with the fixes reverted: 4.2e-1 (per-particle kicks and two end samples of the star's reaction per tick), 3.2e-3 (exact star reaction, per-particle hydro kicks)"
disk_diagnostic_exact:
  value: 1.0e-12
  source: "exact: a Kepler orbit's Runge-Lenz vector is constant along it, so gas on ellipses of one eccentricity and periapsis has |<e>| = e, and circular midplane orbits have v_phi = v_circ; the barycentre reset is exact arithmetic (tests/suite/disk_diagnostics.rs)"
  reason: "round-off of the cross products and means over ~100 particles per bin (~1e-15); measuring about the origin instead of the displaced, moving star gives errors ~0.1"
disk_quality_dispersion:
  value: 0.06
  source: "exact by construction: tests/suite/disk_diagnostics.rs draws Gaussian velocity noise of 0.3 c_s per component on top of a mean, an m = 1 pattern, v_z ∝ z and v_phi ∝ z^2, which the diagnostic must remove"
  reason: "relative sampling error of an rms from N ~ 1500-4000 gas particles per bin is 1/sqrt(2N) <= 1.8%; 0.06 is ~3.3 sigma at the smallest bin. Leaving the m = 1 or the z terms in gives > 10%"
disk_quality_height:
  value: 0.05
  source: "exact by construction: heights Gaussian in H = c_s/Omega_K(R) (dust at 0.5 H)"
  reason: "sampling error of an rms from N >= 500 (dust) particles is 1/sqrt(2N) <= 3.2% relative, so 0.05 absolute on 1 (and 0.5) is ~1.6-3 sigma in the worst bin; a wrong H (e.g. c_s/Omega at the bin centre) moves it by ~10%"
disk_quasi_random_noise_ratio:
  value: 0.33
  source: "tests/suite/disk_ics.rs: rms relative deviation of the counts in 20 log annuli (5-250 AU, 25 000 particles) from the exact Sigma; measured random 0.039 (Poisson ~1/sqrt(N_bin) ~ 0.03), quasi-random 0.0013"
  reason: "a low-discrepancy sequence in the cumulative mass has error ~ (log N)^3 / N instead of N^-1/2; the bound asks for 3x less noise, far from the measured 30x, so that a different seed or base keeps passing while a sequence that degenerates to random (ratio ~1) fails"

analytic_hand_calculation:
  value: 1.0e-6
  source: "independent hand calculation in cgs (python, the numbers written in tests/suite/analytic_disk.rs) of Sigma_0, rho_0, c_s, t_s(1 mm), Omega t_s, the St = 1 size, lambda and eta for the paper's disk at 100 AU; the Epstein = Stokes identity at s = 9 lambda / 4"
  reason: "the hand values are quoted to 9-10 digits; 1e-6 passes their rounding and fails any wrong factor, power or constant (G, AU, Msun to 1e-6 are the same constants in both)"

analytic_quadrature:
  value: 1.0e-8
  source: "Simpson quadrature in ln r, 20000 intervals, of 2 pi r Sigma(r) from 0.5 to 300 AU against the disk mass that normalises Sigma_0"
  reason: "Simpson's error on a smooth integrand over 6.4 e-folds with 20000 intervals is ~1e-14; 1e-8 leaves room for round-off and fails a wrong normalisation by orders of magnitude"

analytic_ode:
  value: 1.0e-9
  source: "4th-order Runge-Kutta with 200000 steps of z'' = -Omega^2 z - z'/t_s from rest, against the closed-form settling solution, mu = 0.5, 1.9, 2.1, 5, 40"
  reason: "RK4 error ~(dt)^4 ~ (4.5e-5)^4 times derivatives up to mu^4 ~ 2.6e6: below 1e-11; 1e-9 fails a wrong damping rate or frequency by far"

# ---- dustsph audit (src/audit/mod.rs): fixed before the runs they judge ----

audit_ode_residual:
  value: 1.0e-6
  source: "the closed-form damped oscillation (mu = 0.5) put back into z'' + z'/t_s + Omega^2 z with central differences of step 1e-4"
  reason: "the difference error is ~dt^2 = 1e-8 times the 4th derivative (~1); 1e-6 fails any wrong frequency or damping rate"

audit_claim20_significance:
  value: 1.0
  source: "claim 20 (Fig. 6): v_z ∝ -z; slope of v_z on z and its 95% confidence half-width (Student t)"
  reason: "the claim is the sign and the detection: slope negative with |slope| > 1.0 x its 95% half-width (the CI excludes zero)"

audit_claim3_reynolds:
  value: 1.0
  source: "paper sect. 4, claim 3: Re < 1 throughout"
  reason: "the claim's own threshold"

audit_claim4_epstein:
  value: 0.01
  source: "paper sect. 4, claim 4: Epstein for 1 um to 1 m"
  reason: "at least 99% of those grains in the Epstein regime; the 1% allows the few grains in the densest inner gas the paper itself excludes as unresolved"

audit_claim4_rho_factor:
  value: 3.0
  source: "paper sect. 4, claim 4: the highest gas density reached is ~5e-11 g/cm^3"
  reason: "a peak density in the unresolved inner disk depends on the accretion radius and the inner resolution, neither given by the paper: a factor 3 either way"

audit_claim5_factor:
  value: 2.0
  source: "paper sect. 3.5, claim 5: unresolved (h > H) inside 6 AU (high res) and 20-40 AU (low res)"
  reason: "reference/paper_reading.md sect. 2.5 shows h = 1.2 n^-1/3 gives 26 AU at 25 000 total but 2 AU at 160 000 against the paper's 6: the radius is sensitive to how particles are counted; a factor 2 either way"

audit_claim6_decades:
  value: 1.0
  source: "paper sect. 3.2, claim 6: h varies by up to 1000x"
  reason: "max h / min h within one decade of 1000 (1e2 to 1e4)"

audit_claim7_fraction:
  value: 0.01
  source: "paper Fig. 3, claim 7: mu = 1 contours exist for 100 um, 1 mm and 1 cm; 10 cm never reaches mu = 1"
  reason: "a mu > 1 zone exists when more than 1% of the grains inside 200 AU have mu > 1 (a few grains are noise)"

audit_drift_rate_factor:
  value: 2.0
  source: "Nakagawa et al. 1986 v_r = -2 eta v_K / (St + 1/St), minus the St^2/(1+St^2) part of the gas's radial velocity a grain does not follow (Takeuchi & Lin 2002), median over the grains of a band with each grain's St (eq. 19 at the audit's SPH gas density) and eta from the rotation of the gas interpolated at the grains (against the circular speed at their height); measured: the dust's median radial velocity minus the gas's, mean over the outputs after the transient (issue 21)"
  reason: "assessed only where the expected drift exceeds 5 standard errors of the measurement, so a missing drift fails; the measured/expected ratio of the unmutated mutation-profile runs is 0.74 (1 mm, 80-150 AU), and the median over grains of a nonlinear function of St is not the function of the median: a factor 2 (it was 3 against the model's eta at the band's centre, which a drift against the wrong eta passed)"

audit_claim8_ratio:
  value: 1.0
  source: "paper sect. 5, Fig. 3, claim 8: inside mu > 1 the bigger grains sink and leave a very thin layer close in, the smaller ones a thicker one"
  reason: "an ordering, not a size: z_rms/H of the mu > 1 grains of the bigger size over the smaller's, its 95% upper bound (the two bootstrap intervals combined in quadrature) below 1"

audit_claim9_noise:
  value: 1.0
  source: "paper sect. 5, claim 9: the runs cannot give the dust layer's thickness, the velocity scatter of the SPH particles sets the resolution"
  reason: "the layer's thickness is unresolved where the scatter of the grains' v_z about the settling speed z Omega^2 t_s of eq. 22 is at least that speed at the layer's height: rms(v_z + z Omega^2 t_s) / rms(z Omega^2 t_s) >= 1 at its 95% lower bound"

audit_claim11_pileup:
  value: 1.0
  source: "paper sect. 5, Figs. 1-2, claim 11: 1 m bodies settle in the inner disk, hardly drift, and their density goes up toward the inner edge"
  reason: "a rise is Sigma_d(end)/Sigma_d(0) above 1 in the innermost trusted band at the 95% lower bound of the counting interval; settled is the dust's z_rms/H upper bound below the gas's"

audit_claim12_order:
  value: 1.0
  source: "paper sect. 5, Figs. 1-2, claims 12-13: 10 cm drifts onto the star and gains less density than 1 m; 1 cm piles up and gains most"
  reason: "an ordering of the peak Sigma_d(end)/Sigma_d(0) of the trusted disk: the counting intervals must lie apart (the factor multiplies the lower one's upper bound); 1.0 is plain separation"

audit_claim16_flared:
  value: 0.6
  source: "paper sect. 5, claim 16: above 1 m and below 10 um the dust keeps a flared disk; from 10 um to 10 cm it moves differently from the gas"
  reason: "a population that keeps its orbits keeps the gas's shape, but not its thickness: grains released at rest at height z0 swing as z0 cos(Omega t), whose phase average is z0 / sqrt 2, so a decoupled size's z_rms/H is ~0.71 of the gas's. Flared is the lowest of the three outer bands' lower bounds above 0.6 (1/sqrt 2 less 15% for the gas's own change of z_rms/H over the dust phase, ~10%); not flared, one band's upper bound below it. The innermost trusted band is left out (the paper: 'except near the centre'). A first threshold of 0.8 overlooked the phase average: measured at the paper's resolution, 10 m gave 0.69 (lower bound 0.67); changed with this reason"

audit_claim19_ks:
  value: 0.05
  source: "paper sect. 5, Fig. 5, claim 19 (after Garaud & Lin 2004): at 150 AU the 100 um profile contracts with a self-similar shape"
  reason: "self-similar: the two-sample Kolmogorov-Smirnov test of z/z_rms at the start and the end (135-165 AU) does not reject one shape at the 5% level; contraction: z_rms(end)/z_rms(0) upper bound below 1"

audit_claim21_crossed:
  value: 0.2
  source: "paper sect. 5, claim 21: early on 1 cm and 10 cm grains swing through the midplane on perturbed Kepler orbits, damped by the gas"
  reason: "of the trusted grains added at |z| > H/2, the fraction on the other side of the midplane at 400 yr: a grain released at rest swinging as z0 cos(Omega t) is across it half the time once the radii's phases mix (~0.5, less as the swings damp), an overdamped one creeps toward it at z Omega^2 t_s and crosses only by noise (1 mm and 100 um are reported beside); 0.2 lies between. Damped: the vertical energy sum (w^2 + Omega^2 z^2), w the vertical slip, at the end over 400 yr, upper bound below 1. Two first forms did not separate the sizes and were replaced before any verdict was drawn from them: the fraction of grains whose slip points away from the midplane (1 cm 0.40, 1 mm 0.33, 100 um 0.26) and the kinetic share of the vertical energy (1 cm 0.55, 1 mm 0.47): at 400 yr the gas's velocity noise sets both"

audit_claim22_depletion:
  value: 1.0
  source: "paper sect. 5, Fig. 2, claim 22 (as Garaud et al. 2004): at a given height the intermediate sizes are depleted"
  reason: "the fraction of the dust above one scale height at the end over the start (second trusted band): its minimum over the eight sizes at a size between the extremes, its upper bound below both extremes' lower bounds (the factor multiplies it; 1.0 is plain separation)"

audit_claim10_increase:
  value: 1.5
  source: "paper Figs. 1-2, claim 10: 10 m grains show no density increase"
  reason: "no bin beyond 40 AU above 1.5x its initial dust mass (the gas itself changes by up to 20% in the relaxation)"

audit_claim14_depletion:
  value: 0.5
  source: "paper Figs. 1-2, claim 14: the outer disk is depleted of 1 mm dust"
  reason: "depleted: less than half the initial dust mass left in 150-300 AU at 8000 yr"

shear_stiff_dust_velocity:
  value: 5.0e-2
  source: "issue 19 bar: a grain with stiff drag (decay time 1e-6 of the step) at 40 random places in the middle of a 16^3 gas lattice in linear shear v_y = S x, one step of the integrated drag; |v_dust - v_kernel-weighted gas| / (S h), largest over the grains (tests/suite/dust_shear.rs)"
  reason: "the bar itself. Measured 2.3e-15 (exponential) and 8.8e-7 (Monaghan 1997, one implicit step at dt/t_s ~ 1e6): the grain relaxes to the kernel-weighted gas velocity at eq. 16's rate. Fails with drag.gas_velocity: pair_projected (the velocity eq. 16's pair sum implies, A^-1 sum m s r r^T v: 0.104) and with the paper's pair sweep (operator_split: 1.60, order dependence 2.5)"
drag_pair_order_roundoff:
  value: 1.0e-12
  source: "tests/suite/dust_shear.rs: the same grains with every grain's pairs summed in reverse order; largest |v_forward - v_reversed| / (S h)"
  reason: "round-off: the integrated coupling sums its pairs into one 3x3 system (~60 pairs at 1e-16 relative, and a 3x3 eigen-decomposition); any order-dependent update differs at order 1"

settling_small_grains_vs_terminal:
  value: 1.0e-1
  source: "issue 19 bar: experiments/verification/settling_small.yaml (8 gas per column, Courant 0.6: Omega dt = 0.13) with Omega t_s = 2e-3, 1e-4, 1e-5; the settled fraction relative to tracer grains 1000x smaller laid beside them, 1 - z_rms,d / z_rms,tracer, against the terminal-velocity solution of each grain and its tracer, at each of 8 outputs over 3 code units (tests/suite/dust_settling.rs). Measured max 5.6e-2 (Monaghan 1997, one step), 5.3e-2 and 2.1e-2 (exponential) at 1e-5"
  reason: "the bar itself. What remains is the SPH gas density at the grain (t_s from eq. 19 at rho_SPH, the terminal solution at the model's Gaussian) in a column resolved by 8 particles. The paper's operator-split drag fails by > 1 (the grain drifts with the slip of g dt / 2), and the integrated coupling with drag.rate: pair_sum (eq. 16's projected rate, 0.8 of the law vertically in the stretched column) settles 20% fast. Mutations of the integrated coupling, each run once: the gas's relative acceleration with a flipped sign fails by 0.28, the law's rate halved by 0.93, the grain drifting with its end velocity instead of the step's mean by 0.59"

stored_slip_vs_terminal:
  value: 1.0e-1
  source: "issue 31 bar: experiments/verification/stored_slip.yaml (the paper's disk at 2000 gas, block steps, the star's sub-cycles; Omega dt ~ 0.09 in 50-300 AU), damped on 0.05 orbits (sigma_z ~ 0.08 c_s) and undamped (sigma_z 0.4-0.8 c_s, as the paper's disk), grains at Omega t_s 2e-3 and 1e-4: the median over the grains below 2H of the vertical slip a snapshot stores (the grain's velocity less the SPH gas velocity at its position, sum m W(r, h_b) v_b / sum m W) over the terminal slip t_s (g_z - DV_z/dt), DV/dt from the gas velocity at the grain in two states 0.5 yr apart (src/verification/stored_slip.rs; tests/suite/dust_settling.rs). Measured (RESULTS_VERSION 7): damped 1.030, 1.024 (1.024 at 1e-5), undamped 1.019, 1.017 (1.017)"
  reason: "the bar itself. It fails the engine before issue 31 (RESULTS_VERSION 5: 8.3, 110, 1066 in the damped disk: each step left the grain behind the gas it sat in by the difference between its neighbours' mean acceleration and the change of the gas velocity at its position) and after its first fix (6: the undamped disk 0.81, 0.49, 0.15 in 45-210 AU, the cycle's last closing made before the pair kicks that complete the gas's velocity)"
audit_unbound_fraction:
  value: 1.0e-3
  source: "issue 19 and 21 bar: unbound grains (positive energy about the star, the star's mass with what it accreted) at the end of each dust run, over the grains added, at most 0.1% at every profile"
  reason: "the bar itself. No grain of a disk with 1% dust and no back-reaction can gain energy from the gas beyond the gas's own kinetic noise (sigma_v ~ 0.5 c_s << v_K); an unbound grain is an integration error. 1.4-1.8% of the 1-10 um grains were unbound after 4000 yr at the quick profile with the operator-split drag"

disk_drift_fraction_min:
  value: 0.3
  source: "tests/suite/dust_drift.rs: 10 um and 100 um grains with tracer twins 1000x smaller on the smoke profile's relaxed disk (1000 gas, 2000 yr), the dust stage's physics, 200 yr; median radial displacement relative to the tracers in 40-80 and 80-150 AU over the terminal drift -2 eta v_K St, eta the median of (1 - (v_phi/v_K)^2)/2 of the gas particles the grains were laid on; the bound holds each size's inverse-variance mean over the two bands. Measured (RESULTS_VERSION 8): bands 0.34 +- 0.67, 0.60 +- 0.18 (10 um), 0.25 +- 0.19, 0.66 +- 0.12 (100 um); means 0.58 +- 0.18 and 0.53 +- 0.10. RESULTS_VERSION 7 (the step's drift from the neighbours' mean acceleration): means 0.24 +- 0.22 and 0.39 +- 0.10, which fails. Before the closing's correction (RESULTS_VERSION 5), bands 0.43-0.59"
  reason: "a lower bound, not a tolerance about 1: the smoke gas is held up by its velocity noise (its pressure acceleration at the grains points inwards, eta_P ~ -0.008, while its rotation gives eta 0.034-0.059), and grains that follow the kernel-weighted gas inherit part of that noise and of its support; what fraction is the SPH disk's property, not the drag's. Held on the mean over the bands, not on each band (until RESULTS_VERSION 7 each band was held): a band's ratio has a standard error of 0.12-0.67 (157-197 pairs), so a bound of 0.3 on one band failed or passed by chance. The bound catches a drift lost or reversed (no drag, a flipped sign) and the neighbours' mean acceleration at the opening; the upper bound 1 (the full support) a drift too fast"

passive_gas_vs_roundoff:
  value: 10.0
  source: "issue 20 (passive dust): the smoke disk relaxed 100 yr, then 200 yr of the dust stage with 1 mm passive dust (dust_mode: passive, h_from: own_phase) against the same 200 yr without dust; median over the gas beyond 40 AU of |x - x_dust-free| / h, as a multiple of the same median for the dust-free gas with every position nudged by 1e-15 (tests/suite/passive_dust.rs). Measured 4.8e-6 h against 1.5e-6 h for the nudge (ratio 3.1); the paper's reading (h from gas and dust, dust in the gas's bins, the star pulled by the dust) 7.5e-2 h (ratio 5e4). Also the bound of species sharing one gas: 1 mm and 1 um passive in one run against each alone, median |x_fused - x_solo| / h of the grains beyond 40 AU, 7.2e-7 and 8.8e-7 h against nudges of 1.2e-6 and 2.3e-6 (ratio 0.61)"
  reason: "the dust enters the gas only through the order of its neighbour sums (the dust sits in the same tree) and the tree work its accretion causes, and one species enters another only so: round-off, which the disk's chaos amplifies as it does any 1e-15 nudge. A factor 10 over the nudge separates that from any real coupling. Mutations: the gas's bins seeing the dust (2.9e-3 h) and a grain's h counting every species (2.4e-4 h for 1 mm) fail; a grain's bin also limited by other species' grains did not change the fused test (not a failing mutation: the grains' gas neighbours set their bins)"
passive_gas_star_momentum:
  value: 1.0e-12
  source: "tests/suite/passive_dust.rs: |P_gas + P_star (after) - (before)| / sum m|v| over the 200 yr with passive dust (the star's momentum includes the gas it accreted). Measured 3.6e-16 (4.1e-16 without dust)"
  reason: "round-off: with the dust as test particles the gas and the star are a closed system. Mutation: the star taking the grains' impulses in the block drift gives 1.2e-3; the gas's bins limited and woken by the dust moves the gas by 2.9e-3 h (the shift bound above fails)"
audit_coupling_rate:
  value: 0.2
  source: "the realised drag rate (the snapshot's DragAcceleration, the velocity change the drag operator made over the grain's last drag step / that step) over eq. 19's at the audit's own SPH gas density at the grain, LAD slope of -a_drag on slip / t_s over the three components of every grain with t_s > 100 drag steps in 20-300 AU, ~400 yr after the dust is added, bootstrap 95% interval; unmutated: 0.93-0.97 for 1 cm-10 m at the mutation profile (1000 gas, intervals within [0.81, 1.08]), 0.89-0.98 for 1 mm-10 cm at the quick profile, 0.943 [0.931, 0.961] for 1 mm at 25 000 gas (issue 21)"
  reason: "the whole interval must lie in 1 +- 0.2. The audit's slip is measured with its own gas velocity at the grain's position at the snapshot, the engine's drag used the gas velocity at the step's start over the drag kernel's neighbours: the errors in the slip attenuate the slope by 3-10% (measured), and more for grains with fewer drag steps per t_s, whose slip is smaller against the gas's motion over the step (at 30 steps 300 um read 0.85 [0.78, 0.95], hence 100), and the interval widens where the bin mixes radii. A drag law off by sqrt(8/pi) = 1.6, by 2 or without drag fails"
audit_settling_slope:
  value: 0.25
  source: "the vertical slip (dust - the gas velocity the audit interpolates at the grain) against the slow mode of z'' + z'/t_s + Omega^2 z = 0 (Garaud's -z Omega^2 t_s, eq. 22, as Omega t_s -> 0), t_s from eq. 19 at the audit's SPH gas density, grains with Omega t_s < 0.3 where the gas's h < H in 50-200 AU ~400 yr after the dust is added; LAD slope, bootstrap 95% interval (issue 21). Measured at 25 000 gas: 100 um 1.02 [0.98, 1.06] (9098 grains), 1 mm 0.15 [-0.05, 0.32]"
  reason: "the whole interval must lie in 1 +- 0.25: the settling column's settling-speed error against its exact solution is 0.19 at Omega t_s = 0.21 and 0.06 at 2e-3 (reports/verification.txt), so 0.25 admits the grains' approach to the slow mode from rest and fails a drag law off by 1.6 or 2. Assessed only where h < H: below, the gas is held up by its velocity noise and its mean field is not stationary after the dust is added"
audit_drift_peak_decades:
  value: 0.5
  source: "the Stokes number of the fastest drift over the matrix sizes (a parabola in log St through the fastest size and its two neighbours) against Nakagawa's peak at St = 1; claim 18's peak size against 1 cm by the same parabola in log size"
  reason: "sizes a decade apart: the parabola locates the peak to a fraction of a decade where the three drifts are significant; 0.5 decade (a factor 3 in St) is the half-spacing of the matrix, so a peak at the wrong matrix size fails (it was one decade, which 3 of the 8 sizes passed)"
audit_claim15_scatter:
  value: 3.0
  source: "paper Figs. 1-2, claim 15: 1 um indistinguishable from its initial distribution. The L1 change of its radial mass fractions (10 log bins over the trusted disk) against the gas's own change plus k times the scatter between two samplings of the same distribution with as many grains (the median L1 of 41 bootstrap resamples of the initial dust to it: a second seed's initial disk)"
  reason: "k = 3: indistinguishable means within the sampling noise of a second seed beyond what the gas itself did; a fixed 0.05 (before) was 0.0034 from failing at one profile and meant nothing at another"
audit_claim17_factor:
  value: 3.0
  source: "paper Fig. 4, claim 17: the midplane dust/gas volume density ratio rises from 1e-2 to ~10 (reference/paper_reading.md claim 17 and sect. 2.24; the OCR may say 1) at some radius; the audit's own SPH dust and gas densities at the grains within 0.2 H of the midplane, max over log-R bins, at the end of the 8000-yr dust phase at the paper's high resolution"
  reason: "within a factor 3 of the paper's ~10 as read (the reading with 1 is reported beside in the expected column); assessed only at the paper's particle count, since the midplane density of a settled layer thinner than h is not resolved below it (it was >= 0.5, 20x below the paper's value)"
audit_star_mass:
  value: 5.0e-3
  source: "the star's mass the drag-free grains (t_s > 1000 x the dust phase, outside 20 AU) orbit, relative to the disk model's: LAD slope of each grain's change of E = v^2/2 - G M / r about the model's star (with what it accreted) between the dust's addition and the end, on G M (1/r_1 - 1/r_0), bootstrap interval; unmutated mutation profile: -1.6e-3 [-2.1e-3, -5e-4] (10 m, 269 grains), -2.2e-3 [-5.1e-3, 2.3e-3] (1 m); the engine's star x 1.01 reads +8.2e-3"
  reason: "the star takes the gas's impulses, so the star-centred frame is not inertial at ~1e-3 (the measured offset); 5e-3 admits it and fails a star 1% heavier inside the engine's gravity (the mutation matrix's star_mass_x1p01). Judged on the whole 95% interval lying within +-5e-3, and only where its half-width is below 5e-3 (else reported): at 25 000 gas the 10 cm run's 234 drag-free grains read -6.0e-3 [-1.2e-2, 1.1e-2], an interval that decides nothing (grains drag-free at both ends of the dust phase since issue 22)"
audit_eos_sound_speed:
  value: 1.0e-6
  source: "the relaxed gas's SoundSpeed (the engine's locally isothermal EOS at each particle) against the disk model's c_s(r) = c0 (r/r0)^-q at the particle's cylindrical radius about the star (src/analytic/disk_model.rs), about the coordinate origin where the engine's EOS is centred (as Phantom's ieos = 3); measured 2.2e-16 on the mutation profile's relaxed disk (about the star, which moved 0.04 AU in the relaxation: 8.3e-3 at 0.8 AU)"
  reason: "the same formula evaluated twice: round-off, with six decades of room; an exponent q off by 10% moves it by > 0.1 over the disk"
readers_surface_density:
  value: 1.0e-3
  source: "the surface density of the gas and of the dust in 12 logarithmic annuli over 20-250 AU of the smoke study's relaxed disk with 1 mm grains (400 yr after they were added), the median over the annuli of |reader / dustsph - 1|: yt's SPH projection (800 x 800 pixels over 600 AU about the star; the gas's h redefined as the support 2h, the dust loaded as a stream dataset with 2h), averaged over the pixels of each annulus, against dustsph's own projection on the same pixels (report::maps::surface_density_map, the column-integrated cubic spline); pynbody's 2D profile (pynbody.analysis.profile) against dustsph's mass over area (report::maps::sigma_profile). Measured: yt 1.0e-5 (gas and dust), pynbody 1.7e-14"
  reason: "the issue's bar is 5%; the two sides make the same sum, so 1e-3 leaves a factor 100 over yt's kernel table and single precision. At 5% the check could not fail on the wrong smoothing-length convention: yt reading the stored h as its support radius (scripts/readers/yt_maps.py --raw-h) is off by 2.9e-2 (gas) and 2.5e-2 (dust), and fails this. Against plain mass over area yt's projection differs by 7.3e-2 at the smoke disk's 1000 gas (the kernel spreads mass over h ~ the annulus width): that is smoothing, not a reader's error, and is printed beside"
readers_midplane_density:
  value: 1.0e-3
  source: "yt's SPH slice of the gas density in the star's midplane (120 x 120 pixels over 400 AU; h redefined as 2h, ds.use_sph_normalization = False) against dustsph's own interpolation sum_j m_j W(|x - x_j|, h_j) (report::maps::Field) at the same pixel centres beyond 20 AU; median of |yt / dustsph - 1|. Measured 2.3e-9"
  reason: "the same sum with the same cubic spline once yt is given the support radius. Fails the wrong conventions: yt reading the stored h as its support radius (--raw-h) is off by 0.62; yt's default Shepard normalisation (dividing by sum_j m_j / rho_j W) by 0.13"

phantom_export_h_single:
  value: 2.4e-7
  source: "exact up to single precision: Phantom stores h as real*4 (write_fulldump_fortran, use_kind=4); the dump's h is hfact (m / rho_own)^(1/3) rounded to f32 (scripts/phantom_export_check.py recomputes it from the snapshot)"
  reason: "two f32 ulps (2 x 2^-23 relative): the rounding itself is half an ulp, and a last-bit difference between Rust's and numpy's cube root can move it by one; a wrong hfact or the raw h is off by > 1e-2"

phantom_export_density_rebuilt:
  value: 1.0e-6
  source: "exact up to single precision: sarracen's calc_density, m (hfact / h)^3 with the f32 h of the dump, against the snapshot's own-phase Density"
  reason: "three times the f32 rounding of h (3 x 6e-8) plus margin; dustsph's raw h would give ~1.8-2x (measured on the smoke 1 mm run: median 1.96 gas, 1.77 dust)"

phantom_export_sigma_map:
  value: 5.0e-2
  source: "issue 23 item 3: the sarracen surface density map (column projection of rho) of the exported relaxed smoke disk against dustsph's SPH map (report::maps::Field integrated over z), median over 8 logarithmic annuli 20-250 AU"
  reason: "the issue's bar, kept though far above what is measured (relaxed smoke disk: median 3e-4, worst annulus 7e-4; gas of the 1 mm smoke run, also judged: median 1.1e-2, worst 2.3e-2; the maps differ by their sampling, pixels against polar points and z quadrature, and where there is dust by their h, the dump's own-phase h against dustsph's raw h); a wrong umass or udist is off by orders of magnitude, a lost gas particle type by 100%. Against the mass-binned sigma_profile instead the same map differs by up to 20% per annulus at 1000 particles (particle noise), so the map, not the binning, is the reference"

dustyshock_fraction_of_static:
  value: 0.3333333333333333
  source: "issue 34's bar for the strong-drag DUSTYSHOCK (K = 1000, dust-to-gas 1; Laibe & Price 2012a): at the finest resolution L1(rho_g + rho_d) at most a third of a state that does not move (the initial step at the particles' initial positions). Measured with the parcel drag: 1.68e-2 against 1.27e-1 at resolution 64 (0.13 of it); the pair drag at 32: 1.43e-1 against 1.26e-1"
  reason: "the bar itself: a run must beat standing still by a wide margin to verify anything; the pair drag's viscosity h^2/t_s fails it, the parcel drag passes with a factor 2.5 to spare"

convergence_order_shock_min:
  value: 0.5
  source: "the L1 error of a captured discontinuity falls at most at first order (LeVeque 2002, Finite Volume Methods for Hyperbolic Problems, sect. 8.7): SPH's viscosity spreads the shock over a fixed number of h. Measured over resolutions 16, 32, 64: the isothermal shock tube 0.68 (density) and 0.89 (velocity), the strong-drag dusty shock 0.77 and 0.78"
  reason: "expected 1, measured 0.68-0.89 (the rarefaction's corners and the post-shock wiggles fall slower than the shock's width); a lower bound of 0.5 fails a scheme that does not converge (the pair drag at K = 1000 does not fall below the static state) while leaving room for the measured sub-first order"

convergence_order_smooth:
  value: 0.3
  source: "issue 34's bar: measured orders within 0.3 of the expected 2 in smooth flow (the M4 kernel's O(h^2) smoothing error and the leapfrog's O(dt^2)). Measured over 16, 32, 64 cells per wavelength: the sound speed's observed order 1.87 (to an offset of 2.15e-2, the M4 lattice stiffness at eta = 1.2; fitted against c_s: 0.42), DUSTYWAVE K = 1 with the parcel drag: damping fitted 2.27 (the pair drag: 0.90 over 8-32)"
  reason: "the bar itself. The sound wave's order is the observed order of three grids (Roache 1998), which measures convergence to the scheme's limit; that limit's offset from c_s is bounded separately by sound_wave_speed"

convergence_order_dustybox_dt:
  value: 0.3
  source: "backward Euler (Monaghan 1997), one drag step per half step, is first order in dt; measured over 5, 10, 20, 40 steps per decay time against the exact decay at the discrete SPH rate: fitted 0.98 (the exponential pair scheme, swept pair by pair, 0.98 too)"
  reason: "the same deviation the issue allows the smooth orders; a scheme of the wrong order (a forward step, or a drag that does not decay) leaves it"

dustybox_parcel_dt_spread:
  value: 0.1
  source: "the parcel drag solves each grain's decay exactly over its step, so its DUSTYBOX error (against the continuum decay) does not fall with dt: measured 3.68e-4 at 5 and 3.90e-4 at 40 steps per decay time (6%), what is left being the SPH estimate of the gas velocity and eps at the grain on the lattice"
  reason: "a 10% band around a constant: a scheme first order in dt changes its error 8x over the same range (backward Euler here: 7.48e-3 to 1.52e-3)"
multigrain_dustybox_velocity:
  value: 1.0e-3
  source: "issue 35's bar: the multigrain DUSTYBOX (three species, t_s over 100x, back-reaction on, the integrated coupling) within 1e-3 of |dv0| of the exact (N+1)-velocity solution (a matrix exponential) at dt / t_s,min = 0.1, 10 and 1000"
  reason: "the cell solution is exact in time for a uniform mixture; what is left is the lattice's partition of each grain's mass among its gas neighbours and the round-off of the eigenbasis"
multigrain_dustybox_momentum:
  value: 1.0e-13
  source: "issue 35's bar: total momentum conserved to 1e-13 of sum m |v|"
  reason: "each dust-gas pair's impulse is given to both with opposite signs, so only round-off of the sums remains (~1e-16 per step)"
settling_mixture_terminal:
  value: 0.1
  source: "issue 35's bar: the settling column with back-reaction, 10 um at dust-to-gas 1, within 10% of the mixture's terminal velocity (the median over grains at 0.3-1.5 H of each grain's slip against its massless tracer, over -t_s a_p (1 - exp(-(1 + eps) t / t_s)) / (1 + eps) with a_p = Omega^2 z)"
  reason: "the relaxed SPH column holds its gas up to a few per cent of Omega^2 z, and the gas velocity at a grain carries the lattice's noise; the passive prediction is 2x off at dust-to-gas 1, far outside the band"
settling_mixture_terminal_large_stokes:
  value: 0.15
  source: "the settling column with back-reaction, 1 mm grains (Omega t_s = 0.17-0.22 at the midplane) at dust-to-gas 0.01 and 1: measured 1.03-1.12 of the two-body slip at Omega t = 0.25, 1 and 3"
  reason: "the two-body slip holds a_p and t_s fixed over the grain's path; at Omega t_s ~ 0.2 a grain falls 20-60% of its height over Omega t = 1-3, so the slip it carries lags the local prediction by O(Omega t_s); the passive prediction at dust-to-gas 1 is 2x off, outside the band"
multigrain_dustywave_damping_vs_discrete:
  value: 3.5e-2
  source: "two-species DUSTYWAVE (Epstein grains with t_s = 0.994 and 0.0994, dust-to-gas 0.5 each, back-reaction on, the integrated coupling, 32 cells per wavelength, h from each phase's own neighbours) against the N-species dispersion relation (src/analytic/dustywave_multi.rs) with the discrete SPH sound speed: measured 2.36e-2 (5.35e-2 at 16 cells, 1.53e-2 at 64); against the continuum relation 1.53e-2 (3.3e-3 at 16, 1.85e-2 at 64)"
  reason: "the first version's measured 2.61e-2 + 30%, kept. Its damping converged at order 2.3 (1.29e-1 at 16, 2.46e-3 at 64); the cells' grains now depart from their parcel in slip, not in velocity, which conserves a rotating disk's angular momentum (back_reaction_annulus_angular_momentum) and converges more slowly here (order 1.2, then 0.6, towards ~1.5% below the discrete relation): the test asserts that the error falls from 16 to 32 cells, no longer the order. The speed takes the one-species tolerances dustywave_speed and dustywave_speed_vs_discrete (measured 3.16e-2 and 1.2e-3)"
back_reaction_annulus_angular_momentum:
  value: 1.0e-5
  source: "the gas annulus of experiments/verification/orbit.yaml (2000 gas, live star) with 10 um and 1 cm grains at 1% each, back-reaction on (the integrated coupling's cells), one orbit (35 steps): |dLz|/Lz of gas + dust + star + accreted spin, measured 2.4e-6 (the gas alone, without dust, conserves it to 1e-12: tests/suite/orbit.rs)"
  reason: "what is left is the cell's exchange along the grains' departures in slip, which are not central; the former exchange along the departures in velocity (the flow's own variation across a kernel damped each step) measured 3.3e-4 here and lost 3% of the quick multigrain disk's angular momentum in 400 yr (reports/issue35/global_step_flinging.txt); 4x the measured value"
