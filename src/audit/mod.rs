//! `dustsph audit`: the runs of a study compared with the analytic
//! references (`crate::analytic`) and with the paper's claims, each
//! comparison a named check with a measured value, an expected value, a
//! tolerance from `reference/tolerances.yaml` (compiled in, so fixed before
//! any run it judges) and a status.
//!
//! A check needs what its claim is about: the paper's particle count
//! (claims on the resolved zone and the peak density), the paper's 8000-yr
//! dust phase (claims on the final state), or a grain size of the study.
//! Where the profile lacks it the check says so ("not assessable at this
//! profile") instead of passing.
//!
//! No check compares the engine with itself: each takes its reference from
//! the disk model or from an SPH estimate the audit makes from the
//! snapshot's raw particles ([`snapshot_data::GasField`]), and each is
//! shown to fail under a mutation of the engine (`reports/mutations.md`,
//! `scripts/mutations.py`). One family of checks per file:
//!
//! - [`verification`]: the analytic references against hand calculations;
//! - [`coupling`]: the drag coupling as the integrator realised it, and
//!   the grains the engine ejected;
//! - [`settling`]: the terminal slip against the gas's own pressure
//!   support and against Garaud's law;
//! - [`drift`]: radial drift against Nakagawa et al. with the gas's
//!   measured eta;
//! - [`claims`]: the paper's claims, from primitives.

pub mod claim_shapes;
pub mod claims;
pub mod coupling;
pub mod disk_state;
pub mod drift;
pub mod reduction;
pub mod settling;
pub mod snapshot_data;
pub mod stats;
pub mod verification;

use crate::analytic::disk_model::{self as dm, PowerLawDisk};
use crate::config::study::{grain_label, RunSpec, Study};
use crate::config::{EosConfig, SetupConfig};
use crate::pipeline::cache::{RunDir, State};
use crate::units;
use reduction::{RelaxedReduction, RunReduction};
use serde::{Deserialize, Serialize};
use snapshot_data::{GasField, GasSample, SnapshotData};
pub use stats::{median, slope_through_origin};
use std::path::Path;

// the tolerances live below every module that reads them (the run
// manifests of `pipeline::cache` record their hash too)
pub use crate::tolerances::{tol, tolerances_sha256, TOLERANCES};

/// A measured value for a table: four decimals, or four significant
/// digits in exponent form when that would hide it (|x| < 1e-3, >= 1e6).
pub fn fmt_measured(x: f64) -> String {
    if x != 0.0 && x.is_finite() && (x.abs() < 1e-3 || x.abs() >= 1e6) {
        format!("{x:.3e}")
    } else {
        format!("{x:.4}")
    }
}

/// Outcome of one check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Within its tolerance.
    Pass,
    /// Outside it.
    Fail,
    /// The profile lacks what the check needs (the reason).
    NotAssessable(String),
}

impl Status {
    fn word(&self) -> String {
        match self {
            Status::Pass => "pass".into(),
            Status::Fail => "FAIL".into(),
            Status::NotAssessable(why) => format!("n/a: {why}"),
        }
    }
}

/// One comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Check {
    /// Name, e.g. `garaud_slope[1 mm, 50-200 AU]`.
    pub name: String,
    /// What it checks, with the paper's claim number where there is one.
    pub what: String,
    /// Measured value.
    pub measured: Option<f64>,
    /// Expected value or interval, in words.
    pub expected: String,
    /// Tolerance name in reference/tolerances.yaml.
    pub tolerance: Option<String>,
    /// Status.
    pub status: Status,
}

pub(crate) fn check(
    name: String,
    what: &str,
    measured: f64,
    expected: String,
    tolerance: &str,
    pass: bool,
) -> Check {
    Check {
        name,
        what: what.into(),
        measured: Some(measured),
        expected,
        tolerance: Some(tolerance.into()),
        status: if pass && measured.is_finite() {
            Status::Pass
        } else {
            Status::Fail
        },
    }
}

/// Not assessable, with the value measured anyway (reported only).
pub(crate) fn reported(name: String, what: &str, why: &str, measured: f64) -> Check {
    Check {
        measured: Some(measured),
        ..not_assessable(name, what, why)
    }
}

pub(crate) fn not_assessable(name: String, what: &str, why: &str) -> Check {
    Check {
        name,
        what: what.into(),
        measured: None,
        expected: String::new(),
        tolerance: None,
        status: Status::NotAssessable(why.into()),
    }
}

/// The checks pooled over every size of a study (judged only when none is
/// missing).
pub const POOLED: [&str; 6] = [
    "claim3.",
    "claim4.epstein_fraction",
    "unbound[",
    "claim17.",
    "drift_peak_st[",
    "claim18.",
];

/// The paper's particle count, below which the resolution claims are not
/// assessed.
pub const PAPER_MIN_GAS: usize = 25_000;
/// The paper's dust phase, yr, below which claims on the final state are not
/// assessed.
pub const PAPER_DUST_YR: f64 = 8000.0;

pub(crate) const AU: f64 = units::AU_CM;
pub(crate) const YR: f64 = units::YEAR_S;

/// The disk model of a study's relaxation (cgs).
pub fn disk_model(study: &Study) -> Option<PowerLawDisk> {
    let relax = study.runs.iter().find(|r| r.upstream.is_none())?;
    let e = &relax.experiment;
    let SetupConfig::Disk {
        r_in,
        r_out,
        sigma_index,
        disk_mass,
        ..
    } = e.setup
    else {
        return None;
    };
    let EosConfig::LocallyIsothermal { c0, q, r0, .. } = e.physics.eos else {
        return None;
    };
    let star = e.physics.star?;
    let l = units::LENGTH_CM;
    Some(PowerLawDisk {
        star_mass: star.mass * units::MASS_G,
        disk_mass: disk_mass * units::MASS_G,
        r_in: r_in * l,
        r_out: r_out * l,
        p: sigma_index,
        c0: c0 * units::velocity_cm_s(),
        q,
        r0: r0 * l,
    })
}

/// The pressure support eta of gas rotating at `v_phi` at (R, z):
/// `(1 - (v_phi / v_K(R, z))^2) / 2`, with `v_K(R, z)^2 = G M R^2 /
/// (R^2 + z^2)^(3/2)` the circular speed that the star's gravity alone
/// gives there (gas above the midplane needs less support to rotate
/// slower).
pub fn eta_of_rotation(model: &PowerLawDisk, r: f64, z: f64, v_phi: f64) -> f64 {
    let vk2 = model.v_kepler(r).powi(2) * (r / (r * r + z * z).sqrt()).powi(3);
    0.5 * (1.0 - v_phi * v_phi / vk2)
}

/// One dust run's snapshots: the first (dust just added), the one nearest
/// 400 yr after, the one that ends the transient, the final, and the list
/// of every output.
pub struct DustRun {
    /// `1 mm`.
    pub label: String,
    /// Grain radius, cm.
    pub size_cm: f64,
    /// Dust just added.
    pub first: SnapshotData,
    /// Nearest 400 yr after.
    pub at400: SnapshotData,
    /// The output nearest [`TRANSIENT_YR`] after the dust was added (a
    /// quarter of the dust phase if that is shorter): where the drift is
    /// measured from, once the grains have lost their initial slip.
    pub after_transient: SnapshotData,
    /// Final.
    pub last: SnapshotData,
    /// Years of dust phase.
    pub dust_yr: f64,
    /// Every output: years after the dust was added, file.
    pub outputs: Vec<(f64, std::path::PathBuf)>,
}

impl DustRun {
    /// Every output's snapshot.
    pub fn load_all(&self) -> Result<Vec<(f64, SnapshotData)>, String> {
        self.outputs
            .iter()
            .map(|(t, p)| Ok((*t, snapshot_data::read(p)?)))
            .collect()
    }
}

/// Years after the dust's addition from which the drift is measured.
pub const TRANSIENT_YR: f64 = 1000.0;

/// One dust run's snapshots from the run cache (None when the run is not
/// done there).
pub fn load_dust_run(run: &RunSpec, runs: &Path) -> Result<Option<DustRun>, String> {
    let d = RunDir::new(runs, &run.id);
    let Some(m) = d.manifest()? else {
        return Ok(None);
    };
    if m.state != State::Done {
        return Ok(None);
    }
    let t0 = m.outputs.first().map_or(0.0, |o| o.time_yr);
    let outputs: Vec<(f64, std::path::PathBuf)> = m
        .outputs
        .iter()
        .map(|o| (o.time_yr - t0, d.dir.join(&o.file)))
        .collect();
    let near = outputs
        .iter()
        .skip(1)
        .min_by(|a, b| (a.0 - 400.0).abs().total_cmp(&(b.0 - 400.0).abs()))
        .ok_or("no outputs")?;
    let last = outputs.last().ok_or("no outputs")?;
    let t_tr = TRANSIENT_YR.min(0.25 * last.0);
    let tr = outputs
        .iter()
        .min_by(|a, b| (a.0 - t_tr).abs().total_cmp(&(b.0 - t_tr).abs()))
        .ok_or("no outputs")?;
    let size = run.experiment.add_dust.as_ref().expect("dust").grains.size;
    Ok(Some(DustRun {
        label: grain_label(size),
        size_cm: size * units::LENGTH_CM,
        first: snapshot_data::read(&outputs[0].1)?,
        at400: snapshot_data::read(&near.1)?,
        after_transient: snapshot_data::read(&tr.1)?,
        last: snapshot_data::read(&last.1)?,
        dust_yr: last.0,
        outputs,
    }))
}

/// The dust runs of a study that are done in the cache, in the study's
/// order.
pub fn load_dust_runs(study: &Study, runs: &Path) -> Result<Vec<DustRun>, String> {
    let mut out = Vec::new();
    for r in study
        .runs
        .iter()
        .filter(|r| r.experiment.add_dust.is_some())
    {
        if let Some(d) = load_dust_run(r, runs)? {
            out.push(d);
        }
    }
    Ok(out)
}

/// The gas at dust grain `i` of a snapshot, sampled by the audit from the
/// gas particles, and the grain's t_s from eq. 19 (Stokes above
/// 9 lambda / 4) with that density and the model's c_s(r).
#[derive(Debug, Clone, Copy)]
pub struct GasAtGrain {
    /// Cylindrical radius, cm.
    pub r: f64,
    /// SPH gas density at the grain, g/cm^3.
    pub rho: f64,
    /// SPH gas velocity at the grain, cm/s.
    pub vel: [f64; 3],
    /// Mass-weighted SPH gas velocity at the grain, cm/s.
    pub vel_mass_weighted: [f64; 3],
    /// The gas's hydrodynamic acceleration at the grain, cm/s^2.
    pub acc_hydro: [f64; 3],
    /// Mean gas smoothing length there, cm.
    pub h: f64,
    /// Analytic stopping time there (eq. 19, or Stokes with the drag
    /// coefficient of the grain's Reynolds number), s.
    pub t_s: f64,
    /// The grain's Reynolds number, from its slip through that gas.
    pub reynolds: f64,
    /// Whether that is the Epstein regime.
    pub epstein: bool,
}

/// [`GasAtGrain`] of grain `i` of `snap`, with `field` over its gas (the
/// mean free path of H2, eq. 18, at the gas density there).
pub fn gas_at_grain(
    model: &PowerLawDisk,
    snap: &SnapshotData,
    field: &GasField,
    i: usize,
) -> GasAtGrain {
    let r = snap.dust.r(i);
    let GasSample {
        rho,
        vel,
        vel_mass_weighted,
        acc_hydro,
        h,
    } = field.sample(snap.dust.pos[i]);
    let c_s = model.sound_speed(r);
    let (s, rho_s) = (snap.dust.grain_size[i], snap.dust.grain_density[i]);
    let lambda = dm::mean_free_path(rho, dm::MU_H2, dm::SIGMA_H2_CM2);
    let dv = (0..3)
        .map(|c| (snap.dust.vel[i][c] - vel[c]).powi(2))
        .sum::<f64>()
        .sqrt();
    let epstein = s < 2.25 * lambda;
    let (t_s, reynolds) = dm::t_stop_moving(s, rho_s, rho, c_s, lambda, dv);
    GasAtGrain {
        r,
        rho,
        vel,
        vel_mass_weighted,
        acc_hydro,
        h,
        t_s,
        reynolds,
        epstein,
    }
}

/// [`GasAtGrain`] of every grain of `snap` (in parallel, in grain order).
pub fn gas_at_grains(model: &PowerLawDisk, snap: &SnapshotData) -> Vec<GasAtGrain> {
    use rayon::prelude::*;
    let field = GasField::new(&snap.gas);
    (0..snap.dust.len())
        .into_par_iter()
        .map(|i| gas_at_grain(model, snap, &field, i))
        .collect()
}

/// What every family of checks reads: the reductions of a study's runs.
pub struct Context<'a> {
    /// Its disk model.
    pub model: &'a PowerLawDisk,
    /// Its dust runs that are reduced, in the study's order.
    pub runs: &'a [RunReduction],
    /// The relaxed gas.
    pub relaxed: &'a RelaxedReduction,
    /// At least the paper's particle count.
    pub paper_n: bool,
    /// The high-resolution study.
    pub high: bool,
}

/// Inner edge of the disk the paper trusts (claim 5: resolved outside
/// 6 AU at high and 20-40 AU at low resolution), cm.
pub fn r_trust(high: bool) -> f64 {
    (if high { 6.0 } else { 40.0 }) * AU
}

impl Context<'_> {
    /// [`r_trust`] of the study.
    pub fn r_trust(&self) -> f64 {
        r_trust(self.high)
    }
    /// The trusted zone in words.
    pub fn zone(&self) -> &'static str {
        if self.high {
            "6-300 AU"
        } else {
            "40-300 AU"
        }
    }
}

/// The audit of one study.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Audit {
    /// The study file.
    pub file: String,
    /// Profile.
    pub profile: Option<String>,
    /// SHA-256 of the tolerances file it was judged with.
    #[serde(default)]
    pub tolerances_sha256: String,
    /// The runs whose manifests record another tolerances file: the
    /// tolerances changed after the runs they judge (the report flags it).
    #[serde(default)]
    pub tolerances_changed_after: Vec<String>,
    /// Checks.
    pub checks: Vec<Check>,
    /// The coupling as realised, per size and (R, z) bin (Fig. 8).
    #[serde(default)]
    pub coupling: Vec<coupling::CouplingRow>,
    /// The terminal slip's slopes, per size and R bin.
    #[serde(default)]
    pub settling: Vec<settling::SettlingRow>,
    /// The drift per size and band, measured and expected.
    #[serde(default)]
    pub drift: Vec<drift::DriftRow>,
}

impl Audit {
    /// Write `<dir>/audit_<study file stem>.json` (atomic); its path.
    pub fn write_json(&self, study: &Study, dir: &Path) -> Result<std::path::PathBuf, String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let stem = study
            .file
            .file_stem()
            .map_or_else(|| "audit".into(), |s| s.to_string_lossy().into_owned());
        let path = dir.join(format!("audit_{stem}.json"));
        let json = serde_json::to_string_pretty(self).map_err(|e| e.to_string())?;
        crate::io::atomic::write_bytes(&path, json.as_bytes())?;
        Ok(path)
    }

    /// Failed checks.
    pub fn failed(&self) -> usize {
        self.checks
            .iter()
            .filter(|c| c.status == Status::Fail)
            .count()
    }
    /// Assessable checks.
    pub fn assessable(&self) -> usize {
        self.checks
            .iter()
            .filter(|c| !matches!(c.status, Status::NotAssessable(_)))
            .count()
    }

    /// The table: check, measured, expected, tolerance, status.
    pub fn table(&self) -> String {
        let mut s = format!(
            "audit of {} (profile {}): {} checks, {} assessable, {} failed\n",
            self.file,
            self.profile.as_deref().unwrap_or("none"),
            self.checks.len(),
            self.assessable(),
            self.failed()
        );
        if !self.tolerances_changed_after.is_empty() {
            s.push_str(&format!(
                "WARNING: reference/tolerances.yaml changed after these runs were made: {}\n",
                self.tolerances_changed_after.join(", ")
            ));
        }
        s.push_str(&format!(
            "{:<44} {:>12}  {:<34} {:<28} {}\n",
            "check", "measured", "expected", "tolerance", "status"
        ));
        for c in &self.checks {
            s.push_str(&format!(
                "{:<44} {:>12}  {:<34} {:<28} {}\n",
                c.name,
                c.measured.map_or("-".into(), fmt_measured),
                c.expected,
                c.tolerance.as_deref().unwrap_or("-"),
                c.status.word()
            ));
        }
        s
    }

    /// The measurement tables behind the coupling, settling and drift
    /// checks, as Markdown.
    pub fn tables_markdown(&self) -> String {
        let f = |x: f64| {
            if x.is_finite() {
                format!("{x:.3}")
            } else {
                "-".into()
            }
        };
        let mut s = format!(
            "### {} (profile {})\n\n",
            self.file,
            self.profile.as_deref().unwrap_or("none")
        );
        s.push_str("**The coupling as realised** (realised drag rate / eq. 19's at the audit's SPH gas density; t_s in yr):\n\n| size | R [AU] | \\|z\\|/H | grains | rate ratio | 95% interval | t_s eq. 19, SPH density | t_s measured | t_s eq. 19, model density |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for r in &self.coupling {
            s.push_str(&format!(
                "| {} | {:.0}-{:.0} | {:.0}-{:.0} | {} | {} | [{}, {}] | {:.3e} | {:.3e} | {:.3e} |\n",
                r.size, r.r_au.0, r.r_au.1, r.z_over_h.0, r.z_over_h.1, r.n,
                f(r.rate_ratio), f(r.rate_ratio_lo), f(r.rate_ratio_hi),
                r.t_s_sph_yr, r.t_s_measured_yr, r.t_s_model_yr
            ));
        }
        s.push_str("\n**Settling** (LAD slope of the vertical slip on -t_s a_z, the gas's own support; on Garaud's -z Omega^2 t_s where h < H):\n\n| size | R [AU] | grains | vs support | 95% interval | grains with h < H | vs Garaud | 95% interval |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for r in &self.settling {
            s.push_str(&format!(
                "| {} | {:.0}-{:.0} | {} | {} | [{}, {}] | {} | {} | [{}, {}] |\n",
                r.size,
                r.r_au.0,
                r.r_au.1,
                r.n,
                f(r.support.0),
                f(r.support.1),
                f(r.support.2),
                r.n_resolved,
                f(r.garaud.0),
                f(r.garaud.1),
                f(r.garaud.2)
            ));
        }
        s.push_str("\n**Drift** (dust - gas median radial velocity after the transient, m/s; Nakagawa with each grain's St and the gas's measured eta, and with the model's eta):\n\n| size | band [AU] | grains | St | measured | error | expected, measured eta | expected, model eta | eta_gas / eta_model |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for r in &self.drift {
            s.push_str(&format!(
                "| {} | {:.0}-{:.0} | {} | {} | {} | {} | {} | {} | {} |\n",
                r.size,
                r.band_au.0,
                r.band_au.1,
                r.n,
                f(r.st),
                f(r.measured / 100.0),
                f(r.error / 100.0),
                f(r.expected / 100.0),
                f(r.expected_model_eta / 100.0),
                f(r.eta_ratio)
            ));
        }
        s.push('\n');
        s
    }

    /// The table with each value rounded to `digits` significant digits
    /// (insta snapshots: last-bit changes pass, real changes fail).
    pub fn rounded_table(&self, digits: usize) -> String {
        let mut a = self.clone();
        for c in &mut a.checks {
            c.measured = c.measured.map(|m| {
                if m == 0.0 || !m.is_finite() {
                    m
                } else {
                    format!("{m:.*e}", digits.saturating_sub(1))
                        .parse()
                        .unwrap_or(m)
                }
            });
        }
        a.table()
    }
}

/// Radial bands of the drift check, AU.
pub const DRIFT_BANDS: [(f64, f64); 2] = [(20.0, 60.0), (80.0, 150.0)];
/// Radial range of the settling and coupling checks, AU.
pub const DISK_RANGE: (f64, f64) = (50.0, 200.0);

/// A study's reductions: each run measured from the run cache where it is
/// done there, else read back from the reductions directory.
pub struct StudyReduction {
    /// The relaxed gas (None when the relaxation is neither done nor
    /// reduced: then no dust run is either, and nothing is judged).
    pub relaxed: Option<RelaxedReduction>,
    /// The dust runs, in the study's order.
    pub runs: Vec<RunReduction>,
    /// The dust runs neither done nor reduced: label.
    pub missing: Vec<String>,
    /// The runs read back from reductions rather than measured: label.
    pub read_back: Vec<String>,
    /// Of those, the ones read from the reduction of an earlier engine's run
    /// of the same config (renamed by a `RESULTS_VERSION` since, not yet
    /// run again): label.
    pub earlier_engine: Vec<String>,
}

/// A run's reduction from `dir`, if there is one of this layout for it.
fn read_reduction<T: serde::de::DeserializeOwned>(
    dir: Option<&Path>,
    id: &str,
) -> Result<Option<T>, String> {
    let Some(dir) = dir else { return Ok(None) };
    let p = reduction::path(dir, id, "audit");
    if !p.exists() {
        return Ok(None);
    }
    let v = reduction::version_of(&p)?;
    if v != reduction::REDUCTION_VERSION {
        return Err(format!(
            "{}: reduction version {v}, this build reads {}: remake it from the runs",
            p.display(),
            reduction::REDUCTION_VERSION
        ));
    }
    reduction::read_gz(&p).map(Some)
}

/// The reductions of a study: each run that is done in `runs` is measured
/// (and written to `dir` when given); the others are read from `dir`.
pub fn reduce(study: &Study, runs: &Path, dir: Option<&Path>) -> Result<StudyReduction, String> {
    let model = disk_model(study)
        .ok_or("the study's first stage is not a disk with a locally isothermal EOS and a star")?;
    let high = study.name.contains("high");
    let relax = study
        .runs
        .iter()
        .find(|r| r.upstream.is_none())
        .ok_or("no relaxation run")?;
    let mut read_back = Vec::new();
    let mut earlier_engine = Vec::new();
    let done = |id: &str| -> Result<Option<crate::pipeline::cache::Manifest>, String> {
        Ok(RunDir::new(runs, id)
            .manifest()?
            .filter(|m| m.state == State::Done))
    };
    let relaxed: Option<RelaxedReduction> = match done(&relax.id)? {
        Some(m) => {
            let snap = snapshot_data::read(&RunDir::new(runs, &relax.id).dir.join("final.h5"))?;
            let r = reduction::through_encoding(&reduction::measure_relaxed(&model, &snap, m))?;
            if let Some(dir) = dir {
                reduction::write_gz(&reduction::path(dir, &relax.id, "audit"), &r)?;
            }
            Some(r)
        }
        None => {
            let (r, earlier) = read_reduction_or_earlier(dir, study, relax)?;
            if r.is_some() {
                read_back.push(relax.label());
            }
            if earlier {
                earlier_engine.push(relax.label());
            }
            r
        }
    };
    let (mut out, mut missing) = (Vec::new(), Vec::new());
    for r in study
        .runs
        .iter()
        .filter(|r| r.experiment.add_dust.is_some())
    {
        let label = grain_label(r.experiment.add_dust.as_ref().expect("dust").grains.size);
        match (done(&r.id)?, load_dust_run(r, runs)?) {
            (Some(m), Some(d)) => {
                let red = reduction::through_encoding(&reduction::measure_run(
                    &model,
                    &d,
                    m,
                    r_trust(high),
                )?)?;
                if let Some(dir) = dir {
                    reduction::write_gz(&reduction::path(dir, &r.id, "audit"), &red)?;
                }
                out.push(red);
            }
            _ => match read_reduction_or_earlier::<RunReduction>(dir, study, r)? {
                (Some(red), earlier) => {
                    read_back.push(r.label());
                    if earlier {
                        earlier_engine.push(r.label());
                    }
                    out.push(red);
                }
                (None, _) => missing.push(label),
            },
        }
    }
    Ok(StudyReduction {
        relaxed,
        runs: out,
        missing,
        read_back,
        earlier_engine,
    })
}

/// Run `r`'s reduction from `dir`, or, where `dir` has none of its own, the
/// reduction of the same run by an earlier engine
/// ([`reduction::earlier_engine_id`]; then `true`).
fn read_reduction_or_earlier<T: serde::de::DeserializeOwned>(
    dir: Option<&Path>,
    study: &Study,
    r: &crate::config::study::RunSpec,
) -> Result<(Option<T>, bool), String> {
    if let Some(v) = read_reduction(dir, &r.id)? {
        return Ok((Some(v), false));
    }
    match dir
        .map(|d| reduction::earlier_engine_id(d, study, r))
        .transpose()?
    {
        Some(Some(id)) => Ok((read_reduction(dir, &id)?, true)),
        _ => Ok((None, false)),
    }
}

/// Compute every check of a study whose runs are done in `runs`.
pub fn audit(study: &Study, runs: &Path) -> Result<Audit, String> {
    judge(study, &reduce(study, runs, None)?)
}

/// Every check of a study from its reductions.
pub fn judge(study: &Study, red: &StudyReduction) -> Result<Audit, String> {
    let model = disk_model(study)
        .ok_or("the study's first stage is not a disk with a locally isothermal EOS and a star")?;
    let relax = study
        .runs
        .iter()
        .find(|r| r.upstream.is_none())
        .ok_or("no relaxation run")?;
    let n_gas = match relax.experiment.setup {
        SetupConfig::Disk { n_gas, .. } => n_gas,
        _ => 0,
    };
    let mut checks: Vec<Check> = red
        .missing
        .iter()
        .map(|l| {
            not_assessable(
                format!("run[{l}]"),
                "the dust run of this size",
                "neither done in the run cache nor reduced: its checks are missing from this audit",
            )
        })
        .collect();
    let Some(relaxed) = &red.relaxed else {
        checks.insert(
            0,
            not_assessable(
                "run[relax]".into(),
                "the relaxed gas disk",
                "neither done in the run cache nor reduced: nothing of this study is judged",
            ),
        );
        return Ok(Audit {
            file: study.file.display().to_string(),
            profile: study.profile.clone(),
            tolerances_sha256: tolerances_sha256(),
            tolerances_changed_after: Vec::new(),
            checks,
            coupling: Vec::new(),
            settling: Vec::new(),
            drift: Vec::new(),
        });
    };
    let cx = Context {
        model: &model,
        runs: &red.runs,
        relaxed,
        paper_n: n_gas >= PAPER_MIN_GAS,
        high: study.name.contains("high"),
    };
    checks.extend(verification::checks(&cx));
    let (coupling_checks, coupling_rows) = coupling::checks(&cx);
    checks.extend(coupling_checks);
    let (settling_checks, settling_rows) = settling::checks(&cx);
    checks.extend(settling_checks);
    let (drift_checks, drift_rows) = drift::checks(&cx);
    checks.extend(drift_checks);
    checks.extend(claims::checks(&cx));
    // a check pooled over the sizes (a maximum, a fraction, a peak) is not
    // judged on a matrix with sizes missing: its value is reported
    if !red.missing.is_empty() {
        let why = format!(
            "pooled over the study's sizes, and {} of them are missing ({})",
            red.missing.len(),
            red.missing.join(", ")
        );
        for c in &mut checks {
            if POOLED.iter().any(|p| c.name.starts_with(p))
                && !matches!(c.status, Status::NotAssessable(_))
            {
                c.status = Status::NotAssessable(why.clone());
            }
        }
    }
    // pre-registration: the tolerances each run was made under
    let now = tolerances_sha256();
    let mut changed = Vec::new();
    let manifests = std::iter::once(&relaxed.manifest).chain(red.runs.iter().map(|r| &r.manifest));
    for m in manifests {
        if m.tolerances_sha256.as_deref().is_some_and(|h| h != now) {
            changed.push(match &m.point {
                Some(p) => format!("{}[{p}]", m.stage),
                None => m.stage.clone(),
            });
        }
    }
    Ok(Audit {
        file: study.file.display().to_string(),
        profile: study.profile.clone(),
        tolerances_sha256: now,
        tolerances_changed_after: changed,
        checks,
        coupling: coupling_rows,
        settling: settling_rows,
        drift: drift_rows,
    })
}
