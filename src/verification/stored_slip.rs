//! What a snapshot stores as a small grain's velocity, against the slip
//! the physics gives it.
//!
//! A grain with `t_s << dt` moves with the gas velocity at its position,
//! `V(x)`, plus its terminal slip: in the frame that follows the gas at the
//! grain, the grain is pulled by its own acceleration `g` (the star's) and
//! held by a drag `-(u - V) / t_s` while the gas there accelerates at
//! `DV/dt`, so that `u - V = t_s (g - DV/dt)`; in a stationary disk
//! `DV/dt = 0`, and the slip is Garaud's `-Omega^2 t_s z` (eq. 22).
//!
//! `DV/dt` is the change of the gas velocity at the grain along its path,
//! not the mean acceleration of its gas neighbours: where SPH particles
//! carry random motions the two differ (issue 31). So the measurement takes
//! two synchronised states a short interval apart and reads, per grain,
//! the gas velocity at its position in each (`V = sum m_b W(r, h_b) v_b /
//! sum m_b W(r, h_b)`, the cubic spline of the gas particle's own h: the
//! SPH estimate of the gas velocity at a point, summed here over every gas
//! particle, independently of the engine's pair lists), `DV/dt` as their
//! difference over the interval, and the stored slip as the mean of the two
//! states' `u - V`.

use super::upper_median as median;
use crate::config::Experiment;
use crate::kernel::{CubicSpline, Kernel};
use crate::particles::{Phase, Vec3};
use crate::physics::gravity::{kepler_omega, point_mass_acceleration};
use crate::runner;
use crate::simulation::{RunError, Simulation};
use crate::units;

/// One grain size's stored slip against its terminal slip.
#[derive(Debug, Clone, Copy)]
pub struct StoredSlip {
    /// Grain radius, code units.
    pub size: f64,
    /// Grains measured (in the band, below two scale heights).
    pub grains: usize,
    /// Median `Omega t_s` of those grains.
    pub omega_ts: f64,
    /// Median `Omega dt` of their drag steps.
    pub omega_dt: f64,
    /// Median over the grains of the stored vertical slip over the
    /// terminal one, `t_s (g_z - DV_z/dt)`.
    pub median_ratio: f64,
    /// The same over Garaud's `t_s g_z` (the terminal slip in gas at rest).
    pub median_ratio_garaud: f64,
    /// The interval between the two states, code time.
    pub interval: f64,
}

/// Per grain (by id) of a synchronised state: position about the star,
/// velocity, gas velocity at the grain, t_s, the star's pull, Omega, H and
/// drag step.
struct GrainState {
    id: u64,
    x: Vec3,
    u: Vec3,
    v_gas: Vec3,
    ts: f64,
    g: Vec3,
    omega: f64,
    scale_height: f64,
    drag_dt: f64,
}

/// The gas velocity at `x`: `sum m W(r, h_b) v_b / sum m W(r, h_b)` over
/// every gas particle (None where no gas kernel reaches).
fn gas_velocity_at(sim: &Simulation, x: Vec3) -> Option<Vec3> {
    let p = &sim.particles;
    let (mut w, mut wv) = (0.0, Vec3::zeros());
    for j in 0..p.len() {
        if p.phase[j] != Phase::Gas {
            continue;
        }
        let r = (x - p.pos[j]).norm();
        let k = p.mass[j] * CubicSpline::w(r, p.h[j]);
        w += k;
        wv += p.vel[j] * k;
    }
    (w > 0.0).then(|| wv / w)
}

fn grains(sim: &Simulation) -> Vec<GrainState> {
    let p = &sim.particles;
    let Some(star) = sim.star else {
        return Vec::new();
    };
    (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Dust && p.stopping_time[i].is_finite())
        .filter_map(|i| {
            let v_gas = gas_velocity_at(sim, p.pos[i])?;
            let d = p.pos[i] - star.pos;
            let r = (d[0] * d[0] + d[1] * d[1]).sqrt();
            let omega = kepler_omega(r, star.mass);
            Some(GrainState {
                id: p.id[i],
                x: d,
                u: p.vel[i],
                v_gas,
                ts: p.stopping_time[i],
                g: point_mass_acceleration(d, star.mass),
                omega,
                scale_height: p.sound_speed[i] / omega,
                drag_dt: p.drag_dt[i],
            })
        })
        .collect()
}

/// Relax the gas of `relax`, lay each of the grain radii `sizes` (code
/// length) on it with the dust stage's `add_dust`, evolve for `years` with
/// the physics and integrator of `dust`, then take a second state after
/// `interval_years` more, and compare the stored slip of the grains in
/// `band_au` below two scale heights with their terminal slip.
pub fn stored_slip(
    relax: &Experiment,
    dust: &Experiment,
    sizes: &[f64],
    years: f64,
    interval_years: f64,
    band_au: (f64, f64),
) -> Result<Vec<StoredSlip>, RunError> {
    let add = dust
        .add_dust
        .clone()
        .ok_or_else(|| RunError::Setup("the dust stage adds no dust".into()))?;
    let mut gas = runner::build(relax)?;
    gas.run_until(relax.integrator.t_end, &mut [])?;
    let au = units::au_to_code(1.0);
    let mut out = Vec::new();
    for &size in sizes {
        let mut p = gas.particles.clone();
        let mut a = add.clone();
        a.grains.size = size;
        runner::add_dust(&mut p, &a);
        let mut sim = Simulation::new(
            p,
            gas.domain,
            runner::eos_of(&dust.physics.eos),
            runner::params_of(dust),
            gas.star,
        );
        sim.time = gas.time;
        sim.initialise()?;
        let t0 = sim.time;
        sim.run_until(t0 + units::years_to_code(years), &mut [])?;
        let (ta, a_state) = (sim.time, grains(&sim));
        sim.run_until(ta + units::years_to_code(interval_years), &mut [])?;
        let (tb, b_state) = (sim.time, grains(&sim));
        let dt = tb - ta;
        let b_of: std::collections::HashMap<u64, &GrainState> =
            b_state.iter().map(|g| (g.id, g)).collect();
        let (mut ratio, mut ratio_g, mut ots, mut odt) = (vec![], vec![], vec![], vec![]);
        for ga in &a_state {
            let Some(gb) = b_of.get(&ga.id) else {
                continue;
            };
            let r = (ga.x[0] * ga.x[0] + ga.x[1] * ga.x[1]).sqrt();
            if r < band_au.0 * au || r >= band_au.1 * au || ga.x[2].abs() >= 2.0 * ga.scale_height {
                continue;
            }
            let stored = 0.5 * ((ga.u - ga.v_gas)[2] + (gb.u - gb.v_gas)[2]);
            let ts = 0.5 * (ga.ts + gb.ts);
            let g_z = 0.5 * (ga.g[2] + gb.g[2]);
            let dv_dt = (gb.v_gas[2] - ga.v_gas[2]) / dt;
            let terminal = ts * (g_z - dv_dt);
            let garaud = ts * g_z;
            if terminal == 0.0 || garaud == 0.0 {
                continue;
            }
            ratio.push(stored / terminal);
            ratio_g.push(stored / garaud);
            ots.push(ga.omega * ga.ts);
            odt.push(ga.omega * ga.drag_dt);
        }
        out.push(StoredSlip {
            size,
            grains: ratio.len(),
            omega_ts: median(ots),
            omega_dt: median(odt),
            median_ratio: median(ratio),
            median_ratio_garaud: median(ratio_g),
            interval: dt,
        });
    }
    Ok(out)
}
