#!/usr/bin/env python3
"""The audit's mutation matrix (issue 21): break one piece of the engine,
run both paper matrices at the `mutation` profile (the smoke disk with the
paper's full 8000-yr dust phase) on a fresh cache, audit them with the
unmutated binary, and tabulate which checks each mutant fails.

    python3 scripts/mutations.py            # build what is missing, run, audit, write the table
    python3 scripts/mutations.py --rebuild  # every mutant's binary and runs afresh
    python3 scripts/mutations.py --only drag_x2,no_drag

Each mutant is a one-site source edit, undone with `git checkout` of the
file (the script refuses to start on a file with uncommitted changes). Each
mutant's binary is kept beside its cache: the run id does not hash the
binary, so every mutant gets its own cache. The audit is always the
unmutated code's. A mutant whose runs are bitwise identical to the
unmutated runs (particle positions and velocities of every final snapshot)
is reported as equivalent: no audit can see it, and it says the mutated
code is not on the path the paper profile takes.

About 2.5 minutes per mutant on 2 cores. Outside `make test`; writes
reports/mutations.md and reports/mutations.json.
"""
import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WORK = Path(os.environ.get("DUSTSPH_MUTATIONS", "/tmp/dustsph_mutations"))
STUDIES = ["experiments/paper/lowres.yaml", "experiments/paper/highres.yaml", "experiments/paper/drift_peak.yaml"]
PROFILE = "mutation"

# name: (file, text, replacement, what it breaks)
MUTANTS = {
    "drag_x2": ("src/physics/drag/law.rs",
                "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                "        Regime::Epstein => 2.0 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                "the Epstein drag law doubled"),
    "drag_x1em3": ("src/physics/drag/law.rs",
                   "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                   "        Regime::Epstein => 1e-3 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                   "the Epstein drag law x 1e-3"),
    "reynolds_x1000": ("src/physics/drag/law.rs",
                       "    4.0 * grain_size * dv / (lambda * v_mol)",
                       "    4000.0 * grain_size * dv / (lambda * v_mol)",
                       "the Reynolds number x 1000 (Stokes regimes chosen wrongly)"),
    "epstein_never": ("src/physics/drag/law.rs",
                      "    if lambda > 4.0 * grain_size / 9.0 {",
                      "    if lambda > 4.0e6 * grain_size / 9.0 {",
                      "Stokes drag everywhere"),
    "mu_x0p01": ("src/physics/drag/law.rs",
                 "    1.0 / (omega * stopping_time)",
                 "    0.01 / (omega * stopping_time)",
                 "the written diagnostic mu x 0.01 (no dynamics)"),
    "sigma_third": ("src/physics/drag/pair.rs",
                    "    sigma * k * w / (r2 + eta_r * eta_r * h * h)",
                    "    (sigma / 9.0) * k * w / (r2 + eta_r * eta_r * h * h)",
                    "eq. 16's sigma = 1/3 instead of 3"),
    "projection_off": ("src/physics/drag/slip.rs",
                       "        let rr = r * r.transpose();",
                       "        let rr = nalgebra::Matrix3::<f64>::identity() * r.norm_squared();",
                       "the pair-axis projection of eq. 16 off (drag along the whole slip)"),
    "twin_included": ("src/simulation/drag_step.rs",
                      "        if s > 0.0 && r > 0.0 {",
                      "        if s > 0.0 {",
                      "the co-located gas twin kept among the grain's pairs"),
    "subcycles_off": ("src/simulation/drag_step.rs",
                      "    let s_um = grain_size_cm * 1e4;\n    if s_um >= 1000.0 / 10f64.sqrt() {",
                      "    let s_um = grain_size_cm * 1e4;\n    if s_um >= 0.0 {",
                      "the paper's drag sub-cycles off (one per step for every size)"),
    "no_drag": ("src/simulation/drag_step.rs",
                "                if dt[i].is_nan() || dt[i] <= 0.0 || pairs.is_empty() {",
                "                if true || dt[i].is_nan() || dt[i] <= 0.0 || pairs.is_empty() {",
                "no drag (the integrated coupling skipped)"),
    "star_mass_x1p01": ("src/physics/gravity.rs",
                        "    -dx * (gm / (r2 * r))",
                        "    -dx * (1.01 * gm / (r2 * r))",
                        "the star's mass x 1.01 inside the engine's gravity"),
    "star_mass_x0p8": ("src/physics/gravity.rs",
                       "    -dx * (gm / (r2 * r))",
                       "    -dx * (0.8 * gm / (r2 * r))",
                       "the star's mass x 0.8 inside the engine's gravity (the disk spreads out)"),
    "drag_x5": ("src/physics/drag/law.rs",
                "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                "        Regime::Epstein => 5.0 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                "the Epstein drag law x 5 (the drift peak moves by 0.7 decade in the audit's St)"),
    "eos_q_x1p1": ("src/eos.rs",
                   "                c0 * (r2 / (r0 * r0)).powf(-0.5 * q)",
                   "                c0 * (r2 / (r0 * r0)).powf(-0.55 * q)",
                   "the EOS's temperature index q x 1.1 inside the engine"),
    "drag_x1e3": ("src/physics/drag/law.rs",
                  "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                  "        Regime::Epstein => 1e3 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                  "the Epstein drag law x 1000"),
    "drag_x1e5": ("src/physics/drag/law.rs",
                  "        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                  "        Regime::Epstein => 1e5 * g.rho_gas * v_mol / (g.grain_density * g.grain_size),",
                  "the Epstein drag law x 1e5 (10 m grains coupled like 100 um)"),
    "operator_split": ("src/config/physics.rs",
                       "            DragCoupling::OperatorSplit\n        } else {\n            DragCoupling::Integrated\n        })",
                       "            DragCoupling::OperatorSplit\n        } else {\n            DragCoupling::OperatorSplit\n        })",
                       "the paper's operator-split drag instead of the integrated coupling (the small-grain defect of issue 19)"),
    # the audit's own references (src/analytic/): the engine does not use
    # them, so these reuse the unmutated runs and are audited by the mutant
    "ref_epstein_x2": ("src/analytic/disk_model.rs",
                       "    rho_s * s / (rho * c_s)\n}",
                       "    2.0 * rho_s * s / (rho * c_s)\n}",
                       "the audit's eq. 19 doubled", "reference"),
    "ref_mean_free_path": ("src/analytic/disk_model.rs",
                           "    mu * M_H / (rho * sigma_mol)",
                           "    1e-6 * mu * M_H / (rho * sigma_mol)",
                           "the audit's mean free path x 1e-6", "reference"),
    "ref_drift_x2": ("src/analytic/drift.rs",
                     "    -2.0 * eta * v_k / (st + 1.0 / st)",
                     "    -4.0 * eta * v_k / (st + 1.0 / st)",
                     "the audit's Nakagawa drift doubled", "reference"),
    "ref_settling_phase": ("src/analytic/settling.rs",
                           "        z0 * (-g * t).exp() * ((w * t).cos() + g / w * (w * t).sin())",
                           "        z0 * (-2.0 * g * t).exp() * ((w * t).cos() + g / w * (w * t).sin())",
                           "the audit's damped-oscillation solution damped twice too fast", "reference"),
    "pair_kick_sign": ("src/simulation/pair_kicks.rs",
                       "                            s += a * (c as f64 * half_dt);",
                       "                            s -= a * (c as f64 * half_dt);",
                       "a flipped sign in the block steps' pair-kick correction"),
}


def sh(cmd, **kw):
    return subprocess.run(cmd, shell=True, cwd=ROOT, **kw)


def binary():
    return ROOT / "target" / "release" / "dustsph"


def build():
    r = sh("cargo build --release -q 2>&1", capture_output=True, text=True)
    return r.returncode == 0, r.stdout


def is_reference(name):
    return len(MUTANTS.get(name, ())) > 4 and MUTANTS[name][4] == "reference"


def make_binary(name, spec):
    f, a, b = spec[:3]
    path = ROOT / f
    if sh(f"git diff --quiet -- {f}").returncode != 0:
        sys.exit(f"mutations: {f} has uncommitted changes; commit them first")
    text = path.read_text()
    assert text.count(a) == 1, f"{name}: the text to mutate is not once in {f}"
    path.write_text(text.replace(a, b))
    try:
        ok, log = build()
        if not ok:
            return None, log
        out = WORK / name / "dustsph"
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(binary(), out)
        return out, ""
    finally:
        sh(f"git checkout -q -- {f}")


def run_matrices(name, exe, fresh):
    """Every study with the mutant's binary; the cache computes what is
    missing (all of it when `fresh`)."""
    runs = WORK / name / "runs"
    if fresh:
        (WORK / name / "verify.txt").unlink(missing_ok=True)
        shutil.rmtree(runs, ignore_errors=True)
    for s in STUDIES:
        sh(f"{exe} run {s} --profile {PROFILE} --runs {runs} --quiet > {WORK / name / 'run.log'} 2>&1")


def audit(name):
    runs = WORK / name / "runs"
    rep = WORK / name / "reports"
    exe = WORK / name / "dustsph" if is_reference(name) else binary()
    out = {}
    for s in STUDIES:
        r = sh(f"{exe} audit {s} --profile {PROFILE} --runs {runs} --reports {rep} --report-only",
               capture_output=True, text=True)
        j = rep / PROFILE / f"audit_{Path(s).stem}.json"
        if r.returncode != 0 or not j.exists():
            out[Path(s).stem] = {"error": (r.stdout + r.stderr)[-2000:]}
            continue
        a = json.loads(j.read_text())
        out[Path(s).stem] = {c["name"]: (c["status"] if isinstance(c["status"], str) else "n/a", c["measured"])
                             for c in a["checks"]}
    return out


# the verification experiments each mutant also runs (`dustsph verify`):
# (experiment, check name, regex on its line, tolerance name, how the value
# is formed from the regex groups)
VERIFY = [
    ("dustybox", "verify.dustybox_velocity", r"max \|v - v_exact\|/\|dv0\| (\S+),", "dustybox_velocity_vs_exact",
     lambda g: float(g[0])),
    ("dustywave", "verify.dustywave_damping", r"damping error (\S+) ", "dustywave_damping_intermediate",
     lambda g: float(g[0])),
    ("dustywave", "verify.dustywave_speed", r"phase-speed error (\S+) ", "dustywave_speed",
     lambda g: float(g[0])),
    ("settling_small", "verify.settling_small_vs_terminal",
     r"settled fraction relative to tracers / terminal at the end (\S+) / (\S+),",
     "settling_small_grains_vs_terminal", lambda g: abs(float(g[0]) / float(g[1]) - 1.0)),
    # the witnesses of three mutants no disk check sees (issue 33 item 2):
    # Stokes-regime grains (the Reynolds number), grains with t_s = dt under
    # the operator-split coupling (the sub-cycles), a momentum budget across
    # block levels (the pair kicks)
    ("stokes_box", "verify.stokes_box_slip", r"max \|dv - dv_exact\|/\|dv0\| (\S+)", "stokes_box_slip",
     lambda g: float(g[0])),
    ("subcycled_box", "verify.subcycled_box_velocity", r"max \|v - v_exact\|/\|dv0\| (\S+),", "subcycled_box_velocity",
     lambda g: float(g[0])),
    ("block_momentum", "verify.block_momentum", r"\|dP\|/sum m\|v\| (\S+)", "block_disk_linear_momentum",
     lambda g: float(g[0])),
]


def tolerance(name):
    import re
    text = (ROOT / "reference" / "tolerances.yaml").read_text()
    m = re.search(rf"(?m)^{name}:\n  value: (\S+)", text)
    return float(m.group(1))


def verify(name):
    """Run the verification experiments with the mutant's binary (once) and
    judge each against its tolerance."""
    import re
    exe = WORK / name / "dustsph"
    log = WORK / name / "verify.txt"
    if not log.exists():
        out = []
        for e in sorted({v[0] for v in VERIFY}):
            r = sh(f"{exe} verify experiments/verification/{e}.yaml", capture_output=True, text=True)
            out.append(f"{e}: " + (r.stdout + r.stderr).strip().replace("\n", " ")[-3000:])
        log.write_text("\n".join(out) + "\n")
    lines = {l.split(":", 1)[0]: l for l in log.read_text().splitlines()}
    res = {}
    for e, check, rx, tol, f in VERIFY:
        m = re.search(rx, lines.get(e, ""))
        if not m:
            res[check] = ("fail", None)
            continue
        v = f(m.groups())
        res[check] = ("pass" if v < tolerance(tol) else "fail", v)
    return res


def fingerprint(name):
    """SHA-256 of every final snapshot's positions and velocities."""
    import h5py
    runs = WORK / name / "runs"
    h = hashlib.sha256()
    for m in sorted(runs.glob("*/manifest.json")):
        man = json.loads(m.read_text())
        if not man.get("outputs"):
            h.update(b"missing")
            continue
        with h5py.File(m.parent / man["outputs"][-1]["file"], "r") as f:
            for g in sorted(k for k in f.keys() if k.startswith("PartType")):
                for d in ("Coordinates", "Velocities"):
                    h.update(f[g][d][()].tobytes())
    return h.hexdigest()


def table(results):
    base = results["unmutated"]
    names = [n for n in results if n != "unmutated"]
    lines = ["# The audit's mutation matrix", "",
             "Generated by `python3 scripts/mutations.py` (issue 21): each mutant is a one-site edit of the engine, "
             f"run through both paper matrices at `--profile {PROFILE}` (1000 gas, 2000-yr relaxation, the paper's 8000-yr dust phase) "
             "on a fresh cache and audited by the unmutated code (the `ref_` mutants break the audit's own analytic references instead: the unmutated runs, audited by the mutant). `FAIL` marks a check the mutant fails; `.` a check it passes; "
             "`n/a` one it makes not assessable. A mutant is *equivalent* when its final snapshots are bitwise identical to the unmutated runs.", "",
             "## Mutants", "", "| mutant | what it breaks | file | checks failed | equivalent |", "| --- | --- | --- | --- | --- |"]
    for n in names:
        r = results[n]
        if "build_error" in r:
            lines.append(f"| `{n}` | {MUTANTS[n][3]} | `{MUTANTS[n][0]}` | build failed | - |")
            continue
        failed = sum(1 for st in ("lowres", "highres", "drift_peak", "verification") for c, (s, _) in r["audit"].get(st, {}).items()
                     if isinstance(s, str) and s == "fail" and base["audit"][st].get(c, ("", 0))[0] == "pass")
        eq = "yes" if r["fingerprint"] == base["fingerprint"] else "no"
        if is_reference(n):
            eq = "the audit's own reference: unmutated runs, audited by the mutant"
        lines.append(f"| `{n}` | {MUTANTS[n][3]} | `{MUTANTS[n][0]}` | {failed} | {eq} |")
    lines += ["", "## Checks", ""]
    titles = {"lowres": "experiments/paper/lowres.yaml", "highres": "experiments/paper/highres.yaml",
              "drift_peak": "experiments/paper/drift_peak.yaml",
              "verification": "the verification experiments (`dustsph verify`, each against its exact answer)"}
    for st in ("lowres", "highres", "drift_peak", "verification"):
        checks = [c for c, (s, _) in base["audit"][st].items() if s in ("pass", "fail")]
        lines += [f"### {titles[st]}", "", "| check | unmutated | " + " | ".join(f"`{n}`" for n in names) + " | killed by |",
                  "| --- | --- | " + " | ".join("---" for _ in names) + " | --- |"]
        for c in checks:
            row, kills = [], []
            for n in names:
                a = results[n].get("audit", {}).get(st, {})
                s = a.get(c, ("n/a", None))[0]
                cell = {"fail": "FAIL", "pass": "."}.get(s, "n/a")
                if s == "fail":
                    kills.append(n)
                row.append(cell)
            b = base["audit"][st][c][0]
            lines.append(f"| `{c}` | {b} | " + " | ".join(row) + f" | {len(kills)} |")
        unkilled = [c for c in checks if not any(results[n].get("audit", {}).get(st, {}).get(c, ("",))[0] == "fail" for n in names)]
        lines += ["", f"Checks no mutant fails: {len(unkilled)}" + (": " + ", ".join(f"`{c}`" for c in unkilled) if unkilled else "") + "."]
        na = [c for c, (s, _) in base["audit"][st].items() if s not in ("pass", "fail")]
        lines += ["", f"Not assessable at this profile ({len(na)} checks, each with its reason in the audit JSON): "
                  + ", ".join(f"`{c}`" for c in na), ""]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rebuild", action="store_true", help="every binary and run afresh")
    ap.add_argument("--only", default="", help="comma-separated mutants")
    args = ap.parse_args()
    WORK.mkdir(parents=True, exist_ok=True)
    todo = [n for n in MUTANTS if not args.only or n in args.only.split(",")]
    ok, log = build()
    if not ok:
        sys.exit(log)
    exe = WORK / "unmutated" / "dustsph"
    fresh = args.rebuild or not exe.exists()
    if fresh:
        exe.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(binary(), exe)
    run_matrices("unmutated", exe, fresh)
    for n in todo:
        exe = WORK / n / "dustsph"
        fresh = args.rebuild or not exe.exists()
        if fresh:
            print(f"mutant {n}: build", flush=True)
            exe, log = make_binary(n, MUTANTS[n])
            if exe is None:
                (WORK / n).mkdir(parents=True, exist_ok=True)
                (WORK / n / "build_error").write_text(log)
                continue
        if is_reference(n):
            # the engine is the unmutated one: its runs, audited by the mutant
            if fresh or not (WORK / n / "runs").exists():
                shutil.rmtree(WORK / n / "runs", ignore_errors=True)
                shutil.copytree(WORK / "unmutated" / "runs", WORK / n / "runs")
            continue
        print(f"mutant {n}: run", flush=True)
        run_matrices(n, exe, fresh)
    ok, log = build()  # the unmutated binary again
    if not ok:
        sys.exit(log)
    results = {}
    for n in ["unmutated"] + list(MUTANTS):
        d = WORK / n
        if (d / "build_error").exists():
            results[n] = {"build_error": True}
            continue
        if not (d / "runs").exists():
            continue
        print(f"audit {n}", flush=True)
        a = audit(n)
        a["verification"] = verify(n)
        results[n] = {"audit": a, "fingerprint": fingerprint(n)}
    (ROOT / "reports" / "mutations.json").write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    (ROOT / "reports" / "mutations.md").write_text(table(results))
    print("wrote reports/mutations.md")


if __name__ == "__main__":
    main()
