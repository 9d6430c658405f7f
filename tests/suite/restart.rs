//! A run killed with SIGKILL at an arbitrary moment resumes from its last
//! checkpoint (`dustsph run --resume`) and ends bitwise identical to the
//! uninterrupted run: gas around a live star with accretion, and the dusty
//! wave (drag pairs with back-reaction), and the orbit with block
//! timesteps (checkpoints at the synchronised ends of block cycles).
//!
//! A checkpoint taken inside a block cycle (between two ticks, by
//! `Observer::mid_cycle`) resumes bitwise too: the gas disk with accretion
//! and woken steps, and the dusty shock (drag pairs, opening drag halves).
use crate::common::{experiment, root};
use dustsph::config::{Experiment, TimestepsConfig};
use dustsph::io::checkpoint;
use dustsph::runner;
use dustsph::simulation::{CycleState, Observer, Simulation};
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
pub(crate) fn fingerprint(path: &Path) -> Vec<u64> {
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

/// Every per-particle field (all of them, in engine order), the star's
/// whole state, time, step and the next timestep, as bits.
fn full_state_bits(sim: &Simulation) -> Vec<u64> {
    let p = &sim.particles;
    let mut v = vec![sim.time.to_bits(), sim.step, sim.dt_next.to_bits()];
    for a in [&p.pos, &p.vel, &p.acc_hydro, &p.acc_ext] {
        v.extend(a.iter().flat_map(|x| x.iter().map(|c| c.to_bits())));
    }
    for a in [
        &p.mass,
        &p.h,
        &p.rho,
        &p.rho_other,
        &p.number_density,
        &p.omega,
        &p.sound_speed,
        &p.volume_fraction,
        &p.dt_wanted,
        &p.grain_size,
        &p.grain_density,
        &p.stopping_time,
        &p.reynolds,
        &p.garaud_mu,
    ] {
        v.extend(a.iter().map(|x| x.to_bits()));
    }
    v.extend(p.drag_regime.iter().map(|&r| r as u64));
    v.extend(p.phase.iter().map(|&ph| ph.code() as u64));
    v.extend(p.id.iter().copied());
    if let Some(s) = sim.star {
        let a = s.accreted;
        v.extend(
            s.pos
                .iter()
                .chain(s.vel.iter())
                .chain(a.momentum.iter())
                .chain(a.spin.iter())
                .chain([s.mass, s.accretion_radius, a.mass].iter())
                .map(|x| x.to_bits()),
        );
        v.push(a.count);
    }
    v
}

/// Writes one checkpoint inside a block cycle: at the first tick boundary
/// from the `at`-th on whose tick refitted the tree (with `need_refit`),
/// so that the resumed run's next ticks refit the restored tree.
struct MidCycleCheckpointer<'a> {
    path: PathBuf,
    exp: &'a Experiment,
    at: u64,
    need_refit: bool,
    calls: u64,
    rebuilds: u64,
    written: Option<CycleState>,
    step: u64,
}

impl Observer for MidCycleCheckpointer<'_> {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        assert!(!sim.in_cycle());
        self.rebuilds = sim.stats.rebuilds;
        Ok(())
    }

    fn mid_cycle(&mut self, sim: &Simulation) -> Result<(), String> {
        assert!(sim.in_cycle());
        let refitted = sim.stats.rebuilds == self.rebuilds;
        self.rebuilds = sim.stats.rebuilds;
        self.calls += 1;
        if self.written.is_none() && self.calls >= self.at && (refitted || !self.need_refit) {
            checkpoint::write(&self.path, sim, self.exp)?;
            self.written = sim.cycle();
            self.step = sim.step;
        }
        Ok(())
    }
}

/// Run `e` to `t_end` with a checkpoint written inside a cycle; resume a
/// fresh simulation from it; the two final states must be the same bits.
fn mid_cycle_resume(e: &Experiment, t_end: f64, at: u64, need_refit: bool, name: &str) {
    let dir = std::env::temp_dir().join(format!("dustsph_midcycle_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("checkpoint.h5");
    let mut a = runner::build(e).unwrap();
    let mut obs = MidCycleCheckpointer {
        path: path.clone(),
        exp: e,
        at,
        need_refit,
        calls: 0,
        rebuilds: a.stats.rebuilds,
        written: None,
        step: 0,
    };
    a.run_until(t_end, &mut [&mut obs]).unwrap();
    let c = obs.written.expect("no mid-cycle checkpoint was written");
    // the checkpoint itself says it is inside a cycle, past its opening
    let f = hdf5::File::open(&path).unwrap();
    let clock: Vec<u64> = f
        .dataset("Checkpoint/Cycle/clock")
        .unwrap()
        .read_raw()
        .unwrap();
    assert_eq!(clock[1], c.tick);
    assert!(c.tick > 0 && c.tick < c.total() && c.ticks_done > 0);
    // and some step (of a dust particle, where there is dust) spans it
    let t0: Vec<u64> = f
        .dataset("Checkpoint/Cycle/t0")
        .unwrap()
        .read_raw()
        .unwrap();
    let phase: Vec<u8> = f.dataset("Checkpoint/phase").unwrap().read_raw().unwrap();
    let spans = |ph: u8| (0..t0.len()).any(|i| phase[i] == ph && t0[i] < c.tick);
    let dusty = phase.iter().any(|&ph| ph != 0);
    assert!(
        spans(if dusty { 1 } else { 0 }),
        "no step spans the checkpoint"
    );
    drop(f);
    let mut b = runner::build(e).unwrap();
    checkpoint::read(&path, &mut b, e).unwrap();
    assert_eq!(
        b.cycle(),
        Some(c),
        "the resumed run is not inside the cycle"
    );
    b.run_until(t_end, &mut []).unwrap();
    println!(
        "{name}: checkpoint at tick {} of {} ({} ticks into the cycle, step {}); {} steps, {} ticks in all",
        c.tick,
        c.total(),
        c.ticks_done,
        obs.step,
        a.step,
        a.stats.ticks
    );
    assert!(!b.in_cycle());
    let (fa, fb) = (full_state_bits(&a), full_state_bits(&b));
    assert_eq!(fa.len(), fb.len(), "{name}: particle counts differ");
    assert!(
        fa == fb,
        "{name}: the run resumed inside a cycle differs from the uninterrupted one"
    );
    // refused rather than resumed wrongly: a mid-cycle checkpoint that has
    // lost its cycle state
    let damaged = dir.join("damaged.h5");
    std::fs::copy(&path, &damaged).unwrap();
    hdf5::File::open_rw(&damaged)
        .unwrap()
        .group("Checkpoint")
        .unwrap()
        .unlink("Cycle")
        .unwrap();
    let err = checkpoint::read(&damaged, &mut runner::build(e).unwrap(), e).unwrap_err();
    assert!(err.contains("damaged"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

fn block_timesteps(e: &mut Experiment) {
    e.integrator.timesteps = TimestepsConfig::Block {
        limiter_bins: 2,
        max_levels: 30,
        dust_limiter_bins: 0,
    };
}

/// The paper's gas disk (2500 particles, live star, accretion, the
/// limiter's woken steps): its first cycle has hundreds of ticks; the
/// checkpoint is taken after a tick that refitted the tree.
#[test]
fn block_disk_checkpointed_inside_a_cycle_resumes_bitwise() {
    let mut e = experiment("experiments/paper/disk_relax_n2500.yaml");
    block_timesteps(&mut e);
    e.integrator.t_end = 0.4;
    mid_cycle_resume(&e, 0.4, 100, true, "disk");
}

/// The dusty shock with block steps: drag pairs with back-reaction and the
/// opening drag halves of dust steps that are still open at the checkpoint.
#[test]
fn block_dusty_shock_checkpointed_inside_a_cycle_resumes_bitwise() {
    let mut e = experiment("experiments/verification/dustyshock.yaml");
    block_timesteps(&mut e);
    e.integrator.t_end = 0.05;
    mid_cycle_resume(&e, 0.05, 3, false, "dustyshock");
}

/// Double one particle's x in the checkpoint at `path`, through HDF5, as
/// a flipped bit on disk would change it (the trial: resumed
/// without a word, 4.1 code units away from the uninterrupted run).
fn double_first_x(path: &Path) {
    let f = hdf5::File::open_rw(path).unwrap();
    let d = f.dataset("Checkpoint/pos").unwrap();
    let mut v: Vec<f64> = d.read_raw().unwrap();
    v[0] *= 2.0;
    d.write_raw(&v).unwrap();
}

fn truncate_to_half(path: &Path) {
    let b = std::fs::read(path).unwrap();
    std::fs::write(path, &b[..b.len() / 2]).unwrap();
}

/// A checkpoint carries its SHA-256 (a sidecar) and the one it replaced is
/// kept: a corrupted or truncated checkpoint is never resumed from; the
/// previous one is, bitwise as written; where neither is intact the run is
/// refused with what to do.
#[test]
fn a_corrupted_checkpoint_falls_back_to_the_previous_one_or_is_refused_with_what_to_do() {
    let e = experiment("experiments/verification/dustywave.yaml");
    let dir = std::env::temp_dir().join(format!("dustsph_ckpt_integrity_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("checkpoint.h5");
    let mut sim = runner::build(&e).unwrap();
    sim.run_until(0.05, &mut []).unwrap();
    checkpoint::write(&path, &sim, &e).unwrap();
    let first = full_state_bits(&sim);
    sim.run_until(0.1, &mut []).unwrap();
    checkpoint::write(&path, &sim, &e).unwrap();
    let second = full_state_bits(&sim);
    assert_ne!(first, second);
    let prev = checkpoint::previous(&path);
    let resume = || {
        let mut b = runner::build(&e).unwrap();
        checkpoint::read(&path, &mut b, &e).map(|from| (from, full_state_bits(&b)))
    };
    // intact: the latest
    let (from, bits) = resume().unwrap();
    assert_eq!((from.as_path(), bits == second), (path.as_path(), true));
    // one particle's x doubled: the previous one, as it was written
    double_first_x(&path);
    let (from, bits) = resume().unwrap();
    assert_eq!(from, prev, "resumed from the corrupted checkpoint");
    assert!(
        bits == first,
        "the previous checkpoint's state is not the one written"
    );
    // cut short: the previous one too
    truncate_to_half(&path);
    assert_eq!(resume().unwrap().0, prev);
    // both damaged: refused, saying what was found and how to go on
    truncate_to_half(&prev);
    let err = resume().unwrap_err();
    for want in [
        "no intact checkpoint",
        "corrupted",
        "SHA-256",
        "checkpoint.prev.h5",
        "rm ",
    ] {
        assert!(err.contains(want), "{want:?} not in: {err}");
    }
    println!("{err}");
    // the sidecars go with the checkpoints when a run finishes
    checkpoint::remove(&path);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}
