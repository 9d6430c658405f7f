//! The drag coupling as the engine realised it, and the grains it ejected.
//!
//! The snapshot carries each grain's mean drag acceleration over its last
//! drag step (`DragAcceleration`: the velocity change the drag operator
//! made, over the step). The audit divides it by the slip it measures
//! itself, the grain's velocity minus the gas velocity it interpolates from
//! the gas particles, and compares the rate with eq. 19 evaluated at its
//! own SPH estimate of the gas density there. Everything the drag path
//! does enters the measured rate: the law, the gas density the engine
//! uses, the gas velocity it relaxes to, the integrator and its sub-steps.
//! Only grains whose t_s is at least [`TS_OVER_DT_MIN`] drag steps are
//! used: for shorter ones the step's mean acceleration saturates at
//! slip / dt and says nothing about t_s.

use super::stats::{bootstrap_interval, lad_slope, median, seed_for};
use super::{check, not_assessable, reported, tol, Check, Context, DustRun, GasAtGrain, AU, YR};
use crate::analytic::disk_model::PowerLawDisk;
use serde::{Deserialize, Serialize};

/// Radial bin edges of the coupling table, AU.
pub const R_EDGES_AU: [f64; 5] = [20.0, 50.0, 100.0, 200.0, 300.0];
/// Vertical bin edges, in the model's scale height H(R).
pub const Z_EDGES_H: [f64; 4] = [0.0, 1.0, 2.0, 4.0];
/// Smallest t_s / (drag step) of a grain the coupling is measured on.
pub const TS_OVER_DT_MIN: f64 = 100.0;
/// Bootstrap resamples.
const REPS: usize = 200;

/// The realised coupling in one (size, R, z) bin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CouplingRow {
    /// Grain size label.
    pub size: String,
    /// Radial bin, AU.
    pub r_au: (f64, f64),
    /// Vertical bin, |z| / H.
    pub z_over_h: (f64, f64),
    /// Grains in the bin.
    pub n: usize,
    /// Realised drag rate over eq. 19's at the SPH gas density (LAD slope
    /// of -a_drag on slip / t_s, the three components pooled), with its
    /// bootstrap 95% interval.
    pub rate_ratio: f64,
    /// Lower end of the interval.
    pub rate_ratio_lo: f64,
    /// Upper end.
    pub rate_ratio_hi: f64,
    /// Median eq. 19 t_s at the SPH gas density, yr.
    pub t_s_sph_yr: f64,
    /// The measured t_s: `t_s_sph_yr / rate_ratio`, yr.
    pub t_s_measured_yr: f64,
    /// Eq. 19 at the disk model's density at the bin's median R and z, yr.
    pub t_s_model_yr: f64,
}

/// One grain's sample: `x = slip / t_s` (the drag eq. 19 asks for, per
/// component), `y = -a_drag` (what the engine did), in single precision
/// (the reduction stores them so; the slip is formed in double first).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// slip / t_s, cm/s^2.
    pub x: [f32; 3],
    /// -a_drag, cm/s^2.
    pub y: [f32; 3],
    /// Cylindrical radius, cm.
    pub r: f32,
    /// |z| / H(R).
    pub z_over_h: f32,
    /// z, cm.
    pub z: f32,
    /// Eq. 19 t_s at the SPH gas density, s.
    pub t_s: f32,
}

/// What the coupling checks read of one dust run: its grains with t_s >
/// [`TS_OVER_DT_MIN`] drag steps in 20-300 AU at ~400 yr, and its
/// unbound and accreted fractions at the end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CouplingSamples {
    /// Dust particles with positive energy about the star at the end, over
    /// those added.
    pub unbound_fraction: f64,
    /// Dust particles accreted by the end, over those added.
    pub accreted_fraction: f64,
    /// Whether the snapshot carried `DragAcceleration` (results version 5).
    pub has_drag_acceleration: bool,
    /// Grain material density, g/cm^3.
    pub grain_density_g_cm3: f64,
    /// The grains.
    pub samples: Vec<Sample>,
}

/// Measure a dust run for the coupling checks (`gas400`: the gas at each
/// grain of `d.at400`).
pub fn measure(model: &PowerLawDisk, d: &DustRun, gas400: &[GasAtGrain]) -> CouplingSamples {
    let last = &d.last;
    let m_star = model.star_mass + last.accreted_g;
    let n0 = d.first.dust.len().max(1) as f64;
    let s = &d.at400;
    let has = s.dust.acc_drag.len() == s.dust.len();
    let samples = if !has {
        Vec::new()
    } else {
        (0..s.dust.len())
            .filter_map(|i| {
                let g = &gas400[i];
                let dt = s.dust.drag_dt[i];
                let ok = g.r >= R_EDGES_AU[0] * AU
                    && g.r < R_EDGES_AU[4] * AU
                    && dt > 0.0
                    && g.t_s.is_finite()
                    && g.t_s > TS_OVER_DT_MIN * dt;
                ok.then(|| {
                    let v = s.dust.vel[i];
                    let a = s.dust.acc_drag[i];
                    let z = s.dust.pos[i][2];
                    Sample {
                        x: [0, 1, 2].map(|c| ((v[c] - g.vel_mass_weighted[c]) / g.t_s) as f32),
                        y: [0, 1, 2].map(|c| -a[c] as f32),
                        r: g.r as f32,
                        z_over_h: (z.abs() / model.scale_height(g.r)) as f32,
                        z: z as f32,
                        t_s: g.t_s as f32,
                    }
                })
            })
            .collect()
    };
    CouplingSamples {
        unbound_fraction: last.dust.unbound(m_star) as f64 / n0,
        accreted_fraction: (d.first.dust.len() - last.dust.len()) as f64 / n0,
        has_drag_acceleration: has,
        grain_density_g_cm3: s.dust.grain_density.first().copied().unwrap_or(1.0),
        samples,
    }
}

fn slope_of(samples: &[&Sample], ix: &[usize], comps: &[usize]) -> f64 {
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for &i in ix {
        for &c in comps {
            x.push(f64::from(samples[i].x[c]));
            y.push(f64::from(samples[i].y[c]));
        }
    }
    lad_slope(&x, &y)
}

/// The slope with its bootstrap interval over the grains.
fn slope_interval(samples: &[&Sample], comps: &[usize], seed: u64) -> (f64, f64, f64) {
    let all: Vec<usize> = (0..samples.len()).collect();
    let b = slope_of(samples, &all, comps);
    let (lo, hi) = bootstrap_interval(samples.len(), REPS, seed, |ix| slope_of(samples, ix, comps));
    (b, lo, hi)
}

/// The coupling checks, the unbound and accreted grains, and the table.
pub fn checks(cx: &Context) -> (Vec<Check>, Vec<CouplingRow>) {
    let model = cx.model;
    let (mut checks, mut rows) = (Vec::new(), Vec::new());
    let delta = tol("audit_coupling_rate");
    let mut worst_unbound: Option<(f64, String)> = None;
    for d in cx.runs {
        let label = d.label.clone();
        let m = &d.coupling;
        // grains the engine has ejected (positive energy about the star) at
        // the end (the check over every size is below), and those the star
        // accreted (physics: reported)
        let unbound = m.unbound_fraction;
        if worst_unbound
            .as_ref()
            .is_none_or(|w: &(f64, String)| unbound > w.0)
        {
            worst_unbound = Some((unbound, label.clone()));
        }
        checks.push(reported(
            format!("accreted[{label}]"),
            "dust particles accreted by the star by the end of the dust phase, over those added (physics: not a check)",
            "drift through the inner disk onto the star",
            m.accreted_fraction,
        ));
        let name = format!("coupling_rate[{label}, 20-300 AU]");
        let name_z = format!("coupling_rate_z[{label}, 20-300 AU]");
        if !m.has_drag_acceleration {
            for n in [name, name_z] {
                checks.push(not_assessable(
                    n,
                    "the realised drag rate",
                    "the snapshot has no DragAcceleration (results version < 5)",
                ));
            }
            continue;
        }
        let samples = &m.samples;
        let refs: Vec<&Sample> = samples.iter().collect();
        let what = "realised drag rate (DragAcceleration / the slip the audit measures) over eq. 19's at the audit's SPH gas density, grains with t_s > 100 drag steps at ~400 yr; LAD slope, bootstrap 95% interval";
        if refs.len() < 30 {
            for n in [name, name_z] {
                checks.push(not_assessable(
                    n,
                    what,
                    "fewer than 30 grains with t_s > 100 drag steps in 20-300 AU",
                ));
            }
        } else {
            let (b, lo, hi) = slope_interval(&refs, &[0, 1, 2], seed_for(21, d.size_cm));
            checks.push(Check {
                expected: format!(
                    "1 +- {delta}, whole 95% interval [{lo:.3}, {hi:.3}] ({} grains)",
                    refs.len()
                ),
                ..check(
                    name,
                    what,
                    b,
                    String::new(),
                    "audit_coupling_rate",
                    lo >= 1.0 - delta && hi <= 1.0 + delta,
                )
            });
            let (bz, loz, hiz) = slope_interval(&refs, &[2], seed_for(22, d.size_cm));
            checks.push(Check {
                expected: format!("95% interval [{loz:.3}, {hiz:.3}]"),
                ..reported(
                    name_z,
                    "the same, vertical components only (the rate the settling feels)",
                    "reported: the vertical slip of large grains is their oscillation, often below the gas's velocity noise",
                    bz,
                )
            });
        }
        // the table: per (R, z) bin
        for rb in R_EDGES_AU.windows(2) {
            for zb in Z_EDGES_H.windows(2) {
                let bin: Vec<&Sample> = samples
                    .iter()
                    .filter(|p| {
                        let (r, zh) = (f64::from(p.r), f64::from(p.z_over_h));
                        r >= rb[0] * AU && r < rb[1] * AU && zh >= zb[0] && zh < zb[1]
                    })
                    .collect();
                if bin.len() < 10 {
                    continue;
                }
                let (b, lo, hi) = slope_interval(
                    &bin,
                    &[0, 1, 2],
                    seed_for(23, d.size_cm + rb[0] + 1e3 * zb[0]),
                );
                let ts = median(bin.iter().map(|p| f64::from(p.t_s)).collect());
                let r_med = median(bin.iter().map(|p| f64::from(p.r)).collect());
                let z_med = median(bin.iter().map(|p| f64::from(p.z.abs())).collect());
                let (ts_model, _) = crate::analytic::disk_model::t_stop_h2(
                    d.size_cm,
                    m.grain_density_g_cm3,
                    model.rho(r_med, z_med),
                    model.sound_speed(r_med),
                );
                rows.push(CouplingRow {
                    size: label.clone(),
                    r_au: (rb[0], rb[1]),
                    z_over_h: (zb[0], zb[1]),
                    n: bin.len(),
                    rate_ratio: b,
                    rate_ratio_lo: lo,
                    rate_ratio_hi: hi,
                    t_s_sph_yr: ts / YR,
                    t_s_measured_yr: ts / b / YR,
                    t_s_model_yr: ts_model / YR,
                });
            }
        }
    }
    if let Some((unbound, label)) = worst_unbound {
        checks.push(check(
            "unbound[worst size]".into(),
            "dust particles with positive energy about the star (its mass with what it accreted) at the end of the dust phase, over those added, for the size with the most",
            unbound,
            format!("< {} (worst: {label})", tol("audit_unbound_fraction")),
            "audit_unbound_fraction",
            unbound <= tol("audit_unbound_fraction"),
        ));
    }
    (checks, rows)
}
