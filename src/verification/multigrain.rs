//! Multigrain DUSTYBOX: gas and several dust species, back-reaction on,
//! against the exact solution of the linear (N+1)-velocity system
//! ([`crate::analytic::dustybox_multi`]).

use super::figure::{Panel, Series, Style};
use crate::analytic::dustybox_multi::MultiBox;
use crate::config::{Experiment, SetupConfig};
use crate::particles::{Phase, Vec3};
use crate::runner;
use crate::simulation::{Observer, RunError, Simulation};

/// Result of the multigrain box.
#[derive(Debug, Clone)]
pub struct MultigrainBoxResult {
    /// Each species' stopping time (the single grain's, against still gas,
    /// as the drag law gives it at the SPH gas density), ascending by size.
    pub stopping_times: Vec<f64>,
    /// The largest spread of the stopping time within a species, relative.
    pub stopping_time_spread: f64,
    /// The step over the shortest stopping time.
    pub dt_over_ts_min: f64,
    /// Largest |v - v_exact| over particles, components and steps, over
    /// the largest initial |v_k - u|.
    pub max_velocity_error: f64,
    /// Largest |P(t) - P(0)| over steps, over sum m |v(0)|.
    pub momentum_drift: f64,
    /// Steps taken.
    pub steps: u64,
    /// Each phase's mean x-velocity against the exact solution.
    pub panels: Vec<Panel>,
}

/// The species of a box: each dust particle's index into the species list
/// (0 the first, then `more_species` in order; gas: `usize::MAX`), by its
/// grain size and density (the engine may reorder the particles).
fn species_of(sim: &Simulation, grains: &[(f64, f64)]) -> Result<Vec<usize>, RunError> {
    let p = &sim.particles;
    (0..p.len())
        .map(|i| {
            if p.phase[i] != Phase::Dust {
                return Ok(usize::MAX);
            }
            grains
                .iter()
                .position(|&(s, d)| s == p.grain_size[i] && d == p.grain_density[i])
                .ok_or_else(|| RunError::Observer("a grain of no species".into()))
        })
        .collect()
}

/// Each species' stopping time, `1 / (mean single-grain rate)` of its
/// grains as the drag law gives it at the simulation's last evaluation, and
/// the largest relative spread of the rate within a species. Needs the
/// integrated coupling's back-reaction (which keeps each grain's rate).
fn species_stopping_times(
    sim: &Simulation,
    grains: &[(f64, f64)],
) -> Result<(Vec<f64>, f64), RunError> {
    let kinds = species_of(sim, grains)?;
    let pairs = sim.drag_pairs();
    if pairs.parcel.is_empty() {
        return Err(RunError::Observer(
            "the multigrain verification needs back_reaction: true and coupling: integrated".into(),
        ));
    }
    let mut rates: Vec<Vec<f64>> = vec![Vec::new(); grains.len()];
    for (i, &k) in kinds.iter().enumerate() {
        if k != usize::MAX {
            rates[k].push(pairs.parcel[i].0);
        }
    }
    let mut t_s = Vec::new();
    let mut spread: f64 = 0.0;
    for r in &rates {
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        let (lo, hi) = r
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        spread = spread.max((hi - lo) / mean);
        t_s.push(1.0 / mean);
    }
    Ok((t_s, spread))
}

struct Recorder {
    exact: [MultiBox; 3],
    grains: Vec<(f64, f64)>,
    dv0: f64,
    p0: Vec3,
    scale: f64,
    max_err: f64,
    max_dp: f64,
    series: Vec<Vec<f64>>,
}

impl Observer for Recorder {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        let t = sim.time;
        let at: Vec<(f64, Vec<f64>)> = self.exact.iter().map(|b| b.at(t)).collect();
        // the engine reorders its particles: the species found anew
        let species = species_of(sim, &self.grains).map_err(|e| e.to_string())?;
        let p = &sim.particles;
        let n_sp = self.exact[0].eps.len();
        let mut sum = vec![0.0; n_sp + 1];
        let mut count = vec![0usize; n_sp + 1];
        for (i, &s) in species.iter().enumerate() {
            for (d, (u, v)) in at.iter().enumerate() {
                let want = if s == usize::MAX { *u } else { v[s] };
                let err = (p.vel[i][d] - want).abs() / self.dv0;
                self.max_err = self.max_err.max(err);
            }
            let slot = if s == usize::MAX { 0 } else { s + 1 };
            sum[slot] += p.vel[i][0];
            count[slot] += 1;
        }
        let dp = (sim.total_momentum() - self.p0).norm() / self.scale;
        self.max_dp = self.max_dp.max(dp);
        let mut row = vec![t];
        row.extend(sum.iter().zip(&count).map(|(s, &c)| s / c.max(1) as f64));
        self.series.push(row);
        Ok(())
    }
}

/// Run the multigrain box and compare every particle's velocity, in each
/// component, with the exact solution after every step. The exact system
/// takes each species' stopping time as the drag law gives it in the run
/// (the law itself is verified in `tests/suite/dust_law.rs`), so what is
/// measured is the coupling and its time integration.
pub fn multigrain_box(exp: &Experiment) -> Result<MultigrainBoxResult, RunError> {
    let bad = |m: &str| RunError::Observer(format!("the multigrain box: {m}"));
    let SetupConfig::DustyBox {
        dust_to_gas,
        v_gas,
        v_dust,
        grains: Some(first),
        ref more_species,
        ..
    } = exp.setup
    else {
        return Err(bad("needs a dusty_box setup with grains"));
    };
    let mut eps = vec![dust_to_gas];
    let mut v0 = vec![v_dust];
    let mut grains = vec![(first.size, first.density)];
    for s in more_species {
        eps.push(s.dust_to_gas);
        v0.push(s.v_dust);
        grains.push((s.grains.size, s.grains.density));
    }
    let n_sp = eps.len();
    let mut sim = runner::build(exp)?;
    let (t_s, spread) = species_stopping_times(&sim, &grains)?;
    let exact: [MultiBox; 3] = std::array::from_fn(|d| MultiBox {
        eps: eps.clone(),
        t_s: t_s.clone(),
        u0: v_gas[d],
        v0: v0.iter().map(|v| v[d]).collect(),
    });
    let dv0 = v0
        .iter()
        .map(|v| (Vec3::from(*v) - Vec3::from(v_gas)).norm())
        .fold(0.0, f64::max);
    let p = &sim.particles;
    let scale: f64 = (0..p.len()).map(|i| p.mass[i] * p.vel[i].norm()).sum();
    let mut rec = Recorder {
        exact,
        grains,
        dv0,
        p0: sim.total_momentum(),
        scale,
        max_err: 0.0,
        max_dp: 0.0,
        series: Vec::new(),
    };
    rec.observe(&sim).map_err(RunError::Observer)?;
    let dt = sim.dt_next;
    sim.run_until(exp.integrator.t_end, &mut [&mut rec])?;
    let t_end = exp.integrator.t_end;
    let col = |k: usize| rec.series.iter().map(|r| r[k]).collect::<Vec<f64>>();
    let mut series = vec![Series::new("SPH gas", col(0), col(1), Style::Points)];
    for k in 0..n_sp {
        series.push(Series::new(
            &format!("SPH species {}", k + 1),
            col(0),
            col(k + 2),
            Style::Points,
        ));
    }
    let ex = rec.exact[0].clone();
    series.push(Series::curve("exact gas", (0.0, t_end), 200, |t| {
        ex.at(t).0
    }));
    for k in 0..n_sp {
        let ex = rec.exact[0].clone();
        series.push(Series::curve(
            &format!("exact species {}", k + 1),
            (0.0, t_end),
            200,
            move |t| ex.at(t).1[k],
        ));
    }
    let t_min = t_s.iter().copied().fold(f64::INFINITY, f64::min);
    Ok(MultigrainBoxResult {
        stopping_times: t_s,
        stopping_time_spread: spread,
        dt_over_ts_min: dt / t_min,
        max_velocity_error: rec.max_err,
        momentum_drift: rec.max_dp,
        steps: sim.step,
        panels: vec![Panel::new(
            "multigrain DUSTYBOX: mean x-velocities",
            "t [code]",
            "v_x [code]",
            series,
        )],
    })
}

/// Result of the multigrain DUSTYWAVE.
#[derive(Debug, Clone)]
pub struct MultigrainWaveResult {
    /// Each species' stopping time as the drag law gives it in the run.
    pub stopping_times: Vec<f64>,
    /// The fitted rate of the gas-velocity mode.
    pub measured: nalgebra::Complex<f64>,
    /// The dispersion relation's least-damped travelling root.
    pub exact: nalgebra::Complex<f64>,
    /// The same with the discrete SPH sound speed (the lattice stiffness
    /// measured from the initial pressure acceleration).
    pub exact_discrete: nalgebra::Complex<f64>,
    /// |Re s - Re s_exact| / |Re s_exact|.
    pub damping_error: f64,
    /// The same against the discrete-c relation.
    pub damping_error_discrete: f64,
    /// |Im s - Im s_exact| / |Im s_exact| (the phase speed).
    pub speed_error: f64,
    /// The same against the discrete-c relation.
    pub speed_error_discrete: f64,
}

/// DUSTYWAVE with several species: the lattice, the gas, the sound speed,
/// the physics and the run's length from `exp` (a `dusty_wave` setup,
/// whose own single species is replaced), the species from `species`:
/// (grain radius and intrinsic density, code units; dust-to-gas). The
/// drag is `exp`'s, with the species' stopping times as its law gives them
/// at the SPH gas density of the unperturbed lattice; the mode set up is the
/// least-damped travelling root of the N-species relation
/// ([`crate::analytic::dustywave_multi`]), and its rate is fitted to the
/// gas-velocity mode as for one species.
pub fn multigrain_wave(
    exp: &Experiment,
    species: &[(crate::setup::dusty_box::Grains, f64)],
) -> Result<MultigrainWaveResult, RunError> {
    use crate::analytic::dustywave_multi::MultiWave;
    use crate::config::EosConfig;
    use crate::setup::dusty_wave::{build_mode, DustyWave};
    use nalgebra::Complex;
    let bad = |m: &str| RunError::Observer(format!("the multigrain wave: {m}"));
    let SetupConfig::DustyWave {
        cells_per_wavelength,
        cross_section,
        amplitude,
        rho_gas,
        ..
    } = exp.setup
    else {
        return Err(bad("needs a dusty_wave setup"));
    };
    let EosConfig::Isothermal { sound_speed } = exp.physics.eos else {
        return Err(bad("needs an isothermal EOS"));
    };
    let lattice = (cells_per_wavelength, cross_section, exp.physics.eta);
    let zero = Complex::new(0.0, 0.0);
    let start = |gas: (Complex<f64>, Complex<f64>), dust: &[(Complex<f64>, Complex<f64>)]| {
        let d: Vec<_> = species
            .iter()
            .zip(dust)
            .map(|(&(g, eps), &(delta, v))| (eps, delta, v, g))
            .collect();
        let ic = build_mode(lattice, (rho_gas, gas.0, gas.1), &d);
        let eos = runner::eos_of(&exp.physics.eos);
        let mut sim = Simulation::new(ic.particles, ic.domain, eos, runner::params_of(exp), None);
        sim.initialise().map(|_| sim)
    };
    // 1. the stopping times on the unperturbed lattice
    let grains: Vec<(f64, f64)> = species.iter().map(|(g, _)| (g.size, g.density)).collect();
    let still = start((zero, zero), &vec![(zero, zero); species.len()])?;
    let (t_s, _) = species_stopping_times(&still, &grains)?;
    let wave = MultiWave {
        eps: species.iter().map(|s| s.1).collect(),
        t_s: t_s.clone(),
        sound_speed,
        wavenumber: DustyWave::K,
    };
    let mode = wave
        .travelling_mode(amplitude)
        .ok_or_else(|| bad("no travelling mode"))?;
    // 2. the mode, run and fitted
    let dust: Vec<_> = mode
        .dust_density
        .iter()
        .zip(&mode.dust_velocity)
        .map(|(&d, &v)| (d, v))
        .collect();
    let mut sim = start((mode.gas_density, mode.gas_velocity), &dust)?;
    let p = &sim.particles;
    let gas: Vec<usize> = (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas).collect();
    let x: Vec<f64> = gas.iter().map(|&i| p.pos[i][0]).collect();
    let ax: Vec<f64> = gas.iter().map(|&i| p.acc_hydro[i][0]).collect();
    let (re, im) = crate::analysis::fourier_mode(&x, &ax, DustyWave::K);
    let stiffness = 2.0 * (re * re + im * im).sqrt()
        / (sound_speed * sound_speed * DustyWave::K * mode.gas_density.norm());
    let mut rec = super::dust::ModeRecorder::default();
    rec.record(&sim);
    sim.run_until(exp.integrator.t_end, &mut [&mut rec])?;
    let measured = rec.fitted_rate();
    let disc = MultiWave {
        sound_speed: sound_speed * stiffness.sqrt(),
        ..wave.clone()
    }
    .travelling_mode(1.0)
    .map_or(Complex::new(f64::NAN, f64::NAN), |m| m.s);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    Ok(MultigrainWaveResult {
        stopping_times: t_s,
        measured,
        exact: mode.s,
        exact_discrete: disc,
        damping_error: rel(measured.re, mode.s.re),
        damping_error_discrete: rel(measured.re, disc.re),
        speed_error: rel(measured.im, mode.s.im),
        speed_error_discrete: rel(measured.im, disc.im),
    })
}
