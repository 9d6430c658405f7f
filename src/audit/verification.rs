//! The analytic references themselves, against hand calculations and
//! their own equations: a wrong constant in `crate::analytic` fails here
//! before it can make every other check agree with a wrong reference.
//! And the engine's gravity and orbit integration on the grains that the
//! drag leaves alone: their orbital energy about the model's star.

use super::snapshot_data::{PhaseData, SnapshotData};
use super::{check, not_assessable, tol, Check, Context, DustRun, AU, YR};
use crate::analytic::disk_model::{self as dm, PowerLawDisk};
use crate::analytic::{drift, settling};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The reference checks.
pub fn checks(cx: &Context) -> Vec<Check> {
    let model = cx.model;
    let mut checks = Vec::new();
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
    // the engine's equation of state against the paper's (measured on the
    // relaxed gas: [`measure_eos`])
    if let Some(e) = &cx.relaxed.eos {
        checks.push(check(
            "eos.sound_speed[relaxed gas]".into(),
            "the sound speed of every gas particle (the engine's EOS, as the snapshot carries it) against the disk model's c_s(r) = c0 (r / r0)^-q at its cylindrical radius about the origin, where the EOS is centred, max |ratio - 1|",
            e.worst_about_origin,
            format!(
                "< {} (about the star, {:.3} AU from the origin: {:.1e})",
                tol("audit_eos_sound_speed"),
                e.star_offset_au,
                e.worst_about_star
            ),
            "audit_eos_sound_speed",
            e.worst_about_origin < tol("audit_eos_sound_speed"),
        ));
    }
    // the star's mass that the drag-free grains orbit ([`measure_star_mass`])
    for d in cx.runs {
        let Some(m) = &d.star_mass else { continue };
        let (x, y) = (&m.x, &m.y);
        if x.len() < 30 {
            continue;
        }
        let (eps, lo, hi) =
            super::stats::lad_slope_interval(x, y, 200, super::stats::seed_for(11, d.size_cm));
        let t = tol("audit_star_mass");
        let name = format!("star_mass[{}, drag-free]", d.label);
        let what = "the star's mass the drag-free grains orbit (t_s > 1000 x the dust phase at its start and at its end), relative to the model's, minus 1: LAD slope of each grain's change of E = v^2/2 - G M / r on G M (1/r_1 - 1/r_0), dust added to end";
        let expected = format!(
            "0 +- {t}, whole 95% interval [{lo:.1e}, {hi:.1e}] ({} grains)",
            x.len()
        );
        // judged only where the measurement resolves the tolerance: an
        // interval wider than it decides nothing either way
        checks.push(if 0.5 * (hi - lo) > t {
            Check {
                expected,
                ..super::reported(
                    name,
                    what,
                    "the 95% interval is wider than the tolerance: too few drag-free grains to resolve it",
                    eps,
                )
            }
        } else {
            check(
                name,
                what,
                eps,
                expected,
                "audit_star_mass",
                lo >= -t && hi <= t,
            )
        });
    }
    checks
}

/// The grains whose orbits the energy check judges: t_s over the dust
/// phase at least this.
pub const DRAG_FREE_TS_OVER_SPAN: f64 = 1000.0;

/// The engine's sound speed against the model's over the relaxed gas.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EosSamples {
    /// max |c_s / c_s,model(r) - 1|, r about the origin (where the EOS is
    /// centred).
    pub worst_about_origin: f64,
    /// The same with r about the star.
    pub worst_about_star: f64,
    /// The star's distance from the origin, AU.
    pub star_offset_au: f64,
}

/// Measure the EOS on the relaxed gas (None when the snapshot carries no
/// sound speeds).
pub fn measure_eos(model: &PowerLawDisk, relaxed: &SnapshotData) -> Option<EosSamples> {
    // each gas particle of the relaxed disk against c_s(r) of the disk
    // model at its cylindrical radius about the coordinate origin, where
    // the EOS is centred (as Phantom's locally isothermal ieos = 3; the
    // star starts there and moves by its reflex); the offset about the
    // star itself is reported beside
    let g = &relaxed.gas;
    if g.cs.len() != g.len() || g.is_empty() {
        return None;
    }
    let sp = relaxed.star_pos;
    let worst = |about_star: bool| {
        (0..g.len())
            .map(|i| {
                let [x, y, _] = g.pos[i];
                let r = if about_star {
                    g.r(i)
                } else {
                    ((x + sp[0]).powi(2) + (y + sp[1]).powi(2)).sqrt()
                };
                (g.cs[i] / model.sound_speed(r) - 1.0).abs()
            })
            .fold(0.0f64, f64::max)
    };
    Some(EosSamples {
        worst_about_origin: worst(false),
        worst_about_star: worst(true),
        star_offset_au: (sp[0] * sp[0] + sp[1] * sp[1]).sqrt() / AU,
    })
}

/// The drag-free grains' orbital energies: per grain `x = G M (1/r_1 -
/// 1/r_0)`, `y = E_1 - E_0` (erg/g), dust added to end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StarMassSamples {
    /// G M (1/r_1 - 1/r_0).
    pub x: Vec<f64>,
    /// The change of E = v^2/2 - G M / r.
    pub y: Vec<f64>,
}

/// Measure the drag-free grains of a dust run (`first_gas`, `last_gas`:
/// the gas at each grain of `d.first` and `d.last`; a grain is drag-free
/// when its t_s exceeds [`DRAG_FREE_TS_OVER_SPAN`] dust phases at both). About a star of the model's mass M (plus what
/// it accreted) a grain's energy E = v^2/2 - G M / r is conserved; about M
/// (1 + eps) it is E' = v^2/2 - G M (1 + eps) / r that is, and the E
/// computed with M = E' + eps G M / r changes by eps G M (1/r_1 - 1/r_0)
/// between two snapshots. The LAD slope of the change on that over the
/// grains measures eps: the engine's gravity, its star and its orbit
/// integration judged against the disk model. None when the run has no
/// drag-free grains.
pub fn measure_star_mass(
    model: &PowerLawDisk,
    d: &DustRun,
    first_gas: &[super::GasAtGrain],
    last_gas: &[super::GasAtGrain],
) -> Option<StarMassSamples> {
    let span = (d.last.time_yr - d.first.time_yr) * YR;
    if span <= 0.0 {
        return None;
    }
    let m0 = model.star_mass + d.first.accreted_g;
    let m1 = model.star_mass + d.last.accreted_g;
    let at_end: BTreeMap<u64, usize> = (0..d.last.dust.len())
        .map(|i| (d.last.dust.id[i], i))
        .collect();
    let r = |p: &PhaseData, k: usize| {
        let [a, b, c] = p.pos[k];
        (a * a + b * b + c * c).sqrt()
    };
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for (i, g) in first_gas.iter().enumerate() {
        let drag_free = g.t_s > DRAG_FREE_TS_OVER_SPAN * span;
        if !drag_free || d.first.dust.r(i) <= 20.0 * AU {
            continue;
        }
        let Some(&j) = at_end.get(&d.first.dust.id[i]) else {
            continue;
        };
        // drag-free at the end too: a grain above a thin layer of gas at
        // the start may fall into the disk and lose energy to the drag
        // (at 25 000 gas, 36 such 1 mm grains read eps = -0.39)
        let drag_free_at_end = last_gas[j].t_s > DRAG_FREE_TS_OVER_SPAN * span;
        if !drag_free_at_end {
            continue;
        }
        let e0 = d.first.dust.specific_energy(i, m0);
        let e1 = d.last.dust.specific_energy(j, m1);
        x.push(
            crate::units::G_CGS
                * model.star_mass
                * (1.0 / r(&d.last.dust, j) - 1.0 / r(&d.first.dust, i)),
        );
        y.push(e1 - e0);
    }
    (!x.is_empty()).then_some(StarMassSamples { x, y })
}
