//! From an experiment file to a finished run: build the initial conditions
//! and the simulation, step it with a progress bar, write the snapshot.

use crate::config::{
    AddDustConfig, DragConfig, DragLawConfig, EosConfig, Experiment, GrainConfig, SetupConfig,
    TimestepsConfig,
};
use crate::drag_step::{DragLaw, DragParams};
use crate::eos::Eos;
use crate::io::checkpoint;
use crate::io::snapshot::{self, Provenance};
use crate::particles::{Particles, Vec3};
use crate::setup::dusty_box::{DustyBox, Grains};
use crate::setup::dusty_shock::DustyShock;
use crate::setup::dusty_wave::DustyWave;
use crate::setup::settling_column::SettlingColumn;
use crate::setup::{disk::Disk, shocktube::ShockTube, soundwave::SoundWave, InitialConditions};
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
        h_floor_scale_height: p.h_floor_scale_height,
        vertical_gravity_omega: settling_column_of(exp).map(|c| c.omega),
        gas_damping_time: None,
        disk_damping_orbits: exp.physics.disk_damping_orbits,
        block: match i.timesteps {
            TimestepsConfig::Global => None,
            TimestepsConfig::Block {
                limiter_bins,
                max_levels,
            } => Some(BlockParams {
                limiter_bins,
                max_levels,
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
            cross_section_cm2,
        } => DragLaw::Physical {
            convention,
            molecule_mass: mean_molecular_weight * units::M_H_G / units::MASS_G,
            cross_section: cross_section_cm2 / (units::LENGTH_CM * units::LENGTH_CM),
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
        radius_au,
        star_mass,
        aspect_ratio,
        surface_density_g_cm2,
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
    let r = units::au_to_code(radius_au);
    Some(SettlingColumn {
        omega: (star_mass / r.powi(3)).sqrt(),
        scale_height: aspect_ratio * r,
        surface_density: surface_density_g_cm2 * units::LENGTH_CM.powi(2) / units::MASS_G,
        nxy,
        nz,
        z_max_h,
        grains: grains_of(&grains),
        dust_to_gas,
        eta: exp.physics.eta,
        dust_offset,
    })
}

/// Grains in code units.
pub fn grains_of(g: &GrainConfig) -> Grains {
    Grains {
        size: g.size_cm / units::LENGTH_CM,
        density: g.density_g_cm3 / units::density_g_cm3(),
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
        } => DustyBox {
            cells,
            rho_gas,
            dust_to_gas,
            v_gas: v_gas.into(),
            v_dust: v_dust.into(),
            dust_offset,
            eta: exp.physics.eta,
            grains: grains.map_or(Grains::POINT, |g| grains_of(&g)),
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
/// in total (the paper's protocol, sect. 4). New ids follow the largest
/// (see [`crate::particles::Particles::push`]).
pub fn add_dust(p: &mut crate::particles::Particles, a: &AddDustConfig) {
    use crate::particles::Phase;
    let gas: Vec<usize> = (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas).collect();
    let m_gas: f64 = gas.iter().map(|&i| p.mass[i]).sum();
    let m = a.dust_to_gas * m_gas / (gas.len() * a.per_gas) as f64;
    let g = grains_of(&a.grains);
    for &i in &gas {
        for _ in 0..a.per_gas {
            let (x, v, h) = (p.pos[i], p.vel[i], p.h[i]);
            p.push(Phase::Dust, x, v, m, h);
            p.set_last_grain(g.size, g.density);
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
    let config_star = exp.physics.star.map(|s| Star {
        pos: Vec3::zeros(),
        vel: Vec3::zeros(),
        mass: s.mass,
        accretion_radius: s.accretion_radius,
        fixed: s.fixed,
        accreted: AccretionAccount::default(),
    });
    let (mut ic, star, time) = match &exp.setup {
        SetupConfig::Snapshot { path } => {
            let l = snapshot::read(Path::new(path)).map_err(RunError::Setup)?;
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
    if let Some(a) = exp.add_dust {
        add_dust(&mut ic.particles, &a);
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

struct Progress {
    bar: indicatif::ProgressBar,
    t_end: f64,
}

impl Observer for Progress {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        self.bar
            .set_position((1000.0 * sim.time / self.t_end) as u64);
        self.bar.set_message(format!(
            "step {} t={:.4e} dt={:.2e}",
            sim.step, sim.time, sim.dt_next
        ));
        Ok(())
    }
}

/// What a finished run reports.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// Final snapshot path.
    pub snapshot: PathBuf,
    /// Steps taken.
    pub steps: u64,
    /// Final time.
    pub time: f64,
    /// The engine's counters (updates, ticks, rebuilds) of this process's
    /// part of the run (since the resume, if resumed).
    pub stats: crate::simulation::PassStats,
    /// Wall seconds of this process's part of the run.
    pub wall_s: f64,
    /// The final disk's orbits about the star (runs with a star).
    pub disk: Option<crate::diagnostics::DiskReport>,
}

/// How to run.
#[derive(Debug, Clone, Copy, Default)]
pub struct RunOptions {
    /// No progress bar.
    pub quiet: bool,
    /// Resume from the checkpoint in `out` when one exists.
    pub resume: bool,
}

/// Writes a checkpoint every N steps and/or every T wall seconds. Only
/// states that passed the finite check reach an observer, so the
/// checkpoint is always the last good state.
struct Checkpointer<'a> {
    path: PathBuf,
    exp: &'a Experiment,
    every_steps: Option<u64>,
    every_wall_s: f64,
    last: std::time::Instant,
}

impl Observer for Checkpointer<'_> {
    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        let by_steps = self.every_steps.is_some_and(|n| sim.step.is_multiple_of(n));
        if by_steps || self.last.elapsed().as_secs_f64() >= self.every_wall_s {
            checkpoint::write(&self.path, sim, self.exp)?;
            self.last = std::time::Instant::now();
        }
        Ok(())
    }
}

/// Path of an experiment's checkpoint in `out`.
pub fn checkpoint_path(exp: &Experiment, out: &Path) -> PathBuf {
    out.join(format!("{}_checkpoint.h5", exp.name))
}

/// Run an experiment to its end and write the final snapshot into `out`,
/// checkpointing as it goes (see [`RunOptions::resume`]).
pub fn run(
    exp: &Experiment,
    out: &Path,
    provenance: &Provenance,
    opts: RunOptions,
) -> Result<RunSummary, String> {
    let started = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("{}: cannot create: {e}", out.display()))?;
    let mut sim = build(exp).map_err(|e| e.to_string())?;
    let ckpt = checkpoint_path(exp, out);
    let resuming = opts.resume && ckpt.exists();
    if !resuming {
        let path = out.join(format!("{}_initial.h5", exp.name));
        snapshot::write(&path, &sim, exp, provenance)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    if resuming {
        checkpoint::read(&ckpt, &mut sim, exp)?;
        if !opts.quiet {
            eprintln!(
                "resuming from {} at step {}, t = {:.6e}",
                ckpt.display(),
                sim.step,
                sim.time
            );
        }
    }
    let bar = if opts.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(1000)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent}% {msg}")
            .expect("template")
            .progress_chars("=> "),
    );
    let mut progress = Progress {
        bar,
        t_end: exp.integrator.t_end,
    };
    let mut checkpointer = Checkpointer {
        path: ckpt.clone(),
        exp,
        every_steps: exp.integrator.checkpoint_every_steps,
        every_wall_s: exp.integrator.checkpoint_every_wall_s,
        last: std::time::Instant::now(),
    };
    let result = sim.run_until(
        exp.integrator.t_end,
        &mut [&mut progress, &mut checkpointer],
    );
    progress.bar.finish_and_clear();
    if let Err(e) = result {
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
    let path = out.join(format!("{}_final.h5", exp.name));
    snapshot::write(&path, &sim, exp, provenance)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(RunSummary {
        disk: sim
            .star
            .map(|s| crate::diagnostics::disk_report(&sim.particles, &s, sim.time)),
        snapshot: path,
        steps: sim.step,
        time: sim.time,
        stats: sim.stats,
        wall_s: started.elapsed().as_secs_f64(),
    })
}
