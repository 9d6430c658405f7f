//! Radial drift against Nakagawa et al. (1986) with the gas's measured
//! pressure support.
//!
//! Per size and band, at every output after the transient: the dust's
//! median radial velocity minus the gas's (the drift itself, not a
//! displacement over the phase, which saturates once the fast drifters
//! reach the star), against the median over the same grains of
//! `v_r = -2 eta v_K / (St + 1/St) - St^2 / (1 + St^2) v_gas` (the second
//! term: the part of the gas's own radial motion a grain does not follow),
//! each grain with its own `St = Omega t_s` (eq. 19 at the audit's SPH gas
//! density at the grain), `eta` from the rotation of the gas the audit
//! interpolates at the grains of the band, against the circular speed at
//! their height, and `v_gas` the gas's median radial velocity there; both
//! averaged over the outputs. A drift expected at more than
//! [`EXPECTED_SIGMAS`] standard errors is assessed, so a missing drift
//! fails; a smaller one is reported. The peak of the drift over the sizes
//! is located by a parabola in log St through the fastest size and its two
//! neighbours.

use super::snapshot_data::{PhaseData, SnapshotData};
use super::stats::{median, median_with_error};
use super::{
    check, eta_of_rotation, not_assessable, reported, tol, Check, Context, DustRun, AU, DRIFT_BANDS,
};
use crate::analytic::drift;
use serde::{Deserialize, Serialize};

/// A drift expected beyond this many standard errors of its measurement
/// is assessed.
pub const EXPECTED_SIGMAS: f64 = 5.0;
/// Bootstrap resamples of the medians.
const REPS: usize = 200;

/// One size in one band.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DriftRow {
    /// Grain size label.
    pub size: String,
    /// Grain radius, cm.
    pub size_cm: f64,
    /// Band, AU.
    pub band_au: (f64, f64),
    /// Grains in the band after the transient.
    pub n: usize,
    /// Median drift relative to the gas, cm/s.
    pub measured: f64,
    /// Its standard error, cm/s.
    pub error: f64,
    /// Nakagawa with the gas's measured eta, median over the grains, cm/s.
    pub expected: f64,
    /// The same with the disk model's eta, cm/s.
    pub expected_model_eta: f64,
    /// Median St of the grains.
    pub st: f64,
    /// The gas's measured eta in the band over the model's there.
    pub eta_ratio: f64,
}

/// Radial velocities (cm/s) of the particles of `p` in [lo, hi) AU.
fn radial_velocities(p: &PhaseData, lo: f64, hi: f64) -> Vec<f64> {
    (0..p.len())
        .filter(|&i| p.r(i) >= lo * AU && p.r(i) < hi * AU)
        .map(|i| p.v_r(i))
        .collect()
}

/// One snapshot's drift in [lo, hi) AU: the dust's median radial velocity
/// minus the gas's, its bootstrap standard error, and the gas's median.
pub fn snapshot_drift(s: &SnapshotData, lo: f64, hi: f64) -> (f64, f64, f64) {
    let (md, ed) = median_with_error(&radial_velocities(&s.dust, lo, hi), REPS, 71);
    let (mg, eg) = median_with_error(&radial_velocities(&s.gas, lo, hi), REPS, 72);
    (md - mg, (ed * ed + eg * eg).sqrt(), mg)
}

/// The peak of `(log10 St, drift)` points by a parabola through the
/// fastest (most negative) and its two neighbours in St; None at an end.
pub fn peak_st(points: &[(f64, f64)]) -> Option<f64> {
    let mut p: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    let k = (0..p.len()).min_by(|&a, &b| p[a].1.total_cmp(&p[b].1))?;
    if k == 0 || k + 1 >= p.len() {
        return None;
    }
    let ((x0, y0), (x1, y1), (x2, y2)) = (p[k - 1], p[k], p[k + 1]);
    // vertex of the parabola through three points
    let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    if a <= 0.0 {
        return Some(x1);
    }
    Some((-b / (2.0 * a)).clamp(x0, x2))
}

/// One output's drift and its expectation in one band (cm/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sampled {
    /// Dust minus gas median radial velocity.
    #[serde(with = "super::reduction::num")]
    pub measured: f64,
    /// Its bootstrap standard error.
    #[serde(with = "super::reduction::num")]
    pub error: f64,
    /// Nakagawa with the gas's measured eta, median over the grains.
    #[serde(with = "super::reduction::num")]
    pub expected: f64,
    /// The same with the model's eta.
    #[serde(with = "super::reduction::num")]
    pub expected_model_eta: f64,
    /// Median St.
    #[serde(with = "super::reduction::num")]
    pub st: f64,
    /// eta_gas / eta_model.
    #[serde(with = "super::reduction::num")]
    pub eta_ratio: f64,
    /// Grains in the band.
    pub n: usize,
}

/// What the drift checks read of one dust run: per band (of
/// [`DRIFT_BANDS`]), one [`Sampled`] per output after the transient.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DriftSamples {
    /// `[band][output]`.
    pub bands: Vec<Vec<Sampled>>,
}

/// Measure a dust run for the drift checks: every output from the end of
/// the transient on, one at a time.
pub fn measure(
    model: &crate::analytic::disk_model::PowerLawDisk,
    d: &DustRun,
) -> Result<DriftSamples, String> {
    let t_tr = d.after_transient.time_yr - d.first.time_yr;
    let mut bands: Vec<Vec<Sampled>> = DRIFT_BANDS.iter().map(|_| Vec::new()).collect();
    for (t, path) in &d.outputs {
        if *t + 1e-6 < t_tr || *t <= 0.0 {
            continue;
        }
        let snap = super::snapshot_data::read(path)?;
        let gas = super::gas_at_grains(model, &snap);
        for (b, &(lo, hi)) in DRIFT_BANDS.iter().enumerate() {
            bands[b].push(sample(model, &snap, &gas, lo, hi));
        }
    }
    Ok(DriftSamples { bands })
}

/// The drift and Nakagawa's expectation for the grains of `snap` in
/// [lo, hi) AU, with `gas` the gas the audit samples at each grain.
fn sample(
    model: &crate::analytic::disk_model::PowerLawDisk,
    snap: &SnapshotData,
    gas: &[super::GasAtGrain],
    lo: f64,
    hi: f64,
) -> Sampled {
    let (measured, error, v_gas) = snapshot_drift(snap, lo, hi);
    let inside: Vec<usize> = (0..snap.dust.len())
        .filter(|&i| gas[i].r >= lo * AU && gas[i].r < hi * AU)
        .collect();
    // eta from the rotation of the gas the audit interpolates at each grain
    let eta_gas = median(
        inside
            .iter()
            .map(|&i| {
                let [x, y, z] = snap.dust.pos[i];
                let [u, w, _] = gas[i].vel;
                eta_of_rotation(model, gas[i].r, z, (x * w - y * u) / gas[i].r)
            })
            .collect(),
    );
    let rc = (lo * hi).sqrt() * AU;
    let eta = if eta_gas.is_finite() && eta_gas > 0.0 {
        eta_gas
    } else {
        model.eta(rc)
    };
    let (mut exp, mut exp_model, mut st) = (Vec::new(), Vec::new(), Vec::new());
    for &i in &inside {
        let r = gas[i].r;
        let s = model.omega(r) * gas[i].t_s;
        st.push(s);
        // the part of the gas's radial motion a grain of St does not
        // follow (Takeuchi & Lin 2002)
        let follow = -s * s / (1.0 + s * s) * v_gas;
        exp.push(drift::v_drift(s, eta, model.v_kepler(r)) + follow);
        exp_model.push(drift::v_drift(s, model.eta(r), model.v_kepler(r)) + follow);
    }
    Sampled {
        measured,
        error,
        expected: median(exp),
        expected_model_eta: median(exp_model),
        st: median(st),
        eta_ratio: eta / model.eta(rc),
        n: inside.len(),
    }
}

/// The drift checks and table.
pub fn checks(cx: &Context) -> (Vec<Check>, Vec<DriftRow>) {
    let (mut checks, mut rows) = (Vec::new(), Vec::new());
    let f = tol("audit_drift_rate_factor");
    let mean = |v: &[Sampled], f: &dyn Fn(&Sampled) -> f64| -> f64 {
        let x: Vec<f64> = v.iter().map(f).filter(|x| x.is_finite()).collect();
        if x.is_empty() {
            f64::NAN
        } else {
            x.iter().sum::<f64>() / x.len() as f64
        }
    };
    for (b, &(lo, hi)) in DRIFT_BANDS.iter().enumerate() {
        let band = format!("{lo:.0}-{hi:.0} AU");
        let mut band_rows = Vec::new();
        for d in cx.runs {
            let label = d.label.clone();
            // the outputs with at least 30 grains in the band (the fast
            // drifters empty the inner band)
            let v: Vec<Sampled> = d.drift.bands[b]
                .iter()
                .filter(|x| x.n >= 30)
                .copied()
                .collect();
            let v = &v[..];
            let n_out = v.iter().filter(|x| x.error.is_finite()).count().max(1) as f64;
            let row = DriftRow {
                size: label.clone(),
                size_cm: d.size_cm,
                band_au: (lo, hi),
                n: v.iter().map(|x| x.n).min().unwrap_or(0),
                measured: mean(v, &|x| x.measured),
                error: v
                    .iter()
                    .map(|x| x.error * x.error)
                    .filter(|e| e.is_finite())
                    .sum::<f64>()
                    .sqrt()
                    / n_out,
                expected: mean(v, &|x| x.expected),
                expected_model_eta: mean(v, &|x| x.expected_model_eta),
                st: mean(v, &|x| x.st),
                eta_ratio: mean(v, &|x| x.eta_ratio),
            };
            let name = format!("drift_rate[{label}, {band}]");
            let what = "drift after the transient (the dust's median radial velocity minus the gas's, mean over the outputs) / Nakagawa's with each grain's St and the gas's measured eta (median over the grains, mean over the outputs)";
            let ratio = row.measured / row.expected;
            let sig = row.expected.abs() / row.error;
            if v.len() < 2 || !row.error.is_finite() {
                checks.push(not_assessable(
                    name,
                    what,
                    "fewer than 2 outputs after the transient with at least 30 grains in the band",
                ));
            } else if sig > EXPECTED_SIGMAS {
                checks.push(check(
                    name,
                    what,
                    ratio,
                    format!(
                        "1 (x1/{f}-{f}); expected {:.2} m/s at {sig:.0} standard errors; measured {:.2} +- {:.2}; against the model's eta {:.2} (eta_gas {:.2} x the model's)",
                        row.expected / 100.0,
                        row.measured / 100.0,
                        row.error / 100.0,
                        row.measured / row.expected_model_eta,
                        row.eta_ratio
                    ),
                    "audit_drift_rate_factor",
                    ratio > 0.0 && ratio.ln().abs() < f.ln(),
                ));
            } else {
                checks.push(reported(
                    name,
                    what,
                    &format!("the expected drift is {sig:.1} standard errors of its measurement (< {EXPECTED_SIGMAS}): too small to test at this profile"),
                    ratio,
                ));
            }
            band_rows.push(row);
        }
        // the peak over the sizes
        let pts: Vec<(f64, f64)> = band_rows
            .iter()
            .map(|r| (r.st.log10(), r.measured))
            .collect();
        let fastest = band_rows
            .iter()
            .filter(|r| r.error.is_finite())
            .min_by(|a, b| a.measured.total_cmp(&b.measured));
        let name = format!("drift_peak_st[{band}]");
        let what = "the Stokes number of the fastest drift over the sizes (parabola in log St through the fastest and its neighbours) vs Nakagawa's St = 1, log10";
        // the matrix brackets St = 1 when its sizes reach a factor 3 either
        // side: a significant fastest drift at an end of it is then a peak
        // in the wrong place, not an unlocated one
        let st_range = pts
            .iter()
            .filter(|p| p.0.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.0), b.max(p.0))
            });
        let brackets = st_range.0 < -0.5 && st_range.1 > 0.5;
        let at_end = fastest.map(|f| {
            let l = f.st.log10();
            (l - st_range.0).abs() < 1e-12 || (l - st_range.1).abs() < 1e-12
        });
        let peak = match (peak_st(&pts), at_end) {
            (Some(p), _) => Some(p),
            (None, Some(true)) if brackets => fastest.map(|f| f.st.log10()),
            _ => None,
        };
        match (fastest, peak) {
            (Some(fr), Some(lst)) if -fr.measured > EXPECTED_SIGMAS * fr.error => {
                let dec = tol("audit_drift_peak_decades");
                checks.push(check(
                    name,
                    what,
                    lst,
                    format!("0 +- {dec} (fastest size {}, St {:.2})", fr.size, fr.st),
                    "audit_drift_peak_decades",
                    lst.abs() <= dec,
                ));
                if cx.runs.len() >= 8 && lo < 50.0 {
                    // claim 18 on the same parabola, in log size
                    let sp: Vec<(f64, f64)> = band_rows.iter().map(|r| (r.size_cm.log10(), r.measured)).collect();
                    let ls = peak_st(&sp).unwrap_or(f64::NAN);
                    let (name18, what18) = (
                        format!("claim18.peak_size[{band}]"),
                        "claim 18: the radial migration rate peaks at 1 cm (the peak size by the same parabola in log size, log10 cm)",
                    );
                    checks.push(if cx.paper_n {
                        check(
                            name18,
                            what18,
                            ls,
                            format!("0 +- {dec} (1 cm)"),
                            "audit_drift_peak_decades",
                            ls.abs() <= dec,
                        )
                    } else {
                        reported(
                            name18,
                            what18,
                            "the size at St = 1 follows the gas density, which below the paper's 25 000 gas is not resolved inside ~60 AU (the peak's St is checked above)",
                            ls,
                        )
                    });
                }
            }
            _ => checks.push(not_assessable(
                name,
                what,
                "no size drifts inward at more than 5 standard errors, or the fastest is at an end of a matrix whose St does not reach a factor 3 either side of 1",
            )),
        }
        rows.extend(band_rows);
    }
    (checks, rows)
}
