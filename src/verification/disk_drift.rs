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

use crate::config::Experiment;
use crate::particles::{Phase, Vec3};
use crate::runner;
use crate::simulation::{RunError, Simulation};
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

/// Relax the gas of `relax` (as written), lay grains of `size` (code
/// length) and density `density` (code density) and their tracers on it
/// with the gas's velocities, evolve them with the physics and integrator
/// of `dust` for `years`, and measure the drift in `bands` (AU).
pub fn disk_drift(
    relax: &Experiment,
    dust: &Experiment,
    grain: (f64, f64),
    years: f64,
    bands: &[(f64, f64)],
) -> Result<DiskDriftResult, RunError> {
    let (size, density) = grain;
    let mut gas = runner::build(relax)?;
    gas.run_until(relax.integrator.t_end, &mut [])?;
    let mut p = gas.particles.clone();
    let n = p.len();
    let m_gas: f64 = (0..n).map(|i| p.mass[i]).sum();
    let m = 0.01 * m_gas / n as f64;
    let mut twins = Vec::with_capacity(n);
    for i in 0..n {
        let (x, v, h) = (p.pos[i], p.vel[i], p.h[i]);
        p.push(Phase::Dust, x, v, m, h);
        p.set_last_grain(size, density);
        let g = p.id[p.len() - 1];
        p.push(Phase::Dust, x, v, m, h);
        p.set_last_grain(TRACER_SIZE * size, density);
        twins.push((g, p.id[p.len() - 1]));
    }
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
    let radius = |sim: &Simulation, i: usize| {
        let s = sim.star.map_or(Vec3::zeros(), |s| s.pos);
        let d = sim.particles.pos[i] - s;
        (d[0] * d[0] + d[1] * d[1]).sqrt()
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
        a_pr: f64,
        dts: f64,
        st: f64,
        eta_rot: f64,
    }
    let mut start = Vec::new();
    for &(g, t) in &twins {
        let (Some(&i), Some(&j)) = (idx0.get(&g), idx0.get(&t)) else {
            continue;
        };
        let d = p.pos[i] - star.pos;
        let r = (d[0] * d[0] + d[1] * d[1]).sqrt();
        let rhat = Vec3::new(d[0] / r, d[1] / r, 0.0);
        let (mut w, mut a) = (0.0, Vec3::zeros());
        for pr in &pairs.pairs[pairs.start[i]..pairs.start[i + 1]] {
            w += pr.w;
            a += p.acc_hydro[pr.gas as usize] * pr.w;
        }
        if w <= 0.0 {
            continue;
        }
        let omega = crate::physics::gravity::kepler_omega(r, star.mass);
        let v = p.vel[i] - star.vel;
        let v_phi = (d[0] * v[1] - d[1] * v[0]) / r;
        let v_k = omega * r;
        start.push(Start {
            grain: g,
            tracer: t,
            r,
            a_pr: (a / w).dot(&rhat),
            dts: p.stopping_time[i] - p.stopping_time[j],
            st: omega * p.stopping_time[i],
            eta_rot: 0.5 * (1.0 - (v_phi / v_k).powi(2)),
        });
    }
    let t0 = sim.time;
    let t_end = t0 + units::years_to_code(years);
    sim.run_until(t_end, &mut [])?;
    let dt = sim.time - t0;
    let idx = at(&sim);
    let au = units::au_to_code(1.0);
    let median = |mut v: Vec<f64>| -> f64 {
        if v.is_empty() {
            return f64::NAN;
        }
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mut out = Vec::new();
    for &(lo, hi) in bands {
        let (mut meas, mut pred, mut eta_r, mut eta_p, mut st) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let in_band: Vec<&Start> = start
            .iter()
            .filter(|s| s.r >= lo * au && s.r < hi * au)
            .collect();
        // the gas's support from its rotation (pressure and the velocity
        // noise's together), from the gas particles the grains were laid on
        // (the prediction's), and from the tracers' rotation at the end,
        // the kernel-weighted gas flow the grains follow (reported)
        let eta_gas = median(in_band.iter().map(|s| s.eta_rot).collect());
        let eta_band = median(
            in_band
                .iter()
                .filter_map(|s| idx.get(&s.tracer))
                .map(|&j| {
                    let sp = sim
                        .star
                        .map_or((Vec3::zeros(), Vec3::zeros()), |s| (s.pos, s.vel));
                    let d = sim.particles.pos[j] - sp.0;
                    let v = sim.particles.vel[j] - sp.1;
                    let r = (d[0] * d[0] + d[1] * d[1]).sqrt();
                    let v_k = crate::physics::gravity::kepler_omega(r, star.mass) * r;
                    let v_phi = (d[0] * v[1] - d[1] * v[0]) / r;
                    0.5 * (1.0 - (v_phi / v_k).powi(2))
                })
                .collect(),
        );
        for s in in_band {
            let (Some(&i), Some(&j)) = (idx.get(&s.grain), idx.get(&s.tracer)) else {
                continue;
            };
            meas.push((radius(&sim, i) - radius(&sim, j)) / au);
            let omega = crate::physics::gravity::kepler_omega(s.r, star.mass);
            // v_r = -2 eta v_K St, the grain's St less its tracer's
            pred.push(-2.0 * eta_gas * omega * s.r * omega * s.dts * dt / au);
            let omega = crate::physics::gravity::kepler_omega(s.r, star.mass);
            eta_p.push(-s.a_pr / (2.0 * omega * omega * s.r));
            eta_r.push(s.eta_rot);
            st.push(s.st);
        }
        let k = meas.len();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        let mm = mean(&meas);
        let var = meas.iter().map(|x| (x - mm).powi(2)).sum::<f64>() / (k.max(2) - 1) as f64;
        out.push(BandDrift {
            lo_au: lo,
            hi_au: hi,
            pairs: k,
            measured_au: median(meas.clone()),
            error_au: (var / k.max(1) as f64).sqrt(),
            predicted_au: median(pred),
            eta_rotation: median(eta_r),
            eta_tracers: eta_band,
            eta_pressure: median(eta_p),
            stokes: median(st),
        });
    }
    Ok(DiskDriftResult {
        bands: out,
        years: units::code_to_years(dt),
    })
}
