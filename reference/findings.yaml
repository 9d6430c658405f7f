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
    model's midplane density at 0.5 AU (1.2e-9)
  measured_by: "the report's table of the gas disk after the relaxation (reports/paper/report.md), from reports/paper/reduced/15678f26a0d0ba6d.audit.json.gz; the initial counts from the model's mass fractions, (sqrt(r2) - sqrt(r1)) / (sqrt(300) - sqrt(0.5))"
- check: settling_slope[10 um
  study: lowres
  profile: paper
  cause: >-
    the check reads the grains' velocity slip, and for grains with
    t_s << dt the snapshots' slip carries an extra settling velocity
    beyond Garaud's that their positions do not show. 10 um in 50-200 AU
    where h < H: the slip's slope on Garaud is 1.39 against the gas
    velocity the engine couples to (sum m W v / sum m W; 1.41 against the
    audit's interpolation, so not the audit's estimator), an extra
    0.018 Omega z (median over the grains) at every output 8400-15000 yr,
    which is 0.5 x g dt/2 (Omega x drag step 0.065), against Garaud's own
    Omega t_s = 0.012. The positions: the dust's z_rms over the gas's
    falls from 0.911 to 0.812 in 8400-10000 yr, -11.5% against Garaud's
    -12.4%, then more slowly (0.732 at 15000 yr, 0.4 of Garaud's rate over
    8400-15000 yr). In the first 400 yr after the dust is added it fell
    8.9% against Garaud's 3.1% (a transient at the injection)
  measured_by: "python3 scripts/small_grain_slip.py on the paper profile's 10 um run (run id 02cb401d818a68c6); Garaud's rate from the median Omega t_s of the same grains, d ln z_rms / dt = -Omega^2 t_s"
- check: settling_slope[1 um
  study: lowres
  profile: paper
  cause: >-
    as for 10 um: the slip in the snapshots carries an extra settling
    velocity, 0.026-0.030 Omega z at 8400-16000 yr (0.8-0.9 x g dt/2,
    Omega x drag step 0.066), 20x Garaud's own (Omega t_s = 1.2e-3), so
    the slope on Garaud reads 5.6-7.1 at every output (6.19 against the
    engine's gas velocity, 6.31 against the audit's). The positions: the
    dust's z_rms over the gas's falls 4.4% in the first 400 yr (Garaud:
    0.3%), then from 0.956 to 0.919 over 8400-16000 yr, -4.0% against
    Garaud's -6%
  measured_by: "python3 scripts/small_grain_slip.py on the paper profile's 1 um run (run id f72c2c1e8f589d38)"
