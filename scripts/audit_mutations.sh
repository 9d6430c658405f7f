#!/bin/bash
# Mutation runs of the audit (issue 14): break one piece of the drag law,
# run the smoke matrices, audit them in report mode, list the failed
# checks. About a minute per mutation on 2 cores.
cd "$(dirname "$0")/.."
F=src/physics/drag/law.rs
# each mutation is undone with `git checkout` of the committed file
if ! git diff --quiet -- "$F"; then echo "audit_mutations: $F has uncommitted changes; commit them first"; exit 1; fi
run() {
  name=$1; from=$2; to=$3
  python3 - "$F" "$from" "$to" <<'PY'
import sys
p,a,b=sys.argv[1:4]; s=open(p).read(); assert s.count(a)==1, a; open(p,'w').write(s.replace(a,b))
PY
  cargo build --release -q 2>&1 | grep -E "^error" 
  rm -rf /tmp/runs_mut_$name
  ./target/release/dustsph run experiments/paper/lowres.yaml --profile smoke --runs /tmp/runs_mut_$name --quiet > /dev/null 2>&1
  ./target/release/dustsph run experiments/paper/highres.yaml --profile smoke --runs /tmp/runs_mut_$name --quiet > /dev/null 2>&1
  for f in lowres highres; do
    echo "== $name $f"; ./target/release/dustsph audit experiments/paper/$f.yaml --profile smoke --runs /tmp/runs_mut_$name --reports /tmp/rep_mut --report-only 2>&1 | grep -E "FAIL|^audit of"
  done
  git checkout -q $F
}
run reynolds_x1000 "    4.0 * grain_size * dv / (lambda * v_mol)" "    4000.0 * grain_size * dv / (lambda * v_mol)"
run epstein_never "    if lambda > 4.0 * grain_size / 9.0 {" "    if lambda > 4.0e6 * grain_size / 9.0 {"
run mu_x0p01 "    1.0 / (omega * stopping_time)" "    0.01 / (omega * stopping_time)"
run drag_x2 "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size)," "        Regime::Epstein => 2.0 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),"
run drag_x1em3 "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size)," "        Regime::Epstein => 1e-3 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),"
cargo build --release -q 2>&1 | grep -E "^error"
git status --short src
