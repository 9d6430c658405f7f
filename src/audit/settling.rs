//! Settling: the vertical slip of the grains through the gas against
//! Garaud's law, and against the support the gas's particles have.
//!
//! A grain with `Omega t_s < 1/2` settles through a gas whose mean velocity
//! field is stationary at the slow mode of `z'' + z'/t_s + Omega^2 z = 0`,
//! `v_z = s z`, `s = (-1 + sqrt(1 - 4 Omega^2 t_s^2)) / (2 t_s)`, which is
//! Garaud's `-z Omega^2 t_s` (eq. 22) for `Omega t_s -> 0`. That holds
//! whatever holds the gas up, thermal pressure or the SPH velocity noise's
//! kinetic pressure: the grain relaxes to the gas's mean field, and only
//! gravity acts on it besides. The slip (the grain's v_z minus the gas
//! velocity the audit interpolates at it) is judged against that slow mode
//! where the gas is resolved (h < H), with t_s from eq. 19 at the audit's
//! SPH density.
//!
//! Reported beside: the slip against `-t_s a_z`, `a_z` the gas particles'
//! hydrodynamic acceleration interpolated at the grain (0.37-0.43 of
//! `Omega^2 z` on the 1000-gas disk, 0.7 on the 25 000-gas disk). It is the
//! reference the integrated drag uses within a step, and it is not the
//! support of the gas's mean field where the particles' velocity noise
//! holds the gas up: measured at 25 000 gas 400 yr after 100 um grains were
//! added, the slope is 1.01 [0.98, 1.05] against the slow mode and 1.44
//! [1.40, 1.48] against `-t_s a_z` (issue 21).

use super::stats::{lad_slope_interval, seed_for};
use super::{
    check, not_assessable, reported, tol, Check, Context, DustRun, GasAtGrain, AU, DISK_RANGE,
};
use crate::analytic::disk_model::PowerLawDisk;
use serde::{Deserialize, Serialize};

/// Radial bins of the settling table, AU.
pub const R_BINS_AU: [(f64, f64); 2] = [(50.0, 100.0), (100.0, 200.0)];
/// The overdamped regime the slow mode describes: `Omega t_s` below this
/// (at 1/2 the two modes merge and a grain started at rest approaches the
/// slow mode only over many t_s).
pub const TERMINAL_OMEGA_TS: f64 = 0.3;
/// Bootstrap resamples.
const REPS: usize = 400;

/// The slopes of one size in one radial bin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SettlingRow {
    /// Grain size label.
    pub size: String,
    /// Radial bin, AU.
    pub r_au: (f64, f64),
    /// Terminal grains in the bin.
    pub n: usize,
    /// LAD slope of the vertical slip on `-t_s a_P,z` with its bootstrap
    /// 95% interval.
    pub support: (f64, f64, f64),
    /// Grains where the gas's h < H.
    pub n_resolved: usize,
    /// The same on Garaud's `-z Omega^2 t_s`, grains where h < H (NaN when
    /// fewer than 30).
    pub garaud: (f64, f64, f64),
}

/// One grain at ~400 yr, as the settling checks read it (single
/// precision; the slip is formed in double first).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Grain {
    /// Cylindrical radius, cm.
    pub r: f32,
    /// Vertical slip, dust - gas, cm/s.
    pub slip_z: f32,
    /// `-t_s a_z`, the gas particles' own support, cm/s.
    pub support: f32,
    /// Garaud's slow mode at the grain, cm/s.
    pub garaud: f32,
    /// Whether the gas's h < H there.
    pub resolved: bool,
}

/// What the settling checks read of one dust run at ~400 yr.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SettlingSamples {
    /// Years after the dust was added.
    pub t400_yr: f64,
    /// Grains in 50-200 AU in the overdamped regime.
    pub grains: Vec<Grain>,
    /// Every grain in 50-200 AU: (z [AU], v_z [km/s]) (claim 20).
    pub vz_vs_z: Vec<[f32; 2]>,
}

/// Measure a dust run for the settling checks.
pub fn measure(model: &PowerLawDisk, d: &DustRun, gas400: &[GasAtGrain]) -> SettlingSamples {
    let (r_lo, r_hi) = (DISK_RANGE.0 * AU, DISK_RANGE.1 * AU);
    let s = &d.at400;
    let grains = (0..s.dust.len())
        .filter_map(|i| {
            let g = &gas400[i];
            let om = model.omega(g.r);
            let ok =
                g.r >= r_lo && g.r <= r_hi && g.t_s.is_finite() && om * g.t_s < TERMINAL_OMEGA_TS;
            ok.then(|| {
                let z = s.dust.pos[i][2];
                Grain {
                    r: g.r as f32,
                    slip_z: (s.dust.vel[i][2] - g.vel[2]) as f32,
                    support: (-g.t_s * g.acc_hydro[2]) as f32,
                    garaud: slow_mode_vz(z, om, g.t_s) as f32,
                    resolved: g.h < model.scale_height(g.r),
                }
            })
        })
        .collect();
    let vz_vs_z = gas400
        .iter()
        .enumerate()
        .filter(|(_, g)| g.r >= r_lo && g.r <= r_hi)
        .map(|(i, _)| {
            [
                (s.dust.pos[i][2] / AU) as f32,
                (s.dust.vel[i][2] / 1e5) as f32,
            ]
        })
        .collect();
    SettlingSamples {
        t400_yr: s.time_yr - d.first.time_yr,
        grains,
        vz_vs_z,
    }
}

/// The slow mode's settling velocity at height `z` (overdamped, `Omega
/// t_s < 1/2`): `s z`, `s = (-1 + sqrt(1 - 4 Omega^2 t_s^2)) / (2 t_s)`,
/// Garaud's `-z Omega^2 t_s` to first order (written as
/// `-2 Omega^2 t_s z / (1 + sqrt(1 - 4 Omega^2 t_s^2))`, exact at small t_s).
pub fn slow_mode_vz(z: f64, omega: f64, t_s: f64) -> f64 {
    let x = 2.0 * omega * t_s;
    let root = (1.0 - x * x).max(0.0).sqrt();
    -2.0 * omega * omega * t_s * z / (1.0 + root)
}

fn slope(g: &[&Grain], f: impl Fn(&Grain) -> f32, seed: u64) -> (f64, f64, f64) {
    let x: Vec<f64> = g.iter().map(|p| f64::from(f(p))).collect();
    let y: Vec<f64> = g.iter().map(|p| f64::from(p.slip_z)).collect();
    lad_slope_interval(&x, &y, REPS, seed)
}

/// The settling checks and table.
pub fn checks(cx: &Context) -> (Vec<Check>, Vec<SettlingRow>) {
    let delta = tol("audit_settling_slope");
    let (mut checks, mut rows) = (Vec::new(), Vec::new());
    for d in cx.runs {
        let label = d.label.clone();
        let m = &d.settling;
        let t400 = m.t400_yr;
        let grains = &m.grains;
        let all: Vec<&Grain> = grains.iter().collect();
        let resolved: Vec<&Grain> = grains.iter().filter(|g| g.resolved).collect();
        let name = format!("settling_slope[{label}, 50-200 AU, h < H]");
        let what = "vertical slip (dust - the SPH gas velocity at the grain) vs the slow mode of z'' + z'/t_s + Omega^2 z = 0 (Garaud's -z Omega^2 t_s, eq. 22, as Omega t_s -> 0; t_s from eq. 19 at the audit's SPH density), grains with Omega t_s < 0.3 where the gas's h < H, ~400 yr after the dust is added; LAD slope, bootstrap 95% interval";
        if resolved.len() >= 30 {
            let (b, lo, hi) = slope(&resolved, |g| g.garaud, seed_for(41, d.size_cm));
            checks.push(Check {
                expected: format!(
                    "1 +- {delta}, whole 95% interval [{lo:.2}, {hi:.2}] ({} grains, t+{t400:.0} yr)",
                    resolved.len()
                ),
                ..check(
                    name,
                    what,
                    b,
                    String::new(),
                    "audit_settling_slope",
                    lo >= 1.0 - delta && hi <= 1.0 + delta,
                )
            });
        } else if !all.is_empty() {
            checks.push(not_assessable(
                name,
                what,
                "fewer than 30 grains with Omega t_s < 0.3 where the gas's h < H: below the paper's particle count the gas is held up by its velocity noise and its mean field is not stationary after the dust is added (the gas's h shrinks, since it counts both phases), so no reference for the slip is exact",
            ));
        }
        // the slip against the particles' own support, reported
        if all.len() >= 30 {
            let (b, lo, hi) = slope(&all, |g| g.support, seed_for(31, d.size_cm));
            checks.push(Check {
                expected: format!("95% interval [{lo:.2}, {hi:.2}], {} grains", all.len()),
                ..reported(
                    format!("settling_vs_support[{label}, 50-200 AU]"),
                    "vertical slip vs -t_s a_z, a_z the gas particles' hydrodynamic acceleration interpolated at the grain, grains with Omega t_s < 0.3",
                    "reported: the particles' support is not the support of the gas's mean field where their velocity noise holds the gas up (module doc)",
                    b,
                )
            });
        }
        for (b, &(lo, hi)) in R_BINS_AU.iter().enumerate() {
            let bin: Vec<&Grain> = grains
                .iter()
                .filter(|g| f64::from(g.r) >= lo * AU && f64::from(g.r) < hi * AU)
                .collect();
            if bin.len() < 10 {
                continue;
            }
            let res: Vec<&Grain> = bin.iter().copied().filter(|g| g.resolved).collect();
            rows.push(SettlingRow {
                size: label.clone(),
                r_au: (lo, hi),
                n: bin.len(),
                support: slope(&bin, |g| g.support, seed_for(51 + b as u64, d.size_cm)),
                n_resolved: res.len(),
                garaud: if res.len() >= 30 {
                    slope(&res, |g| g.garaud, seed_for(61 + b as u64, d.size_cm))
                } else {
                    (f64::NAN, f64::NAN, f64::NAN)
                },
            });
        }
        // claim 20: v_z against z for 1 mm and 100 um
        let xd: Vec<f64> = m.vz_vs_z.iter().map(|p| f64::from(p[0])).collect();
        let yd: Vec<f64> = m.vz_vs_z.iter().map(|p| f64::from(p[1])).collect();
        if (d.size_cm - 0.01).abs() < 1e-9 {
            let (b, _) = super::slope_through_origin(&xd, &yd);
            checks.push(reported(
                format!("claim20.vz_vs_z[{label}]"),
                "claim 20 for 100 um: the paper finds it weaker or noisier",
                "the paper itself does not claim a clear v_z ∝ -z for 100 um (reported only)",
                b,
            ));
        }
        if (d.size_cm - 0.1).abs() < 1e-9 {
            let (b, ci) = super::slope_through_origin(&xd, &yd);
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
    (checks, rows)
}
