//! From an experiment file to a finished run: build the initial conditions
//! and the simulation, step it with a progress bar, write the snapshot.

use crate::config::{
    AddDustConfig, DragConfig, DragLawConfig, EosConfig, Experiment, GrainConfig, SetupConfig,
    TimestepsConfig,
};
use crate::eos::Eos;
use crate::io::checkpoint;
use crate::io::snapshot::{self, Provenance};
use crate::particles::{Particles, Vec3};
use crate::setup::dusty_box::{DustyBox, Grains};
use crate::setup::dusty_shock::DustyShock;
use crate::setup::dusty_wave::DustyWave;
use crate::setup::settling_column::SettlingColumn;
use crate::setup::{disk::Disk, shocktube::ShockTube, soundwave::SoundWave, InitialConditions};
use crate::simulation::drag_step::{DragLaw, DragParams};
use crate::simulation::{
    AccretionAccount, BlockParams, Observer, Params, RunError, Simulation, Star,
};
use crate::units;
use std::path::{Path, PathBuf};

/// The engine's equation of state for a config.
pub fn eos_of(e: &EosConfig) -> Eos {
    match *e {
        EosConfig::Isothermal { sound_speed } => Eos::Isothermal { sound_speed },
        EosConfig::LocallyIsothermal { c0, q, r0, radius } => {
            Eos::LocallyIsothermal { c0, q, r0, radius }
        }
    }
}

/// The engine's numerical parameters for a config.
pub fn params_of(exp: &Experiment) -> Params {
    let p = &exp.physics;
    let i = &exp.integrator;
    Params {
        eta: p.eta,
        h_tolerance: p.h_tolerance,
        grad_h: p.grad_h,
        viscosity: p.viscosity,
        courant: i.courant,
        force_factor: i.force_factor,
        star_dt_factor: i.star_dt_factor,
        dt_max: i.dt_max.unwrap_or(f64::INFINITY),
        drag: p.drag.map(|d| drag_params_of(&d)),
        h_from: p.h_from,
        dust_mode: p.dust_mode,
        dust_density: p.dust_density,
        h_floor_scale_height: p.h_floor_scale_height,
        vertical_gravity_omega: settling_column_of(exp).map(|c| c.omega),
        gas_damping_time: None,
        disk_damping_orbits: exp.physics.disk_damping_orbits,
        block: match i.timesteps {
            TimestepsConfig::Global => None,
            TimestepsConfig::Block {
                limiter_bins,
                max_levels,
                dust_limiter_bins,
            } => Some(BlockParams {
                limiter_bins,
                max_levels,
                dust_limiter_bins,
                ..BlockParams::default()
            }),
        },
        uniform_field: p.uniform_field.map(|u| {
            (
                u.phase,
                Vec3::new(u.acceleration[0], u.acceleration[1], u.acceleration[2]),
            )
        }),
    }
}

/// The engine's drag parameters (code units) for a config.
pub fn drag_params_of(d: &DragConfig) -> DragParams {
    let law = match d.law {
        DragLawConfig::ConstantK { k, convention } => DragLaw::ConstantK { k, convention },
        DragLawConfig::Physical {
            convention,
            mean_molecular_weight,
            cross_section,
        } => DragLaw::Physical {
            convention,
            molecule_mass: mean_molecular_weight * units::M_H_G / units::MASS_G,
            cross_section,
        },
    };
    DragParams {
        law,
        sigma: d.sigma.value(),
        regulariser: d.regulariser,
        back_reaction: d.back_reaction,
        scheme: d.scheme,
        one_way: d.one_way_denominator,
        subcycles: d.subcycles,
        kernel: d.kernel,
        coupling: d.coupling(),
        gas_velocity: d.gas_velocity,
        rate: d.rate,
        gas_acceleration: d.gas_acceleration,
    }
}

/// The disk setup of an experiment (None unless `setup.kind: disk`).
pub fn disk_of(exp: &Experiment) -> Option<Disk> {
    let SetupConfig::Disk {
        n_gas,
        r_in,
        r_out,
        sigma_index,
        disk_mass,
        pressure_corrected,
        sampling,
    } = exp.setup
    else {
        return None;
    };
    let EosConfig::LocallyIsothermal { c0, q, r0, .. } = exp.physics.eos else {
        return None;
    };
    let star = exp.physics.star?;
    Some(Disk {
        n_gas,
        r_in,
        r_out,
        sigma_index,
        disk_mass,
        star_mass: star.mass,
        c0,
        q,
        r0,
        pressure_corrected,
        sampling,
        seed: exp.seed,
        eta: exp.physics.eta,
    })
}

/// The settling-column setup of an experiment, in code units.
pub fn settling_column_of(exp: &Experiment) -> Option<SettlingColumn> {
    let SetupConfig::SettlingColumn {
        radius,
        star_mass,
        aspect_ratio,
        surface_density,
        nxy,
        nz,
        z_max_h,
        grains,
        dust_to_gas,
        dust_offset,
    } = exp.setup
    else {
        return None;
    };
    let r = radius;
    Some(SettlingColumn {
        omega: (star_mass / r.powi(3)).sqrt(),
        scale_height: aspect_ratio * r,
        surface_density,
        nxy,
        nz,
        z_max_h,
        grains: grains_of(&grains),
        dust_to_gas,
        eta: exp.physics.eta,
        dust_offset,
    })
}

/// Grains in code units (the config holds code units).
pub fn grains_of(g: &GrainConfig) -> Grains {
    Grains {
        size: g.size,
        density: g.density,
    }
}

/// The dusty-wave setup of an experiment (None unless `setup.kind: dusty_wave`
/// with an isothermal EOS and a constant_k drag law).
pub fn dusty_wave_of(exp: &Experiment) -> Option<DustyWave> {
    let SetupConfig::DustyWave {
        cells_per_wavelength,
        cross_section,
        amplitude,
        rho_gas,
        dust_to_gas,
    } = exp.setup
    else {
        return None;
    };
    let EosConfig::Isothermal { sound_speed } = exp.physics.eos else {
        return None;
    };
    let Some(DragConfig {
        law: DragLawConfig::ConstantK { k, .. },
        ..
    }) = exp.physics.drag
    else {
        return None;
    };
    Some(DustyWave {
        cells_per_wavelength,
        cross_section,
        amplitude,
        rho_gas,
        dust_to_gas,
        k_drag: k,
        sound_speed,
        eta: exp.physics.eta,
    })
}

/// Initial conditions of an experiment.
pub fn initial_conditions(exp: &Experiment) -> InitialConditions {
    match exp.setup {
        SetupConfig::SoundWave {
            cells_per_wavelength,
            lattice,
            cross_section,
            amplitude,
            density,
        } => {
            let c = match exp.physics.eos {
                EosConfig::Isothermal { sound_speed } => sound_speed,
                EosConfig::LocallyIsothermal { c0, .. } => c0,
            };
            SoundWave {
                cells_per_wavelength,
                lattice,
                cross_section,
                amplitude,
                density,
                sound_speed: c,
                eta: exp.physics.eta,
            }
            .build()
        }
        SetupConfig::ShockTube {
            resolution,
            cross_section,
            rho_left,
            lattice,
        } => ShockTube {
            resolution,
            cross_section,
            rho_left,
            eta: exp.physics.eta,
            lattice,
        }
        .build(),
        SetupConfig::DustyBox {
            cells,
            rho_gas,
            dust_to_gas,
            v_gas,
            v_dust,
            dust_offset,
            grains,
            ref more_species,
        } => DustyBox {
            cells,
            rho_gas,
            dust_to_gas,
            v_gas: v_gas.into(),
            v_dust: v_dust.into(),
            dust_offset,
            eta: exp.physics.eta,
            grains: grains.map_or(Grains::POINT, |g| grains_of(&g)),
            more_species: more_species
                .iter()
                .map(|s| (grains_of(&s.grains), s.dust_to_gas, s.v_dust.into()))
                .collect(),
        }
        .build(),
        SetupConfig::DustyWave { .. } => dusty_wave_of(exp).expect("validated dusty wave").build(),
        SetupConfig::DustyShock {
            resolution,
            cross_section,
            rho_left,
            dust_to_gas,
            lattice,
        } => DustyShock {
            gas: ShockTube {
                resolution,
                cross_section,
                rho_left,
                eta: exp.physics.eta,
                lattice,
            },
            dust_to_gas,
        }
        .build(),
        SetupConfig::Disk { .. } => disk_of(exp).expect("validated disk config").build(),
        SetupConfig::SettlingColumn { .. } => {
            settling_column_of(exp).expect("validated column").build()
        }
        SetupConfig::Snapshot { .. } => unreachable!("snapshot setups are read by build()"),
    }
}

/// Lay `a.per_gas` dust particles on top of every gas particle, with its
/// velocity and smoothing length, holding `a.dust_to_gas` of the gas mass
/// in total (the paper's protocol, sect. 4); then as many of each of
/// `a.more_species`, holding its own share. New ids follow the largest
/// (see [`crate::particles::Particles::push`]).
pub fn add_dust(p: &mut crate::particles::Particles, a: &AddDustConfig) {
    use crate::particles::Phase;
    let gas: Vec<usize> = (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas).collect();
    let m_gas: f64 = gas.iter().map(|&i| p.mass[i]).sum();
    // the first species, then each of `more_species`, each on every gas
    // particle in turn
    let species = std::iter::once((a.grains, a.dust_to_gas))
        .chain(a.more_species.iter().map(|s| (s.grains, s.dust_to_gas)));
    for (grains, dust_to_gas) in species {
        let m = dust_to_gas * m_gas / (gas.len() * a.per_gas) as f64;
        let g = grains_of(&grains);
        for &i in &gas {
            for _ in 0..a.per_gas {
                let (x, v, h) = (p.pos[i], p.vel[i], p.h[i]);
                p.push(Phase::Dust, x, v, m, h);
                p.set_last_grain(g.size, g.density);
            }
        }
    }
}

/// Shift particles and star so that their barycentre is at the origin and
/// at rest.
pub fn centre_on_barycentre(p: &mut Particles, star: &mut Star) {
    let (m, mx, mv) = crate::diagnostics::mass_moments(p, star);
    let (x, v) = (mx / m, mv / m);
    for i in 0..p.len() {
        p.pos[i] -= x;
        p.vel[i] -= v;
    }
    star.pos -= x;
    star.vel -= v;
}

/// Build and initialise the simulation of an experiment.
pub fn build(exp: &Experiment) -> Result<Simulation, RunError> {
    build_in(exp, None)
}

/// The snapshot a `setup.path` names: a file, or `run:<id>`, the final
/// snapshot of that run in the run cache `runs`, or, where the cache lacks
/// it, the run's shipped initial condition ([`crate::io::shipped`]).
pub fn snapshot_source(path: &str, runs: Option<&Path>) -> Result<PathBuf, RunError> {
    match path.strip_prefix("run:") {
        Some(id) => {
            let dir = runs.ok_or_else(|| {
                RunError::Setup(format!(
                    "setup.path `{path}` names a run of the cache, and no cache was given"
                ))
            })?;
            let cached = dir.join(id).join(FINAL_SNAPSHOT);
            if !cached.is_file() {
                if let Some(shipped) = crate::io::shipped::find(id) {
                    crate::io::shipped::verify(&shipped).map_err(RunError::Setup)?;
                    return Ok(shipped);
                }
            }
            Ok(cached)
        }
        None => Ok(PathBuf::from(path)),
    }
}

/// The final snapshot's name inside a cached run's directory.
pub const FINAL_SNAPSHOT: &str = "final.h5";

/// [`build`], with `run:<id>` snapshot paths looked up in the run cache.
pub fn build_in(exp: &Experiment, runs: Option<&Path>) -> Result<Simulation, RunError> {
    let config_star = exp.physics.star.map(|s| Star {
        pos: Vec3::zeros(),
        vel: Vec3::zeros(),
        mass: s.mass,
        accretion_radius: s.accretion_radius,
        fixed: s.fixed,
        accreted: AccretionAccount::default(),
        test_accreted: AccretionAccount::default(),
    });
    let (mut ic, star, time) = match &exp.setup {
        SetupConfig::Snapshot { path } => {
            let l = snapshot::read(&snapshot_source(path, runs)?).map_err(RunError::Setup)?;
            let ic = InitialConditions {
                particles: l.particles,
                domain: l.domain,
            };
            // the snapshot's star carries its motion and accretion account;
            // a star in the config may only restate it
            (ic, l.star.or(config_star), l.time)
        }
        SetupConfig::Disk { .. } => {
            // the barycentre of star + disk at rest at the origin (as
            // Phantom's disc setups do): the sampled disk's own net
            // momentum would otherwise move the whole system
            let mut ic = initial_conditions(exp);
            let mut star = config_star;
            if let Some(s) = star.as_mut().filter(|s| !s.fixed) {
                centre_on_barycentre(&mut ic.particles, s);
            }
            (ic, star, 0.0)
        }
        _ => (initial_conditions(exp), config_star, 0.0),
    };
    if let Some(a) = &exp.add_dust {
        add_dust(&mut ic.particles, a);
    }
    let mut sim = Simulation::new(
        ic.particles,
        ic.domain,
        eos_of(&exp.physics.eos),
        params_of(exp),
        star,
    );
    sim.time = time;
    sim.initialise()?;
    Ok(sim)
}

/// Set by Ctrl-C (see [`install_interrupt_handler`]): the running
/// simulations write a checkpoint at their next step and stop.
pub static INTERRUPT: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The message of a run stopped by [`INTERRUPT`].
pub const INTERRUPTED: &str = "interrupted";

/// Make Ctrl-C (SIGINT, SIGTERM) set [`INTERRUPT`]; a second Ctrl-C exits
/// at once.
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| {
        if INTERRUPT.swap(true, std::sync::atomic::Ordering::SeqCst) {
            eprintln!("\nsecond interrupt: exiting without a checkpoint");
            std::process::exit(130);
        }
        eprintln!("\ninterrupt: writing checkpoints, then stopping (Ctrl-C again to exit at once)");
    });
}

struct Progress {
    bar: indicatif::ProgressBar,
    label: String,
    t_start: f64,
    t_end: f64,
    started: std::time::Instant,
    updates0: u64,
    /// Not a terminal: a plain line every `plain_every_s`.
    plain: bool,
    last_line: std::time::Instant,
    last_draw: std::time::Instant,
}

const PLAIN_EVERY_S: f64 = 30.0;

/// The simulated time a state has reached: inside a block cycle, the
/// cycle's start plus its ticks done.
pub fn time_reached(sim: &Simulation) -> f64 {
    match sim.cycle() {
        Some(c) => sim.time + c.tick as f64 * c.tick_dt(),
        None => sim.time,
    }
}

impl Progress {
    /// Time reached, fraction done, updates per second, ETA in seconds.
    fn numbers(&self, sim: &Simulation) -> (f64, f64, f64, f64) {
        let t = time_reached(sim);
        let frac = ((t - self.t_start) / (self.t_end - self.t_start)).clamp(0.0, 1.0);
        let wall = self.started.elapsed().as_secs_f64();
        let rate = (sim.stats.updates - self.updates0) as f64 / wall.max(1e-9);
        let eta = if frac > 0.0 {
            wall * (1.0 - frac) / frac
        } else {
            f64::NAN
        };
        (t, frac, rate, eta)
    }
}

impl Observer for Progress {
    fn mid_cycle(&mut self, sim: &Simulation) -> Result<(), String> {
        // many ticks a second: redraw a few times a second
        if self.last_draw.elapsed().as_secs_f64() < 0.25 {
            return Ok(());
        }
        self.observe(sim)
    }

    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        self.last_draw = std::time::Instant::now();
        let (t, frac, rate, eta) = self.numbers(sim);
        let (t_yr, end_yr) = (units::code_to_years(t), units::code_to_years(self.t_end));
        if self.plain {
            if self.last_line.elapsed().as_secs_f64() >= PLAIN_EVERY_S {
                eprintln!(
                    "{}: t = {t_yr:.1} / {end_yr:.1} yr ({:.1}%), {rate:.3e} updates/s, ETA {eta:.0} s",
                    self.label,
                    100.0 * frac,
                );
                self.last_line = std::time::Instant::now();
            }
            return Ok(());
        }
        self.bar.set_position((1000.0 * frac) as u64);
        self.bar.set_message(format!(
            "{} t={t_yr:.0}/{end_yr:.0} yr {rate:.2e} upd/s",
            self.label
        ));
        Ok(())
    }
}

/// A snapshot written by a run, besides the initial one.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// Its path.
    pub path: PathBuf,
    /// Its time, code units.
    pub time: f64,
}

/// What a finished run reports.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// Final snapshot path.
    pub snapshot: PathBuf,
    /// Every snapshot of the run (initial, scheduled outputs, final), in
    /// time order, including those a resumed run found written.
    pub outputs: Vec<Output>,
    /// Steps taken.
    pub steps: u64,
    /// Final time.
    pub time: f64,
    /// The engine's counters (updates, ticks, rebuilds) of this process's
    /// part of the run (since the resume, if resumed).
    pub stats: crate::simulation::PassStats,
    /// Wall seconds of this process's part of the run.
    pub wall_s: f64,
    /// Whether it resumed from a checkpoint.
    pub resumed: bool,
    /// The final disk's orbits about the star (runs with a star).
    pub disk: Option<crate::diagnostics::DiskReport>,
}

/// How a run names its files in its output directory.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Naming {
    /// `<name>_initial.h5`, `<name>_final.h5`, `<name>_checkpoint.h5`,
    /// `<name>_out001.h5` (several experiments may share a directory).
    #[default]
    Prefixed,
    /// `initial.h5`, `final.h5`, `checkpoint.h5`, `out001.h5` (a run
    /// directory of the cache).
    Plain,
}

impl Naming {
    fn file(self, exp: &Experiment, what: &str) -> String {
        match self {
            Naming::Prefixed => format!("{}_{what}.h5", exp.name),
            Naming::Plain => format!("{what}.h5"),
        }
    }
}

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// No progress bar.
    pub quiet: bool,
    /// Resume from the checkpoint in `out` when one exists.
    pub resume: bool,
    /// File names.
    pub naming: Naming,
    /// The run cache that `run:<id>` snapshot paths refer to.
    pub runs: Option<PathBuf>,
    /// A progress bar to draw on (e.g. one of a MultiProgress); default: a
    /// new one.
    pub bar: Option<indicatif::ProgressBar>,
    /// Label of the progress lines (default: the experiment's name).
    pub label: Option<String>,
}

/// Writes a checkpoint every N steps and/or every T wall seconds, and on
/// an interrupt (then stops the run). Only states that passed the finite
/// check reach an observer, so the checkpoint is always the last good
/// state.
struct Checkpointer<'a> {
    path: PathBuf,
    exp: &'a Experiment,
    every_steps: Option<u64>,
    every_wall_s: f64,
    last: std::time::Instant,
}

impl Checkpointer<'_> {
    /// Write when `due`, on an interrupt, or when the wall interval has
    /// passed; stop the run on an interrupt.
    fn check(&mut self, sim: &Simulation, due: bool) -> Result<(), String> {
        let interrupted = INTERRUPT.load(std::sync::atomic::Ordering::SeqCst);
        if due || interrupted || self.last.elapsed().as_secs_f64() >= self.every_wall_s {
            checkpoint::write(&self.path, sim, self.exp)?;
            self.last = std::time::Instant::now();
        }
        if interrupted {
            return Err(INTERRUPTED.into());
        }
        Ok(())
    }
}

impl Observer for Checkpointer<'_> {
    /// Inside a long block cycle: by wall time and on an interrupt (the
    /// engine resumes such a checkpoint mid-cycle, bit for bit).
    fn mid_cycle(&mut self, sim: &Simulation) -> Result<(), String> {
        self.check(sim, false)
    }

    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        let by_steps = self.every_steps.is_some_and(|n| sim.step.is_multiple_of(n));
        self.check(sim, by_steps)
    }
}

/// Run an experiment to its end and write the final snapshot into `out`,
/// checkpointing as it goes (see [`RunOptions::resume`]).
pub fn run(
    exp: &Experiment,
    out: &Path,
    provenance: &Provenance,
    opts: RunOptions,
) -> Result<RunSummary, String> {
    run_with(exp, out, provenance, opts, &mut [])
}

/// [`run`], with more observers (called after every step, after the
/// progress bar and the checkpointer).
pub fn run_with(
    exp: &Experiment,
    out: &Path,
    provenance: &Provenance,
    opts: RunOptions,
    extra: &mut [&mut dyn Observer],
) -> Result<RunSummary, String> {
    let started = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("{}: cannot create: {e}", out.display()))?;
    let mut sim = build_in(exp, opts.runs.as_deref()).map_err(|e| e.to_string())?;
    let t_start = sim.time;
    // a run from a snapshot starts at the snapshot's time: only now is it
    // known whether its outputs fall within the run
    if let Some((key, t)) = exp
        .outputs
        .as_ref()
        .and_then(|o| o.beyond(exp.integrator.t_end - t_start))
    {
        use crate::config::quantity::{format, Dimension::Time};
        return Err(format!(
            "outputs.{key} = {} is after the end of the run: it starts at t = {} and \
             ends at integrator.t_end = {} (outputs are counted from the start)",
            format(t, Time, "yr"),
            format(t_start, Time, "yr"),
            format(exp.integrator.t_end, Time, "yr"),
        ));
    }
    let names = opts.naming;
    let ckpt = out.join(names.file(exp, "checkpoint"));
    let resuming = opts.resume && checkpoint::exists(&ckpt);
    let initial = out.join(names.file(exp, "initial"));
    if !resuming {
        snapshot::write(&initial, &sim, exp, provenance)
            .map_err(|e| format!("{}: {e}", initial.display()))?;
    }
    let label = opts.label.clone().unwrap_or_else(|| exp.name.clone());
    if resuming {
        let from = checkpoint::read(&ckpt, &mut sim, exp)?;
        if !opts.quiet {
            if from != ckpt {
                eprintln!(
                    "{label}: {} is not intact (corrupted, cut short or missing); resuming from the previous checkpoint",
                    ckpt.display()
                );
            }
            eprintln!(
                "{label}: resuming from {} at step {}, t = {:.1} yr",
                from.display(),
                sim.step,
                units::code_to_years(sim.time)
            );
        }
    }
    let plain = !opts.quiet && !std::io::IsTerminal::is_terminal(&std::io::stderr());
    let bar = match (&opts.bar, opts.quiet || plain) {
        (_, true) => indicatif::ProgressBar::hidden(),
        (Some(b), false) => b.clone(),
        (None, false) => indicatif::ProgressBar::new(1000),
    };
    bar.set_length(1000);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {percent:>3}% ETA {eta:>4} {msg}",
        )
        .expect("template")
        .progress_chars("=> "),
    );
    let t_end = exp.integrator.t_end;
    let mut progress = Progress {
        bar,
        label: label.clone(),
        t_start,
        t_end,
        started: std::time::Instant::now(),
        updates0: sim.stats.updates,
        plain,
        last_line: std::time::Instant::now(),
        last_draw: std::time::Instant::now(),
    };
    let mut checkpointer = Checkpointer {
        path: ckpt.clone(),
        exp,
        every_steps: exp.integrator.checkpoint_every_steps,
        every_wall_s: exp.integrator.checkpoint_every_wall_s,
        last: std::time::Instant::now(),
    };
    let stops = exp
        .outputs
        .as_ref()
        .map(|o| o.times(t_start, t_end))
        .unwrap_or_default();
    let mut outputs = vec![Output {
        path: initial,
        time: t_start,
    }];
    let mut result = Ok(());
    // the scheduled outputs, then the end (written below, after the checks)
    let targets = stops.iter().copied().map(Some).chain(std::iter::once(None));
    for (k, stop) in targets.enumerate() {
        let target = stop.unwrap_or(t_end);
        let path = stop.map(|_| out.join(names.file(exp, &format!("out{:03}", k + 1))));
        if sim.time < target * (1.0 - 1e-14) {
            let mut obs: Vec<&mut dyn Observer> = vec![&mut progress, &mut checkpointer];
            obs.extend(extra.iter_mut().map(|o| &mut **o as &mut dyn Observer));
            result = sim.run_until(target, &mut obs);
            if result.is_err() {
                break;
            }
            if let Some(p) = &path {
                snapshot::write(p, &sim, exp, provenance)
                    .map_err(|e| format!("{}: {e}", p.display()))?;
            }
        } else if let Some(p) = path.as_ref().filter(|p| !p.exists()) {
            return Err(format!(
                "{}: missing, and the checkpoint is past it (t = {:.1} yr); remove {} to rerun",
                p.display(),
                units::code_to_years(sim.time),
                ckpt.display()
            ));
        }
        if let Some(path) = path {
            outputs.push(Output { path, time: target });
        }
    }
    progress.bar.finish_and_clear();
    if let Err(e) = result {
        if matches!(&e, RunError::Observer(m) if m == INTERRUPTED) {
            return Err(format!(
                "{INTERRUPTED} at t = {:.1} yr; checkpoint {}",
                units::code_to_years(time_reached(&sim)),
                ckpt.display()
            ));
        }
        // the failed state is not written (it did not pass the finite
        // check); the checkpoint holds the last good state
        let kept = if ckpt.exists() {
            format!(
                "; last good state: {} (resume with --resume)",
                ckpt.display()
            )
        } else {
            "; no checkpoint was written yet".into()
        };
        return Err(format!("{e}; run stopped at t = {:.6e}{kept}", sim.time));
    }
    let path = out.join(names.file(exp, "final"));
    snapshot::write(&path, &sim, exp, provenance)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    outputs.push(Output {
        path: path.clone(),
        time: sim.time,
    });
    Ok(RunSummary {
        disk: sim
            .star
            .map(|s| crate::diagnostics::disk_report(&sim.particles, &s, sim.time)),
        snapshot: path,
        outputs,
        steps: sim.step,
        time: sim.time,
        stats: sim.stats,
        wall_s: started.elapsed().as_secs_f64(),
        resumed: resuming,
    })
}
