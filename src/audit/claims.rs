//! The paper's claims (reading.md sect. 7, claims 3-22), each recomputed
//! from the snapshot's primitives: the gas density and velocity the audit
//! interpolates at each grain, the model's c_s and Omega, the grain's size
//! and density. No claim reads a diagnostic the engine wrote about itself
//! (its Reynolds number, regime or mu).
//!
//! Claims on the final state (10, 14, 15, 17) are assessed only at the end
//! of the paper's 8000-yr dust phase; claims on the resolution (4's peak
//! density, 5, 6, 17) only at the paper's particle count.

use super::snapshot_data::{GasField, PhaseData};
use super::{check, not_assessable, reported, tol, Check, Context, DustRun, AU, PAPER_DUST_YR};
use crate::config::study::grain_label;
use crate::units;
use rand::{Rng, SeedableRng};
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

/// The claim checks.
pub fn checks(cx: &Context) -> Vec<Check> {
    let model = cx.model;
    let dust = cx.dust;
    let mut checks = Vec::new();
    let r_trust = cx.r_trust();
    let zone = cx.zone();
    let trusted = |r: f64| r >= r_trust && r <= 300.0 * AU;
    let is = |d: &DustRun, s: f64| (d.size_cm - s).abs() < 1e-9 * s.max(1.0);

    // ---- claims 3, 4: Reynolds numbers and regimes, from primitives ----
    // Re = 2 s |v_d - v_g| / nu with nu = lambda c_s / 2 and lambda =
    // mu m_H / (rho_g sigma_H2) at the audit's gas density (eq. 18)
    let (mut re_max, mut re_all) = (0.0f64, 0.0f64);
    let (mut ep, mut all) = (0usize, 0usize);
    for (k, d) in dust.iter().enumerate() {
        for g in cx.last[k].iter() {
            if g.rho.is_nan() || g.rho <= 0.0 {
                continue;
            }
            let re = g.reynolds;
            re_all = re_all.max(re);
            if trusted(g.r) {
                re_max = re_max.max(re);
                if d.size_cm <= 100.0 + 1e-9 {
                    all += 1;
                    ep += g.epstein as usize;
                }
            }
        }
    }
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
    let rho_max = cx.relaxed.gas.rho.iter().copied().fold(0.0f64, f64::max);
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
    let relaxed = cx.relaxed;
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
            let m = super::median(c.iter().map(|x| x.1).collect());
            if m < 1.0 {
                found = c[0].0 / AU;
                break;
            }
        }
        found
    };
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
    let (hmin, hmax) = relaxed
        .gas
        .h
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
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
        for (k, d) in dust.iter().enumerate() {
            if !cx.paper_n {
                if [0.01, 0.1, 1.0, 10.0].iter().any(|&s| is(d, s)) {
                    checks.push(not_assessable(
                        format!("claim7.mu[{}, to 200 AU]", grain_label(d.size_cm / units::LENGTH_CM)),
                        "claim 7: the mu = 1 zones of Fig. 3",
                        "mu follows the gas density, which below the paper's 25 000 gas is not resolved inside ~60 AU",
                    ));
                }
                continue;
            }
            let label = grain_label(d.size_cm / units::LENGTH_CM);
            let mu: Vec<f64> = cx.last[k]
                .iter()
                .filter(|g| g.r >= r_trust && g.r < 200.0 * AU && g.t_s.is_finite())
                .map(|g| 1.0 / (model.omega(g.r) * g.t_s))
                .collect();
            if mu.is_empty() {
                continue;
            }
            let frac = mu.iter().filter(|&&m| m > 1.0).count() as f64 / mu.len() as f64;
            let mu_max = mu.iter().copied().fold(0.0f64, f64::max);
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
    let sigma_ratio = |d: &DustRun, lo: f64, hi: f64| -> f64 {
        let m = |p: &PhaseData| -> f64 {
            (0..p.len())
                .filter(|&i| p.r(i) >= lo * AU && p.r(i) < hi * AU)
                .map(|i| p.mass[i])
                .sum()
        };
        m(&d.last.dust) / m(&d.first.dust).max(1e-300)
    };
    let final_state = "a claim on the end of the 8000-yr dust phase";
    for d in dust {
        let full = d.dust_yr >= PAPER_DUST_YR * 0.999;
        if is(d, 1000.0) {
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
                reported("claim10.no_increase[10 m]".into(), "claim 10", final_state, peak)
            });
        }
        if is(d, 0.1) {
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
                reported("claim14.outer_depleted[1 mm]".into(), "claim 14", final_state, outer)
            });
        }
        if is(d, 1e-4) {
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
            let scatter = sc[sc.len() / 2];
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
    let mut ratio_max = 0.0f64;
    for (k, d) in dust.iter().enumerate() {
        let dust_field = GasField::new(&d.last.dust);
        let mut per_bin: BTreeMap<i64, (f64, usize)> = BTreeMap::new();
        for (i, g) in cx.last[k].iter().enumerate() {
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
        for (_, (s, n)) in per_bin {
            if n >= 10 {
                ratio_max = ratio_max.max(s / n as f64);
            }
        }
    }
    let full = dust.iter().all(|d| d.dust_yr >= PAPER_DUST_YR * 0.999);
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
    checks
}
