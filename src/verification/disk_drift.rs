//! The radial drift of tightly coupled grains through a pressure-supported
//! gas disk, against the terminal drift.
//!
//! A grain with `t_s << 1/Omega` rotates with its gas and lacks the
//! pressure support the gas has: it slips radially at `v_r = t_s a_P,r`,
//! where `a_P,r = -(1/rho) dP/dr = -2 eta v_K Omega` is the gas's pressure
//! acceleration (Weidenschilling 1977; Nakagawa et al. 1986 at St << 1:
//! `v_r = -2 eta v_K St`). In the SPH disk the gas is supported by its
//! velocity noise too (at low resolution more than by its pressure: its
//! pressure acceleration at the grains can even point inwards), and what
//! the grain lacks is the whole support, seen in the gas's rotation:
//! `eta = (1 - (v_phi / v_K)^2) / 2`, measured from the gas in each band.
//! (The integrated drag takes the pressure part as the lag of its exact
//! solution and the rest as the gas's velocity changing between steps.)
//!
//! The gas disk's own motion is large (its particles carry a velocity
//! noise of ~0.5 c_s), the drift small. So every grain gets a tracer twin
//! 1000 times smaller at the same place, which moves with the gas; the
//! drift is the grain's radius less its tracer's.

use super::upper_median as median;
use crate::config::Experiment;
use crate::particles::Vec3;
use crate::physics::gravity::kepler_omega;
use crate::runner;
use crate::simulation::{RunError, Simulation, Star};
use crate::units;

/// Size of a tracer grain over the grain's.
pub const TRACER_SIZE: f64 = 1e-3;

/// One radial band's drift.
#[derive(Debug, Clone, Copy)]
pub struct BandDrift {
    /// The band, AU.
    pub lo_au: f64,
    /// The band, AU.
    pub hi_au: f64,
    /// Grain-tracer pairs that start in it and survive.
    pub pairs: usize,
    /// Median radial displacement of the grains relative to their tracers,
    /// AU (the median: in the SPH disk's noisy flow a few pairs part ways).
    pub measured_au: f64,
    /// The standard error of the mean displacement, AU (for the reader).
    pub error_au: f64,
    /// The terminal drift's median prediction, `-2 eta v_K (St_grain -
    /// St_tracer) t` with the band's eta from the gas particles' rotation, AU.
    pub predicted_au: f64,
    /// The gas particles' support there from their rotation,
    /// `(1 - (v_phi / v_K)^2) / 2`, median (the prediction's).
    pub eta_rotation: f64,
    /// The same from the tracers' rotation at the end: the support of the
    /// kernel-weighted gas flow the grains follow (for the reader).
    pub eta_tracers: f64,
    /// The same from its pressure acceleration at the grains,
    /// `-a_P,r / (2 v_K Omega)`, median.
    pub eta_pressure: f64,
    /// Median Stokes number `Omega t_s` of the grains.
    pub stokes: f64,
}

/// Result of [`disk_drift`].
#[derive(Debug, Clone)]
pub struct DiskDriftResult {
    /// Per band.
    pub bands: Vec<BandDrift>,
    /// Years of drift.
    pub years: f64,
}

/// A particle's cylindrical radius, azimuthal velocity and Keplerian
/// angular velocity about the star.
fn orbit(sim: &Simulation, star: &Star, i: usize) -> (f64, f64, f64) {
    let d = sim.particles.pos[i] - star.pos;
    let v = sim.particles.vel[i] - star.vel;
    let r = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let v_phi = (d[0] * v[1] - d[1] * v[0]) / r;
    (r, v_phi, kepler_omega(r, star.mass))
}

/// The pressure support a rotation at radius `r` implies,
/// `(1 - (v_phi / v_K)^2) / 2`.
fn eta_of_rotation(r: f64, v_phi: f64, omega: f64) -> f64 {
    0.5 * (1.0 - (v_phi / (omega * r)).powi(2))
}

/// Relax the gas of `relax` (as written), lay grains of radius `size`
/// (code length) with the dust stage's `add_dust` (its density and
/// dust-to-gas ratio) and their tracers on it, with the gas's velocities,
/// evolve them with the physics and integrator of `dust` for `years`, and
/// measure the drift in `bands` (AU).
pub fn disk_drift(
    relax: &Experiment,
    dust: &Experiment,
    size: f64,
    years: f64,
    bands: &[(f64, f64)],
) -> Result<DiskDriftResult, RunError> {
    let add = dust
        .add_dust
        .clone()
        .ok_or_else(|| RunError::Setup("the dust stage adds no dust".into()))?;
    let mut gas = runner::build(relax)?;
    gas.run_until(relax.integrator.t_end, &mut [])?;
    let mut p = gas.particles.clone();
    let n_gas = p.len();
    // the grains, then their tracers, each laid on the gas in its order
    for s in [size, TRACER_SIZE * size] {
        let mut a = add.clone();
        a.grains.size = s;
        runner::add_dust(&mut p, &a);
    }
    let n_grains = p.len() - n_gas;
    let twins: Vec<(u64, u64)> = (0..n_grains / 2)
        .map(|k| (p.id[n_gas + k], p.id[n_gas + n_grains / 2 + k]))
        .collect();
    let mut sim = Simulation::new(
        p,
        gas.domain,
        runner::eos_of(&dust.physics.eos),
        runner::params_of(dust),
        gas.star,
    );
    sim.time = gas.time;
    sim.initialise()?;
    let star = sim
        .star
        .ok_or_else(|| RunError::Setup("the disk needs a star".into()))?;
    let at = |sim: &Simulation| -> std::collections::HashMap<u64, usize> {
        (0..sim.particles.len())
            .map(|i| (sim.particles.id[i], i))
            .collect()
    };
    // at the start: each grain's radius, t_s, and the gas's radial
    // pressure acceleration at it (kernel-weighted over its drag pairs)
    let idx0 = at(&sim);
    let p = &sim.particles;
    let pairs = sim.drag_pairs();
    struct Start {
        grain: u64,
        tracer: u64,
        r: f64,
        omega: f64,
        a_pr: f64,
        ts: f64,
        dts: f64,
        eta_rot: f64,
    }
    let mut start = Vec::new();
    for &(g, t) in &twins {
        let (Some(&i), Some(&j)) = (idx0.get(&g), idx0.get(&t)) else {
            continue;
        };
        let (mut w, mut a) = (0.0, Vec3::zeros());
        for pr in &pairs.pairs[pairs.start[i]..pairs.start[i + 1]] {
            w += pr.w;
            a += p.acc_hydro[pr.gas as usize] * pr.w;
        }
        if w <= 0.0 {
            continue;
        }
        let (r, v_phi, omega) = orbit(&sim, &star, i);
        let d = p.pos[i] - star.pos;
        let rhat = Vec3::new(d[0] / r, d[1] / r, 0.0);
        start.push(Start {
            grain: g,
            tracer: t,
            r,
            omega,
            a_pr: (a / w).dot(&rhat),
            ts: p.stopping_time[i],
            dts: p.stopping_time[i] - p.stopping_time[j],
            eta_rot: eta_of_rotation(r, v_phi, omega),
        });
    }
    let t0 = sim.time;
    sim.run_until(t0 + units::years_to_code(years), &mut [])?;
    let dt = sim.time - t0;
    let star_end = sim.star.unwrap_or(star);
    let idx = at(&sim);
    let au = units::au_to_code(1.0);
    let mut out = Vec::new();
    for &(lo, hi) in bands {
        let in_band: Vec<&Start> = start
            .iter()
            .filter(|s| s.r >= lo * au && s.r < hi * au)
            .collect();
        // the gas's support from its rotation (pressure and the velocity
        // noise's together), from the gas particles the grains were laid on
        // (the prediction's), and from the tracers' rotation at the end,
        // the kernel-weighted gas flow the grains follow (reported)
        let eta_gas = median(in_band.iter().map(|s| s.eta_rot).collect());
        let eta_tracers = median(
            in_band
                .iter()
                .filter_map(|s| idx.get(&s.tracer))
                .map(|&j| {
                    let (r, v_phi, omega) = orbit(&sim, &star_end, j);
                    eta_of_rotation(r, v_phi, omega)
                })
                .collect(),
        );
        let (mut meas, mut pred, mut eta_p, mut st) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for s in in_band {
            let (Some(&i), Some(&j)) = (idx.get(&s.grain), idx.get(&s.tracer)) else {
                continue;
            };
            meas.push((orbit(&sim, &star_end, i).0 - orbit(&sim, &star_end, j).0) / au);
            // v_r = -2 eta v_K St, the grain's St less its tracer's
            pred.push(-2.0 * eta_gas * s.omega * s.r * s.omega * s.dts * dt / au);
            eta_p.push(-s.a_pr / (2.0 * s.omega * s.omega * s.r));
            st.push(s.omega * s.ts);
        }
        let k = meas.len();
        let mm = meas.iter().sum::<f64>() / k.max(1) as f64;
        let var = meas.iter().map(|x| (x - mm).powi(2)).sum::<f64>() / (k.max(2) - 1) as f64;
        out.push(BandDrift {
            lo_au: lo,
            hi_au: hi,
            pairs: k,
            measured_au: median(meas),
            error_au: (var / k.max(1) as f64).sqrt(),
            predicted_au: median(pred),
            eta_rotation: eta_gas,
            eta_tracers,
            eta_pressure: median(eta_p),
            stokes: median(st),
        });
    }
    Ok(DiskDriftResult {
        bands: out,
        years: units::code_to_years(dt),
    })
}
