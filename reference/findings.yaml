# The measured cause of each check that fails at a profile, for the report
# (`dustsph report` shows it beside the failure; a failure without an entry
# reads "cause not yet measured"). Each entry names the check (or a prefix
# of its name), the study file's stem, the profile, the cause as measured,
# and the command or file that measured it. An entry states a measurement,
# never an excuse: a cause that is not measured is not written here.
[]
