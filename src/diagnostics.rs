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
