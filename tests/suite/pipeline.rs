//! The study pipeline (issue 13): the paper's low-resolution matrix at the
//! smoke profile runs through the cache once, a second call computes
//! nothing, a matrix killed with SIGKILL finishes on the next call with
//! every final snapshot bitwise equal to the uninterrupted matrix's, and
//! the Slurm export runs the matrix on a real (local) Slurm.
use crate::common::root;
use dustsph::config::study::Study;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_dustsph")
}

fn lowres() -> PathBuf {
    root().join("experiments/paper/lowres.yaml")
}

fn dustsph(args: &[&str]) -> (bool, String) {
    let o = Command::new(bin()).args(args).output().unwrap();
    (
        o.status.success(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
    )
}

/// `dustsph <cmd...> <file> --profile smoke --runs <runs> <extra...>`.
fn smoke(cmd: &[&str], file: &Path, runs: &Path, extra: &[&str]) -> (bool, String) {
    let mut args: Vec<&str> = cmd.to_vec();
    args.extend([
        file.to_str().unwrap(),
        "--profile",
        "smoke",
        "--runs",
        runs.to_str().unwrap(),
    ]);
    args.extend(extra);
    dustsph(&args)
}

pub(crate) fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dustsph_pipeline_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Remove `dir` when the test process exits: the smoke matrix's cache is
/// shared by tests that run in any order, so no single test may remove it.
fn remove_at_exit(dir: &Path) {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    extern "C" fn remove() {
        if let Some(d) = DIR.get() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
    if DIR.set(dir.to_path_buf()).is_ok() {
        // SAFETY: `remove` is a plain extern "C" fn that touches only DIR,
        // set once before it is registered.
        unsafe {
            libc::atexit(remove);
        }
    }
}

/// The smoke matrix, run once per test binary: (cache, first call's output).
pub(crate) fn smoke_matrix() -> &'static (PathBuf, String) {
    static M: OnceLock<(PathBuf, String)> = OnceLock::new();
    M.get_or_init(|| {
        let runs = scratch("smoke");
        remove_at_exit(&runs);
        let (ok, out) = smoke(&["run"], &lowres(), &runs, &["--quiet"]);
        assert!(ok, "smoke matrix failed:\n{out}");
        (runs, out)
    })
}

fn summary_lines(out: &str) -> Vec<&str> {
    out.lines()
        .filter(|l| {
            l.len() > 18
                && l.as_bytes()[16] == b' '
                && l[..16].chars().all(|c| c.is_ascii_hexdigit())
        })
        .collect()
}

#[test]
fn smoke_matrix_computes_each_run_once_then_reports_every_run_cached() {
    let (runs, first) = smoke_matrix();
    let lines = summary_lines(first);
    assert_eq!(lines.len(), 9, "relax + eight sizes:\n{first}");
    assert!(lines.iter().all(|l| l.contains("computed")), "{first}");
    assert_eq!(lines.iter().filter(|l| l.contains(" relax ")).count(), 1);
    let (ok, again) = smoke(&["run"], &lowres(), runs, &["--quiet"]);
    assert!(ok, "{again}");
    let lines = summary_lines(&again);
    assert_eq!(lines.len(), 9, "{again}");
    assert!(lines.iter().all(|l| l.ends_with("cached")), "{again}");
    let (ok, status) = smoke(&["status"], &lowres(), runs, &[]);
    assert!(ok, "{status}");
    assert_eq!(status.matches(" done ").count(), 9, "{status}");
    // every manifest records the run and its outputs with checksums
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    for r in &study.runs {
        let m = dustsph::pipeline::cache::RunDir::new(runs, &r.id)
            .manifest()
            .unwrap()
            .unwrap();
        assert_eq!(m.id, r.id);
        assert_eq!(m.state, dustsph::pipeline::cache::State::Done);
        assert!(m.outputs.len() >= 2 && m.outputs.iter().all(|o| o.sha256.len() == 64));
        if r.stage == "dust" {
            // initial, 200 yr, final (400 yr after the dust is added)
            let t: Vec<f64> = m
                .outputs
                .iter()
                .map(|o| o.time_yr - m.outputs[0].time_yr)
                .collect();
            assert_eq!(t.len(), 3, "{t:?}");
            assert!(
                (t[1] - 200.0).abs() < 1e-6 && (t[2] - 400.0).abs() < 1e-6,
                "{t:?}"
            );
        }
    }
}

#[test]
fn matrix_killed_with_sigkill_finishes_on_the_next_call_bitwise() {
    let (full, _) = smoke_matrix();
    let runs = scratch("killed");
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let mm = study
        .runs
        .iter()
        .find(|r| r.point.as_deref() == Some("grain_size = 1 mm"))
        .unwrap();
    let file = lowres();
    let args = [
        "run",
        file.to_str().unwrap(),
        "--profile",
        "smoke",
        "--runs",
        runs.to_str().unwrap(),
        "--only",
        "grain_size=1mm",
        "--quiet",
    ];
    let mut child = Command::new(bin()).args(args).spawn().unwrap();
    // kill it at the 1 mm run's first checkpoint (every 0.2 s of wall time
    // at the smoke profile, also inside block cycles)
    let ckpt = runs.join(&mm.id).join("checkpoint.h5");
    let t0 = Instant::now();
    while !ckpt.exists() && t0.elapsed() < Duration::from_secs(300) {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(ckpt.exists(), "no checkpoint within 300 s");
    child.kill().unwrap();
    let st = child.wait().unwrap();
    assert!(!st.success(), "the run finished before the kill");
    let (ok, out) = dustsph(&args);
    assert!(ok, "{out}");
    assert!(out.contains("resumed from checkpoint"), "{out}");
    for r in [study.runs.iter().find(|r| r.stage == "relax").unwrap(), mm] {
        let a = full.join(&r.id).join("final.h5");
        let b = runs.join(&r.id).join("final.h5");
        assert!(
            crate::restart::fingerprint(&a) == crate::restart::fingerprint(&b),
            "{}: the resumed matrix's final snapshot differs from the uninterrupted one",
            r.label()
        );
    }
    let _ = std::fs::remove_dir_all(&runs);
}

/// A local Slurm of scripts/slurm-local.sh with its state in a scratch
/// directory of this test: its daemons are stopped and its state removed
/// when the guard drops (also when the test fails), so no daemon outlives
/// the test that started it.
struct LocalSlurm {
    state: PathBuf,
    conf: String,
}

impl LocalSlurm {
    fn start() -> Self {
        let state = scratch("slurm_state");
        let mut guard = LocalSlurm {
            state,
            conf: String::new(),
        };
        let o = guard.script("start");
        let out = String::from_utf8_lossy(&o.stdout).to_string();
        assert!(
            o.status.success(),
            "scripts/slurm-local.sh start failed (set DUSTSPH_SKIP_SLURM=1 where Slurm cannot run):\n{out}\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
        guard.conf = out
            .lines()
            .find_map(|l| l.strip_prefix("export SLURM_CONF="))
            .expect("export SLURM_CONF= line")
            .trim()
            .trim_matches('"')
            .to_string();
        guard
    }

    fn script(&self, cmd: &str) -> std::process::Output {
        Command::new("bash")
            .arg(root().join("scripts/slurm-local.sh"))
            .arg(cmd)
            .env("SLURM_LOCAL_DIR", &self.state)
            .output()
            .unwrap()
    }
}

impl Drop for LocalSlurm {
    fn drop(&mut self) {
        let _ = self.script("stop");
        let _ = std::fs::remove_dir_all(&self.state);
    }
}

#[test]
fn slurm_job_arrays_run_the_smoke_matrix_to_completion() {
    if std::env::var_os("DUSTSPH_SKIP_SLURM").is_some() {
        eprintln!("DUSTSPH_SKIP_SLURM set: the Slurm test is skipped");
        return;
    }
    let slurm = LocalSlurm::start();
    let conf = slurm.conf.clone();
    let dir = scratch("slurm");
    let runs = dir.join("runs");
    let file = root().join("experiments/paper/highres.yaml");
    let script = dir.join("submit.sh");
    let (ok, out) = smoke(
        &["export", "slurm"],
        &file,
        &runs,
        &["--output", script.to_str().unwrap()],
    );
    assert!(ok, "{out}");
    let text = std::fs::read_to_string(&script).unwrap();
    assert!(
        text.contains("--array=0-0") && text.contains("--array=0-3"),
        "{text}"
    );
    assert!(text.contains("--dependency=afterok:$JOB_RELAX"), "{text}");
    let sub = Command::new("bash")
        .arg(&script)
        .env("SLURM_CONF", &conf)
        .current_dir(&dir)
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&sub.stdout).to_string();
    assert!(
        sub.status.success(),
        "{said}{}",
        String::from_utf8_lossy(&sub.stderr)
    );
    let jobs: Vec<String> = said
        .lines()
        .filter_map(|l| l.split("job ").nth(1))
        .filter_map(|r| r.split_whitespace().next())
        .map(str::to_string)
        .collect();
    assert_eq!(jobs.len(), 2, "{said}");
    let t0 = Instant::now();
    loop {
        let q = Command::new("squeue")
            .args(["-h", "-j", &jobs.join(",")])
            .env("SLURM_CONF", &conf)
            .output()
            .unwrap();
        let left = String::from_utf8_lossy(&q.stdout).trim().to_string();
        if left.is_empty() {
            break;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(900),
            "Slurm jobs still queued:\n{left}"
        );
        std::thread::sleep(Duration::from_millis(500));
    }
    let (ok, status) = smoke(&["status"], &file, &runs, &[]);
    assert!(ok, "{status}");
    let logs: String = std::fs::read_dir(&runs)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with("slurm-"))
        .map(|e| std::fs::read_to_string(e.path()).unwrap_or_default())
        .collect();
    assert_eq!(
        status.matches(" done ").count(),
        5,
        "{status}\nlogs:\n{logs}"
    );
    let _ = std::fs::remove_dir_all(&dir);
    drop(slurm);
}

#[test]
fn smoke_audit_passes_with_ten_assessable_checks_and_its_table_is_stable() {
    let (runs, _) = smoke_matrix();
    let reports = scratch("reports");
    // `make test` runs the smoke audit without --report-only: a failed check fails
    let (ok, out) = smoke(
        &["audit"],
        &lowres(),
        runs,
        &["--reports", reports.to_str().unwrap()],
    );
    assert!(ok, "the smoke audit failed:\n{out}");
    assert!(reports.join("smoke/audit_lowres.json").exists());
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let a = dustsph::audit::audit(&study, runs).unwrap();
    assert_eq!(a.failed(), 0, "{}", a.table());
    assert!(a.assessable() >= 10, "{}", a.table());
    let assessed = |prefix: &str| {
        a.checks
            .iter()
            .any(|c| c.name.starts_with(prefix) && c.status == dustsph::audit::Status::Pass)
    };
    for kind in [
        "analytic.",
        "star_mass[",
        "unbound[",
        "coupling_rate[",
        "claim",
    ] {
        assert!(assessed(kind), "no passing `{kind}` check:\n{}", a.table());
    }
    // two significant digits: last-bit changes pass, real changes fail
    let mut table = a.rounded_table(2);
    table = table.replace(
        &study.file.display().to_string(),
        "experiments/paper/lowres.yaml",
    );
    insta::assert_snapshot!("smoke_audit_lowres", table);
    let _ = std::fs::remove_dir_all(&reports);
}

#[test]
fn the_audit_from_the_reductions_alone_is_the_audit_from_the_runs_to_the_byte() {
    let (runs, _) = smoke_matrix();
    let dir = scratch("reduced");
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let fresh = dustsph::audit::reduce(&study, runs, Some(&dir)).unwrap();
    assert!(fresh.read_back.is_empty() && fresh.missing.is_empty());
    let a = serde_json::to_string(&dustsph::audit::judge(&study, &fresh).unwrap()).unwrap();
    let files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    // the relaxation and the eight dust runs, one file each
    assert_eq!(files.len(), 9, "{files:?}");
    let bytes: Vec<Vec<u8>> = files.iter().map(|f| std::fs::read(f).unwrap()).collect();
    // no run cache: every run is read back from its reduction
    let empty = scratch("no_runs");
    let back = dustsph::audit::reduce(&study, &empty, Some(&dir)).unwrap();
    assert_eq!(back.read_back.len(), 9, "{:?}", back.read_back);
    let b = serde_json::to_string(&dustsph::audit::judge(&study, &back).unwrap()).unwrap();
    assert_eq!(
        a, b,
        "the audit from the reductions differs from the audit from the runs"
    );
    // measuring again writes the same bytes
    dustsph::audit::reduce(&study, runs, Some(&dir)).unwrap();
    for (f, b0) in files.iter().zip(&bytes) {
        assert_eq!(&std::fs::read(f).unwrap(), b0, "{} changed", f.display());
    }
    // a run neither in the cache nor reduced is named, and its checks are
    // missing from the audit, not passed
    let mm = study
        .runs
        .iter()
        .find(|r| r.label().contains("1 mm"))
        .unwrap();
    std::fs::remove_file(dustsph::audit::reduction::path(&dir, &mm.id, "audit")).unwrap();
    let part = dustsph::audit::reduce(&study, &empty, Some(&dir)).unwrap();
    assert_eq!(part.missing, vec!["1 mm".to_string()]);
    let c = dustsph::audit::judge(&study, &part).unwrap();
    let named: Vec<&str> = c
        .checks
        .iter()
        .map(|k| k.name.as_str())
        .filter(|n| n.contains("[1 mm") && !n.starts_with("analytic."))
        .collect();
    // (the analytic references are evaluated for 1 mm whatever was run)
    assert_eq!(named, vec!["run[1 mm]"], "{}", c.table());
    assert!(matches!(
        c.checks[0].status,
        dustsph::audit::Status::NotAssessable(_)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&empty);
}

/// The fraction of pixels unlike the corner pixel, and the distinct colours.
fn ink(path: &Path) -> (f64, usize) {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    let bg = *img.get_pixel(0, 0);
    let mut colours = std::collections::BTreeSet::new();
    let mut other = 0usize;
    for p in img.pixels() {
        if *p != bg {
            other += 1;
        }
        if colours.len() < 10_000 {
            colours.insert(p.0);
        }
    }
    (
        other as f64 / (img.width() * img.height()) as f64,
        colours.len(),
    )
}

#[test]
fn smoke_report_draws_every_figure_and_renders_in_headless_chromium() {
    let (runs, _) = smoke_matrix();
    // the high-resolution smoke runs are the low-resolution ones (one cache)
    let high = root().join("experiments/paper/highres.yaml");
    let (ok, out) = smoke(&["run"], &high, runs, &["--quiet"]);
    assert!(ok, "{out}");
    assert!(
        summary_lines(&out).iter().all(|l| l.ends_with("cached")),
        "{out}"
    );
    let reports = scratch("report");
    let (ok, out) = dustsph(&[
        "report",
        "--low",
        lowres().to_str().unwrap(),
        "--high",
        high.to_str().unwrap(),
        "--profile",
        "smoke",
        "--runs",
        runs.to_str().unwrap(),
        "--reports",
        reports.to_str().unwrap(),
    ]);
    assert!(ok, "{out}");
    let dir = reports.join("smoke");
    let figs = [
        "fig1_face_on.png",
        "fig2_edge_on.png",
        "fig3_mu_contours.png",
        "fig4_sigma_rho.png",
        "fig5_rho_z_150au.png",
        "fig6_vz_z.png",
        "fig7_migration_vs_size.png",
        "fig8_ts_vs_eq19.png",
    ];
    for f in figs {
        let (frac, colours) = ink(&dir.join(f));
        // a drawn figure: axes, labels and data cover several percent of the
        // canvas in many colours (a blank or one-colour canvas fails)
        assert!(
            frac > 0.03 && colours > 20,
            "{f}: {frac:.3} of the pixels drawn, {colours} colours"
        );
    }
    for f in [
        "fig3_mu_contours.svg",
        "fig4_sigma_rho.svg",
        "fig6_vz_z.svg",
    ] {
        let t = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(
            t.contains("<svg") && t.matches("<polyline").count() + t.matches("<circle").count() > 3,
            "{f}"
        );
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for f in figs {
        assert!(md.contains(f), "report.md lacks {f}");
    }
    assert!(md.contains("## Provenance") && md.contains("## The whole audit"));
    // headless Chromium: the page renders and every image loads
    let chromium = ["chromium", "chromium-browser"]
        .into_iter()
        .find(|c| {
            Command::new(c)
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
        })
        .expect("chromium (make testdeps installs it)");
    let url = format!("file://{}", dir.join("index.html").display());
    let shot = dir.join("screenshot.png");
    let base = [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--hide-scrollbars",
        "--window-size=1300,2400",
    ];
    let o = Command::new(chromium)
        .args(base)
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&url)
        .output()
        .unwrap();
    assert!(
        o.status.success() && shot.exists(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let (frac, colours) = ink(&shot);
    assert!(
        frac > 0.05 && colours > 50,
        "screenshot {frac:.3} drawn, {colours} colours"
    );
    let o = Command::new(chromium)
        .args(base)
        .args(["--virtual-time-budget=10000", "--dump-dom"])
        .arg(&url)
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&o.stdout);
    assert!(
        dom.contains("data-missing-images=\"0\""),
        "images missing in the rendered report: {}",
        dom.lines()
            .find(|l| l.contains("data-missing"))
            .unwrap_or("no marker")
    );
    let _ = std::fs::remove_dir_all(&reports);
}

/// Scale a per-particle dataset of the dust in a snapshot in place.
fn scale_dust_dataset(path: &Path, name: &str, by: [f64; 3]) {
    let f = hdf5::File::open_rw(path).unwrap();
    let d = f.dataset(&format!("PartType3/{name}")).unwrap();
    let mut a: ndarray::Array2<f64> = d.read_2d().unwrap();
    for mut row in a.rows_mut() {
        for c in 0..3 {
            row[c] *= by[c];
        }
    }
    d.write(&a).unwrap();
    // every handle closed, so that the file is flushed before it is sealed
    drop(d);
    drop(f);
    // as a wrong engine would have written it: sealed with its own digest
    // (an unsealed change is refused as corruption, tests/suite/snapshot_io.rs)
    dustsph::io::checksum::seal(path).unwrap();
}

/// The snapshot of the smoke run of `size` nearest `t_yr` after the dust
/// was added, in the cache `runs`.
pub(crate) fn smoke_output(runs: &Path, size: &str, t_yr: f64) -> PathBuf {
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let run = study
        .runs
        .iter()
        .find(|r| r.point.as_deref() == Some(&format!("grain_size = {size}")))
        .unwrap();
    let d = dustsph::pipeline::cache::RunDir::new(runs, &run.id);
    let m = d.manifest().unwrap().unwrap();
    let t0 = m.outputs[0].time_yr;
    let o = m
        .outputs
        .iter()
        .min_by(|a, b| {
            ((a.time_yr - t0) - t_yr)
                .abs()
                .total_cmp(&((b.time_yr - t0) - t_yr).abs())
        })
        .unwrap();
    d.dir.join(&o.file)
}

#[test]
fn the_smoke_audit_fails_when_a_snapshot_says_the_physics_is_wrong() {
    // the same runs with three quantities broken in their snapshots, each
    // as a wrong engine would have written it: the 1 cm grains' realised
    // drag doubled (a drag law twice too strong), the 1 mm grains' vertical
    // velocities reversed (settling upwards), every 10 um grain twice as
    // fast at the end (ejected); each must fail its check and leave the
    // others alone
    let (runs, _) = smoke_matrix();
    let broken = scratch("broken");
    let st = Command::new("cp")
        .args([
            "-r",
            &format!("{}/.", runs.display()),
            broken.to_str().unwrap(),
        ])
        .status()
        .unwrap();
    assert!(st.success());
    scale_dust_dataset(
        &smoke_output(&broken, "1 cm", 400.0),
        "DragAcceleration",
        [2.0; 3],
    );
    scale_dust_dataset(
        &smoke_output(&broken, "1 mm", 400.0),
        "Velocities",
        [1.0, 1.0, -1.0],
    );
    scale_dust_dataset(&smoke_output(&broken, "10 um", 1e9), "Velocities", [2.0; 3]);
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let a = dustsph::audit::audit(&study, &broken).unwrap();
    let status = |name: &str| {
        a.checks
            .iter()
            .find(|c| c.name.starts_with(name))
            .unwrap_or_else(|| panic!("no check {name}:\n{}", a.table()))
            .status
            .clone()
    };
    use dustsph::audit::Status;
    for name in [
        "coupling_rate[1 cm",
        "claim20.vz_vs_z[1 mm]",
        "unbound[worst size]",
    ] {
        assert_eq!(
            status(name),
            Status::Fail,
            "{name} did not fail:\n{}",
            a.table()
        );
    }
    for name in ["coupling_rate[10 cm", "star_mass[10 m"] {
        assert_eq!(status(name), Status::Pass, "{name} failed:\n{}", a.table());
    }
    let _ = std::fs::remove_dir_all(&broken);
}

#[test]
fn a_report_with_no_run_done_or_reduced_finishes_and_says_what_is_missing() {
    // with every run missing the figures have no data: the colour bars'
    // range was infinite and plotters looked for its key points forever
    let (runs, out) = (scratch("empty_cache"), scratch("empty_cache_reports"));
    let mut child = Command::new(bin())
        .args([
            "report",
            "--profile",
            "smoke",
            "--runs",
            runs.to_str().unwrap(),
            "--reports",
            out.to_str().unwrap(),
        ])
        // to a file: a full pipe would block the child
        .stdout(std::fs::File::create(out.join("stdout.txt")).unwrap())
        .stderr(std::fs::File::create(out.join("stderr.txt")).unwrap())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if t0.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap_or_default();
    let text = format!("{}{}", read("stdout.txt"), read("stderr.txt"));
    let _ = std::fs::remove_dir_all(&runs);
    let _ = std::fs::remove_dir_all(&out);
    assert!(
        status.is_some(),
        "dustsph report did not finish in 120 s:\n{text}"
    );
    assert!(text.contains("neither run nor reduced"), "{text}");
}

/// A run whose manifest says another live dustsph process is computing it
/// is refused with what to do, not computed a second time into the same
/// directory (the two would write one run's checkpoints and outputs);
/// `dustsph status` shows it running, not stale.
#[test]
fn a_run_another_live_dustsph_is_computing_is_not_started_twice() {
    use dustsph::pipeline::cache::{self, RunDir, State};
    let runs = scratch("busy");
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let relax = study.runs.iter().find(|r| r.upstream.is_none()).unwrap();
    // a process whose command line names dustsph, as a real run's does
    let mut other = Command::new("bash")
        .args(["-c", "exec -a dustsph-other-run sleep 120"])
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(200));
    let mut m = cache::new_manifest(&study.name, relax);
    m.state = State::Running;
    m.pid = Some(other.id());
    RunDir::new(&runs, &relax.id).write_manifest(&m).unwrap();
    let (st_ok, st) = smoke(&["status"], &lowres(), &runs, &[]);
    let t = Instant::now();
    let (ok, out) = smoke(&["run"], &lowres(), &runs, &["--only", "stage=relax"]);
    let _ = other.kill();
    let _ = other.wait();
    let _ = std::fs::remove_dir_all(&runs);
    assert!(st_ok, "{st}");
    assert!(
        st.lines()
            .any(|l| l.contains(&relax.id) && l.contains("running") && !l.contains("stale")),
        "{st}"
    );
    assert!(!ok, "started a second time:\n{out}");
    assert!(
        out.contains(&format!("already running in process {}", m.pid.unwrap()))
            && out.contains("not started twice")
            && out.contains("resume"),
        "{out}"
    );
    assert!(
        t.elapsed() < Duration::from_secs(30),
        "it computed instead of refusing"
    );
}
