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

pub mod snapshot_data;

use crate::analytic::disk_model::{self as dm, PowerLawDisk};
use crate::analytic::{drift, settling};
use crate::config::study::{grain_label, Study};
use crate::config::{EosConfig, SetupConfig};
use crate::pipeline::cache::RunDir;
use crate::units;
use serde::{Deserialize, Serialize};
use snapshot_data::{GasField, SnapshotData};
use std::collections::BTreeMap;
use std::path::Path;

/// The tolerances file, compiled in.
pub const TOLERANCES: &str = include_str!("../../reference/tolerances.yaml");

#[derive(Debug, Deserialize)]
struct Tol {
    value: f64,
    #[allow(dead_code)]
    source: String,
    #[allow(dead_code)]
    reason: String,
}

/// A tolerance by name (panics if missing: a programming error caught by
/// the test suite).
pub fn tol(name: &str) -> f64 {
    let t: BTreeMap<String, Tol> = serde_saphyr::from_str(TOLERANCES).expect("tolerances parse");
    t.get(name)
        .unwrap_or_else(|| panic!("tolerance `{name}` missing from reference/tolerances.yaml"))
        .value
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

fn check(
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
fn reported(name: String, what: &str, why: &str, measured: f64) -> Check {
    Check {
        measured: Some(measured),
        ..not_assessable(name, what, why)
    }
}

fn not_assessable(name: String, what: &str, why: &str) -> Check {
    Check {
        name,
        what: what.into(),
        measured: None,
        expected: String::new(),
        tolerance: None,
        status: Status::NotAssessable(why.into()),
    }
}

/// The paper's particle count, below which the resolution claims are not
/// assessed.
pub const PAPER_MIN_GAS: usize = 25_000;
/// The paper's dust phase, yr, below which claims on the final state are not
/// assessed.
pub const PAPER_DUST_YR: f64 = 8000.0;

const AU: f64 = units::AU_CM;
const YR: f64 = units::YEAR_S;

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

/// The gas's pressure support eta in [lo, hi) AU from its rotation,
/// `eta = (1 - (v_phi / v_K)^2) / 2` (median over the gas particles there).
pub fn measured_eta(model: &PowerLawDisk, gas: &snapshot_data::PhaseData, lo: f64, hi: f64) -> f64 {
    let v: Vec<f64> = (0..gas.len())
        .filter(|&i| gas.r(i) >= lo * AU && gas.r(i) < hi * AU)
        .map(|i| {
            let r = gas.r(i);
            let [x, y, _] = gas.pos[i];
            let [u, w, _] = gas.vel[i];
            let v_phi = (x * w - y * u) / r;
            0.5 * (1.0 - (v_phi / model.v_kepler(r)).powi(2))
        })
        .collect();
    if v.is_empty() {
        return f64::NAN;
    }
    median(v)
}

/// One dust run's snapshots: the first (dust just added), the one nearest
/// 400 yr after, the final, and the list of every output.
pub struct DustRun {
    /// `1 mm`.
    pub label: String,
    /// Grain radius, cm.
    pub size_cm: f64,
    /// Dust just added.
    pub first: SnapshotData,
    /// Nearest 400 yr after.
    pub at400: SnapshotData,
    /// Final.
    pub last: SnapshotData,
    /// Years of dust phase.
    pub dust_yr: f64,
    /// Every output: years after the dust was added, file.
    pub outputs: Vec<(f64, std::path::PathBuf)>,
}

impl DustRun {
    /// Mean radial displacement rate (cm/s) of the dust minus the gas, with
    /// its standard error, for the particles that start in [lo, hi) AU,
    /// from the dust's addition to the end (particles tracked by id). A
    /// particle the star accreted counts as having reached r = 0 at the end
    /// (a lower bound on its drift): left out, the fastest drifters of a
    /// band would vanish from its mean.
    pub fn drift_slip(&self, lo: f64, hi: f64) -> (f64, f64) {
        let dt = (self.last.time_yr - self.first.time_yr) * YR;
        let rate = |a: &snapshot_data::PhaseData, b: &snapshot_data::PhaseData| {
            let r_end: BTreeMap<u64, f64> = (0..b.len()).map(|i| (b.id[i], b.r(i))).collect();
            let v: Vec<f64> = (0..a.len())
                .filter_map(|i| {
                    let r0 = a.r(i);
                    let r1 = r_end.get(&a.id[i]).copied().unwrap_or(0.0);
                    (r0 >= lo * AU && r0 < hi * AU).then(|| (r1 - r0) / dt)
                })
                .collect();
            let n = v.len().max(2) as f64;
            let mean = v.iter().sum::<f64>() / n;
            let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
            (mean, var / n)
        };
        let (md, vd) = rate(&self.first.dust, &self.last.dust);
        let (mg, vg) = rate(&self.first.gas, &self.last.gas);
        (md - mg, (vd + vg).sqrt())
    }

    /// Every output's snapshot.
    pub fn load_all(&self) -> Result<Vec<(f64, SnapshotData)>, String> {
        self.outputs
            .iter()
            .map(|(t, p)| Ok((*t, snapshot_data::read(p)?)))
            .collect()
    }
}

/// The dust runs of a study, in the study's order.
pub fn load_dust_runs(study: &Study, runs: &Path) -> Result<Vec<DustRun>, String> {
    let mut out = Vec::new();
    for r in study
        .runs
        .iter()
        .filter(|r| r.experiment.add_dust.is_some())
    {
        let d = RunDir::new(runs, &r.id);
        let m = d.manifest()?.ok_or_else(|| {
            format!(
                "run {} ({}) has no manifest in {}",
                r.id,
                r.label(),
                runs.display()
            )
        })?;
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
        let size = r.experiment.add_dust.expect("dust").grains.size;
        out.push(DustRun {
            label: grain_label(size),
            size_cm: size * units::LENGTH_CM,
            first: snapshot_data::read(&outputs[0].1)?,
            at400: snapshot_data::read(&near.1)?,
            last: snapshot_data::read(&last.1)?,
            dust_yr: last.0,
            outputs,
        });
    }
    Ok(out)
}

/// Median of a list (NaN when empty).
fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The gas at dust grain `i` of a snapshot: its SPH density and velocity
/// there, and the grain's t_s from eq. 19 (Stokes above 9 lambda / 4) with
/// that density and the model's c_s(r).
pub struct GasAtGrain {
    /// Cylindrical radius, cm.
    pub r: f64,
    /// SPH gas density at the grain, g/cm^3.
    pub rho: f64,
    /// SPH gas velocity at the grain, cm/s.
    pub vel: [f64; 3],
    /// Analytic stopping time there, s.
    pub t_s: f64,
}

/// [`GasAtGrain`] of grain `i` of `snap`, with `field` over its gas.
pub fn gas_at_grain(
    model: &PowerLawDisk,
    snap: &SnapshotData,
    field: &GasField,
    i: usize,
) -> GasAtGrain {
    let r = snap.dust.r(i);
    let (rho, vel) = field.at(snap.dust.pos[i]);
    let (t_s, _) = dm::t_stop_h2(
        snap.dust.grain_size[i],
        snap.dust.grain_density[i],
        rho,
        model.sound_speed(r),
    );
    GasAtGrain { r, rho, vel, t_s }
}

/// Least-squares slope through the origin of y on x with its 95%
/// confidence half-width (Student t, n - 1 degrees of freedom).
pub fn slope_through_origin(x: &[f64], y: &[f64]) -> (f64, f64) {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    let n = x.len();
    if n < 3 {
        return (f64::NAN, f64::NAN);
    }
    let sxx: f64 = x.iter().map(|a| a * a).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| a * b).sum();
    let b = sxy / sxx;
    let rss: f64 = x.iter().zip(y).map(|(a, c)| (c - b * a).powi(2)).sum();
    let se = (rss / (n as f64 - 1.0) / sxx).sqrt();
    let t = StudentsT::new(0.0, 1.0, n as f64 - 1.0)
        .map(|d| d.inverse_cdf(0.975))
        .unwrap_or(2.0);
    (b, t * se)
}

/// The audit of one study.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Audit {
    /// The study file.
    pub file: String,
    /// Profile.
    pub profile: Option<String>,
    /// Checks.
    pub checks: Vec<Check>,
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
        s.push_str(&format!(
            "{:<44} {:>12}  {:<34} {:<28} {}\n",
            "check", "measured", "expected", "tolerance", "status"
        ));
        for c in &self.checks {
            s.push_str(&format!(
                "{:<44} {:>12}  {:<34} {:<28} {}\n",
                c.name,
                c.measured.map_or("-".into(), |m| format!("{m:.4}")),
                c.expected,
                c.tolerance.as_deref().unwrap_or("-"),
                c.status.word()
            ));
        }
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
/// Radial range of the Garaud and t_s checks, AU.
pub const DISK_RANGE: (f64, f64) = (50.0, 200.0);

/// Compute every check of a study whose runs are done in `runs`.
pub fn audit(study: &Study, runs: &Path) -> Result<Audit, String> {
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
    let paper_n = n_gas >= PAPER_MIN_GAS;
    let dust = load_dust_runs(study, runs)?;
    let relaxed = snapshot_data::read(&RunDir::new(runs, &relax.id).dir.join("final.h5"))?;
    let mut checks = Vec::new();

    // ---- the analytic references themselves ----
    {
        let r = 100.0 * AU;
        let ts = dm::t_epstein(0.1, 1.0, model.rho(r, 0.0), model.sound_speed(r));
        // hand calculation in cgs: tests/suite/analytic_disk.rs
        let hand = if (model.p - 1.5).abs() < 1e-12 && (model.q - 0.375).abs() < 1e-12 {
            Some(2.958_254_736e9)
        } else {
            None
        };
        checks.push(match hand {
            Some(h) => check(
                "analytic.t_s_epstein[1 mm, 100 AU]".into(),
                "eq. 19 at the disk model's midplane vs a hand calculation in cgs",
                ts / h,
                "1 (2.958e9 s)".into(),
                "analytic_hand_calculation",
                (ts / h - 1.0).abs() < tol("analytic_hand_calculation"),
            ),
            None => not_assessable(
                "analytic.t_s_epstein[1 mm, 100 AU]".into(),
                "eq. 19 vs a hand calculation",
                "the hand value is for the paper's disk",
            ),
        });
        // settling: the closed form against its own ODE (central difference)
        let (om, tsn) = (1.0, 2.0); // mu = 0.5, the 1-10 cm regime
        let dt = 1e-4;
        let z = |t: f64| settling::height(t, 1.0, om, tsn);
        let t = 2.3;
        let resid = (z(t + dt) - 2.0 * z(t) + z(t - dt)) / (dt * dt)
            + (z(t + dt) - z(t - dt)) / (2.0 * dt) / tsn
            + om * om * z(t);
        checks.push(check(
            "analytic.settling_ode_residual[mu 0.5]".into(),
            "damped vertical oscillation solves z'' + z'/t_s + Omega^2 z = 0",
            resid.abs(),
            "0".into(),
            "audit_ode_residual",
            resid.abs() < tol("audit_ode_residual"),
        ));
        let eta = model.eta(r);
        let vk = model.v_kepler(r);
        let peak = drift::v_drift(1.0, eta, vk) / (-eta * vk);
        checks.push(check(
            "analytic.drift_peak[St 1]".into(),
            "Nakagawa/Weidenschilling drift at St = 1 is -eta v_K",
            peak,
            "1".into(),
            "analytic_hand_calculation",
            (peak - 1.0).abs() < tol("analytic_hand_calculation"),
        ));
    }

    // ---- per dust run: t_s in the disk, Garaud's law ----
    let (r_lo, r_hi) = (DISK_RANGE.0 * AU, DISK_RANGE.1 * AU);
    for d in &dust {
        let label = grain_label(d.size_cm / units::LENGTH_CM);
        // grains the engine has ejected (positive energy about the star) at
        // the end, and those the star accreted (physics: reported)
        {
            let last = &d.last;
            let m_star = model.star_mass + last.accreted_g;
            let n0 = d.first.dust.len().max(1) as f64;
            let unbound = last.dust.unbound(m_star) as f64 / n0;
            checks.push(check(
                format!("unbound[{label}]"),
                "dust particles with positive energy about the star at the end of the dust phase, over those added",
                unbound,
                format!("< {}", tol("audit_unbound_fraction")),
                "audit_unbound_fraction",
                unbound <= tol("audit_unbound_fraction"),
            ));
            let accreted = (d.first.dust.len() - last.dust.len()) as f64 / n0;
            checks.push(reported(
                format!("accreted[{label}]"),
                "dust particles accreted by the star by the end of the dust phase, over those added (physics: not a check)",
                "drift through the inner disk onto the star",
                accreted,
            ));
        }
        let snap = &d.first;
        let field = GasField::new(&snap.gas);
        let mut ratios = Vec::new();
        for i in 0..snap.dust.len() {
            let g = gas_at_grain(&model, snap, &field, i);
            if g.r >= r_lo && g.r <= r_hi {
                ratios.push(snap.dust.stopping_time[i] / g.t_s);
            }
        }
        let med = median(ratios);
        checks.push(check(
            format!("t_s_in_disk[{label}]"),
            "drag law's t_s as the code evaluates it, at the dust added, vs eq. 19 (or Stokes) from the SPH gas density at the grain and c_s(r), 50-200 AU, median ratio",
            med,
            "1".into(),
            "audit_ts_in_disk",
            (med - 1.0).abs() < tol("audit_ts_in_disk"),
        ));
        // Garaud: slip v_z (dust - gas at the grain) vs -z Omega^2 t_s, for
        // grains in the terminal regime (Omega t_s < 0.5)
        let s400 = &d.at400;
        let f400 = GasField::new(&s400.gas);
        let (mut x, mut y, mut xd, mut yd) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for i in 0..s400.dust.len() {
            let g = gas_at_grain(&model, s400, &f400, i);
            if g.r < r_lo || g.r > r_hi {
                continue;
            }
            let z = s400.dust.pos[i][2];
            let om = model.omega(g.r);
            // claim 20: v_z against z itself
            xd.push(z / AU);
            yd.push(s400.dust.vel[i][2] / 1e5);
            if om * g.t_s < 0.5 {
                x.push(settling::terminal_vz(z, om, g.t_s) / 1e5);
                y.push((s400.dust.vel[i][2] - g.vel[2]) / 1e5);
            }
        }
        let t400 = s400.time_yr - d.first.time_yr;
        let garaud_size = [0.1, 0.01].iter().any(|s| (d.size_cm - s).abs() < 1e-9);
        let oscillating = [1.0, 10.0].iter().any(|s| (d.size_cm - s).abs() < 1e-9);
        if oscillating {
            checks.push(not_assessable(
                format!("garaud_slope[{label}, 50-200 AU]"),
                "Garaud's terminal settling",
                "Omega t_s > 1 here: the damped-oscillation regime, no terminal velocity to compare",
            ));
        } else if !garaud_size {
            // the slip of 1 m-10 m (no drag) and 1-10 um (slip below the
            // gas noise) is not a test of eq. 22
        } else if x.len() >= 30 {
            let (b, ci) = slope_through_origin(&x, &y);
            checks.push(Check {
                expected: format!("1 +- tol, 95% CI +-{ci:.2} ({} grains, t+{t400:.0} yr)", x.len()),
                ..check(
                    format!("garaud_slope[{label}, 50-200 AU]"),
                    "slip v_z vs Garaud's -z Omega^2 t_s (eq. 22, t_s from the simulation's gas), grains with Omega t_s < 0.5",
                    b,
                    String::new(),
                    "audit_garaud_slope",
                    // the 95% interval overlaps 1 +- tolerance
                    (b - 1.0).abs() < tol("audit_garaud_slope") + ci,
                )
            });
        } else {
            checks.push(not_assessable(
                format!("garaud_slope[{label}, 50-200 AU]"),
                "Garaud's terminal settling",
                "fewer than 30 grains with Omega t_s < 0.5 in 50-200 AU (not the terminal regime)",
            ));
        }
        if (d.size_cm - 0.01).abs() < 1e-9 {
            let (b, _) = crate::audit::slope_through_origin(&xd, &yd);
            checks.push(reported(
                format!("claim20.vz_vs_z[{label}]"),
                "claim 20 for 100 um: the paper finds it weaker or noisier",
                "the paper itself does not claim a clear v_z ∝ -z for 100 um (reported only)",
                b,
            ));
        }
        if (d.size_cm - 0.1).abs() < 1e-9 {
            let (b, ci) = crate::audit::slope_through_origin(&xd, &yd);
            checks.push(Check {
                expected: format!("< 0, CI excludes 0 (+-{ci:.2e})"),
                ..check(
                    format!("claim20.vz_vs_z[{label}]"),
                    "claim 20: v_z ∝ -z at ~400 yr, slope of v_z [km/s] on z [AU] in 50-200 AU",
                    b,
                    String::new(),
                    "audit_claim20_significance",
                    b < 0.0 && b.abs() > ci * tol("audit_claim20_significance"),
                )
            });
        }
    }

    // ---- claims 3, 4, 6, 7: regimes, Reynolds numbers, h, mu ----
    // over the disk the paper trusts (claim 5: resolved outside 6 AU at high
    // and 20-40 AU at low resolution) out to its edge
    let high = study.name.contains("high");
    let r_trust = if high { 6.0 } else { 40.0 } * AU;
    let trusted = |p: &snapshot_data::PhaseData, i: usize| {
        let r = p.r(i);
        r >= r_trust && r <= 300.0 * AU
    };
    let zone = if high { "6-300 AU" } else { "40-300 AU" };
    let max_over = |f: &dyn Fn(&snapshot_data::PhaseData, usize) -> f64, all: bool| {
        dust.iter()
            .flat_map(|d| {
                let p = &d.last.dust;
                (0..p.len())
                    .filter(move |&i| all || trusted(p, i))
                    .map(move |i| f(p, i))
            })
            .fold(0.0f64, f64::max)
    };
    let re_max = max_over(&|p, i| p.reynolds[i], false);
    let re_all = max_over(&|p, i| p.reynolds[i], true);
    checks.push(Check {
        expected: format!("< 1 (all radii: {re_all:.3e})"),
        ..check(
            format!("claim3.reynolds_max[{zone}]"),
            "claim 3: Re < 1 throughout the trusted disk (max over every grain of every run, final snapshots)",
            re_max,
            String::new(),
            "audit_claim3_reynolds",
            re_max < tol("audit_claim3_reynolds"),
        )
    });
    let (mut ep, mut all) = (0usize, 0usize);
    for d in dust.iter().filter(|d| d.size_cm <= 100.0 + 1e-9) {
        for i in 0..d.last.dust.len() {
            if trusted(&d.last.dust, i) {
                all += 1;
                ep += (d.last.dust.regime[i] == 0.0) as usize;
            }
        }
    }
    if all > 0 {
        let f = ep as f64 / all as f64;
        checks.push(check(
            format!("claim4.epstein_fraction[1 um-1 m, {zone}]"),
            "claim 4: Epstein for 1 um to 1 m (fraction of those grains in the Epstein regime)",
            f,
            ">= 0.99".into(),
            "audit_claim4_epstein",
            f >= 1.0 - tol("audit_claim4_epstein"),
        ));
    }
    let rho_max = relaxed.gas.rho.iter().copied().fold(0.0f64, f64::max);
    checks.push(if paper_n {
        check(
            "claim4.rho_gas_max".into(),
            "claim 4: the highest gas density, g/cm^3 (relaxed disk)",
            rho_max,
            "5e-11 within x3".into(),
            "audit_claim4_rho_factor",
            (rho_max / 5e-11).ln().abs() < tol("audit_claim4_rho_factor").ln(),
        )
    } else {
        reported(
            "claim4.rho_gas_max".into(),
            "claim 4: highest gas density 5e-11 g/cm^3",
            "depends on the particle count; needs the paper's >= 25 000 gas",
            rho_max,
        )
    });
    // h = H: the radius inside which the median h exceeds H
    let mut hh: Vec<(f64, f64)> = (0..relaxed.gas.len())
        .map(|i| {
            let r = relaxed.gas.r(i);
            (r, relaxed.gas.h[i] / model.scale_height(r))
        })
        .collect();
    hh.sort_by(|a, b| a.0.total_cmp(&b.0));
    let r_res = {
        let chunk = (hh.len() / 40).max(20);
        let mut found = f64::NAN;
        for c in hh.chunks(chunk) {
            let m = median(c.iter().map(|x| x.1).collect());
            if m < 1.0 {
                found = c[0].0 / AU;
                break;
            }
        }
        found
    };
    checks.push(if paper_n {
        let f = tol("audit_claim5_factor");
        let (lo, hi) = if high { (6.0 / f, 6.0 * f) } else { (20.0 / f, 40.0 * f) };
        check(
            "claim5.h_equals_H_radius".into(),
            "claim 5: the disk is unresolved (h > H) inside 6 AU (high res) / 20-40 AU (low res), AU",
            r_res,
            format!("[{lo}, {hi}] AU (paper /{f} to x{f})"),
            "audit_claim5_factor",
            r_res >= lo && r_res <= hi,
        )
    } else {
        reported("claim5.h_equals_H_radius".into(),
                "claim 5: h = H at 6 AU (high) / 20-40 AU (low)",
                "scales with the particle count; needs the paper's >= 25 000 gas", r_res)
    });
    let (hmin, hmax) = relaxed
        .gas
        .h
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
    let hr = hmax / hmin;
    checks.push(if paper_n {
        check(
            "claim6.h_range".into(),
            "claim 6: h varies by up to 1000x over the disk (max h / min h, relaxed gas)",
            hr,
            "[1e2, 1e4]".into(),
            "audit_claim6_decades",
            (hr.log10() - 3.0).abs() <= tol("audit_claim6_decades"),
        )
    } else {
        reported("claim6.h_range".into(),
                "claim 6: h varies by up to 1000x",
                "the smallest h (inner disk) scales with the particle count; needs the paper's >= 25 000 gas", hr)
    });
    for d in &dust {
        let label = grain_label(d.size_cm / units::LENGTH_CM);
        let inside: Vec<f64> = (0..d.last.dust.len())
            .filter(|&i| d.last.dust.r(i) >= r_trust && d.last.dust.r(i) < 200.0 * AU)
            .map(|i| d.last.dust.mu[i])
            .collect();
        if inside.is_empty() {
            continue;
        }
        let frac = inside.iter().filter(|&&m| m > 1.0).count() as f64 / inside.len() as f64;
        let mu_max = inside.iter().copied().fold(0.0f64, f64::max);
        if !high {
            // Fig. 3 shows the high-resolution runs
            continue;
        }
        if [0.01, 0.1, 1.0]
            .iter()
            .any(|s| (d.size_cm - s).abs() < 1e-9)
        {
            checks.push(check(
                format!("claim7.mu_above_1_fraction[{label}, to 200 AU]"),
                "claim 7: a drag-dominated zone (mu > 1) inside 200 AU for 100 um, 1 mm, 1 cm",
                frac,
                format!("> {}", tol("audit_claim7_fraction")),
                "audit_claim7_fraction",
                frac > tol("audit_claim7_fraction"),
            ));
        }
        if (d.size_cm - 10.0).abs() < 1e-9 {
            checks.push(check(
                format!("claim7.mu_max[{label}, to 200 AU]"),
                "claim 7: 10 cm never reaches mu = 1 (max mu, trusted disk to 200 AU)",
                mu_max,
                "< 1".into(),
                "audit_claim7_fraction",
                mu_max < 1.0,
            ));
        }
    }

    // ---- migration (claim 18) and the analytic drift ----
    for (b, &(lo, hi)) in DRIFT_BANDS.iter().enumerate() {
        let mut rates: Vec<(f64, f64, f64, f64)> = Vec::new(); // (size, measured slip, analytic, its standard error)
                                                               // the gas's own pressure support in the band, from its rotation when
                                                               // the dust is added: v_phi = v_K sqrt(1 - 2 eta) (the SPH gas lags
                                                               // Kepler by more than the model's eta where its velocity noise
                                                               // supports it too, and the drift follows the gas's eta)
        let rc = (lo * hi).sqrt() * AU;
        let eta_gas = dust
            .first()
            .map_or(f64::NAN, |d| measured_eta(&model, &d.first.gas, lo, hi));
        let eta = if eta_gas.is_finite() && eta_gas > 0.0 {
            eta_gas
        } else {
            model.eta(rc)
        };
        for d in &dust {
            let (slip, err) = d.drift_slip(lo, hi);
            let st = model.omega(rc)
                * dm::t_stop_h2(d.size_cm, 1.0, model.rho(rc, 0.0), model.sound_speed(rc)).0;
            rates.push((
                d.size_cm,
                slip,
                drift::v_drift(st, eta, model.v_kepler(rc)),
                err,
            ));
        }
        if rates.len() < 3 {
            continue;
        }
        let fastest_run = rates.iter().min_by(|a, b| a.1.total_cmp(&b.1)).copied();
        let fastest = fastest_run.map_or(f64::NAN, |x| x.0);
        let sigmas = fastest_run.map_or(0.0, |x| -x.1 / x.3);
        let band = format!("{lo:.0}-{hi:.0} AU");
        if sigmas < tol("audit_drift_significance") {
            checks.push(reported(format!("drift_fastest_size[{band}]"),
                    "the size with the fastest inward drift relative to the gas",
                    &format!(
                        "no size drifts inward significantly (fastest at {sigmas:.1} standard errors): too short a dust phase"
                    ), fastest));
            continue;
        }
        let fastest_an = rates
            .iter()
            .min_by(|a, b| a.2.total_cmp(&b.2))
            .map(|x| x.0)
            .unwrap_or(f64::NAN);
        let decades = (fastest / fastest_an).log10().abs();
        checks.push(Check {
            expected: format!("analytic {} (within 1 decade)", grain_label(fastest_an / units::LENGTH_CM)),
            ..check(
                format!("drift_fastest_size[{band}]"),
                "the size with the fastest mean inward drift relative to the gas (cm) vs the analytic St = 1 peak, matrix sizes",
                fastest,
                String::new(),
                "audit_drift_decades",
                decades <= tol("audit_drift_decades"),
            )
        });
        if b == 0 && dust.len() >= 8 {
            let dec = (fastest / 1.0).log10().abs();
            checks.push(check(
                format!("claim18.fastest_size[{band}]"),
                "claim 18: the radial migration rate peaks at 1 cm (measured fastest size, cm)",
                fastest,
                "1 cm (within 1 decade)".into(),
                "audit_drift_decades",
                dec <= tol("audit_drift_decades"),
            ));
        }
        // the drift of the size nearest St = 1 against the formula
        if let Some(best) = rates
            .iter()
            .filter(|x| x.2 < 0.0)
            .min_by(|a, b| a.2.total_cmp(&b.2))
        {
            let ratio = best.1 / best.2;
            let ratio_model = ratio * eta / model.eta(rc);
            checks.push(check(
                format!("drift_rate_ratio[{}, {band}]", grain_label(best.0 / units::LENGTH_CM)),
                "measured mean drift relative to the gas / Nakagawa-Weidenschilling at the band's centre with the gas's measured eta, for the size nearest St = 1",
                ratio,
                format!(
                    "1 (x0.33-3); eta_gas {:.2} x the model's, against which {ratio_model:.2}",
                    eta / model.eta(rc)
                ),
                "audit_drift_rate_factor",
                ratio > 0.0 && ratio.ln().abs() < tol("audit_drift_rate_factor").ln(),
            ));
        }
    }

    // ---- claims 10, 14, 15, 17: the dust distribution against t = 0 ----
    let sigma_ratio = |d: &DustRun, lo: f64, hi: f64| -> f64 {
        let m = |p: &snapshot_data::PhaseData| -> f64 {
            (0..p.len())
                .filter(|&i| p.r(i) >= lo * AU && p.r(i) < hi * AU)
                .map(|i| p.mass[i])
                .sum()
        };
        m(&d.last.dust) / m(&d.first.dust).max(1e-300)
    };
    let l1 = |a: &snapshot_data::PhaseData, b: &snapshot_data::PhaseData| -> f64 {
        // L1 distance of the mass fractions in 10 log bins over the trusted
        // disk, normalised within it
        let (r0, r1) = (r_trust / AU, 300.0f64);
        let bins = |p: &snapshot_data::PhaseData| -> Vec<f64> {
            let mut v = [0.0; 10];
            let mut tot = 0.0;
            for i in 0..p.len() {
                let r = p.r(i) / AU;
                if (r0..r1).contains(&r) {
                    let k = ((r / r0).ln() / (r1 / r0).ln() * 10.0) as usize;
                    v[k.min(9)] += p.mass[i];
                    tot += p.mass[i];
                }
            }
            v.iter().map(|x| x / tot.max(1e-300)).collect()
        };
        bins(a)
            .iter()
            .zip(bins(b))
            .map(|(x, y)| (x - y).abs())
            .sum()
    };
    for d in &dust {
        let full = d.dust_yr >= PAPER_DUST_YR * 0.999;
        let is = |s: f64| (d.size_cm - s).abs() < 1e-9 * s.max(1.0);
        if is(1000.0) {
            let peak = [(40.0, 80.0), (80.0, 150.0), (150.0, 300.0)]
                .iter()
                .map(|&(a, b)| sigma_ratio(d, a, b))
                .fold(0.0f64, f64::max);
            checks.push(if full {
                check(
                    "claim10.no_increase[10 m]".into(),
                    "claim 10: 10 m grains show no density increase beyond 40 AU (max Sigma_d/Sigma_d(0) in 3 bins)",
                    peak,
                    "< 1.5".into(),
                    "audit_claim10_increase",
                    peak < tol("audit_claim10_increase"),
                )
            } else {
                reported("claim10.no_increase[10 m]".into(), "claim 10", "a claim on the end of the 8000-yr dust phase", peak)
            });
        }
        if is(0.1) {
            let outer = sigma_ratio(d, 150.0, 300.0);
            checks.push(if full {
                check(
                    "claim14.outer_depleted[1 mm]".into(),
                    "claim 14: the outer disk is depleted of 1 mm dust (Sigma_d/Sigma_d(0), 150-300 AU)",
                    outer,
                    "< 0.5".into(),
                    "audit_claim14_depletion",
                    outer < tol("audit_claim14_depletion"),
                )
            } else {
                reported("claim14.outer_depleted[1 mm]".into(), "claim 14", "a claim on the end of the 8000-yr dust phase", outer)
            });
        }
        if is(1e-4) {
            let ld = l1(&d.last.dust, &d.first.dust);
            let lg = l1(&d.last.gas, &d.first.gas);
            checks.push(Check {
                expected: format!("<= gas's {lg:.4} + {}", tol("audit_claim15_l1")),
                ..check(
                    format!("claim15.indistinguishable[1 um, {zone}]"),
                    "claim 15: 1 um indistinguishable from its initial distribution (L1 of the radial mass fractions vs t = 0, trusted disk)",
                    ld,
                    String::new(),
                    "audit_claim15_l1",
                    ld <= lg + tol("audit_claim15_l1"),
                )
            });
        }
    }
    // claim 17: the dust-to-gas volume density ratio, midplane, max over bins
    let mut ratio_max = 0.0f64;
    for d in &dust {
        let f = GasField::new(&d.last.gas);
        let mut per_bin: BTreeMap<i64, (f64, usize)> = BTreeMap::new();
        for i in 0..d.last.dust.len() {
            let r = d.last.dust.r(i);
            let z = d.last.dust.pos[i][2];
            if r < 20.0 * AU || z.abs() > 0.2 * model.scale_height(r) {
                continue;
            }
            let (rho_g, _) = f.at(d.last.dust.pos[i]);
            let k = ((r / AU).ln() * 5.0) as i64;
            let e = per_bin.entry(k).or_insert((0.0, 0));
            e.0 += d.last.dust.rho[i] / rho_g.max(1e-300);
            e.1 += 1;
        }
        for (_, (s, n)) in per_bin {
            if n >= 10 {
                ratio_max = ratio_max.max(s / n as f64);
            }
        }
    }
    let full = dust.iter().all(|d| d.dust_yr >= PAPER_DUST_YR * 0.999);
    checks.push(if !high {
        reported("claim17.dust_to_gas_max".into(), "claim 17", "a claim on the high-resolution runs (Fig. 4)", ratio_max)
    } else if full {
        check(
            "claim17.dust_to_gas_max".into(),
            "claim 17: the midplane dust/gas volume density ratio rises from 1e-2 to ~1-10 at some radius",
            ratio_max,
            ">= 0.5".into(),
            "audit_claim17_ratio",
            ratio_max >= tol("audit_claim17_ratio"),
        )
    } else {
        reported("claim17.dust_to_gas_max".into(), "claim 17", "a claim on the end of the 8000-yr dust phase", ratio_max)
    });
    for (n, what) in [
        ("claim8", "large grains in mu > 1 settle and accrete fast; pile-up of smaller grains (qualitative)"),
        ("claim9", "dust-layer thickness not predictable (no number)"),
        ("claim11-13", "1 m / 10 cm / 1 cm settling and pile-up (qualitative, Figs. 1-2)"),
        ("claim16", "flared dust disk for s > 1 m and s < 10 um (qualitative thresholds)"),
        ("claim19", "100 um self-similar settling at 150 AU (Fig. 5)"),
        ("claim21", "1-10 cm grains oscillate about the midplane until damped"),
        ("claim22", "intermediate sizes depleted at a given height (Fig. 2)"),
    ] {
        checks.push(not_assessable(
            n.into(),
            what,
            "not turned into a number yet (see the closing note of issue 14)",
        ));
    }
    Ok(Audit {
        file: study.file.display().to_string(),
        profile: study.profile.clone(),
        checks,
    })
}
