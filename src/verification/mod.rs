//! Measurements of the verification experiments against their exact
//! answers. Tests assert on these numbers; `dustsph verify` prints them.

pub mod convergence;
pub mod disk_drift;
pub mod dust;
pub mod figure;
pub mod multigrain;
pub mod settling_mixture;
pub mod stored_slip;

use crate::analysis;
use crate::analytic::isothermal_riemann::{IsothermalRiemann, State};
use crate::config::{EosConfig, Experiment, SetupConfig};
use crate::particles::Vec3;
use crate::runner;
use crate::setup::soundwave::SoundWave;
use crate::simulation::{Observer, RunError, Simulation};

/// The upper median of a list (the element at `len / 2` once sorted; NaN
/// when empty): the disk measurements' estimator (`disk_drift`,
/// `stored_slip`).
pub(crate) fn upper_median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Result of the sound-wave test.
#[derive(Debug, Clone)]
pub struct SoundWaveResult {
    /// Measured phase speed.
    pub speed: f64,
    /// Exact speed (the isothermal sound speed).
    pub exact: f64,
    /// |speed - exact| / exact.
    pub relative_error: f64,
    /// The speed the discrete SPH system should give: c_s times the square
    /// root of the ratio of the SPH acceleration of the initial
    /// displacement to the continuum one (the lattice-sum "stiffness").
    pub discrete_speed: f64,
    /// The v_x mode's phase against time, measured and exact.
    pub panels: Vec<figure::Panel>,
}

struct PhaseRecorder {
    t: Vec<f64>,
    phase: Vec<f64>,
}

impl PhaseRecorder {
    fn record(&mut self, sim: &Simulation) {
        let p = &sim.particles;
        let x: Vec<f64> = p.pos.iter().map(|v| v[0]).collect();
        let vx: Vec<f64> = p.vel.iter().map(|v| v[0]).collect();
        let (re, im) = analysis::fourier_mode(&x, &vx, SoundWave::K);
        self.t.push(sim.time);
        self.phase.push(im.atan2(re));
    }
}

impl Observer for PhaseRecorder {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        self.record(sim);
        Ok(())
    }
}

/// Run the sound wave and fit the phase of the v_x mode: for a wave
/// `sin(k(x - c t))` the phase falls as `-k c t`.
pub fn sound_wave(exp: &Experiment) -> Result<SoundWaveResult, RunError> {
    let EosConfig::Isothermal { sound_speed } = exp.physics.eos else {
        return Err(RunError::Observer(
            "sound wave needs an isothermal EOS".into(),
        ));
    };
    let SetupConfig::SoundWave { amplitude, .. } = exp.setup else {
        return Err(RunError::Observer("not a sound wave".into()));
    };
    let mut sim = runner::build(exp)?;
    let x: Vec<f64> = sim.particles.pos.iter().map(|v| v[0]).collect();
    let ax: Vec<f64> = sim.particles.acc_hydro.iter().map(|v| v[0]).collect();
    let (re, im) = analysis::fourier_mode(&x, &ax, SoundWave::K);
    // continuum: a_x = -c^2 d(delta rho/rho)/dx = -c^2 A k cos(kx): mode amplitude c^2 A k / 2
    let stiffness =
        2.0 * (re * re + im * im).sqrt() / (sound_speed * sound_speed * amplitude * SoundWave::K);
    let mut rec = PhaseRecorder {
        t: vec![],
        phase: vec![],
    };
    rec.record(&sim);
    sim.run_until(exp.integrator.t_end, &mut [&mut rec])?;
    let ph = analysis::unwrap_phase(&rec.phase);
    let (slope, _) = analysis::linear_fit(&rec.t, &ph);
    let speed = -slope / SoundWave::K;
    let discrete_speed = sound_speed * stiffness.sqrt();
    let t_end = rec.t.last().copied().unwrap_or(0.0);
    let ph0 = ph.first().copied().unwrap_or(0.0);
    let k = SoundWave::K;
    let panels = vec![figure::Panel::new(
        "sound wave: phase of the v_x mode",
        "t [code]",
        "phase [rad]",
        vec![
            figure::Series::new("SPH", rec.t.clone(), ph, figure::Style::Points),
            figure::Series::curve("exact, c_s", (0.0, t_end), 64, |t| {
                ph0 - k * sound_speed * t
            }),
            figure::Series {
                style: figure::Style::Dashed,
                ..figure::Series::curve("discrete-SPH c", (0.0, t_end), 64, |t| {
                    ph0 - k * discrete_speed * t
                })
            },
        ],
    )];
    Ok(SoundWaveResult {
        speed,
        exact: sound_speed,
        relative_error: (speed - sound_speed).abs() / sound_speed,
        discrete_speed,
        panels,
    })
}

/// Result of the shock-tube test.
#[derive(Debug, Clone)]
pub struct ShockTubeResult {
    /// Mean |rho - rho_exact| over particles with |x| < 0.4, divided by
    /// the left density.
    pub l1_density: f64,
    /// Mean |v_x - u_exact| over the same particles, divided by c_s.
    pub l1_velocity: f64,
    /// Particles compared.
    pub compared: usize,
    /// Density and velocity against x, the particles and the exact solution.
    pub panels: Vec<figure::Panel>,
}

/// The density and velocity panels of a tube at time `t`: the particles
/// `(x, rho, v)` (of each named set) and the exact solution's curves.
pub fn tube_panels(
    name: &str,
    t: f64,
    sets: &[(&str, Vec<[f64; 3]>)],
    exact: &IsothermalRiemann,
    rho_label: &str,
) -> Vec<figure::Panel> {
    let span = (-1.0, 1.0);
    let n = 801;
    let col = |v: &Vec<[f64; 3]>, k: usize| v.iter().map(|r| r[k]).collect::<Vec<f64>>();
    let mut rho = Vec::new();
    let mut vel = Vec::new();
    for (label, v) in sets {
        if v.iter().any(|r| r[1].is_finite()) {
            rho.push(figure::Series::new(
                label,
                col(v, 0),
                col(v, 1),
                figure::Style::Points,
            ));
        }
        vel.push(figure::Series::new(
            label,
            col(v, 0),
            col(v, 2),
            figure::Style::Points,
        ));
    }
    // the exact solution in |x| < 0.5, where the mirrored interface's
    // waves have not arrived
    let inside = |x: f64| x.abs() <= 0.5;
    let ex = |f: &dyn Fn(f64) -> f64| {
        let mut c = figure::Series::curve("exact", span, n, f);
        let keep: Vec<usize> = (0..c.x.len()).filter(|&k| inside(c.x[k])).collect();
        c.x = keep.iter().map(|&k| c.x[k]).collect();
        c.y = keep.iter().map(|&k| c.y[k]).collect();
        c
    };
    rho.push(ex(&|x| exact.sample(x / t).rho));
    vel.push(ex(&|x| exact.sample(x / t).u));
    vec![
        figure::Panel::new(
            &format!("{name}: density, t = {t:.2}"),
            "x [code]",
            rho_label,
            rho,
        ),
        figure::Panel::new(
            &format!("{name}: velocity, t = {t:.2}"),
            "x [code]",
            "v_x [code]",
            vel,
        ),
    ]
}

/// Run the shock tube and compare with the exact isothermal solution.
pub fn shock_tube(exp: &Experiment) -> Result<ShockTubeResult, RunError> {
    let SetupConfig::ShockTube { rho_left, .. } = exp.setup else {
        return Err(RunError::Observer("not a shock tube".into()));
    };
    let EosConfig::Isothermal { sound_speed: c } = exp.physics.eos else {
        return Err(RunError::Observer(
            "shock tube needs an isothermal EOS".into(),
        ));
    };
    let mut sim = runner::build(exp)?;
    sim.run_until(exp.integrator.t_end, &mut [])?;
    let exact = IsothermalRiemann::solve(
        State {
            rho: rho_left,
            u: 0.0,
        },
        State {
            rho: rho_left / crate::setup::shocktube::ShockTube::RATIO,
            u: 0.0,
        },
        c,
    );
    let t = sim.time;
    let p = &sim.particles;
    let (mut dr, mut du, mut n) = (0.0, 0.0, 0usize);
    for i in 0..p.len() {
        let x = p.pos[i][0];
        if x.abs() < 0.4 {
            let s = exact.sample(x / t);
            dr += (p.rho[i] - s.rho).abs();
            du += (p.vel[i][0] - s.u).abs();
            n += 1;
        }
    }
    let pts: Vec<[f64; 3]> = (0..p.len())
        .map(|i| [p.pos[i][0], p.rho[i], p.vel[i][0]])
        .collect();
    Ok(ShockTubeResult {
        l1_density: dr / n as f64 / rho_left,
        l1_velocity: du / n as f64 / c,
        compared: n,
        panels: tube_panels("shock tube", t, &[("SPH gas", pts)], &exact, "rho [code]"),
    })
}

/// Result of the orbiting-gas conservation test.
#[derive(Debug, Clone, Copy)]
pub struct OrbitResult {
    /// |L(t_end) - L(0)| / |L(0)|, totals including the star.
    pub angular_momentum_drift: f64,
    /// |P(t_end) - P(0)| / sum_i m_i |v_i| (round-off scale).
    pub momentum_drift: f64,
    /// Particles accreted.
    pub accreted: u64,
    /// Steps taken.
    pub steps: u64,
}

/// Run gas around the star and measure conservation.
pub fn orbit(exp: &Experiment) -> Result<OrbitResult, RunError> {
    let mut sim = runner::build(exp)?;
    let l0 = sim.total_angular_momentum();
    let p0 = sim.total_momentum();
    let scale: f64 = (0..sim.particles.len())
        .map(|i| sim.particles.mass[i] * sim.particles.vel[i].norm())
        .sum();
    sim.run_until(exp.integrator.t_end, &mut [])?;
    let dl: Vec3 = sim.total_angular_momentum() - l0;
    let dp: Vec3 = sim.total_momentum() - p0;
    Ok(OrbitResult {
        angular_momentum_drift: dl.norm() / l0.norm(),
        momentum_drift: dp.norm() / scale,
        accreted: sim.star.map_or(0, |s| s.accreted.count),
        steps: sim.step,
    })
}

/// Run the verification that matches the experiment's setup and describe
/// the result in one line.
pub fn report(exp: &Experiment) -> Result<String, String> {
    let e = |e: RunError| e.to_string();
    Ok(match exp.setup {
        SetupConfig::SoundWave {
            cells_per_wavelength,
            ..
        } => {
            let r = sound_wave(exp).map_err(e)?;
            format!(
                "sound wave, {cells_per_wavelength} lattice cells/wavelength: speed {:.6} vs exact {:.6}, relative error {:.3e}; discrete-SPH speed {:.6}",
                r.speed, r.exact, r.relative_error, r.discrete_speed
            )
        }
        SetupConfig::ShockTube { resolution, .. } => {
            let r = shock_tube(exp).map_err(e)?;
            format!(
                "shock tube, resolution {resolution}: L1(rho)/rho_L {:.4e}, L1(v)/c_s {:.4e} over {} particles",
                r.l1_density, r.l1_velocity, r.compared
            )
        }
        SetupConfig::DustyBox {
            ref more_species, ..
        } if !more_species.is_empty() => {
            let r = multigrain::multigrain_box(exp).map_err(e)?;
            format!(
                "multigrain dustybox: {} species, t_s {:?}, dt/t_s,min {:.3e}, {} steps: max |v - v_exact|/|dv0| {:.3e}, max |dP|/sum m|v| {:.3e}",
                r.stopping_times.len(),
                r.stopping_times.iter().map(|t| format!("{t:.3e}")).collect::<Vec<_>>(),
                r.dt_over_ts_min,
                r.steps,
                r.max_velocity_error,
                r.momentum_drift
            )
        }
        SetupConfig::DustyBox { .. }
        | SetupConfig::DustyWave { .. }
        | SetupConfig::DustyShock { .. } => dust::report(exp).map_err(e)?,
        SetupConfig::SettlingColumn { .. } if exp.physics.drag.is_some_and(|d| d.back_reaction) => {
            let r = settling_mixture::mixture_settling(exp, 3.0, &[0.25, 1.0, 3.0]).map_err(e)?;
            format!(
                "settling with back-reaction (St_mid {:.3e}, dust-to-gas {}, {} grains, Omega dt {:.3}): slip / the mixture's at Omega t {:?}: {:?} (the passive prediction: {:?})",
                r.stokes_midplane,
                r.dust_to_gas,
                r.grains,
                r.omega_dt,
                r.omega_t,
                r.median_ratio.iter().map(|q| format!("{q:.4}")).collect::<Vec<_>>(),
                r.median_ratio_passive.iter().map(|q| format!("{q:.4}")).collect::<Vec<_>>()
            )
        }
        SetupConfig::Snapshot { .. } => {
            return Err("a run from a snapshot has no verification; use `dustsph run`".into())
        }
        SetupConfig::SettlingColumn { .. } => dust::report(exp).map_err(e)?,
        SetupConfig::Disk { .. } => {
            let r = orbit(exp).map_err(e)?;
            format!(
                "orbit: {} steps, {} accreted, |dL|/|L| {:.3e}, |dP|/sum m|v| {:.3e}",
                r.steps, r.accreted, r.angular_momentum_drift, r.momentum_drift
            )
        }
    })
}
