//! The paper's claims (reference/paper_reading.md sect. 4, claims 3-22), each recomputed
//! from the snapshot's primitives: the gas density and velocity the audit
//! interpolates at each grain, the model's c_s and Omega, the grain's size
//! and density. No claim reads a diagnostic the engine wrote about itself
//! (its Reynolds number, regime or mu).
//!
//! Claims on the final state (10, 14, 15, 17) are assessed only at the end
//! of the paper's 8000-yr dust phase; claims on the resolution (4's peak
//! density, 5, 6, 17) only at the paper's particle count.

use super::reduction::RunReduction;
use super::snapshot_data::{GasField, PhaseData, SnapshotData};
use super::{
    check, not_assessable, reported, tol, Check, Context, DustRun, GasAtGrain, AU, PAPER_DUST_YR,
};
use crate::analytic::disk_model::PowerLawDisk;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Mass fractions of a phase in 10 log bins over [r0, r1) AU.
fn radial_fractions(p: &PhaseData, r0: f64, r1: f64, pick: impl Fn(usize) -> usize) -> [f64; 10] {
    let mut v = [0.0; 10];
    let mut tot = 0.0;
    for k in 0..p.len() {
        let i = pick(k);
        let r = p.r(i) / AU;
        if (r0..r1).contains(&r) {
            let b = ((r / r0).ln() / (r1 / r0).ln() * 10.0) as usize;
            v[b.min(9)] += p.mass[i];
            tot += p.mass[i];
        }
    }
    v.map(|x| x / f64::max(tot, 1e-300))
}

fn l1(a: &[f64; 10], b: &[f64; 10]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum()
}

/// What the claims read of one dust run, measured from its snapshots.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClaimSamples {
    /// Claim 3: the largest Re in the trusted disk, at the end.
    pub reynolds_max_trusted: f64,
    /// The largest Re at any radius.
    pub reynolds_max_all: f64,
    /// Claim 4: grains (s <= 1 m) in the trusted disk, and those in the
    /// Epstein regime.
    pub epstein_count: (usize, usize),
    /// Claim 7: over the trusted disk to 200 AU at the end: the fraction
    /// with mu > 1 and the largest mu (None when no grain is there).
    #[serde(default)]
    pub mu: Option<(f64, f64)>,
    /// Claims 10 and 14: Sigma_d(end) / Sigma_d(0) in 40-80, 80-150 and
    /// 150-300 AU.
    pub sigma_ratio: [f64; 3],
    /// Claim 15 (1 um only): the L1 change of the dust's radial mass
    /// fractions in the trusted disk, the gas's, and the sampling scatter.
    #[serde(default)]
    pub claim15: Option<(f64, f64, f64)>,
    /// Claim 17: the largest midplane dust/gas volume density ratio over
    /// log-R bins at the end.
    pub dust_to_gas_max: f64,
    /// Claims 8, 9, 11-13, 16, 19, 21, 22 (None in reductions measured
    /// before them).
    #[serde(default)]
    pub shape: Option<super::claim_shapes::ShapeSamples>,
}

/// What the claims read of the relaxed gas.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RelaxedClaims {
    /// Claim 4: the highest gas density, g/cm^3.
    pub rho_gas_max: f64,
    /// Claim 5: h/H by radius, the gas in radial order in chunks of 1/40 of
    /// the particles (at least 20): (inner radius [AU], median h/H).
    pub h_over_h_profile: Vec<(f64, f64)>,
    /// Claim 6: the smallest and largest h, cm.
    pub h_range_cm: (f64, f64),
}

/// Measure the relaxed gas for claims 4-6.
pub fn measure_relaxed(model: &PowerLawDisk, relaxed: &SnapshotData) -> RelaxedClaims {
    let g = &relaxed.gas;
    let mut hh: Vec<(f64, f64)> = (0..g.len())
        .map(|i| {
            let r = g.r(i);
            (r, g.h[i] / model.scale_height(r))
        })
        .collect();
    hh.sort_by(|a, b| a.0.total_cmp(&b.0));
    let chunk = (hh.len() / 40).max(20);
    RelaxedClaims {
        rho_gas_max: g.rho.iter().copied().fold(0.0f64, f64::max),
        h_over_h_profile: hh
            .chunks(chunk)
            .map(|c| (c[0].0 / AU, super::median(c.iter().map(|x| x.1).collect())))
            .collect(),
        h_range_cm: g
            .h
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h))),
    }
}

/// Measure one dust run for the claims (`last_gas`: the gas at each grain
/// of `d.last`; `r_trust`: the inner edge of the trusted disk, cm).
pub fn measure(
    model: &PowerLawDisk,
    d: &DustRun,
    gas400: &[GasAtGrain],
    last_gas: &[GasAtGrain],
    r_trust: f64,
) -> ClaimSamples {
    let trusted = |r: f64| r >= r_trust && r <= 300.0 * AU;
    // claims 3, 4: Re = 2 s |v_d - v_g| / nu with nu = lambda c_s / 2 and
    // lambda = mu m_H / (rho_g sigma_H2) at the audit's gas density (eq. 18)
    let (mut re_max, mut re_all) = (0.0f64, 0.0f64);
    let (mut ep, mut all) = (0usize, 0usize);
    for g in last_gas {
        if g.rho.is_nan() || g.rho <= 0.0 {
            continue;
        }
        re_all = re_all.max(g.reynolds);
        if trusted(g.r) {
            re_max = re_max.max(g.reynolds);
            if d.size_cm <= 100.0 + 1e-9 {
                all += 1;
                ep += g.epstein as usize;
            }
        }
    }
    // claim 7: mu = 1 / (Omega t_s), t_s from eq. 19 at the audit's density
    let mu: Vec<f64> = last_gas
        .iter()
        .filter(|g| g.r >= r_trust && g.r < 200.0 * AU && g.t_s.is_finite())
        .map(|g| 1.0 / (model.omega(g.r) * g.t_s))
        .collect();
    let mu = (!mu.is_empty()).then(|| {
        (
            mu.iter().filter(|&&m| m > 1.0).count() as f64 / mu.len() as f64,
            mu.iter().copied().fold(0.0f64, f64::max),
        )
    });
    // claims 10, 14: the dust distribution against t = 0
    let sigma_ratio = |lo: f64, hi: f64| -> f64 {
        let m = |p: &PhaseData| -> f64 {
            (0..p.len())
                .filter(|&i| p.r(i) >= lo * AU && p.r(i) < hi * AU)
                .map(|i| p.mass[i])
                .sum()
        };
        m(&d.last.dust) / m(&d.first.dust).max(1e-300)
    };
    let claim15 = ((d.size_cm - 1e-4).abs() < 1e-13).then(|| {
        let (r0, r1) = (r_trust / AU, 300.0);
        let first = radial_fractions(&d.first.dust, r0, r1, |i| i);
        let ld = l1(&radial_fractions(&d.last.dust, r0, r1, |i| i), &first);
        let lg = l1(
            &radial_fractions(&d.last.gas, r0, r1, |i| i),
            &radial_fractions(&d.first.gas, r0, r1, |i| i),
        );
        // the scatter between two samplings of the same distribution
        // with this many grains (a second seed's initial disk):
        // bootstrap resamples of the initial dust, median L1 to it
        let n = d.first.dust.len();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
        let mut sc: Vec<f64> = (0..41)
            .map(|_| {
                let pick: Vec<usize> = (0..n).map(|_| rng.random_range(0..n)).collect();
                l1(
                    &radial_fractions(&d.first.dust, r0, r1, |k| pick[k]),
                    &first,
                )
            })
            .collect();
        sc.sort_by(f64::total_cmp);
        (ld, lg, sc[sc.len() / 2])
    });
    // claim 17: the midplane dust-to-gas volume density ratio
    let dust_field = GasField::new(&d.last.dust);
    let mut per_bin: BTreeMap<i64, (f64, usize)> = BTreeMap::new();
    for (i, g) in last_gas.iter().enumerate() {
        let z = d.last.dust.pos[i][2];
        if g.r < 20.0 * AU || z.abs() > 0.2 * model.scale_height(g.r) {
            continue;
        }
        let (rho_d, _) = dust_field.at(d.last.dust.pos[i]);
        let b = ((g.r / AU).ln() * 5.0) as i64;
        let e = per_bin.entry(b).or_insert((0.0, 0));
        e.0 += rho_d / g.rho.max(1e-300);
        e.1 += 1;
    }
    let dust_to_gas_max = per_bin
        .values()
        .filter(|(_, n)| *n >= 10)
        .map(|(s, n)| s / *n as f64)
        .fold(0.0f64, f64::max);
    ClaimSamples {
        reynolds_max_trusted: re_max,
        reynolds_max_all: re_all,
        epstein_count: (all, ep),
        mu,
        sigma_ratio: [
            sigma_ratio(40.0, 80.0),
            sigma_ratio(80.0, 150.0),
            sigma_ratio(150.0, 300.0),
        ],
        claim15,
        dust_to_gas_max,
        shape: Some(super::claim_shapes::measure(
            model, d, gas400, last_gas, r_trust,
        )),
    }
}

/// The claim checks.
pub fn checks(cx: &Context) -> Vec<Check> {
    let runs = cx.runs;
    let mut checks = Vec::new();
    let zone = cx.zone();
    let is = |d: &RunReduction, s: f64| (d.size_cm - s).abs() < 1e-9 * s.max(1.0);

    // ---- claims 3, 4: Reynolds numbers and regimes, from primitives ----
    let re_max = runs
        .iter()
        .map(|d| d.claims.reynolds_max_trusted)
        .fold(0.0f64, f64::max);
    let re_all = runs
        .iter()
        .map(|d| d.claims.reynolds_max_all)
        .fold(0.0f64, f64::max);
    let all: usize = runs.iter().map(|d| d.claims.epstein_count.0).sum();
    let ep: usize = runs.iter().map(|d| d.claims.epstein_count.1).sum();
    checks.push(Check {
        expected: format!("< 1 (all radii: {re_all:.3e})"),
        ..check(
            format!("claim3.reynolds_max[{zone}]"),
            "claim 3: Re < 1 throughout the trusted disk (Re = 2 s |slip| / nu from the audit's gas density and velocity at each grain, nu = lambda c_s / 2; max over every grain of every run, final snapshots)",
            re_max,
            String::new(),
            "audit_claim3_reynolds",
            re_max < tol("audit_claim3_reynolds"),
        )
    });
    if all > 0 {
        let f = ep as f64 / all as f64;
        checks.push(check(
            format!("claim4.epstein_fraction[1 um-1 m, {zone}]"),
            "claim 4: Epstein for 1 um to 1 m (fraction of those grains with s < 9 lambda / 4, lambda from the audit's gas density at the grain)",
            f,
            ">= 0.99".into(),
            "audit_claim4_epstein",
            f >= 1.0 - tol("audit_claim4_epstein"),
        ));
    }
    let relaxed = &cx.relaxed.claims;
    let rho_max = relaxed.rho_gas_max;
    checks.push(if cx.paper_n {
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

    // ---- claims 5, 6: where h = H, the range of h ----
    let r_res = relaxed
        .h_over_h_profile
        .iter()
        .find(|c| c.1 < 1.0)
        .map_or(f64::NAN, |c| c.0);
    checks.push(if cx.paper_n {
        let f = tol("audit_claim5_factor");
        let (lo, hi) = if cx.high { (6.0 / f, 6.0 * f) } else { (20.0 / f, 40.0 * f) };
        check(
            "claim5.h_equals_H_radius".into(),
            "claim 5: the disk is unresolved (h > H) inside 6 AU (high res) / 20-40 AU (low res), AU",
            r_res,
            format!("[{lo}, {hi}] AU (paper /{f} to x{f})"),
            "audit_claim5_factor",
            r_res >= lo && r_res <= hi,
        )
    } else {
        reported(
            "claim5.h_equals_H_radius".into(),
            "claim 5: h = H at 6 AU (high) / 20-40 AU (low)",
            "scales with the particle count; needs the paper's >= 25 000 gas",
            r_res,
        )
    });
    let (hmin, hmax) = relaxed.h_range_cm;
    let hr = hmax / hmin;
    checks.push(if cx.paper_n {
        check(
            "claim6.h_range".into(),
            "claim 6: h varies by up to 1000x over the disk (max h / min h, relaxed gas)",
            hr,
            "[1e2, 1e4]".into(),
            "audit_claim6_decades",
            (hr.log10() - 3.0).abs() <= tol("audit_claim6_decades"),
        )
    } else {
        reported(
            "claim6.h_range".into(),
            "claim 6: h varies by up to 1000x",
            "the smallest h (inner disk) scales with the particle count; needs the paper's >= 25 000 gas",
            hr,
        )
    });

    // ---- claim 7: mu = 1 / (Omega t_s), t_s from eq. 19 at the audit's density ----
    if cx.high {
        for d in runs {
            if !cx.paper_n {
                if [0.01, 0.1, 1.0, 10.0].iter().any(|&s| is(d, s)) {
                    checks.push(not_assessable(
                        format!("claim7.mu[{}, to 200 AU]", d.label),
                        "claim 7: the mu = 1 zones of Fig. 3",
                        "mu follows the gas density, which below the paper's 25 000 gas is not resolved inside ~60 AU",
                    ));
                }
                continue;
            }
            let label = &d.label;
            let Some((frac, mu_max)) = d.claims.mu else {
                continue;
            };
            if [0.01, 0.1, 1.0].iter().any(|&s| is(d, s)) {
                checks.push(check(
                    format!("claim7.mu_above_1_fraction[{label}, to 200 AU]"),
                    "claim 7: a drag-dominated zone (mu > 1, mu = 1 / (Omega t_s) with eq. 19 at the audit's gas density) inside 200 AU for 100 um, 1 mm, 1 cm",
                    frac,
                    format!("> {}", tol("audit_claim7_fraction")),
                    "audit_claim7_fraction",
                    frac > tol("audit_claim7_fraction"),
                ));
            }
            if is(d, 10.0) {
                checks.push(check(
                    format!("claim7.mu_max[{label}, to 200 AU]"),
                    "claim 7: 10 cm never reaches mu = 1 (max mu from eq. 19 at the audit's gas density, trusted disk to 200 AU)",
                    mu_max,
                    "< 1".into(),
                    "audit_claim7_fraction",
                    mu_max < 1.0,
                ));
            }
        }
    }

    // ---- claims 10, 14, 15: the dust distribution against t = 0 ----
    let final_state = "a claim on the end of the 8000-yr dust phase";
    for d in runs {
        let full = d.dust_yr >= PAPER_DUST_YR * 0.999;
        if is(d, 1000.0) {
            let peak = d.claims.sigma_ratio.iter().copied().fold(0.0f64, f64::max);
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
                reported("claim10.no_increase[10 m]".into(), "claim 10", final_state, peak)
            });
        }
        if is(d, 0.1) {
            let outer = d.claims.sigma_ratio[2];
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
                reported("claim14.outer_depleted[1 mm]".into(), "claim 14", final_state, outer)
            });
        }
        if let Some((ld, lg, scatter)) = d.claims.claim15 {
            let k = tol("audit_claim15_scatter");
            let name = format!("claim15.indistinguishable[1 um, {zone}]");
            let what = "claim 15: 1 um indistinguishable from its initial distribution (L1 of the radial mass fractions vs t = 0, trusted disk, beyond the gas's own change)";
            checks.push(if full {
                Check {
                    expected: format!("<= gas's {lg:.4} + {k} x the sampling scatter {scatter:.4}"),
                    ..check(
                        name,
                        what,
                        ld,
                        String::new(),
                        "audit_claim15_scatter",
                        ld <= lg + k * scatter,
                    )
                }
            } else {
                reported(name, what, final_state, ld)
            });
        }
    }

    // ---- claim 17: the midplane dust-to-gas volume density ratio ----
    let ratio_max = runs
        .iter()
        .map(|d| d.claims.dust_to_gas_max)
        .fold(0.0f64, f64::max);
    let full = runs.iter().all(|d| d.dust_yr >= PAPER_DUST_YR * 0.999);
    let what17 = "claim 17: the midplane dust/gas volume density ratio rises from 1e-2 to ~10 at some radius (the audit's SPH dust and gas densities at the grains within 0.2 H of the midplane, max over log-R bins)";
    checks.push(if !cx.high {
        reported(
            "claim17.dust_to_gas_max".into(),
            what17,
            "a claim on the high-resolution runs (Fig. 4)",
            ratio_max,
        )
    } else if !full {
        reported(
            "claim17.dust_to_gas_max".into(),
            what17,
            final_state,
            ratio_max,
        )
    } else if !cx.paper_n {
        reported(
            "claim17.dust_to_gas_max".into(),
            what17,
            "the midplane density of a settled layer needs the paper's resolution (160 000 gas)",
            ratio_max,
        )
    } else {
        let f = tol("audit_claim17_factor");
        check(
            "claim17.dust_to_gas_max".into(),
            what17,
            ratio_max,
            format!("10 within x{f} (the OCR may say 1: reported beside)"),
            "audit_claim17_factor",
            (ratio_max / 10.0).ln().abs() <= f.ln(),
        )
    });
    checks.extend(super::claim_shapes::checks(cx));
    checks
}
