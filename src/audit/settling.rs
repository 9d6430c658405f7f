//! Settling: the terminal slip of the grains against the support the gas
//! they sit in actually has, and against Garaud's law.
//!
//! A grain with `Omega t_s < 1/2` in gas of pressure acceleration `a_P`
//! slips through it at `v_d - v_g = -t_s a_P` (the gas feels `g + a_P`, the
//! grain `g` and the drag). In thermal hydrostatic balance `a_P,z = Omega^2
//! z`, which is Garaud's `-z Omega^2 t_s` (eq. 22); where h > H the SPH gas
//! is held up by its velocity noise too, and `a_P,z` is a fraction of
//! `Omega^2 z`. So the drag is judged against the gas's own support (the
//! audit's SPH gradient of `P = c_s^2 rho` at the grain, and eq. 19 at its
//! SPH density), and the paper's law is reported where h < H.

use super::stats::{lad_slope_interval, median, seed_for};
use super::{check, not_assessable, reported, tol, Check, Context, AU, DISK_RANGE};
use crate::analytic::settling;
use crate::config::study::grain_label;
use crate::units;
use serde::{Deserialize, Serialize};

/// Radial bins of the settling table, AU.
pub const R_BINS_AU: [(f64, f64); 2] = [(50.0, 100.0), (100.0, 200.0)];
/// The terminal regime: `Omega t_s` below this.
pub const TERMINAL_OMEGA_TS: f64 = 0.5;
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

struct Grain {
    r: f64,
    slip_z: f64,
    support: f64,
    garaud: f64,
    resolved: bool,
}

fn slope(g: &[&Grain], f: impl Fn(&Grain) -> f64, seed: u64) -> (f64, f64, f64) {
    let x: Vec<f64> = g.iter().map(|p| f(p)).collect();
    let y: Vec<f64> = g.iter().map(|p| p.slip_z).collect();
    lad_slope_interval(&x, &y, REPS, seed)
}

/// The settling checks and table.
pub fn checks(cx: &Context) -> (Vec<Check>, Vec<SettlingRow>) {
    let model = cx.model;
    let delta = tol("audit_settling_slope");
    let (mut checks, mut rows) = (Vec::new(), Vec::new());
    let (r_lo, r_hi) = (DISK_RANGE.0 * AU, DISK_RANGE.1 * AU);
    for (k, d) in cx.dust.iter().enumerate() {
        let label = grain_label(d.size_cm / units::LENGTH_CM);
        let s = &d.at400;
        let t400 = s.time_yr - d.first.time_yr;
        let gas = &cx.at400[k];
        let grains: Vec<Grain> = (0..s.dust.len())
            .filter_map(|i| {
                let g = &gas[i];
                let om = model.omega(g.r);
                let ok = g.r >= r_lo
                    && g.r <= r_hi
                    && g.t_s.is_finite()
                    && om * g.t_s < TERMINAL_OMEGA_TS;
                ok.then(|| {
                    let z = s.dust.pos[i][2];
                    Grain {
                        r: g.r,
                        slip_z: s.dust.vel[i][2] - g.vel[2],
                        support: -g.t_s * g.acc_hydro[2],
                        garaud: settling::terminal_vz(z, om, g.t_s),
                        resolved: g.h < model.scale_height(g.r),
                    }
                })
            })
            .collect();
        let all: Vec<&Grain> = grains.iter().collect();
        let name = format!("settling_vs_support[{label}, 50-200 AU]");
        let what = "vertical slip (dust - SPH gas at the grain) vs -t_s a_z, the gas's own hydrodynamic (pressure and viscous) acceleration interpolated at the grain, and eq. 19 at its SPH density, terminal grains (Omega t_s < 0.5) ~400 yr after the dust is added; LAD slope, bootstrap 95% interval";
        // the slip expected from the gas, against the gas's velocity noise:
        // where it is below, the slope's interval cannot be narrower than
        // 1 +- delta whatever the drag does, and the size is no test of it
        let sigma_gas = {
            let v: Vec<f64> = (0..s.gas.len())
                .filter(|&i| s.gas.r(i) >= r_lo && s.gas.r(i) <= r_hi)
                .map(|i| s.gas.vel[i][2])
                .collect();
            let m = median(v.clone());
            1.4826 * median(v.iter().map(|x| (x - m).abs()).collect())
        };
        let sxx: f64 = grains.iter().map(|g| g.support * g.support).sum();
        // LAD's efficiency against least squares for Gaussian noise: 2/pi
        let expected_half_width =
            1.96 * (0.5 * std::f64::consts::PI).sqrt() * sigma_gas / sxx.sqrt();
        if all.len() < 30 {
            checks.push(not_assessable(
                name,
                what,
                "fewer than 30 terminal grains (Omega t_s < 0.5) in 50-200 AU",
            ));
        } else if expected_half_width.is_nan() || expected_half_width >= delta {
            checks.push(reported(
                name,
                what,
                &format!(
                    "the slip the gas's support predicts is below the gas's vertical velocity noise ({:.0} m/s): expected interval +-{expected_half_width:.2} > {delta}, so the size is no test of the drag",
                    sigma_gas / 100.0
                ),
                slope(&all, |g| g.support, seed_for(31, d.size_cm)).0,
            ));
        } else {
            let (b, lo, hi) = slope(&all, |g| g.support, seed_for(31, d.size_cm));
            checks.push(Check {
                expected: format!(
                    "1 +- {delta}, whole 95% interval [{lo:.2}, {hi:.2}] ({} grains, t+{t400:.0} yr)",
                    all.len()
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
        }
        // Garaud's law where the gas is resolved (h < H)
        let resolved: Vec<&Grain> = grains.iter().filter(|g| g.resolved).collect();
        let garaud_name = format!("garaud_slope[{label}, 50-200 AU, h < H]");
        if resolved.len() >= 30 {
            let (b, lo, hi) = slope(&resolved, |g| g.garaud, seed_for(41, d.size_cm));
            checks.push(Check {
                expected: format!("1 (paper eq. 22); 95% interval [{lo:.2}, {hi:.2}], {} grains", resolved.len()),
                ..reported(
                    garaud_name,
                    "vertical slip vs Garaud's -z Omega^2 t_s (eq. 22, t_s at the SPH density), terminal grains where the gas's h < H: the paper's law, which holds only where the gas is in thermal hydrostatic balance (reported; the drag is judged against the gas's own support above)",
                    "reported: the gas's support is the reference, this says how far the gas is from thermal balance",
                    b,
                )
            });
        } else if !all.is_empty() {
            checks.push(not_assessable(
                garaud_name,
                "Garaud's law, terminal grains where h < H",
                "fewer than 30 terminal grains where the gas's h < H (h > H at this particle count)",
            ));
        }
        for (b, &(lo, hi)) in R_BINS_AU.iter().enumerate() {
            let bin: Vec<&Grain> = grains
                .iter()
                .filter(|g| g.r >= lo * AU && g.r < hi * AU)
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
        let (mut xd, mut yd) = (Vec::new(), Vec::new());
        for (i, g) in gas.iter().enumerate() {
            let r = g.r;
            if r >= r_lo && r <= r_hi {
                xd.push(s.dust.pos[i][2] / AU);
                yd.push(s.dust.vel[i][2] / 1e5);
            }
        }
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
