//! The settling column with back-reaction: grains and the gas they push
//! back on, each grain's vertical slip against the terminal velocity of the
//! mixture.
//!
//! The gas column is relaxed alone under `(1 + eps)` times its gravity,
//! so that its pressure holds up the mixture, `a_p = (1 + eps) Omega^2 z`,
//! once the dust is laid on it at rest with dust-to-gas `eps`. Locally the grain and its gas form a two-body system whose slip
//! `w = v_d - v_g` obeys `dw/dt = -a_p - (1 + eps) w / t_s` (the grain does
//! not feel the pressure; gravity acts on both alike), so that
//!
//! ```text
//! w(t) = -t_s a_p / (1 + eps) (1 - exp(-(1 + eps) t / t_s))
//! ```
//!
//! tends to the mixture's terminal slip `-t_s a_p / (1 + eps)`, its
//! stopping time being `t_s / (1 + eps)` (Laibe & Price 2014's terminal
//! velocity approximation, `t_s grad P / rho_g` with the mixture's `t_s`).
//! The slip is measured against a tracer grain 1000 times smaller, of
//! negligible mass, laid at each grain's place, whose own slip is the same
//! expression at its stopping time. `a_p` is the gas's hydrodynamic
//! acceleration interpolated at the grain. The mixture's terminal slip is
//! then `-t_s Omega^2 z` whatever `eps`: a prediction without back-reaction
//! (`-t_s a_p`) is `1 + eps` times too fast.

use super::dust::{settling_start, TRACER_SIZE};
use crate::config::Experiment;
use crate::particles::Phase;
use crate::simulation::{Observer, RunError};

/// Keeps each gas particle's vertical hydrodynamic acceleration at the
/// last two steps' ends, by id.
#[derive(Default)]
struct StepStart {
    before: std::collections::HashMap<u64, f64>,
    now: std::collections::HashMap<u64, f64>,
}

impl Observer for StepStart {
    fn observe(&mut self, sim: &crate::simulation::Simulation) -> Result<(), String> {
        let p = &sim.particles;
        self.before = std::mem::take(&mut self.now);
        self.now = (0..p.len())
            .filter(|&i| p.phase[i] == Phase::Gas)
            .map(|i| (p.id[i], p.acc_hydro[i][2]))
            .collect();
        Ok(())
    }
}

/// What the mixture's settling measured.
#[derive(Debug, Clone)]
pub struct MixtureSettlingResult {
    /// Omega t_s at the midplane (the law's, at the SPH gas density).
    pub stokes_midplane: f64,
    /// The column's dust-to-gas ratio.
    pub dust_to_gas: f64,
    /// Omega t of each sample.
    pub omega_t: Vec<f64>,
    /// At each sample, the median over the grains of their slip against
    /// their tracer over the two-body prediction.
    pub median_ratio: Vec<f64>,
    /// The same with the slip predicted without back-reaction (`eps = 0`):
    /// what a scheme leaving the dust's push on the gas out would give.
    pub median_ratio_passive: Vec<f64>,
    /// At each sample, the median over the grains of the gas's pressure
    /// acceleration at the grain over Omega^2 z (1 + eps: the column holding
    /// up the mixture).
    pub support: Vec<f64>,
    /// Grains measured (0.3 H < |z| < 1.5 H at the start).
    pub grains: usize,
    /// Omega dt of the steps.
    pub omega_dt: f64,
}

/// Run the column with back-reaction and measure the slips at the times
/// `omega_t` (Omega t after the dust is laid).
pub fn mixture_settling(
    exp: &Experiment,
    relax_orbits: f64,
    omega_t: &[f64],
) -> Result<MixtureSettlingResult, RunError> {
    let eps = match &exp.setup {
        crate::config::SetupConfig::SettlingColumn { dust_to_gas, .. } => *dust_to_gas,
        _ => return Err(RunError::Observer("not a settling column".into())),
    };
    // the gas relaxed under (1 + eps) g: in balance with the mixture
    let start = settling_start(exp, relax_orbits, true, 1e-6, 1.0 + eps)?;
    let (mut sim, col) = (start.sim, start.col);
    let h = col.scale_height;
    // the grains measured, with their tracers
    let p = &sim.particles;
    let index: std::collections::HashMap<u64, usize> = (0..p.len()).map(|i| (p.id[i], i)).collect();
    let pairs: Vec<(u64, u64)> = start
        .tracer_of
        .iter()
        .filter(|(g, _)| {
            let z = p.pos[index[*g]][2].abs();
            z > 0.3 * h && z < 1.5 * h
        })
        .map(|(&g, &t)| (g, t))
        .collect();
    let rate_mid = {
        let dp = sim.drag_pairs();
        let near: Vec<f64> = (0..p.len())
            .filter(|&i| {
                p.phase[i] == Phase::Dust
                    && start.twin_of.contains_key(&p.id[i])
                    && p.pos[i][2].abs() < 0.5 * h
            })
            .map(|i| dp.parcel.get(i).map_or(0.0, |r| r.0))
            .collect();
        near.iter().sum::<f64>() / near.len().max(1) as f64
    };
    if rate_mid <= 0.0 {
        return Err(RunError::Observer(
            "the mixture's settling needs back_reaction: true and coupling: integrated".into(),
        ));
    }
    let t0 = sim.time;
    let step0 = sim.step;
    let mut out = MixtureSettlingResult {
        stokes_midplane: col.omega / rate_mid,
        dust_to_gas: eps,
        omega_t: Vec::new(),
        median_ratio: Vec::new(),
        median_ratio_passive: Vec::new(),
        support: Vec::new(),
        grains: pairs.len(),
        omega_dt: 0.0,
    };
    let slip =
        |t: f64, ts: f64, a_p: f64, e: f64| -ts * a_p / (1.0 + e) * -(-(1.0 + e) * t / ts).exp_m1();
    // each gas particle's vertical hydrodynamic acceleration at the start
    // of the last step: what the step's cells were integrated with
    let mut last = StepStart::default();
    last.observe(&sim).map_err(RunError::Observer)?;
    for &wt in omega_t {
        sim.run_until(t0 + wt / col.omega, &mut [&mut last])?;
        let t = sim.time - t0;
        let p = &sim.particles;
        let dp = sim.drag_pairs();
        let index: std::collections::HashMap<u64, usize> =
            (0..p.len()).map(|i| (p.id[i], i)).collect();
        let (mut ratios, mut passive, mut a_hold) = (Vec::new(), Vec::new(), Vec::new());
        for &(g, tr) in &pairs {
            let (i, j) = (index[&g], index[&tr]);
            let rate = dp.parcel.get(i).map_or(0.0, |r| r.0);
            if rate <= 0.0 {
                continue;
            }
            let ts = 1.0 / rate;
            // the gas's pressure (and viscous) acceleration at the grain:
            // its gas neighbours' hydrodynamic accelerations, kernel-weighted
            let (mut w_sum, mut a_sum, mut a_start) = (0.0, 0.0, 0.0);
            for pr in &dp.pairs[dp.start[i]..dp.start[i + 1]] {
                let b = pr.gas as usize;
                w_sum += pr.w;
                a_sum += pr.w * p.acc_hydro[b][2];
                a_start += pr.w * last.before.get(&p.id[b]).copied().unwrap_or(f64::NAN);
            }
            if w_sum <= 0.0 {
                continue;
            }
            // the step's cells were integrated with the acceleration at its
            // start, and the slip follows it within t_s: the mean of the
            // step's two ends
            let a_p = 0.5 * (a_sum + a_start) / w_sum;
            a_hold.push(a_p / (col.omega * col.omega * p.pos[i][2]));
            let measured = p.vel[i][2] - p.vel[j][2];
            let want = slip(t, ts, a_p, eps) - slip(t, TRACER_SIZE * ts, a_p, eps);
            let want0 = slip(t, ts, a_p, 0.0) - slip(t, TRACER_SIZE * ts, a_p, 0.0);
            ratios.push(measured / want);
            passive.push(measured / want0);
        }
        out.omega_t.push(col.omega * t);
        out.median_ratio.push(crate::analysis::median(ratios));
        out.median_ratio_passive
            .push(crate::analysis::median(passive));
        out.support.push(crate::analysis::median(a_hold));
    }
    out.omega_dt = col.omega * (sim.time - t0) / (sim.step - step0).max(1) as f64;
    Ok(out)
}
