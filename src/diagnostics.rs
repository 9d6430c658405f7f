//! Diagnostics of disk snapshots for the issue bars and the report: the
//! surface density against the initial one, and what the star accreted.

use crate::analysis;
use crate::io::snapshot;
use crate::particles::{Particles, Phase, Vec3};
use std::path::Path;

/// Sigma(r) of a later snapshot against an earlier one.
#[derive(Debug, Clone)]
pub struct SigmaComparison {
    /// Bin radii, AU.
    pub radius_au: Vec<f64>,
    /// Sigma_final / Sigma_initial per bin (gas).
    pub ratio: Vec<f64>,
    /// max |ratio - 1|.
    pub max_deviation: f64,
    /// Mass accreted by the star by the later snapshot over the initial gas mass.
    pub accreted_fraction: f64,
    /// Times of the two snapshots, years.
    pub time_yr: (f64, f64),
}

/// The gas's radial profile about `centre` (cylindrical radius and height
/// measured from it) in `bins` logarithmic annuli from `r_lo` to `r_hi`,
/// code units.
pub fn gas_profile(
    p: &Particles,
    centre: Vec3,
    r_lo: f64,
    r_hi: f64,
    bins: usize,
) -> analysis::RadialProfile {
    let c = centre;
    let gas: Vec<usize> = (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas).collect();
    let r: Vec<f64> = gas
        .iter()
        .map(|&i| ((p.pos[i][0] - c[0]).powi(2) + (p.pos[i][1] - c[1]).powi(2)).sqrt())
        .collect();
    let z: Vec<f64> = gas.iter().map(|&i| p.pos[i][2] - c[2]).collect();
    let m: Vec<f64> = gas.iter().map(|&i| p.mass[i]).collect();
    analysis::radial_profile(&r, &z, &m, r_lo, r_hi, bins)
}

/// Compare the gas surface density of `later` with `earlier` in `bins`
/// logarithmic annuli between `r_lo_au` and `r_hi_au`.
pub fn compare_sigma(
    earlier: &Path,
    later: &Path,
    r_lo_au: f64,
    r_hi_au: f64,
    bins: usize,
) -> Result<SigmaComparison, String> {
    let a = snapshot::read(earlier)?;
    let b = snapshot::read(later)?;
    let prof = |l: &snapshot::Loaded| {
        let c = l.star.map(|s| s.pos).unwrap_or_default();
        gas_profile(&l.particles, c, r_lo_au / 100.0, r_hi_au / 100.0, bins)
    };
    let (pa, pb) = (prof(&a), prof(&b));
    if pa.sigma.len() != bins || pb.sigma.len() != bins {
        return Err("an annulus is empty: use fewer bins".into());
    }
    let ratio: Vec<f64> = pb.sigma.iter().zip(&pa.sigma).map(|(x, y)| x / y).collect();
    let max_deviation = ratio.iter().map(|r| (r - 1.0).abs()).fold(0.0, f64::max);
    let m_gas0: f64 = (0..a.particles.len())
        .filter(|&i| a.particles.phase[i] == Phase::Gas)
        .map(|i| a.particles.mass[i])
        .sum();
    let acc = |l: &snapshot::Loaded| l.star.map_or(0.0, |s| s.accreted.mass);
    Ok(SigmaComparison {
        radius_au: pa.radius.iter().map(|r| r * 100.0).collect(),
        ratio,
        max_deviation,
        accreted_fraction: (acc(&b) - acc(&a)) / m_gas0,
        time_yr: (
            crate::units::code_to_years(a.time),
            crate::units::code_to_years(b.time),
        ),
    })
}

impl SigmaComparison {
    /// A plain-text table.
    pub fn table(&self) -> String {
        let mut s = format!(
            "Sigma(t = {:.0} yr) / Sigma(t = {:.0} yr), gas\n  R [AU]   ratio\n",
            self.time_yr.1, self.time_yr.0
        );
        for (r, q) in self.radius_au.iter().zip(&self.ratio) {
            s += &format!("  {r:7.1}  {q:.4}\n");
        }
        s += &format!(
            "max |ratio - 1| = {:.4}; accreted {:.4e} of the initial gas mass\n",
            self.max_deviation, self.accreted_fraction
        );
        s
    }
}

/// The radial bins of the disk diagnostics, AU (issue 10).
pub const ORBIT_BINS_AU: [(f64, f64); 6] = [
    (20.0, 30.0),
    (30.0, 50.0),
    (50.0, 80.0),
    (80.0, 120.0),
    (120.0, 200.0),
    (200.0, 300.0),
];

/// The gas's orbits in one radial bin about the star.
#[derive(Debug, Clone, PartialEq)]
pub struct OrbitBin {
    /// Cylindrical radius range about the star, AU.
    pub r_au: (f64, f64),
    /// Gas particles in the bin.
    pub count: usize,
    /// Coherent eccentricity: the length of the bin's mean Runge-Lenz
    /// (eccentricity) vector about the star.
    pub eccentricity: f64,
    /// Median of `1 - v_phi / v_circ(R, z)` (the rotation lag against the
    /// point-mass circular velocity at the particle's R and z).
    pub lag_median: f64,
}

/// The frame of a disk snapshot: the star against the system's barycentre,
/// and the total linear momentum.
#[derive(Debug, Clone, PartialEq)]
pub struct DiskReport {
    /// Time, years.
    pub time_yr: f64,
    /// The star's position, code units.
    pub star_pos: Vec3,
    /// The star's velocity, code units.
    pub star_vel: Vec3,
    /// Barycentre of particles + star (accreted mass included), code units.
    pub barycentre: Vec3,
    /// Total linear momentum (particles + star, which holds what it accreted).
    pub momentum: Vec3,
    /// sum m |v| of the particles (the scale of the momentum).
    pub momentum_scale: f64,
    /// Total angular momentum about the origin: particles, the star's orbit
    /// and the spin it gained by accretion.
    pub angular_momentum: Vec3,
    /// Per bin of [`ORBIT_BINS_AU`].
    pub bins: Vec<OrbitBin>,
    /// Per bin of [`QUALITY_BINS_AU`].
    pub quality: Vec<QualityBin>,
}

/// Total mass, `sum m x` and `sum m v` of the star and the particles (the
/// star first, then the particles in index order).
pub fn mass_moments(p: &Particles, star: &crate::simulation::Star) -> (f64, Vec3, Vec3) {
    let (mut m, mut mx, mut mv) = (star.mass, star.pos * star.mass, star.vel * star.mass);
    for i in 0..p.len() {
        m += p.mass[i];
        mx += p.pos[i] * p.mass[i];
        mv += p.vel[i] * p.mass[i];
    }
    (m, mx, mv)
}

/// The orbit diagnostics of the gas about the star (position, velocity and
/// mass of the star from the snapshot or the simulation, never the origin).
pub fn disk_report(p: &Particles, star: &crate::simulation::Star, time: f64) -> DiskReport {
    let (xs, vs, gm) = (star.pos, star.vel, star.mass);
    let mut per_bin: Vec<(usize, Vec3, Vec<f64>)> =
        vec![(0, Vec3::zeros(), Vec::new()); ORBIT_BINS_AU.len()];
    let (m, mx, mv) = mass_moments(p, star);
    let mut scale = 0.0;
    let mut l = xs.cross(&vs) * gm + star.accreted.spin;
    for i in 0..p.len() {
        l += p.pos[i].cross(&p.vel[i]) * p.mass[i];
        scale += p.mass[i] * p.vel[i].norm();
        if p.phase[i] != Phase::Gas {
            continue;
        }
        let (r, v) = (p.pos[i] - xs, p.vel[i] - vs);
        let big_r = (r[0] * r[0] + r[1] * r[1]).sqrt();
        let r_au = big_r * 100.0;
        let Some(k) = ORBIT_BINS_AU
            .iter()
            .position(|&(lo, hi)| (lo..hi).contains(&r_au))
        else {
            continue;
        };
        // Runge-Lenz: e = v x L / GM - r / |r|, L = r x v
        let e = v.cross(&r.cross(&v)) / gm - r / r.norm();
        let rs2 = r.norm_squared();
        let v_circ = (gm * big_r * big_r / (rs2 * rs2.sqrt())).sqrt();
        let v_phi = (r[0] * v[1] - r[1] * v[0]) / big_r;
        let b = &mut per_bin[k];
        b.0 += 1;
        b.1 += e;
        b.2.push(1.0 - v_phi / v_circ);
    }
    let bins = per_bin
        .into_iter()
        .zip(ORBIT_BINS_AU)
        .map(|((count, esum, mut lags), r_au)| {
            lags.sort_by(f64::total_cmp);
            OrbitBin {
                r_au,
                count,
                eccentricity: if count > 0 {
                    (esum / count as f64).norm()
                } else {
                    f64::NAN
                },
                lag_median: median_sorted(&lags),
            }
        })
        .collect();
    DiskReport {
        time_yr: crate::units::code_to_years(time),
        star_pos: xs,
        star_vel: vs,
        barycentre: mx / m,
        momentum: mv,
        momentum_scale: scale,
        angular_momentum: l,
        bins,
        quality: disk_quality(p, star),
    }
}

fn median_sorted(sorted: &[f64]) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => sorted[n / 2],
        n => 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]),
    }
}

/// [`disk_report`] of a snapshot file.
pub fn disk_report_of(path: &Path) -> Result<DiskReport, String> {
    let l = snapshot::read(path)?;
    let star = l
        .star
        .ok_or_else(|| format!("{}: the snapshot has no star", path.display()))?;
    Ok(disk_report(&l.particles, &star, l.time))
}

impl DiskReport {
    /// A plain-text table.
    pub fn table(&self) -> String {
        let au = |v: Vec3| v * 100.0;
        let off = au(self.star_pos - self.barycentre);
        let mut s = format!(
            "disk at t = {:.0} yr, about the star\n  star at ({:.4}, {:.4}, {:.4}) AU, {:.4} AU from the barycentre; star velocity ({:.3e}, {:.3e}, {:.3e}) code\n  total momentum ({:.3e}, {:.3e}, {:.3e}) = {:.3e} of sum m|v|; total Lz {:.10e}\n  R [AU]     gas   |<e>|   median lag 1 - v_phi/v_circ\n",
            self.time_yr,
            au(self.star_pos)[0],
            au(self.star_pos)[1],
            au(self.star_pos)[2],
            off.norm(),
            self.star_vel[0],
            self.star_vel[1],
            self.star_vel[2],
            self.momentum[0],
            self.momentum[1],
            self.momentum[2],
            self.momentum.norm() / self.momentum_scale,
            self.angular_momentum[2],
        );
        for b in &self.bins {
            s += &format!(
                "  {:3.0}-{:<4.0} {:7}  {:.4}  {:+.4}\n",
                b.r_au.0, b.r_au.1, b.count, b.eccentricity, b.lag_median
            );
        }
        s + &quality_table(&self.quality)
    }
}

/// The radial bins of the disk-quality diagnostic, AU (issue 12).
pub const QUALITY_BINS_AU: [(f64, f64); 5] = [
    (40.0, 60.0),
    (60.0, 90.0),
    (90.0, 130.0),
    (130.0, 190.0),
    (190.0, 250.0),
];

/// How calm the gas is in one radial bin about the star.
#[derive(Debug, Clone, PartialEq)]
pub struct QualityBin {
    /// Cylindrical radius range about the star, AU.
    pub r_au: (f64, f64),
    /// Gas and dust particles in the bin.
    pub count: (usize, usize),
    /// Residual dispersions of the gas velocity over the local sound speed,
    /// (v_R, v_phi, v_z): after the least-squares fit of a mean and an m = 1
    /// term in azimuth is removed, and for v_z a term linear in z, for v_phi
    /// one in z^2 (the vertical shear of the rotation); v_phi is measured
    /// against v_K(R), so the Keplerian shear across the bin is not counted.
    pub sigma_over_cs: (f64, f64, f64),
    /// rms of z / H over the gas, H = c_s / Omega_K(R).
    pub z_rms_over_h: f64,
    /// The dust's rms z / H over the gas's (NaN without dust).
    pub dust_to_gas_height: f64,
}

/// Residual rms of `y` after a least-squares fit on the columns `cols`
/// (each row one sample), each residual divided by `scale`.
fn residual_rms(cols: &[Vec<f64>], y: &[f64], scale: &[f64]) -> f64 {
    let (n, k) = (y.len(), cols.len());
    if n <= k {
        return f64::NAN;
    }
    let a = nalgebra::DMatrix::from_fn(n, k, |i, j| cols[j][i]);
    let b = nalgebra::DVector::from_column_slice(y);
    let Ok(coef) = a.clone().svd(true, true).solve(&b, 1e-12) else {
        return f64::NAN;
    };
    let r = b - a * coef;
    let ss: f64 = r.iter().zip(scale).map(|(r, s)| (r / s).powi(2)).sum();
    (ss / (n - k) as f64).sqrt()
}

/// [`QualityBin`]s of the disk about the star. The gas's sound speed is the
/// particles' own (`sound_speed`, as a snapshot stores it).
pub fn disk_quality(p: &Particles, star: &crate::simulation::Star) -> Vec<QualityBin> {
    let (xs, vs, gm) = (star.pos, star.vel, star.mass);
    // per bin, of the gas: phi, z, v_R, v_phi - v_circ, v_z, c_s, z/H; of
    // the dust: z/H (H from the particle's own c_s, which the engine sets
    // for dust too)
    #[derive(Default, Clone)]
    struct Acc {
        phi: Vec<f64>,
        z: Vec<f64>,
        vr: Vec<f64>,
        vp: Vec<f64>,
        vz: Vec<f64>,
        cs: Vec<f64>,
        zh: Vec<f64>,
        dust_zh: Vec<f64>,
    }
    let mut acc = vec![Acc::default(); QUALITY_BINS_AU.len()];
    for i in 0..p.len() {
        let (r, v) = (p.pos[i] - xs, p.vel[i] - vs);
        let big_r = (r[0] * r[0] + r[1] * r[1]).sqrt();
        let Some(k) = QUALITY_BINS_AU
            .iter()
            .position(|&(lo, hi)| (lo..hi).contains(&(big_r * 100.0)))
        else {
            continue;
        };
        let a = &mut acc[k];
        let omega_k = (gm / big_r.powi(3)).sqrt();
        if p.phase[i] == Phase::Dust {
            a.dust_zh.push(r[2] * omega_k / p.sound_speed[i]);
            continue;
        }
        let (c, s) = (r[0] / big_r, r[1] / big_r);
        let v_k = (gm / big_r).sqrt();
        a.phi.push(s.atan2(c));
        a.z.push(r[2]);
        a.vr.push(v[0] * c + v[1] * s);
        a.vp.push(-v[0] * s + v[1] * c - v_k);
        a.vz.push(v[2]);
        a.cs.push(p.sound_speed[i]);
        a.zh.push(r[2] * omega_k / p.sound_speed[i]);
    }
    acc.into_iter()
        .zip(QUALITY_BINS_AU)
        .map(|(a, r_au)| {
            let n = a.phi.len();
            let ones = vec![1.0; n];
            let cos: Vec<f64> = a.phi.iter().map(|f| f.cos()).collect();
            let sin: Vec<f64> = a.phi.iter().map(|f| f.sin()).collect();
            let m1 = [ones, cos, sin];
            let mut m1z = m1.to_vec();
            m1z.push(a.z.clone());
            let mut m1z2 = m1.to_vec();
            m1z2.push(a.z.iter().map(|z| z * z).collect());
            let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
            let dust_zh = a.dust_zh;
            let z_rms = rms(&a.zh);
            QualityBin {
                r_au,
                count: (n, dust_zh.len()),
                sigma_over_cs: (
                    residual_rms(&m1, &a.vr, &a.cs),
                    residual_rms(&m1z2, &a.vp, &a.cs),
                    residual_rms(&m1z, &a.vz, &a.cs),
                ),
                z_rms_over_h: z_rms,
                dust_to_gas_height: if dust_zh.is_empty() {
                    f64::NAN
                } else {
                    rms(&dust_zh) / z_rms
                },
            }
        })
        .collect()
}

/// A plain-text table of [`disk_quality`].
pub fn quality_table(bins: &[QualityBin]) -> String {
    let mut s = String::from(
        "gas velocity dispersion about the star over c_s (mean and m = 1 removed; for v_z also z, for v_phi - v_K also z^2)\n  R [AU]     gas   dust  sigma_vR  sigma_vphi  sigma_vz  z_rms/H  H_d/H_g\n",
    );
    for b in bins {
        s += &format!(
            "  {:3.0}-{:<4.0} {:6} {:6}  {:8.3}  {:10.3}  {:8.3}  {:7.3}  {:7.3}\n",
            b.r_au.0,
            b.r_au.1,
            b.count.0,
            b.count.1,
            b.sigma_over_cs.0,
            b.sigma_over_cs.1,
            b.sigma_over_cs.2,
            b.z_rms_over_h,
            b.dust_to_gas_height
        );
    }
    s
}
