//! Measurements of the dusty-gas verification problems against their
//! exact answers: DUSTYBOX, DUSTYWAVE, DUSTYSHOCK and the terminal velocity.

use super::figure::{Panel, Series, Style};
use crate::analysis;
use crate::analytic::dustybox::DustyBox as ExactBox;
use crate::analytic::dustywave::DustyWave as Dispersion;
use crate::analytic::isothermal_riemann::{IsothermalRiemann, State};
use crate::config::{DragConfig, DragLawConfig, EosConfig, Experiment, SetupConfig};
use crate::particles::{Phase, Vec3};
use crate::runner;
use crate::setup::dusty_wave::DustyWave;
use crate::setup::shocktube::ShockTube;
use crate::simulation::{Observer, RunError, Simulation};
use nalgebra::Complex;

fn constant_k(exp: &Experiment) -> Result<(f64, bool), RunError> {
    match exp.physics.drag {
        Some(DragConfig {
            law: DragLawConfig::ConstantK { k, .. },
            back_reaction,
            ..
        }) => Ok((k, back_reaction)),
        _ => Err(RunError::Observer(
            "this verification needs a constant_k drag law".into(),
        )),
    }
}

/// Result of DUSTYBOX.
#[derive(Debug, Clone)]
pub struct DustyBoxResult {
    /// Largest |v_x - v_exact| over particles and steps, over |dv0|.
    pub max_velocity_error: f64,
    /// The same against the exact decay at the discrete SPH rate (the rate
    /// the initial pair sums give): the error of the time integration alone.
    pub max_velocity_error_discrete: f64,
    /// Discrete SPH decay rate of the dust over the continuum rate K / rho_d
    /// (the lattice sum of the drag kernel).
    pub rate_factor: f64,
    /// Largest |P(t) - P(0)| over steps, over sum m |v(0)|.
    pub momentum_drift: f64,
    /// Decay time of the relative velocity.
    pub decay_time: f64,
    /// Timestep over the decay time.
    pub dt_over_ts: f64,
    /// Steps taken.
    pub steps: u64,
    /// Drag sub-steps per half step (last step).
    pub substeps: u32,
    /// Mean gas and dust velocities against time, and the exact decay.
    pub panels: Vec<Panel>,
}

struct BoxRecorder {
    exact: ExactBox,
    discrete: ExactBox,
    dv0: f64,
    p0: Vec3,
    scale: f64,
    max_err: f64,
    max_err_discrete: f64,
    max_dp: f64,
    /// (t, mean v_x of the gas, of the dust) after each step.
    series: Vec<[f64; 3]>,
}

impl BoxRecorder {
    fn record(&mut self, sim: &Simulation) {
        let (vg, vd) = self.exact.velocities(sim.time);
        let (vg2, vd2) = self.discrete.velocities(sim.time);
        let p = &sim.particles;
        let mean = |ph: Phase| {
            let (s, n) = (0..p.len())
                .filter(|&i| p.phase[i] == ph)
                .fold((0.0, 0usize), |(s, n), i| (s + p.vel[i][0], n + 1));
            s / n.max(1) as f64
        };
        self.series
            .push([sim.time, mean(Phase::Gas), mean(Phase::Dust)]);
        for i in 0..p.len() {
            let gas = p.phase[i] == Phase::Gas;
            let ve = if gas { vg } else { vd };
            let ve2 = if gas { vg2 } else { vd2 };
            self.max_err = self.max_err.max((p.vel[i][0] - ve).abs() / self.dv0);
            self.max_err_discrete = self
                .max_err_discrete
                .max((p.vel[i][0] - ve2).abs() / self.dv0);
        }
        self.max_dp = self
            .max_dp
            .max((sim.total_momentum() - self.p0).norm() / self.scale);
    }
}

impl Observer for BoxRecorder {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        self.record(sim);
        Ok(())
    }
}

/// DUSTYBOX's exact solution for the experiment's setup and drag.
pub fn exact_box(exp: &Experiment) -> Result<ExactBox, RunError> {
    let SetupConfig::DustyBox {
        rho_gas,
        dust_to_gas,
        v_gas,
        v_dust,
        ..
    } = exp.setup
    else {
        return Err(RunError::Observer("not a dusty box".into()));
    };
    let (k, back_reaction) = constant_k(exp)?;
    Ok(ExactBox {
        rho_gas,
        rho_dust: rho_gas * dust_to_gas,
        k,
        v_gas0: v_gas[0],
        v_dust0: v_dust[0],
        back_reaction,
    })
}

/// Run DUSTYBOX and compare every particle's velocity with the exact decay
/// after every step.
pub fn dusty_box(exp: &Experiment) -> Result<DustyBoxResult, RunError> {
    let exact = exact_box(exp)?;
    let mut sim = runner::build(exp)?;
    let scale: f64 = (0..sim.particles.len())
        .map(|i| sim.particles.mass[i] * sim.particles.vel[i].norm())
        .sum();
    let rate_factor = discrete_rate(&sim) / (exact.k / exact.rho_dust);
    let mut rec = BoxRecorder {
        exact,
        discrete: ExactBox {
            k: exact.k * rate_factor,
            ..exact
        },
        dv0: (exact.v_dust0 - exact.v_gas0).abs(),
        p0: sim.total_momentum(),
        scale,
        max_err: 0.0,
        max_err_discrete: 0.0,
        max_dp: 0.0,
        series: Vec::new(),
    };
    rec.record(&sim);
    let dt = sim.dt_next;
    sim.run_until(exp.integrator.t_end, &mut [&mut rec])?;
    let col = |k: usize| rec.series.iter().map(|r| r[k]).collect::<Vec<f64>>();
    let t_end = exp.integrator.t_end;
    let panels = vec![Panel::new(
        "DUSTYBOX: mean velocities",
        "t [code]",
        "v_x [code]",
        vec![
            Series::new("SPH gas", col(0), col(1), Style::Points),
            Series::new("SPH dust", col(0), col(2), Style::Points),
            Series::curve("exact gas", (0.0, t_end), 200, |t| exact.velocities(t).0),
            Series::curve("exact dust", (0.0, t_end), 200, |t| exact.velocities(t).1),
        ],
    )];
    Ok(DustyBoxResult {
        panels,
        max_velocity_error: rec.max_err,
        max_velocity_error_discrete: rec.max_err_discrete,
        rate_factor,
        momentum_drift: rec.max_dp,
        decay_time: exact.decay_time(),
        dt_over_ts: dt / exact.decay_time(),
        steps: sim.step,
        substeps: sim.stats.drag_substeps,
    })
}

/// Result of the Stokes box: a grain of the Stokes regime slowing down in
/// still gas under the paper's drag coefficients (eqs. 5-7).
#[derive(Debug, Clone, Copy)]
pub struct StokesBoxResult {
    /// The initial Reynolds number of the exact solution.
    pub reynolds0: f64,
    /// The time the exact slip reaches Re = 1, over the run's end.
    pub re1_at: f64,
    /// Largest |dv - dv_exact| over dust particles and steps, over |dv0|.
    pub max_slip_error: f64,
    /// The step over the shortest decay time of the exact solution
    /// (1 / its rate at the initial slip).
    pub dt_rate: f64,
    /// Steps taken.
    pub steps: u64,
}

struct StokesRecorder {
    exact: crate::analytic::stokes_decay::StokesDecay,
    v_gas: f64,
    max_err: f64,
}

impl Observer for StokesRecorder {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        let want = self.exact.slip(sim.time);
        let p = &sim.particles;
        for i in (0..p.len()).filter(|&i| p.phase[i] == Phase::Dust) {
            let err = (p.vel[i][0] - self.v_gas - want).abs() / self.exact.dv0;
            self.max_err = self.max_err.max(err);
        }
        Ok(())
    }
}

/// Run the Stokes box (a dusty box with the physical drag law, grains in
/// the Stokes regime, back-reaction off) and compare every grain's slip
/// with the exact nonlinear decay after every step.
pub fn stokes_box(exp: &Experiment) -> Result<StokesBoxResult, RunError> {
    use crate::analytic::stokes_decay::{StokesDecay, StokesGrain};
    let bad = |m: &str| RunError::Observer(format!("the Stokes box: {m}"));
    let SetupConfig::DustyBox {
        rho_gas,
        v_gas,
        v_dust,
        grains: Some(grains),
        ..
    } = exp.setup
    else {
        return Err(bad("needs a dusty_box setup with grains"));
    };
    let Some(
        drag @ DragConfig {
            back_reaction: false,
            ..
        },
    ) = exp.physics.drag
    else {
        return Err(bad("needs the physical drag law without back-reaction"));
    };
    // the law's constants in code units, as the engine reads the config
    let crate::simulation::drag_step::DragLaw::Physical {
        convention,
        molecule_mass,
        cross_section,
    } = runner::drag_params_of(&drag).law
    else {
        return Err(bad("needs the physical drag law without back-reaction"));
    };
    let EosConfig::Isothermal { sound_speed } = exp.physics.eos else {
        return Err(bad("needs an isothermal gas"));
    };
    let dv0 = v_dust[0] - v_gas[0];
    if dv0 <= 0.0 || v_dust[1] != v_gas[1] || v_dust[2] != v_gas[2] {
        return Err(bad("needs the dust moving along +x relative to the gas"));
    }
    let exact = StokesDecay::new(
        &StokesGrain {
            grain_size: grains.size,
            grain_density: grains.density,
            rho_gas,
            molecular_speed: convention.molecular_speed(sound_speed),
            molecule_mass,
            cross_section,
        },
        dv0,
    )
    .map_err(|e| bad(&e))?;
    let mut sim = runner::build(exp)?;
    let dt = sim.dt_next;
    let mut rec = StokesRecorder {
        exact,
        v_gas: v_gas[0],
        max_err: 0.0,
    };
    sim.run_until(exp.integrator.t_end, &mut [&mut rec])?;
    let rate0 = exact.rate_linear * exact.reynolds0().max(1.0).powf(0.4);
    Ok(StokesBoxResult {
        reynolds0: exact.reynolds0(),
        re1_at: exact.time_to_re1() / exp.integrator.t_end,
        max_slip_error: rec.max_err,
        dt_rate: dt * rate0,
        steps: sim.step,
    })
}

/// Mean over dust particles of the rate at which the discrete SPH drag
/// relaxes a uniform x-velocity difference: the pair sums' `sum_b m_b s_ib
/// x_ib^2`, or, with the integrated coupling at the law's rate, the law's
/// rate at the SPH densities ([`crate::simulation::drag_step::DragPairs::relaxation_rate_x`]).
pub fn discrete_rate(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    let pairs = sim.drag_pairs();
    let Some(dp) = sim.params.drag else {
        return 0.0;
    };
    let (mut sum, mut n) = (0.0, 0usize);
    for i in (0..p.len()).filter(|&i| p.phase[i] == Phase::Dust) {
        sum += pairs.relaxation_rate_x(p, i, &dp);
        n += 1;
    }
    sum / n as f64
}

/// Result of the terminal-velocity test.
#[derive(Debug, Clone, Copy)]
pub struct TerminalVelocityResult {
    /// Mass-weighted mean dust velocity relative to the gas, along the field.
    pub measured: f64,
    /// a t_s with t_s = rho_d / K (no back-reaction).
    pub exact: f64,
    /// |measured - exact| / exact.
    pub relative_error: f64,
}

/// A uniform field on the dust in still gas, back-reaction off: after many
/// stopping times the dust drifts at a t_s.
pub fn terminal_velocity(exp: &Experiment) -> Result<TerminalVelocityResult, RunError> {
    let SetupConfig::DustyBox {
        rho_gas,
        dust_to_gas,
        ..
    } = exp.setup
    else {
        return Err(RunError::Observer("not a dusty box".into()));
    };
    let (k, _) = constant_k(exp)?;
    let Some(field) = exp.physics.uniform_field else {
        return Err(RunError::Observer(
            "terminal velocity needs physics.uniform_field".into(),
        ));
    };
    let g = Vec3::from(field.acceleration);
    let ghat = g / g.norm();
    let mut sim = runner::build(exp)?;
    sim.run_until(exp.integrator.t_end, &mut [])?;
    let p = &sim.particles;
    let mean = |ph: Phase| {
        let (mut mv, mut m) = (Vec3::zeros(), 0.0);
        for i in (0..p.len()).filter(|&i| p.phase[i] == ph) {
            mv += p.vel[i] * p.mass[i];
            m += p.mass[i];
        }
        mv / m
    };
    let measured = (mean(Phase::Dust) - mean(Phase::Gas)).dot(&ghat);
    let exact = g.norm() * rho_gas * dust_to_gas / k;
    Ok(TerminalVelocityResult {
        measured,
        exact,
        relative_error: (measured - exact).abs() / exact,
    })
}

/// Result of DUSTYWAVE.
#[derive(Debug, Clone)]
pub struct DustyWaveResult {
    /// Exact rate s of the least-damped mode (continuum sound speed).
    pub exact: Complex<f64>,
    /// Exact rate with the discrete-SPH sound speed c sqrt(stiffness).
    pub exact_discrete: Complex<f64>,
    /// Measured rate: Re from the decay of the gas-velocity mode, Im from
    /// its phase.
    pub measured: Complex<f64>,
    /// |Re measured - Re exact| / |Re exact|.
    pub damping_error: f64,
    /// |Im measured - Im exact| / |Im exact| (the phase speed).
    pub speed_error: f64,
    /// The same two against the discrete-SPH rate.
    pub damping_error_discrete: f64,
    /// Phase-speed error against the discrete-SPH rate.
    pub speed_error_discrete: f64,
    /// The gas-velocity mode's log amplitude and phase against time,
    /// measured and exact.
    pub panels: Vec<Panel>,
}

/// The gas-velocity Fourier mode at the box's wavenumber, after each step.
#[derive(Default)]
pub(crate) struct ModeRecorder {
    t: Vec<f64>,
    log_amp: Vec<f64>,
    phase: Vec<f64>,
}

impl ModeRecorder {
    /// The mode's rate `s` fitted to the record: the slope of its log
    /// amplitude (Re) and of its unwrapped phase (Im).
    pub(crate) fn fitted_rate(&self) -> Complex<f64> {
        let (damping, _) = analysis::linear_fit(&self.t, &self.log_amp);
        let (omega, _) = analysis::linear_fit(&self.t, &analysis::unwrap_phase(&self.phase));
        Complex::new(damping, omega)
    }

    pub(crate) fn record(&mut self, sim: &Simulation) {
        let p = &sim.particles;
        let gas: Vec<usize> = (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas).collect();
        let x: Vec<f64> = gas.iter().map(|&i| p.pos[i][0]).collect();
        let vx: Vec<f64> = gas.iter().map(|&i| p.vel[i][0]).collect();
        let (re, im) = analysis::fourier_mode(&x, &vx, DustyWave::K);
        self.t.push(sim.time);
        self.log_amp.push(0.5 * (re * re + im * im).ln());
        self.phase.push(im.atan2(re));
    }
}

impl Observer for ModeRecorder {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        self.record(sim);
        Ok(())
    }
}

/// Run DUSTYWAVE and fit the gas-velocity mode `exp(s t)`.
pub fn dusty_wave(exp: &Experiment) -> Result<DustyWaveResult, RunError> {
    let setup = runner::dusty_wave_of(exp)
        .ok_or_else(|| RunError::Observer("not a dusty wave with constant_k".into()))?;
    let EosConfig::Isothermal { sound_speed } = exp.physics.eos else {
        return Err(RunError::Observer(
            "dusty wave needs an isothermal EOS".into(),
        ));
    };
    let mode = setup
        .mode()
        .ok_or_else(|| RunError::Observer("no travelling mode".into()))?;
    let mut sim = runner::build(exp)?;
    // discrete stiffness: SPH pressure acceleration of the gas displacement
    // over the continuum value -c^2 d(delta)/dx (mode amplitude c^2 k |delta| / 2)
    let p = &sim.particles;
    let gas: Vec<usize> = (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas).collect();
    let x: Vec<f64> = gas.iter().map(|&i| p.pos[i][0]).collect();
    let ax: Vec<f64> = gas.iter().map(|&i| p.acc_hydro[i][0]).collect();
    let (re, im) = analysis::fourier_mode(&x, &ax, DustyWave::K);
    let stiffness = 2.0 * (re * re + im * im).sqrt()
        / (sound_speed * sound_speed * DustyWave::K * mode.gas_density.norm());
    let mut rec = ModeRecorder {
        t: vec![],
        log_amp: vec![],
        phase: vec![],
    };
    rec.record(&sim);
    sim.run_until(exp.integrator.t_end, &mut [&mut rec])?;
    let measured = rec.fitted_rate();
    let disc = Dispersion {
        sound_speed: sound_speed * stiffness.sqrt(),
        ..setup.dispersion()
    }
    .travelling_mode(1.0)
    .map(|m| m.s)
    .unwrap_or(Complex::new(f64::NAN, f64::NAN));
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let t_end = rec.t.last().copied().unwrap_or(0.0);
    let (a0, ph) = (rec.log_amp[0], analysis::unwrap_phase(&rec.phase));
    let ph0 = ph[0];
    let (s_exact, s_disc) = (mode.s, disc);
    let dashed = |c: Series| Series {
        style: Style::Dashed,
        ..c
    };
    let panels = vec![
        Panel::new(
            "DUSTYWAVE: gas-velocity mode amplitude",
            "t [code]",
            "ln |v_g mode| [code]",
            vec![
                Series::new("SPH", rec.t.clone(), rec.log_amp.clone(), Style::Points),
                Series::curve("exact (dispersion relation)", (0.0, t_end), 64, |t| {
                    a0 + s_exact.re * t
                }),
                dashed(Series::curve("discrete-SPH c", (0.0, t_end), 64, |t| {
                    a0 + s_disc.re * t
                })),
            ],
        ),
        Panel::new(
            "DUSTYWAVE: gas-velocity mode phase",
            "t [code]",
            "phase [rad]",
            vec![
                Series::new("SPH", rec.t.clone(), ph, Style::Points),
                Series::curve("exact (dispersion relation)", (0.0, t_end), 64, |t| {
                    ph0 + s_exact.im * t
                }),
                dashed(Series::curve("discrete-SPH c", (0.0, t_end), 64, |t| {
                    ph0 + s_disc.im * t
                })),
            ],
        ),
    ];
    Ok(DustyWaveResult {
        panels,
        exact: mode.s,
        exact_discrete: disc,
        measured,
        damping_error: rel(measured.re, mode.s.re),
        speed_error: rel(measured.im, mode.s.im),
        damping_error_discrete: rel(measured.re, disc.re),
        speed_error_discrete: rel(measured.im, disc.im),
    })
}

/// Result of DUSTYSHOCK.
#[derive(Debug, Clone)]
pub struct DustyShockResult {
    /// Mean |rho_g + rho_d - exact| / rho_total,L over gas particles with |x| < 0.4.
    pub l1_density: f64,
    /// Mean |v_gas - u_exact| / c_eff over the same particles.
    pub l1_velocity: f64,
    /// The same two for the initial state left as it is (what a run that
    /// does not move would score).
    pub l1_density_static: f64,
    /// Velocity L1 of the static state: mean |u_exact| / c_eff.
    pub l1_velocity_static: f64,
    /// Particles compared.
    pub compared: usize,
    /// Total density and velocities against x, the particles and the
    /// strong-drag limit's solution.
    pub panels: Vec<Panel>,
}

/// Run DUSTYSHOCK and compare the total density at the gas particles with
/// the isothermal Riemann solution of a gas of density rho_g + rho_d and
/// sound speed c / sqrt(1 + eps) (the strong-drag limit).
pub fn dusty_shock(exp: &Experiment) -> Result<DustyShockResult, RunError> {
    let SetupConfig::DustyShock {
        rho_left,
        dust_to_gas,
        ..
    } = exp.setup
    else {
        return Err(RunError::Observer("not a dusty shock".into()));
    };
    let EosConfig::Isothermal { sound_speed: c } = exp.physics.eos else {
        return Err(RunError::Observer(
            "dusty shock needs an isothermal EOS".into(),
        ));
    };
    let mut sim = runner::build(exp)?;
    // the state that does not move: each particle where it was laid, with
    // its side's initial density and no velocity
    let x0: Vec<f64> = (0..sim.particles.len())
        .filter(|&i| sim.particles.phase[i] == Phase::Gas)
        .map(|i| sim.particles.pos[i][0])
        .collect();
    sim.run_until(exp.integrator.t_end, &mut [])?;
    let f = 1.0 + dust_to_gas;
    let exact = IsothermalRiemann::solve(
        State {
            rho: rho_left * f,
            u: 0.0,
        },
        State {
            rho: rho_left * f / ShockTube::RATIO,
            u: 0.0,
        },
        c / f.sqrt(),
    );
    let t = sim.time;
    let c_eff = c / f.sqrt();
    let p = &sim.particles;
    let (mut dr, mut dv, mut n) = (0.0, 0.0, 0usize);
    for i in (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas) {
        let x = p.pos[i][0];
        if x.abs() < 0.4 {
            let s = exact.sample(x / t);
            dr += (p.rho[i] + p.rho_other[i] - s.rho).abs();
            dv += (p.vel[i][0] - s.u).abs();
            n += 1;
        }
    }
    // the static state over the gas particles laid in |x| < 0.4
    let (mut dr0, mut dv0, mut n0) = (0.0, 0.0, 0usize);
    for &x in &x0 {
        if x.abs() < 0.4 {
            let s = exact.sample(x / t);
            let rho_static = if x < 0.0 {
                rho_left * f
            } else {
                rho_left * f / ShockTube::RATIO
            };
            dr0 += (rho_static - s.rho).abs();
            dv0 += s.u.abs();
            n0 += 1;
        }
    }
    let (nf, n0f) = (n as f64, n0 as f64);
    let set = |phase: Phase, with_rho: bool| -> Vec<[f64; 3]> {
        (0..p.len())
            .filter(|&i| p.phase[i] == phase)
            .map(|i| {
                let rho = if with_rho {
                    p.rho[i] + p.rho_other[i]
                } else {
                    f64::NAN
                };
                [p.pos[i][0], rho, p.vel[i][0]]
            })
            .collect()
    };
    let panels = super::tube_panels(
        "DUSTYSHOCK, K = 1000",
        t,
        &[
            ("SPH gas", set(Phase::Gas, true)),
            ("SPH dust", set(Phase::Dust, false)),
        ],
        &exact,
        "rho_g + rho_d [code]",
    );
    Ok(DustyShockResult {
        l1_density: dr / nf / (rho_left * f),
        l1_velocity: dv / nf / c_eff,
        l1_density_static: dr0 / n0f / (rho_left * f),
        l1_velocity_static: dv0 / n0f / c_eff,
        compared: n,
        panels,
    })
}

/// Size of the tracer grains laid beside the settling grains, over theirs.
pub const TRACER_SIZE: f64 = 1e-3;

/// Result of the settling column.
#[derive(Debug, Clone)]
pub struct SettlingResult {
    /// Sample times, code units.
    pub time: Vec<f64>,
    /// Measured rms height of the tracked dust, over H.
    pub measured: Vec<f64>,
    /// The terminal-velocity prediction, over H.
    pub predicted: Vec<f64>,
    /// max |measured / predicted - 1| over the samples.
    pub max_relative_error: f64,
    /// The same grains under the full equation of motion from rest,
    /// `z'' = -Omega^2 z - z'/t_s(z)`, over H.
    pub predicted_full: Vec<f64>,
    /// max |measured / predicted_full - 1|.
    pub max_relative_error_full: f64,
    /// Midplane Stokes number Omega t_s0 of the analytic model.
    pub stokes_midplane: f64,
    /// Dust particles tracked (those starting below `start_below_h` H).
    pub tracked: usize,
    /// The rms height of the tracked grains' gas twins (the gas particles
    /// they were laid on), over H: the gas column's own motion.
    pub gas_twins: Vec<f64>,
    /// The settled fraction relative to the tracers, `1 - z_d(t) /
    /// z_tracers(t)` (rms heights): with `tracers`, each grain has a twin
    /// grain 1000 times smaller laid at the same place, which moves with
    /// the gas around it, so that the gas column's own motion cancels; without,
    /// `1 - z_d(t) / z_d(0)`.
    pub settled_relative: Vec<f64>,
    /// The same fraction from the terminal solution of each grain and its
    /// tracer.
    pub settled_terminal: Vec<f64>,
    /// max over the samples after the first of |settled_relative /
    /// settled_terminal - 1|: the settling speed's error.
    pub max_settling_error: f64,
    /// Steps (or block cycles) taken in the dust phase, and the mean
    /// Omega dt of a step.
    pub steps: u64,
    /// Omega times the mean step.
    pub omega_dt: f64,
}

/// Terminal-velocity settling (reference/paper_reading.md sect. 5.2, Garaud et al. 2004):
/// `dz/dt = -Omega^2 t_s(z) z` with the Epstein `t_s(z) = t_s0 exp(z^2/2H^2)`,
/// integrated by RK4 from `z0` for `t`.
pub fn terminal_settling(z0: f64, t: f64, omega: f64, ts0: f64, h: f64) -> f64 {
    let f = |z: f64| -omega * omega * ts0 * (0.5 * z * z / (h * h)).exp() * z;
    let n = 2000;
    let dt = t / n as f64;
    let mut z = z0;
    for _ in 0..n {
        let k1 = f(z);
        let k2 = f(z + 0.5 * dt * k1);
        let k3 = f(z + 0.5 * dt * k2);
        let k4 = f(z + dt * k3);
        z += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    z
}

/// The full vertical equation of motion of a grain from rest in the gas
/// column, `z'' = -Omega^2 z - z' / t_s(z)`, by RK4 (the terminal-velocity
/// solution is its limit for Omega t_s << 1). Below Omega t_s0 = 1e-3 the
/// equation is too stiff for an explicit integrator and differs from the
/// terminal solution by O((Omega t_s)^2) < 1e-6 in rate: the terminal
/// solution is returned.
pub fn damped_settling(z0: f64, t: f64, omega: f64, ts0: f64, h: f64) -> f64 {
    if omega * ts0 < 1e-3 {
        return terminal_settling(z0, t, omega, ts0, h);
    }
    let f = |z: f64, v: f64| {
        let ts = ts0 * (0.5 * z * z / (h * h)).exp();
        (v, -omega * omega * z - v / ts)
    };
    // step well below the shortest t_s on the way (at most |z0|)
    let ts_min = ts0;
    let n = ((t / (0.05 * ts_min)).ceil() as usize).max(200);
    let dt = t / n as f64;
    let (mut z, mut v) = (z0, 0.0);
    for _ in 0..n {
        let (a1, b1) = f(z, v);
        let (a2, b2) = f(z + 0.5 * dt * a1, v + 0.5 * dt * b1);
        let (a3, b3) = f(z + 0.5 * dt * a2, v + 0.5 * dt * b2);
        let (a4, b4) = f(z + dt * a3, v + dt * b3);
        z += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        v += dt / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
    }
    z
}

/// The settling column's gas relaxed alone for `relax_orbits` orbits, and
/// the dust laid on it at rest; with `tracers`, every grain gets a twin 1000
/// times smaller at the same place, of `tracer_mass` times its mass (see
/// [`SettlingResult::settled_relative`]). The gas relaxes under
/// `relax_gravity` times the column's gravity (1 + eps: the pressure that
/// holds up the mixture once the dust is laid on it).
pub(crate) fn settling_start(
    exp: &Experiment,
    relax_orbits: f64,
    tracers: bool,
    tracer_mass: f64,
    relax_gravity: f64,
) -> Result<SettlingStart, RunError> {
    let col = runner::settling_column_of(exp)
        .ok_or_else(|| RunError::Observer("not a settling column".into()))?;
    // 1. the gas column alone relaxes for `relax_orbits` orbits, its
    //    velocities damped on 1/Omega (Price & Laibe 2015 relax the gas
    //    first): the stretched-lattice start rings at |v_z| ~ 0.1 c_s
    let ic = runner::initial_conditions(exp);
    let keep: Vec<bool> = ic
        .particles
        .phase
        .iter()
        .map(|&p| p == Phase::Gas)
        .collect();
    let mut gp = ic.particles.clone();
    gp.retain_mask(&keep);
    let mut params = runner::params_of(exp);
    params.drag = None;
    params.gas_damping_time = Some(1.0 / col.omega);
    params.vertical_gravity_omega = Some(col.omega * relax_gravity.sqrt());
    let eos = runner::eos_of(&exp.physics.eos);
    let mut gas = Simulation::new(gp, ic.domain, eos, params, None);
    gas.initialise()?;
    gas.run_until(
        relax_orbits * 2.0 * std::f64::consts::PI / col.omega,
        &mut [],
    )?;
    // 2. dust on the relaxed gas, all at rest. With `dust_offset` each grain
    //    is shifted within its column cell by an R2 quasi-random offset
    //    (Roberts 2018), so that the grains sample every position relative
    //    to the gas columns: grains falling along lattice lines see a drag
    //    sum up to 14% off the continuum (the sliding DUSTYBOX), the
    //    average over the cell is the continuum one
    let dx = col.scale_height * (2.0 * std::f64::consts::PI).sqrt() / col.nz as f64;
    let mut p = gas.particles.clone();
    for v in p.vel.iter_mut() {
        *v = Vec3::zeros();
    }
    let mut twin_of = std::collections::HashMap::new();
    let mut tracer_of = std::collections::HashMap::new();
    let (a1, a2) = (0.754_877_666_246_692_7, 0.569_840_290_998_053_3);
    for i in 0..p.len() {
        let off = if col.dust_offset {
            let k = p.id[i] as f64 + 0.5;
            Vec3::new((k * a1).fract() * dx, (k * a2).fract() * dx, 0.0)
        } else {
            Vec3::zeros()
        };
        let x = ic.domain.wrap(p.pos[i] + off);
        let (m, h) = (p.mass[i] * col.dust_to_gas, p.h[i]);
        p.push(Phase::Dust, x, Vec3::zeros(), m, h);
        p.set_last_grain(col.grains.size, col.grains.density);
        let id = p.id[p.len() - 1];
        twin_of.insert(id, p.id[i]);
        if tracers {
            p.push(Phase::Dust, x, Vec3::zeros(), m * tracer_mass, h);
            p.set_last_grain(TRACER_SIZE * col.grains.size, col.grains.density);
            tracer_of.insert(id, p.id[p.len() - 1]);
        }
    }
    let mut sim = Simulation::new(p, ic.domain, eos, runner::params_of(exp), None);
    sim.initialise()?;
    Ok(SettlingStart {
        sim,
        col,
        twin_of,
        tracer_of,
    })
}

/// The settling column's start ([`settling_start`]): the relaxed gas with
/// the dust laid on it at rest, each grain's gas twin and tracer by id.
pub(crate) struct SettlingStart {
    /// The simulation, initialised.
    pub sim: Simulation,
    /// The column.
    pub col: crate::setup::settling_column::SettlingColumn,
    /// Each grain's id -> the id of the gas particle it was laid on.
    pub twin_of: std::collections::HashMap<u64, u64>,
    /// Each grain's id -> its tracer's id (with tracers).
    pub tracer_of: std::collections::HashMap<u64, u64>,
}

/// Relax the gas column, lay the dust on it ([`settling_start`]), run the
/// settling and compare the rms height of the dust that starts below
/// `start_below_h` H (where Omega t_s < ~0.6 and the terminal-velocity
/// solution holds) with the terminal-velocity settling of the same
/// particles, every `sample_dt`; with `tracers`, against them too.
pub fn settling(
    exp: &Experiment,
    relax_orbits: f64,
    start_below_h: f64,
    sample_dt: f64,
    tracers: bool,
) -> Result<SettlingResult, RunError> {
    let SettlingStart {
        mut sim,
        col,
        twin_of,
        tracer_of,
    } = settling_start(exp, relax_orbits, tracers, 1.0, 1.0)?;
    let h = col.scale_height;
    let ts0 = col.grains.density * col.grains.size / (col.rho0() * col.sound_speed());
    let p = &sim.particles;
    let z0: std::collections::HashMap<u64, f64> = (0..p.len())
        .filter(|&i| {
            // the settling grains (not their tracers)
            twin_of.contains_key(&p.id[i]) && p.pos[i][2].abs() < start_below_h * h
        })
        .map(|i| (p.id[i], p.pos[i][2]))
        .collect();
    // the rms height over H of the particles whose ids are in `ids`
    let rms_of = |sim: &Simulation, ids: &std::collections::HashSet<u64>| {
        let p = &sim.particles;
        let (mut s, mut n) = (0.0, 0usize);
        for i in 0..p.len() {
            if ids.contains(&p.id[i]) {
                s += p.pos[i][2] * p.pos[i][2];
                n += 1;
            }
        }
        (s / n as f64).sqrt() / h
    };
    let grains: std::collections::HashSet<u64> = z0.keys().copied().collect();
    // each grain's gas twin (the gas particle it was laid on) and tracer
    let twins: std::collections::HashSet<u64> = z0.keys().map(|id| twin_of[id]).collect();
    let tracer_ids: std::collections::HashSet<u64> = z0
        .keys()
        .filter_map(|id| tracer_of.get(id).copied())
        .collect();
    let rms = |sim: &Simulation| rms_of(sim, &grains);
    let rms_twins = |sim: &Simulation| rms_of(sim, &twins);
    let rms_tracers = |sim: &Simulation| rms_of(sim, &tracer_ids);
    // the rms height over H of the same grains under `solution` with the
    // midplane stopping time `ts`
    let predict_with = |t: f64, ts: f64, solution: fn(f64, f64, f64, f64, f64) -> f64| {
        let s: f64 = z0
            .values()
            .map(|&z| solution(z, t, col.omega, ts, h).powi(2))
            .sum();
        (s / z0.len() as f64).sqrt() / h
    };
    let predict = |t: f64| predict_with(t, ts0, terminal_settling);
    let predict_tracers = |t: f64| predict_with(t, TRACER_SIZE * ts0, terminal_settling);
    let predict_full = |t: f64| predict_with(t, ts0, damped_settling);
    let mut out = SettlingResult {
        time: vec![0.0],
        measured: vec![rms(&sim)],
        predicted: vec![predict(0.0)],
        max_relative_error: 0.0,
        predicted_full: vec![predict_full(0.0)],
        max_relative_error_full: 0.0,
        stokes_midplane: col.omega * ts0,
        tracked: z0.len(),
        gas_twins: vec![rms_twins(&sim)],
        settled_relative: vec![0.0],
        settled_terminal: vec![0.0],
        max_settling_error: 0.0,
        steps: 0,
        omega_dt: 0.0,
    };

    let (t_start, step0) = (sim.time, sim.step);
    let mut t_next = sample_dt;
    while t_next <= exp.integrator.t_end * (1.0 + 1e-12) {
        sim.run_until(t_next, &mut [])?;
        let (m, q) = (rms(&sim), predict(sim.time));
        out.time.push(sim.time);
        out.measured.push(m);
        out.predicted.push(q);
        out.max_relative_error = out.max_relative_error.max((m / q - 1.0).abs());
        let qf = predict_full(sim.time);
        out.predicted_full.push(qf);
        out.max_relative_error_full = out.max_relative_error_full.max((m / qf - 1.0).abs());
        let g = rms_twins(&sim);
        let (rel, term) = if tracers {
            (
                1.0 - m / rms_tracers(&sim),
                1.0 - q / predict_tracers(sim.time),
            )
        } else {
            (1.0 - m / out.measured[0], 1.0 - q / out.predicted[0])
        };
        out.gas_twins.push(g);
        out.settled_relative.push(rel);
        out.settled_terminal.push(term);
        out.max_settling_error = out.max_settling_error.max((rel / term - 1.0).abs());
        t_next += sample_dt;
    }
    out.steps = sim.step - step0;
    out.omega_dt = col.omega * (sim.time - t_start) / out.steps.max(1) as f64;
    Ok(out)
}

/// One-line report of a dusty verification experiment.
pub fn report(exp: &Experiment) -> Result<String, RunError> {
    Ok(match exp.setup {
        SetupConfig::DustyBox { .. } if exp.physics.uniform_field.is_some() => {
            let r = terminal_velocity(exp)?;
            format!(
                "terminal velocity: {:.6e} vs a t_s {:.6e}, relative error {:.3e}",
                r.measured, r.exact, r.relative_error
            )
        }
        SetupConfig::DustyBox { .. }
            if matches!(
                exp.physics.drag,
                Some(DragConfig {
                    law: DragLawConfig::Physical { .. },
                    ..
                })
            ) =>
        {
            let r = stokes_box(exp)?;
            format!(
                "stokes box: Re0 {:.3e}, Re = 1 at {:.3} of the run, {} steps, dt x rate0 {:.3e}: max |dv - dv_exact|/|dv0| {:.3e}",
                r.reynolds0, r.re1_at, r.steps, r.dt_rate, r.max_slip_error
            )
        }
        SetupConfig::DustyBox { .. } => {
            let r = dusty_box(exp)?;
            format!(
                "dustybox: dt/t_s {:.3e}, {} steps, {} drag sub-steps: max |v - v_exact|/|dv0| {:.3e}, max |dP|/sum m|v| {:.3e}",
                r.dt_over_ts, r.steps, r.substeps, r.max_velocity_error, r.momentum_drift
            )
        }
        SetupConfig::DustyWave { .. } => {
            let r = dusty_wave(exp)?;
            format!(
                "dustywave: s measured {:.5} {:+.5}i, exact {:.5} {:+.5}i (discrete-SPH c: {:.5} {:+.5}i); damping error {:.3e} ({:.3e} discrete), phase-speed error {:.3e} ({:.3e} discrete)",
                r.measured.re, r.measured.im, r.exact.re, r.exact.im, r.exact_discrete.re, r.exact_discrete.im,
                r.damping_error, r.damping_error_discrete, r.speed_error, r.speed_error_discrete
            )
        }
        SetupConfig::DustyShock { .. } => {
            let r = dusty_shock(exp)?;
            format!(
                "dustyshock: L1(rho_g + rho_d)/rho_L {:.4e}, L1(v_g)/c_eff {:.4e} over {} gas particles (a state that does not move: {:.4e}, {:.4e})",
                r.l1_density, r.l1_velocity, r.compared, r.l1_density_static, r.l1_velocity_static
            )
        }
        SetupConfig::SettlingColumn { .. } => {
            let r = settling(exp, 3.0, 1.5, exp.integrator.t_end / 8.0, true)?;
            let pairs: Vec<String> = (0..r.time.len())
                .map(|k| {
                    format!(
                        "t {:.3}: {:.4}/{:.4}/{:.4}",
                        r.time[k], r.measured[k], r.predicted[k], r.predicted_full[k]
                    )
                })
                .collect();
            format!(
                "settling (St_mid {:.3e}, {} grains from |z| < 1.5 H, {} steps, Omega dt {:.3}): rms z/H measured/terminal-velocity/full equation {}; max relative error vs terminal {:.3e}, vs full {:.3e}; settled fraction relative to tracers / terminal at the end {:.4e} / {:.4e}, max settling-speed error {:.3e}",
                r.stokes_midplane,
                r.tracked,
                r.steps,
                r.omega_dt,
                pairs.join(", "),
                r.max_relative_error,
                r.max_relative_error_full,
                r.settled_relative.last().unwrap_or(&0.0),
                r.settled_terminal.last().unwrap_or(&0.0),
                r.max_settling_error
            )
        }
        _ => return Err(RunError::Observer("not a dusty verification setup".into())),
    })
}
