//! `dustsph multigrain`: a multigrain disk set beside its twin (the same
//! sizes without back-reaction, or as test particles): for every grain
//! size, by radius, the dust's rms height, its radial drift since it was
//! laid and its surface density, and the midplane's dust-to-gas ratio of
//! all sizes together; a table of where the two differ, and a figure.

use super::verification::draw;
use crate::io::snapshot;
use crate::particles::{Phase, Vec3};
use crate::units;
use crate::verification::figure::{Panel, Series, Style};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Radial bin edges, AU: 12 logarithmic bins over 1-300 AU.
fn edges() -> Vec<f64> {
    (0..=12)
        .map(|k| 10f64.powf(k as f64 * 300f64.log10() / 12.0))
        .collect()
}

/// One size's profiles (per radial bin; NaN where it has fewer than 10 grains).
#[derive(Debug, Clone)]
pub struct SizeProfile {
    /// Grain radius, cm.
    pub size_cm: f64,
    /// Grains in the bin (by their radius when laid).
    pub count: Vec<usize>,
    /// rms height at the end, AU, by the radius when laid.
    pub z_rms_au: Vec<f64>,
    /// Median radial displacement since laid, AU, by the radius when laid.
    pub drift_au: Vec<f64>,
    /// Surface density at the end, g/cm^2, by the radius at the end.
    pub sigma_g_cm2: Vec<f64>,
}

/// A run's profiles: each size's, and the midplane's dust-to-gas ratio.
#[derive(Debug, Clone)]
pub struct RunProfiles {
    /// Time since the dust was laid, yr.
    pub span_yr: f64,
    /// Each size, ascending.
    pub sizes: Vec<SizeProfile>,
    /// All sizes' dust over the gas within |z| < H/2 at the end, by radius.
    pub eps_midplane: Vec<f64>,
}

fn cylindrical(x: Vec3, star: Vec3) -> (f64, f64) {
    let d = x - star;
    ((d[0] * d[0] + d[1] * d[1]).sqrt(), d[2])
}

fn bin_of(e: &[f64], r_au: f64) -> Option<usize> {
    (r_au >= e[0] && r_au < e[e.len() - 1]).then(|| e.partition_point(|&x| x <= r_au) - 1)
}

/// The scale height `c_s / Omega_K` (code units) at a cylindrical radius,
/// from the EOS and the star of the run's resolved config (its manifest).
fn scale_height_of(dir: &Path) -> Result<impl Fn(f64) -> f64, String> {
    let path = dir.join("manifest.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let code = v["config_code"]
        .as_str()
        .ok_or_else(|| format!("{}: no config_code", path.display()))?;
    let exp: crate::config::Experiment =
        serde_saphyr::from_str(code).map_err(|e| format!("{}: {e}", path.display()))?;
    let eos = crate::runner::eos_of(&exp.physics.eos);
    let m = exp.physics.star.map_or(1.0, |s| s.mass);
    Ok(move |r: f64| eos.sound_speed(&Vec3::new(r, 0.0, 0.0)) / (m / r.powi(3)).sqrt())
}

/// Measure a run directory's `initial.h5` and `final.h5`.
pub fn measure(dir: &Path) -> Result<RunProfiles, String> {
    let scale_height = scale_height_of(dir)?;
    let first = snapshot::read(&dir.join("initial.h5"))?;
    let last = snapshot::read(&dir.join("final.h5"))?;
    let (p0, p1) = (&first.particles, &last.particles);
    let star0 = first.star.map_or(Vec3::zeros(), |s| s.pos);
    let star1 = last.star.map_or(Vec3::zeros(), |s| s.pos);
    let au = units::au_to_code(1.0);
    let e = edges();
    let nb = e.len() - 1;
    let r_laid: HashMap<u64, f64> = (0..p0.len())
        .filter(|&i| p0.phase[i] == Phase::Dust)
        .map(|i| (p0.id[i], cylindrical(p0.pos[i], star0).0 / au))
        .collect();
    let mut sizes: Vec<f64> = (0..p1.len())
        .filter(|&i| p1.phase[i] == Phase::Dust)
        .map(|i| p1.grain_size[i])
        .collect();
    sizes.sort_by(f64::total_cmp);
    sizes.dedup();
    let area = |b: usize| std::f64::consts::PI * ((e[b + 1] * au).powi(2) - (e[b] * au).powi(2));
    let sigma_cgs = units::MASS_G / units::LENGTH_CM.powi(2);
    let mut out = Vec::new();
    for &s in &sizes {
        let (mut n, mut z2, mut m) = (vec![0usize; nb], vec![0.0; nb], vec![0.0; nb]);
        let mut dr: Vec<Vec<f64>> = vec![Vec::new(); nb];
        for i in (0..p1.len()).filter(|&i| p1.phase[i] == Phase::Dust && p1.grain_size[i] == s) {
            let (r, z) = cylindrical(p1.pos[i], star1);
            if let Some(&r0) = r_laid.get(&p1.id[i]) {
                if let Some(b) = bin_of(&e, r0) {
                    n[b] += 1;
                    z2[b] += (z / au).powi(2);
                    dr[b].push(r / au - r0);
                }
            }
            if let Some(b) = bin_of(&e, r / au) {
                m[b] += p1.mass[i];
            }
        }
        let ok = |b: usize| n[b] >= 10;
        out.push(SizeProfile {
            size_cm: s * units::LENGTH_CM,
            z_rms_au: (0..nb)
                .map(|b| {
                    if ok(b) {
                        (z2[b] / n[b] as f64).sqrt()
                    } else {
                        f64::NAN
                    }
                })
                .collect(),
            drift_au: (0..nb)
                .map(|b| {
                    if ok(b) {
                        crate::analysis::median(dr[b].clone())
                    } else {
                        f64::NAN
                    }
                })
                .collect(),
            sigma_g_cm2: (0..nb).map(|b| m[b] / area(b) * sigma_cgs).collect(),
            count: n,
        });
    }
    let (mut md, mut mg) = (vec![0.0; nb], vec![0.0; nb]);
    for i in 0..p1.len() {
        let (r, z) = cylindrical(p1.pos[i], star1);
        if z.abs() > 0.5 * scale_height(r) {
            continue;
        }
        if let Some(b) = bin_of(&e, r / au) {
            match p1.phase[i] {
                Phase::Dust => md[b] += p1.mass[i],
                Phase::Gas => mg[b] += p1.mass[i],
            }
        }
    }
    Ok(RunProfiles {
        span_yr: units::code_to_years(last.time - first.time),
        sizes: out,
        eps_midplane: (0..nb)
            .map(|b| if mg[b] > 0.0 { md[b] / mg[b] } else { f64::NAN })
            .collect(),
    })
}

/// A run directory as the report shows it: under the home directory as
/// `~/...`, so that the text does not depend on who ran it.
fn shown(dir: &Path) -> String {
    match std::env::var_os("HOME").map(PathBuf::from) {
        Some(home) => match dir.strip_prefix(&home) {
            Ok(rest) => format!("~/{}", rest.display()),
            Err(_) => dir.display().to_string(),
        },
        None => dir.display().to_string(),
    }
}

fn label(size_cm: f64) -> String {
    units::grain_label(size_cm / units::LENGTH_CM)
}

/// The largest |a/b - 1| over bins where both are finite, and its bin's
/// centre in AU (NaN, NaN: none).
fn worst(a: &[f64], b: &[f64]) -> (f64, f64) {
    let e = edges();
    let mut w = (f64::NAN, f64::NAN);
    for k in 0..a.len() {
        let d = a[k] / b[k] - 1.0;
        if d.is_finite() && (w.0.is_nan() || d.abs() > w.0.abs()) {
            w = (d, (e[k] * e[k + 1]).sqrt());
        }
    }
    w
}

/// Compare `coupled` with `twin`, write `<stem>.png/.svg` and `<stem>.md`
/// into `out`; returns the markdown.
pub fn write(
    coupled: &Path,
    twin: &Path,
    twin_label: &str,
    out: &Path,
    stem: &str,
) -> Result<(String, Vec<PathBuf>), String> {
    let a = measure(coupled)?;
    let b = measure(twin)?;
    if a.sizes.len() != b.sizes.len() {
        return Err("the two runs hold different grain sizes".into());
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let e = edges();
    let centres: Vec<f64> = (0..e.len() - 1).map(|k| (e[k] * e[k + 1]).sqrt()).collect();
    let mut md = format!(
        "# Multigrain disk: back-reaction on against {twin_label}\n\n\
         `{}` against `{}`, {:.0} yr after the dust was laid. Per grain size, by the radius \
         at which each grain was laid (radial bins of 1-300 AU, 12 logarithmic; a bin needs \
         10 grains): the largest relative difference of the rms height z_rms, of the median \
         radial drift since laid, and of the surface density Sigma_d (by the radius at the \
         end), with the bin where it is largest.\n\n\
         | size | z_rms: largest difference (at R) | drift: largest difference (at R) | Sigma_d: largest difference (at R) | drift at 10-30 AU, coupled / twin [AU] |\n\
         | --- | --- | --- | --- | --- |\n",
        shown(coupled),
        shown(twin),
        a.span_yr
    );
    for (sa, sb) in a.sizes.iter().zip(&b.sizes) {
        let (z, zr) = worst(&sa.z_rms_au, &sb.z_rms_au);
        let (d, dr) = worst(&sa.drift_au, &sb.drift_au);
        let (s, sr) = worst(&sa.sigma_g_cm2, &sb.sigma_g_cm2);
        let mid = |p: &SizeProfile| {
            let k = (0..centres.len()).filter(|&k| centres[k] > 10.0 && centres[k] < 30.0);
            let v: Vec<f64> = k.map(|k| p.drift_au[k]).filter(|x| x.is_finite()).collect();
            v.iter().sum::<f64>() / v.len().max(1) as f64
        };
        md += &format!(
            "| {} | {:+.1}% ({:.0} AU) | {:+.1}% ({:.0} AU) | {:+.1}% ({:.0} AU) | {:.3e} / {:.3e} |\n",
            label(sa.size_cm),
            100.0 * z,
            zr,
            100.0 * d,
            dr,
            100.0 * s,
            sr,
            mid(sa),
            mid(sb)
        );
    }
    md += "\nThe midplane's dust-to-gas ratio of all sizes together (|z| < H/2), by radius:\n\n| R [AU] | coupled | twin |\n| --- | --- | --- |\n";
    for (k, c) in centres.iter().enumerate() {
        md += &format!(
            "| {c:.1} | {:.3} | {:.3} |\n",
            a.eps_midplane[k], b.eps_midplane[k]
        );
    }
    let panel = |title: &str, y: &str, f: &dyn Fn(&SizeProfile) -> Vec<f64>| {
        let mut series = Vec::new();
        for (sa, sb) in a.sizes.iter().zip(&b.sizes) {
            let pick = |v: Vec<f64>| -> (Vec<f64>, Vec<f64>) {
                centres
                    .iter()
                    .zip(v)
                    .filter(|(_, y)| y.is_finite() && *y > 0.0)
                    .map(|(x, y)| (*x, y))
                    .unzip()
            };
            let (x1, y1) = pick(f(sa));
            let (x2, y2) = pick(f(sb));
            series.push(Series::new(
                &format!("{} coupled", label(sa.size_cm)),
                x1,
                y1,
                Style::Points,
            ));
            series.push(Series::new(
                &format!("{} twin", label(sb.size_cm)),
                x2,
                y2,
                Style::Dashed,
            ));
        }
        Panel {
            log: true,
            ..Panel::new(title, "R [AU]", y, series)
        }
    };
    let panels = vec![
        panel("dust rms height", "z_rms [AU]", &|p| p.z_rms_au.clone()),
        panel("inward drift since laid", "-dR [AU]", &|p| {
            p.drift_au.iter().map(|d| -d).collect()
        }),
        panel("dust surface density", "Sigma_d [g/cm2]", &|p| {
            p.sigma_g_cm2.clone()
        }),
    ];
    let figs = draw(out, stem, &panels)?;
    let md_path = out.join(format!("{stem}.md"));
    crate::io::atomic::write_bytes(&md_path, md.as_bytes())?;
    Ok((md, figs))
}
