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
