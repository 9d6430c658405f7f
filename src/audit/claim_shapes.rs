//! The shape of the dust distribution: claims 8, 9, 11-13, 16, 19, 21 and
//! 22 (reference/paper_reading.md sect. 4), each measured from the grains'
//! positions and velocities, the audit's gas at each grain and the disk
//! model, and judged with an interval.
//!
//! Per run ([`measure`], kept in the reduction):
//! - four log bands from the trusted radius to 300 AU: the dust's and the
//!   gas's z_rms / H, Sigma_d(end) / Sigma_d(0), the mass fraction above
//!   one scale height at the start and the end;
//! - the grains with mu = 1 / (Omega t_s) > 1 in the trusted disk at the
//!   end: their z_rms / H, and the scatter of their v_z about the settling
//!   speed of eq. 22 over that speed at the layer's rms height (claim 9);
//! - the peak of Sigma_d(end) / Sigma_d(0) over eight log bins;
//! - 135-165 AU: z / z_rms at the start and the end (claim 19);
//! - at 400 yr and at the end: the fraction of trusted grains whose
//!   vertical slip points away from the midplane, and the rms vertical slip
//!   (claim 21).
//!
//! Checks ([`checks`]) compare sizes where the claim does: each needs its
//! sizes reduced by this code, and says which are missing otherwise.

use super::reduction::RunReduction;
use super::stats::{bootstrap_interval, seed_for};
use super::{check, not_assessable, reported, tol, Check, Context, DustRun, GasAtGrain, AU};
use crate::analytic::disk_model::PowerLawDisk;
use serde::{Deserialize, Serialize};

const REPS: usize = 400;

/// A value with its 95% interval.
pub type Interval = (f64, f64, f64);

/// One radial band at the end against the start.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Band {
    /// Inner and outer radius, AU.
    pub r_au: (f64, f64),
    /// Grains there at the start and at the end.
    pub n: (usize, usize),
    /// The dust's z_rms / H at the end (bootstrap over the grains).
    pub zrms_dust: Interval,
    /// The gas's z_rms / H at the end.
    pub zrms_gas: f64,
    /// Sigma_d(end) / Sigma_d(0) (Poisson on the two counts).
    pub sigma_ratio: Interval,
    /// Mass fraction of the band's dust above one scale height: start, end
    /// (Wilson interval at the end).
    pub above_h: (f64, Interval),
}

/// What the shape claims read of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShapeSamples {
    /// Four log bands, the trusted radius to 300 AU.
    pub bands: Vec<Band>,
    /// Grains with mu > 1 in the trusted disk at the end: count, z_rms / H.
    pub mu_zone: Option<(usize, Interval)>,
    /// Claim 9: rms of v_z + z Omega^2 t_s over rms of z Omega^2 t_s, the
    /// mu > 1 grains at the end.
    pub noise_over_settling: Option<Interval>,
    /// Peak Sigma_d(end) / Sigma_d(0) over eight log bins of the trusted
    /// disk: radius [AU], ratio.
    pub sigma_peak: (f64, Interval),
    /// Claim 19: z / z_rms in 135-165 AU, start and end (sorted), and
    /// z_rms(end) / z_rms(0).
    pub at150: Option<(Vec<f32>, Vec<f32>, Interval)>,
    /// Claim 21: of the trusted grains added at |z| > H/2, the fraction on
    /// the other side of the midplane at 400 yr (Wilson interval): a
    /// swinging grain crosses it, an overdamped one creeps toward it.
    pub crossed_400: Interval,
    /// Claim 21: their vertical energy sum (w^2 + Omega^2 z^2) at the end
    /// over that at 400 yr (1 without damping).
    pub energy_decay: Interval,
}

/// Wilson 95% interval of a fraction k / n.
fn wilson(k: usize, n: usize) -> Interval {
    if n == 0 {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    let (p, nf, z) = (k as f64 / n as f64, n as f64, 1.96f64);
    let c = (p + z * z / (2.0 * nf)) / (1.0 + z * z / nf);
    let w = z / (1.0 + z * z / nf) * (p * (1.0 - p) / nf + z * z / (4.0 * nf * nf)).sqrt();
    (p, c - w, c + w)
}

/// m1 / m0 with the counting interval of n1 and n0 grains.
fn count_ratio(m1: f64, m0: f64, n1: usize, n0: usize) -> Interval {
    let r = m1 / m0.max(1e-300);
    if n1 == 0 || n0 == 0 {
        return (r, 0.0, f64::INFINITY);
    }
    let s = (1.0 / n1 as f64 + 1.0 / n0 as f64).sqrt() * 1.96;
    (r, r * (-s).exp(), r * s.exp())
}

fn rms(v: &[f64], ix: &[usize]) -> f64 {
    (ix.iter().map(|&i| v[i] * v[i]).sum::<f64>() / ix.len().max(1) as f64).sqrt()
}

/// [`rms`] over every element.
fn rms_all(v: &[f64]) -> f64 {
    rms(v, &(0..v.len()).collect::<Vec<_>>())
}

fn rms_interval(v: &[f64], seed: u64) -> Interval {
    let (lo, hi) = bootstrap_interval(v.len(), REPS, seed, |ix| rms(v, ix));
    (rms_all(v), lo, hi)
}

/// Measure one run (`gas400`, `last_gas`: the gas at each grain of
/// `d.at400` and `d.last`; `r_trust` in cm).
pub fn measure(
    model: &PowerLawDisk,
    d: &DustRun,
    gas400: &[GasAtGrain],
    last_gas: &[GasAtGrain],
    r_trust: f64,
) -> ShapeSamples {
    let (first, last) = (&d.first.dust, &d.last.dust);
    let z_h =
        |p: &super::snapshot_data::PhaseData, i: usize| p.pos[i][2] / model.scale_height(p.r(i));
    let seed = |tag: u64| seed_for(tag, d.size_cm);
    let r_out = 300.0 * AU;
    let edges = |n: usize| -> Vec<f64> {
        (0..=n)
            .map(|k| r_trust * (r_out / r_trust).powf(k as f64 / n as f64))
            .collect()
    };
    let in_band = |p: &super::snapshot_data::PhaseData, lo: f64, hi: f64| -> Vec<usize> {
        (0..p.len())
            .filter(|&i| p.r(i) >= lo && p.r(i) < hi)
            .collect()
    };
    let mass = |p: &super::snapshot_data::PhaseData, ix: &[usize]| -> f64 {
        ix.iter().map(|&i| p.mass[i]).sum()
    };
    // Sigma_d(end) / Sigma_d(0) in [lo, hi), with its counting interval
    let sigma_ratio = |i0: &[usize], i1: &[usize]| {
        count_ratio(mass(last, i1), mass(first, i0), i1.len(), i0.len())
    };
    let e4 = edges(4);
    let bands = e4
        .windows(2)
        .enumerate()
        .map(|(b, w)| {
            let (i0, i1) = (in_band(first, w[0], w[1]), in_band(last, w[0], w[1]));
            let zd: Vec<f64> = i1.iter().map(|&i| z_h(last, i)).collect();
            let gas = in_band(&d.last.gas, w[0], w[1]);
            let zg: Vec<f64> = gas.iter().map(|&i| z_h(&d.last.gas, i)).collect();
            let above = |p: &super::snapshot_data::PhaseData, ix: &[usize]| -> usize {
                ix.iter().filter(|&&i| z_h(p, i).abs() > 1.0).count()
            };
            Band {
                r_au: (w[0] / AU, w[1] / AU),
                n: (i0.len(), i1.len()),
                zrms_dust: rms_interval(&zd, seed(80 + b as u64)),
                zrms_gas: rms_all(&zg),
                sigma_ratio: sigma_ratio(&i0, &i1),
                above_h: (
                    above(first, &i0) as f64 / i0.len().max(1) as f64,
                    wilson(above(last, &i1), i1.len()),
                ),
            }
        })
        .collect();
    // the mu > 1 grains of the trusted disk at the end
    let mu_ix: Vec<usize> = (0..last.len())
        .filter(|&i| {
            let g = &last_gas[i];
            g.r >= r_trust && g.r <= r_out && g.t_s.is_finite() && model.omega(g.r) * g.t_s < 1.0
        })
        .collect();
    let (mu_zone, noise_over_settling) = if mu_ix.len() >= 20 {
        let zd: Vec<f64> = mu_ix.iter().map(|&i| z_h(last, i)).collect();
        let settle: Vec<f64> = mu_ix
            .iter()
            .map(|&i| {
                let om = model.omega(last_gas[i].r);
                -last.pos[i][2] * om * om * last_gas[i].t_s
            })
            .collect();
        let dev: Vec<f64> = mu_ix
            .iter()
            .zip(&settle)
            .map(|(&i, s)| last.vel[i][2] - s)
            .collect();
        let ratio = |ix: &[usize]| rms(&dev, ix) / rms(&settle, ix);
        let (lo, hi) = bootstrap_interval(dev.len(), REPS, seed(90), ratio);
        (
            Some((mu_ix.len(), rms_interval(&zd, seed(91)))),
            Some((rms_all(&dev) / rms_all(&settle), lo, hi)),
        )
    } else {
        (None, None)
    };
    // the peak Sigma_d ratio over eight log bins
    let e8 = edges(8);
    let sigma_peak = e8
        .windows(2)
        .map(|w| {
            let (i0, i1) = (in_band(first, w[0], w[1]), in_band(last, w[0], w[1]));
            ((w[0] * w[1]).sqrt() / AU, sigma_ratio(&i0, &i1))
        })
        .filter(|(_, r)| r.0.is_finite())
        .fold((f64::NAN, (f64::NAN, f64::NAN, f64::NAN)), |best, x| {
            if best.1 .0.is_nan() || x.1 .0 > best.1 .0 {
                x
            } else {
                best
            }
        });
    // claim 19: the profile at 150 AU, scaled by its width
    let at150 = {
        let (i0, i1) = (
            in_band(first, 135.0 * AU, 165.0 * AU),
            in_band(last, 135.0 * AU, 165.0 * AU),
        );
        (i0.len() >= 30 && i1.len() >= 30).then(|| {
            let z0: Vec<f64> = i0.iter().map(|&i| first.pos[i][2]).collect();
            let z1: Vec<f64> = i1.iter().map(|&i| last.pos[i][2]).collect();
            let (w0, w1) = (rms_all(&z0), rms_all(&z1));
            let scaled = |v: &[f64], w: f64| {
                let mut s: Vec<f32> = v.iter().map(|z| (z / w) as f32).collect();
                s.sort_by(f32::total_cmp);
                s
            };
            let (lo, hi) = bootstrap_interval(z1.len(), REPS, seed(92), |ix| rms(&z1, ix) / w0);
            (scaled(&z0, w0), scaled(&z1, w1), (w1 / w0, lo, hi))
        })
    };
    // claim 21: swings through the midplane, and their damping: each
    // trusted grain's vertical slip w and Omega z
    let vertical =
        |p: &super::snapshot_data::PhaseData, gas: &[GasAtGrain]| -> (Vec<f64>, Vec<f64>) {
            (0..p.len())
                .filter(|&i| gas[i].r >= r_trust && gas[i].r <= r_out && gas[i].rho > 0.0)
                .map(|i| {
                    (
                        p.vel[i][2] - gas[i].vel[2],
                        model.omega(gas[i].r) * p.pos[i][2],
                    )
                })
                .unzip()
        };
    let all = |v: &[f64]| (0..v.len()).collect::<Vec<_>>();
    let (w400, oz400) = vertical(&d.at400.dust, gas400);
    let (w_end, oz_end) = vertical(last, last_gas);
    let sq = |v: &[f64], ix: &[usize]| ix.iter().map(|&i| v[i] * v[i]).sum::<f64>();
    // the same grains at injection and at 400 yr, by id
    let crossed_400 = {
        let z0: std::collections::HashMap<u64, f64> = (0..first.len())
            .filter(|&i| {
                let r = first.r(i);
                r >= r_trust && r <= r_out && z_h(first, i).abs() > 0.5
            })
            .map(|i| (first.id[i], first.pos[i][2]))
            .collect();
        let a = &d.at400.dust;
        let (mut n, mut k) = (0usize, 0usize);
        for i in 0..a.len() {
            if let Some(z) = z0.get(&a.id[i]) {
                n += 1;
                k += (a.pos[i][2] * z < 0.0) as usize;
            }
        }
        wilson(k, n)
    };
    // the energy per grain, end over 400 yr (two samples: the ratio of
    // means, each resampled)
    let e_mean =
        |w: &[f64], oz: &[f64], ix: &[usize]| (sq(w, ix) + sq(oz, ix)) / ix.len().max(1) as f64;
    let e400 = e_mean(&w400, &oz400, &all(&w400));
    let (lo, hi) = bootstrap_interval(w_end.len(), REPS, seed(94), |ix| {
        e_mean(&w_end, &oz_end, ix) / e400
    });
    let energy_decay = (
        e_mean(&w_end, &oz_end, &all(&w_end)) / e400.max(1e-300),
        lo,
        hi,
    );
    ShapeSamples {
        bands,
        mu_zone,
        noise_over_settling,
        sigma_peak,
        at150,
        crossed_400,
        energy_decay,
    }
}

/// The two-sample Kolmogorov-Smirnov distance of two sorted samples.
pub fn ks_distance(a: &[f32], b: &[f32]) -> f64 {
    let (mut i, mut j, mut d) = (0usize, 0usize, 0.0f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        d = d.max((i as f64 / a.len() as f64 - j as f64 / b.len() as f64).abs());
    }
    d
}

/// The KS distance two samples of these sizes exceed with probability
/// `alpha` when drawn from one distribution (asymptotic:
/// c(alpha) = sqrt(-ln(alpha / 2) / 2), 1.358 at 5%).
pub fn ks_critical(n: usize, m: usize, alpha: f64) -> f64 {
    (-(alpha / 2.0).ln() / 2.0).sqrt() * ((n + m) as f64 / (n * m) as f64).sqrt()
}

fn fmt(i: &Interval) -> String {
    format!("{:.3} [{:.3}, {:.3}]", i.0, i.1, i.2)
}

/// The shape checks.
pub fn checks(cx: &Context) -> Vec<Check> {
    let mut out = Vec::new();
    let full = |d: &RunReduction| d.dust_yr >= super::PAPER_DUST_YR * 0.999;
    let find = |s: f64| {
        cx.runs
            .iter()
            .find(|d| (d.size_cm - s).abs() < 1e-9 * s.max(1.0))
    };
    // the runs a check needs, or why it cannot be judged; a check whose
    // sizes are not all in this study is the other study's claim (a run of
    // the study that is missing is named by its own `run[...]` entry)
    let need = |sizes: &[(f64, &str)]| -> Result<Vec<(&RunReduction, &ShapeSamples)>, String> {
        let mut v = Vec::new();
        let mut why = Vec::new();
        for (s, label) in sizes {
            match find(*s) {
                None => return Err(String::new()),
                Some(d) if !full(d) => why.push(format!(
                    "{label}: a claim on the end of the 8000-yr dust phase ({:.0} yr run)",
                    d.dust_yr
                )),
                Some(d) => match &d.claims.shape {
                    None => why.push(format!(
                        "{label}: its reduction predates this check (measured at {}; measure the run again)",
                        d.measured_at
                    )),
                    Some(sh) => v.push((d, sh)),
                },
            }
        }
        if why.is_empty() {
            Ok(v)
        } else {
            Err(why.join("; "))
        }
    };
    let zone = cx.zone();

    // claim 8: inside mu > 1, the bigger grains' layer is thinner
    let what8 = "claim 8: inside mu > 1 the bigger grains leave a thinner layer, the smaller a thicker one (z_rms/H of the grains with mu > 1 at the end, trusted disk; each ratio bigger/smaller with its 95% interval)";
    match need(&[(1.0, "1 cm"), (0.1, "1 mm"), (0.01, "100 um")]) {
        Ok(v) => {
            let z: Vec<Option<Interval>> = v.iter().map(|(_, s)| s.mu_zone.map(|m| m.1)).collect();
            for (k, pair) in ["1 cm / 1 mm", "1 mm / 100 um"].iter().enumerate() {
                let name = format!("claim8.layer_ratio[{pair}, mu > 1]");
                match (z[k], z[k + 1]) {
                    (Some(a), Some(b)) => {
                        // the ratio's interval from the two independent intervals
                        let r = a.0 / b.0;
                        let hi = r
                            * (1.0
                                + ((a.2 / a.0 - 1.0).powi(2) + (1.0 - b.1 / b.0).powi(2)).sqrt());
                        out.push(Check {
                            expected: format!(
                                "< {} at the 95% upper bound ({hi:.3})",
                                tol("audit_claim8_ratio")
                            ),
                            ..check(
                                name,
                                what8,
                                r,
                                String::new(),
                                "audit_claim8_ratio",
                                hi < tol("audit_claim8_ratio"),
                            )
                        });
                    }
                    _ => out.push(not_assessable(
                        name,
                        what8,
                        "fewer than 20 grains with mu > 1 in the trusted disk",
                    )),
                }
            }
        }
        Err(why) if !why.is_empty() => {
            out.push(not_assessable("claim8.layer_ratio".into(), what8, &why))
        }
        Err(_) => {}
    }

    // claim 9: the layer's thickness is not resolved: the velocity scatter
    // about the settling law exceeds the settling speed at the layer's height
    let what9 = "claim 9: the dust layer's thickness is set by the particles' velocity scatter, not resolved (rms of v_z + z Omega^2 t_s over rms of z Omega^2 t_s, grains with mu > 1 at the end)";
    for (s, label) in [(1.0, "1 cm"), (0.1, "1 mm")] {
        let name = format!("claim9.noise_over_settling[{label}, mu > 1]");
        match need(&[(s, label)]) {
            Ok(v) => match v[0].1.noise_over_settling {
                Some(q) => out.push(Check {
                    expected: format!(
                        ">= {} at the 95% lower bound ({})",
                        tol("audit_claim9_noise"),
                        fmt(&q)
                    ),
                    ..check(
                        name,
                        what9,
                        q.0,
                        String::new(),
                        "audit_claim9_noise",
                        q.1 >= tol("audit_claim9_noise"),
                    )
                }),
                None => out.push(not_assessable(
                    name,
                    what9,
                    "fewer than 20 grains with mu > 1 in the trusted disk",
                )),
            },
            Err(why) if !why.is_empty() => out.push(not_assessable(name, what9, &why)),
            Err(_) => {}
        }
    }

    // claims 11-13: 1 m piles up in the inner disk; 10 cm is lost to the
    // star and gains less; 1 cm gains most
    let what11 = "claim 11: 1 m bodies settle in the inner disk and pile up there (innermost trusted band: Sigma_d(end)/Sigma_d(0) above 1 and dust z_rms/H below the gas's, each at its 95% bound)";
    match need(&[(100.0, "1 m")]) {
        Ok(v) => {
            let b = &v[0].1.bands[0];
            let settled = b.zrms_dust.2 / b.zrms_gas;
            let pass = b.sigma_ratio.1 > tol("audit_claim11_pileup") && settled < 1.0;
            out.push(Check {
                expected: format!("Sigma ratio lower bound > 1 ({}), z_rms,d upper bound / z_rms,g < 1 ({settled:.3})", fmt(&b.sigma_ratio)),
                ..check(format!("claim11.inner_pileup[1 m, {:.0}-{:.0} AU]", b.r_au.0, b.r_au.1), what11, b.sigma_ratio.0, String::new(), "audit_claim11_pileup", pass)
            });
        }
        Err(why) if !why.is_empty() => out.push(not_assessable(
            "claim11.inner_pileup[1 m]".into(),
            what11,
            &why,
        )),
        Err(_) => {}
    }
    let what12 = "claims 12-13: the peak of Sigma_d(end)/Sigma_d(0) in the trusted disk is ordered 1 cm > 1 m > 10 cm, and 10 cm loses more grains to the star than 1 m (intervals apart)";
    match need(&[(100.0, "1 m"), (10.0, "10 cm"), (1.0, "1 cm")]) {
        Ok(v) => {
            let (m1, c10, c1) = (
                v[0].1.sigma_peak.1,
                v[1].1.sigma_peak.1,
                v[2].1.sigma_peak.1,
            );
            let acc = |k: usize| v[k].0.coupling.accreted_fraction;
            out.push(Check {
                expected: format!(
                    "10 cm upper bound < 1 m lower bound (10 cm {}, 1 m {})",
                    fmt(&c10),
                    fmt(&m1)
                ),
                ..check(
                    format!("claim12.peak_below_1m[10 cm, {zone}]"),
                    what12,
                    c10.0 / m1.0,
                    String::new(),
                    "audit_claim12_order",
                    c10.2 * tol("audit_claim12_order") < m1.1,
                )
            });
            out.push(Check {
                expected: format!("> 1 m's {:.4}", acc(0)),
                ..check(
                    "claim12.accreted_above_1m[10 cm]".into(),
                    what12,
                    acc(1),
                    String::new(),
                    "audit_claim12_order",
                    acc(1) > acc(0),
                )
            });
            out.push(Check {
                expected: format!(
                    "1 cm lower bound > the larger of 1 m's and 10 cm's upper bounds (1 cm {})",
                    fmt(&c1)
                ),
                ..check(
                    format!("claim13.strongest_peak[1 cm, {zone}]"),
                    what12,
                    c1.0,
                    String::new(),
                    "audit_claim12_order",
                    c1.1 > tol("audit_claim12_order") * m1.2.max(c10.2),
                )
            });
        }
        Err(why) if !why.is_empty() => {
            out.push(not_assessable("claim12-13.peak_order".into(), what12, &why))
        }
        Err(_) => {}
    }

    // claim 16: flared above 1 m and below 10 um, not in between
    let f = tol("audit_claim16_flared");
    let what16 = "claim 16: 10 m and 1 um keep a flared disk (dust z_rms/H over the gas's >= the threshold in the three outer bands, lower bound), 10 cm to 100 um do not (upper bound below it in at least one)";
    let sizes16 = [
        (1000.0, "10 m", true),
        (1e-4, "1 um", true),
        (10.0, "10 cm", false),
        (1.0, "1 cm", false),
        (0.1, "1 mm", false),
        (0.01, "100 um", false),
    ];
    for (s, label, flared) in sizes16 {
        let name = format!("claim16.flared[{label}]");
        match need(&[(s, label)]) {
            Ok(v) => {
                let outer = &v[0].1.bands[1..];
                let lo = outer
                    .iter()
                    .map(|b| b.zrms_dust.1 / b.zrms_gas)
                    .fold(f64::INFINITY, f64::min);
                let hi_min = outer
                    .iter()
                    .map(|b| b.zrms_dust.2 / b.zrms_gas)
                    .fold(f64::INFINITY, f64::min);
                let mid = outer
                    .iter()
                    .map(|b| b.zrms_dust.0 / b.zrms_gas)
                    .fold(f64::INFINITY, f64::min);
                out.push(Check {
                    expected: if flared {
                        format!("flared: lowest lower bound >= {f} ({lo:.3})")
                    } else {
                        format!("not flared: some band's upper bound < {f} ({hi_min:.3})")
                    },
                    ..check(
                        name,
                        what16,
                        mid,
                        String::new(),
                        "audit_claim16_flared",
                        if flared { lo >= f } else { hi_min < f },
                    )
                });
            }
            Err(why) if !why.is_empty() => out.push(not_assessable(name, what16, &why)),
            Err(_) => {}
        }
    }

    // claim 19: 100 um at 150 AU contracts with a self-similar shape
    let what19 = "claim 19: at 150 AU the 100 um profile contracts with a self-similar shape (135-165 AU: z_rms(end)/z_rms(0) upper bound < 1; two-sample KS distance of z/z_rms, start vs end, below its 5% critical value)";
    match need(&[(0.01, "100 um")]) {
        Ok(v) => match &v[0].1.at150 {
            Some((z0, z1, w)) => {
                let (dks, crit) = (
                    ks_distance(z0, z1),
                    ks_critical(z0.len(), z1.len(), tol("audit_claim19_ks")),
                );
                out.push(Check {
                    expected: format!("< 1 at the upper bound ({})", fmt(w)),
                    ..check(
                        "claim19.contraction[100 um, 150 AU]".into(),
                        what19,
                        w.0,
                        String::new(),
                        "audit_claim19_ks",
                        w.2 < 1.0,
                    )
                });
                out.push(Check {
                    expected: format!(
                        "< {crit:.4} (KS at {}, {} and {} grains)",
                        tol("audit_claim19_ks"),
                        z0.len(),
                        z1.len()
                    ),
                    ..check(
                        "claim19.self_similar[100 um, 150 AU]".into(),
                        what19,
                        dks,
                        String::new(),
                        "audit_claim19_ks",
                        dks < crit,
                    )
                });
            }
            None => out.push(not_assessable(
                "claim19.contraction[100 um, 150 AU]".into(),
                what19,
                "fewer than 30 grains in 135-165 AU",
            )),
        },
        Err(why) if !why.is_empty() => out.push(not_assessable(
            "claim19.contraction[100 um, 150 AU]".into(),
            what19,
            &why,
        )),
        Err(_) => {}
    }

    // claim 21: 1 cm and 10 cm swing through the midplane, damped
    let what21 = "claim 21: early on 1 cm and 10 cm grains swing through the midplane (of the trusted grains added at |z| > H/2, the fraction on the other side of it at 400 yr, lower bound above the threshold: an overdamped grain creeps toward it and does not cross), and the gas damps the swings (their vertical energy, sum (w^2 + Omega^2 z^2) with w the vertical slip, at the end over 400 yr, upper bound < 1)";
    for (s, label) in [(10.0, "10 cm"), (1.0, "1 cm")] {
        match need(&[(s, label)]) {
            Ok(v) => {
                let sh = v[0].1;
                let a = sh.crossed_400;
                out.push(Check {
                    expected: format!(
                        "lower bound > {} ({})",
                        tol("audit_claim21_crossed"),
                        fmt(&a)
                    ),
                    ..check(
                        format!("claim21.swing[{label}, 400 yr]"),
                        what21,
                        a.0,
                        String::new(),
                        "audit_claim21_crossed",
                        a.1 > tol("audit_claim21_crossed"),
                    )
                });
                let dcy = sh.energy_decay;
                out.push(Check {
                    expected: format!("< 1 at the upper bound ({})", fmt(&dcy)),
                    ..check(
                        format!("claim21.damped[{label}]"),
                        what21,
                        dcy.0,
                        String::new(),
                        "audit_claim21_crossed",
                        dcy.2 < 1.0,
                    )
                });
            }
            Err(why) if !why.is_empty() => out.push(not_assessable(
                format!("claim21.swing[{label}, 400 yr]"),
                what21,
                &why,
            )),
            Err(_) => {}
        }
    }
    // the smaller sizes beside them, reported: an overdamped grain does
    // not cross the midplane
    for (s, label) in [(0.1, "1 mm"), (0.01, "100 um")] {
        if let Ok(v) = need(&[(s, label)]) {
            out.push(reported(
                format!("claim21.swing[{label}, 400 yr]"),
                what21,
                "reported beside 1 cm and 10 cm: a smaller size, for comparison",
                v[0].1.crossed_400.0,
            ));
        }
    }

    // claim 22: at a fixed height the intermediate sizes are depleted
    let what22 = "claim 22: at a fixed height (one scale height) the intermediate sizes are depleted (fraction of the dust above H at the end over the start, band 2 of 4; the smallest ratio is at a size between 10 m and 1 um, its upper bound below both extremes' lower bounds)";
    let all8 = [
        (1000.0, "10 m"),
        (100.0, "1 m"),
        (10.0, "10 cm"),
        (1.0, "1 cm"),
        (0.1, "1 mm"),
        (0.01, "100 um"),
        (1e-3, "10 um"),
        (1e-4, "1 um"),
    ];
    match need(&all8) {
        Ok(v) => {
            let ratio = |sh: &ShapeSamples| {
                let b = &sh.bands[1];
                let f0 = b.above_h.0.max(1e-300);
                (
                    b.above_h.1 .0 / f0,
                    b.above_h.1 .1 / f0,
                    b.above_h.1 .2 / f0,
                )
            };
            let r: Vec<Interval> = v.iter().map(|(_, s)| ratio(s)).collect();
            let (kmin, rmin) = r
                .iter()
                .enumerate()
                .min_by(|a, b| a.1 .0.total_cmp(&b.1 .0))
                .map(|(k, x)| (k, *x))
                .unwrap();
            let ends = r[0].1.min(r[r.len() - 1].1);
            let pass =
                kmin > 0 && kmin < r.len() - 1 && rmin.2 * tol("audit_claim22_depletion") < ends;
            out.push(Check {
                expected: format!("minimum at an intermediate size ({}: {}), below 10 m's and 1 um's lower bounds ({ends:.3})", all8[kmin].1, fmt(&rmin)),
                ..check(format!("claim22.depleted_at_h[{:.0}-{:.0} AU]", v[0].1.bands[1].r_au.0, v[0].1.bands[1].r_au.1), what22, rmin.0, String::new(), "audit_claim22_depletion", pass)
            });
        }
        Err(why) if !why.is_empty() => {
            out.push(not_assessable("claim22.depleted_at_h".into(), what22, &why))
        }
        Err(_) => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ks_distance_of_a_sample_with_itself_is_zero_and_of_shifted_ones_their_gap() {
        let a: Vec<f32> = (0..100).map(|i| i as f32).collect();
        assert_eq!(ks_distance(&a, &a), 0.0);
        let b: Vec<f32> = (50..150).map(|i| i as f32).collect();
        assert!((ks_distance(&a, &b) - 0.5).abs() < 1e-12);
        assert!((ks_critical(100, 100, 0.05) - 0.19205).abs() < 1e-4);
    }

    #[test]
    fn wilson_interval_brackets_the_fraction() {
        let (p, lo, hi) = wilson(30, 100);
        assert!((p - 0.3).abs() < 1e-12 && lo < 0.3 && hi > 0.3);
        assert!(
            (lo - 0.2189).abs() < 1e-3 && (hi - 0.3958).abs() < 1e-3,
            "{lo} {hi}"
        );
    }
}
