//! A run killed with SIGKILL at an arbitrary moment resumes from its last
//! checkpoint (`dustsph run --resume`) and ends bitwise identical to the
//! uninterrupted run: gas around a live star with accretion, and the dusty
//! wave (drag pairs with back-reaction), and the orbit with block
//! timesteps (checkpoints at the synchronised ends of block cycles).
use crate::common::root;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_dustsph")
}

fn read_f64(f: &hdf5::File, group: &str, name: &str) -> Vec<u64> {
    let v: Vec<f64> = f
        .group(group)
        .unwrap()
        .dataset(name)
        .unwrap()
        .read_raw()
        .unwrap();
    v.iter().map(|x| x.to_bits()).collect()
}

/// Every particle array and the star's state, as bits.
fn fingerprint(path: &Path) -> Vec<u64> {
    let f = hdf5::File::open(path).unwrap();
    let mut out = vec![];
    let t: f64 = f
        .group("Header")
        .unwrap()
        .attr("Time")
        .unwrap()
        .read_scalar()
        .unwrap();
    out.push(t.to_bits());
    for g in ["PartType0", "PartType3"] {
        if f.group(g).is_err() {
            continue;
        }
        for d in [
            "Coordinates",
            "Velocities",
            "Masses",
            "SmoothingLength",
            "Density",
            "StoppingTime",
        ] {
            out.extend(read_f64(&f, g, d));
        }
        let ids: Vec<u64> = f
            .group(g)
            .unwrap()
            .dataset("ParticleIDs")
            .unwrap()
            .read_raw()
            .unwrap();
        out.extend(ids);
    }
    if let Ok(s) = f.group("Star") {
        for a in ["Position", "Velocity", "AccretedSpin"] {
            let v: Vec<f64> = s.attr(a).unwrap().read_raw().unwrap();
            out.extend(v.iter().map(|x| x.to_bits()));
        }
        let m: f64 = s.attr("Mass").unwrap().read_scalar().unwrap();
        out.push(m.to_bits());
    }
    out
}

fn run(exp: &Path, out: &Path, resume: bool) {
    let mut c = Command::new(bin());
    c.args([
        "run",
        exp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    if resume {
        c.arg("--resume");
    }
    let st = c.status().unwrap();
    assert!(st.success(), "dustsph run failed");
}

fn kill_and_resume(source: &str, t_end: f64, name: &str) {
    kill_and_resume_with(source, t_end, name, "");
}

/// As [`kill_and_resume`], with `extra` lines added under `integrator:`.
fn kill_and_resume_with(source: &str, t_end: f64, name: &str, extra: &str) {
    // one directory per variant: the tests run in parallel
    let dir = std::env::temp_dir().join(format!(
        "dustsph_restart_{name}_{}_{}",
        extra.len(),
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(root().join(source)).unwrap();
    let text = text.replace(
        "integrator:\n",
        &format!("integrator:\n  checkpoint_every_steps: 1\n{extra}"),
    );
    let re = with_t_end(&text, t_end);
    let exp = dir.join("exp.yaml");
    std::fs::write(&exp, re).unwrap();
    let (a, b): (PathBuf, PathBuf) = (dir.join("a"), dir.join("b"));
    run(&exp, &a, false);
    // the interrupted run: SIGKILL a moment after its first checkpoints
    let mut child = Command::new(bin())
        .args([
            "run",
            exp.to_str().unwrap(),
            "--out",
            b.to_str().unwrap(),
            "--quiet",
        ])
        .spawn()
        .unwrap();
    let ckpt = b.join(format!("{name}_checkpoint.h5"));
    let t0 = Instant::now();
    while !ckpt.exists() && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(20));
    }
    // a few steps after the first checkpoint (every step writes one), well
    // before the end: a fixed long sleep let fast runs finish first
    std::thread::sleep(Duration::from_millis(100));
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let final_b = b.join(format!("{name}_final.h5"));
    assert!(ckpt.exists(), "no checkpoint before the kill");
    assert!(
        !final_b.exists(),
        "the run finished before it was killed: make it longer"
    );
    run(&exp, &b, true);
    let fa = fingerprint(&a.join(format!("{name}_final.h5")));
    let fb = fingerprint(&final_b);
    assert_eq!(fa.len(), fb.len());
    assert!(
        fa == fb,
        "{name}: the resumed run differs from the uninterrupted one"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Replace the `t_end:` line's value.
fn with_t_end(text: &str, t_end: f64) -> String {
    text.lines()
        .map(|l| {
            if l.trim_start().starts_with("t_end:") {
                format!("  t_end: {t_end:?} code")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn orbit_killed_with_sigkill_resumes_bitwise() {
    kill_and_resume("experiments/verification/orbit.yaml", 12.0, "orbit");
}

#[test]
fn dusty_wave_killed_with_sigkill_resumes_bitwise() {
    kill_and_resume("experiments/verification/dustywave.yaml", 0.4, "dustywave");
}

#[test]
fn block_timestep_orbit_killed_with_sigkill_resumes_bitwise() {
    kill_and_resume_with(
        "experiments/verification/orbit.yaml",
        40.0,
        "orbit",
        "  timesteps: { kind: block, limiter_bins: 2 }\n",
    );
}
