//! Validation of a parsed experiment: every value against its allowed
//! range, and the combinations a setup needs (a disk needs a star, a
//! dusty wave a constant-K drag law, ...). Each error names the file, the
//! key, the value and what is allowed.

use super::quantity::{self, Dimension};
use super::*;
use std::path::Path;

struct Check<'a> {
    file: &'a Path,
}

impl Check<'_> {
    fn range(&self, key: &str, v: f64, lo: f64, hi: f64, lo_open: bool) -> Result<(), ConfigError> {
        let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
        if ok {
            Ok(())
        } else {
            Err(ConfigError::Invalid {
                file: self.file.to_path_buf(),
                key: key.into(),
                value: format!("{v}"),
                allowed: format!(
                    "a finite number in {}{lo}, {hi}]",
                    if lo_open { "(" } else { "[" }
                ),
            })
        }
    }
    fn count(&self, key: &str, v: usize, lo: usize, hi: usize) -> Result<(), ConfigError> {
        if (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(ConfigError::Invalid {
                file: self.file.to_path_buf(),
                key: key.into(),
                value: format!("{v}"),
                allowed: format!("an integer in [{lo}, {hi}]"),
            })
        }
    }
    /// A quantity in a range, named in `unit`.
    #[allow(clippy::too_many_arguments)]
    fn qrange(
        &self,
        key: &str,
        v: f64,
        lo: f64,
        hi: f64,
        lo_open: bool,
        dim: Dimension,
        unit: &str,
    ) -> Result<(), ConfigError> {
        let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
        if ok {
            return Ok(());
        }
        let b = |x: f64| {
            if x.is_finite() {
                quantity::format(x, dim, unit)
            } else {
                "inf".into()
            }
        };
        Err(self.fail(
            key,
            quantity::format(v, dim, unit),
            &format!(
                "{} in {}{}, {}]",
                dim.a_name(),
                if lo_open { "(" } else { "[" },
                b(lo),
                b(hi)
            ),
        ))
    }
    /// A strictly positive, finite quantity, named in `unit`.
    fn positive(&self, key: &str, v: f64, dim: Dimension, unit: &str) -> Result<(), ConfigError> {
        if v.is_finite() && v > 0.0 {
            return Ok(());
        }
        Err(self.fail(
            key,
            quantity::format(v, dim, unit),
            &format!("{} > 0", dim.a_name()),
        ))
    }
    /// Grain size and density within the drag law's range.
    /// One further dust species `key` (`...more_species[n]`): its
    /// dust-to-gas ratio in (0, `max`] and its grains.
    fn species(
        &self,
        key: &str,
        dust_to_gas: f64,
        max: f64,
        g: &GrainConfig,
    ) -> Result<(), ConfigError> {
        self.range(&format!("{key}.dust_to_gas"), dust_to_gas, 0.0, max, true)?;
        self.grains(&format!("{key}.grains"), g)
    }

    fn grains(&self, key: &str, g: &GrainConfig) -> Result<(), ConfigError> {
        let s_cm = g.size * crate::units::LENGTH_CM;
        if !(s_cm.is_finite() && (GRAIN_SIZE_MIN_CM..=GRAIN_SIZE_MAX_CM).contains(&s_cm)) {
            return Err(self.fail(
                &format!("{key}.size"),
                quantity::format(g.size, Dimension::Length, "cm"),
                GRAIN_SIZE_RANGE,
            ));
        }
        let rho = g.density * crate::units::density_g_cm3();
        if !(rho.is_finite() && rho > 0.0 && rho <= GRAIN_DENSITY_MAX_G_CM3) {
            return Err(self.fail(
                &format!("{key}.density"),
                quantity::format(g.density, Dimension::Density, "g/cm3"),
                "an intrinsic density in (0, 30] g/cm3 (no solid is denser than 22.6 g/cm3)",
            ));
        }
        Ok(())
    }
    fn fail(&self, key: &str, value: String, allowed: &str) -> ConfigError {
        ConfigError::Invalid {
            file: self.file.to_path_buf(),
            key: key.into(),
            value,
            allowed: allowed.into(),
        }
    }
}

impl Experiment {
    /// Check every value against its allowed range.
    pub fn validate(&self, path: &Path) -> Result<(), ConfigError> {
        let c = Check { file: path };
        let inf = f64::INFINITY;
        match self.setup {
            SetupConfig::SoundWave {
                cells_per_wavelength,
                cross_section,
                amplitude,
                density,
                ..
            } => {
                c.count("setup.cells_per_wavelength", cells_per_wavelength, 4, 4096)?;
                c.count("setup.cross_section", cross_section, 6, 4096)?;
                c.range("setup.amplitude", amplitude, 0.0, 0.5, true)?;
                c.positive("setup.density", density, Dimension::Density, "code")?;
            }
            SetupConfig::ShockTube {
                resolution,
                cross_section,
                rho_left,
                ..
            } => {
                c.count("setup.resolution", resolution, 8, 8192)?;
                c.count("setup.cross_section", cross_section, 12, 4096)?;
                if cross_section % 2 != 0 {
                    return Err(c.fail(
                        "setup.cross_section",
                        cross_section.to_string(),
                        "an even integer",
                    ));
                }
                if resolution % 2 != 0 {
                    return Err(c.fail(
                        "setup.resolution",
                        resolution.to_string(),
                        "an even integer",
                    ));
                }
                c.positive("setup.rho_left", rho_left, Dimension::Density, "code")?;
            }
            SetupConfig::DustyBox {
                cells,
                rho_gas,
                dust_to_gas,
                v_gas,
                v_dust,
                grains,
                ref more_species,
                ..
            } => {
                c.count("setup.cells", cells, 5, 1024)?;
                for (n, sp) in more_species.iter().enumerate() {
                    let key = format!("setup.more_species[{n}]");
                    c.species(&key, sp.dust_to_gas, inf, &sp.grains)?;
                    for k in 0..3 {
                        c.qrange(
                            &format!("{key}.v_dust[{k}]"),
                            sp.v_dust[k],
                            -inf,
                            inf,
                            false,
                            Dimension::Velocity,
                            "code",
                        )?;
                    }
                }
                c.positive("setup.rho_gas", rho_gas, Dimension::Density, "code")?;
                c.range("setup.dust_to_gas", dust_to_gas, 0.0, inf, true)?;
                for k in 0..3 {
                    let v = Dimension::Velocity;
                    c.qrange(
                        &format!("setup.v_gas[{k}]"),
                        v_gas[k],
                        -inf,
                        inf,
                        false,
                        v,
                        "code",
                    )?;
                    c.qrange(
                        &format!("setup.v_dust[{k}]"),
                        v_dust[k],
                        -inf,
                        inf,
                        false,
                        v,
                        "code",
                    )?;
                }
                if let Some(g) = grains {
                    c.grains("setup.grains", &g)?;
                }
            }
            SetupConfig::DustyWave {
                cells_per_wavelength,
                cross_section,
                amplitude,
                rho_gas,
                dust_to_gas,
            } => {
                c.count("setup.cells_per_wavelength", cells_per_wavelength, 8, 4096)?;
                c.count("setup.cross_section", cross_section, 6, 4096)?;
                c.range("setup.amplitude", amplitude, 0.0, 0.1, true)?;
                c.positive("setup.rho_gas", rho_gas, Dimension::Density, "code")?;
                c.range("setup.dust_to_gas", dust_to_gas, 0.0, inf, true)?;
                if !matches!(self.physics.eos, EosConfig::Isothermal { .. }) {
                    return Err(c.fail(
                        "physics.eos.kind",
                        "locally_isothermal".into(),
                        "isothermal for a dusty_wave setup",
                    ));
                }
                let ok = matches!(
                    self.physics.drag,
                    Some(DragConfig {
                        law: DragLawConfig::ConstantK { .. },
                        ..
                    })
                );
                if !ok {
                    return Err(c.fail(
                        "physics.drag.law.kind",
                        "not constant_k".into(),
                        "constant_k for a dusty_wave setup (its eigenmode needs K)",
                    ));
                }
            }
            SetupConfig::DustyShock {
                resolution,
                cross_section,
                rho_left,
                dust_to_gas,
                ..
            } => {
                c.count("setup.resolution", resolution, 8, 8192)?;
                c.count("setup.cross_section", cross_section, 12, 4096)?;
                if cross_section % 2 != 0 || resolution % 2 != 0 {
                    return Err(c.fail(
                        "setup.cross_section / setup.resolution",
                        format!("{cross_section} / {resolution}"),
                        "even integers",
                    ));
                }
                c.positive("setup.rho_left", rho_left, Dimension::Density, "code")?;
                c.range("setup.dust_to_gas", dust_to_gas, 0.0, inf, true)?;
            }
            SetupConfig::SettlingColumn {
                radius,
                star_mass,
                aspect_ratio,
                surface_density,
                nxy,
                nz,
                z_max_h,
                grains,
                dust_to_gas,
                ..
            } => {
                c.positive("setup.radius", radius, Dimension::Length, "AU")?;
                c.positive("setup.star_mass", star_mass, Dimension::Mass, "Msun")?;
                c.range("setup.aspect_ratio", aspect_ratio, 0.0, 1.0, true)?;
                c.positive(
                    "setup.surface_density",
                    surface_density,
                    Dimension::SurfaceDensity,
                    "g/cm2",
                )?;
                c.count("setup.nxy", nxy, 6, 4096)?;
                c.count("setup.nz", nz, 8, 100_000)?;
                c.range("setup.z_max_h", z_max_h, 1.0, 10.0, false)?;
                c.grains("setup.grains", &grains)?;
                c.range("setup.dust_to_gas", dust_to_gas, 0.0, 1e3, true)?;
                let r = radius;
                let want = aspect_ratio * r * (star_mass / r.powi(3)).sqrt();
                let ok = matches!(self.physics.eos, EosConfig::Isothermal { sound_speed }
                    if (sound_speed / want - 1.0).abs() < 1e-6);
                if !ok {
                    return Err(c.fail(
                        "physics.eos",
                        format!("{:?}", self.physics.eos),
                        &format!("{{ kind: isothermal, sound_speed: {want:.12e} }} (H Omega of the column)"),
                    ));
                }
                if self.physics.star.is_some() {
                    return Err(c.fail(
                        "physics.star",
                        "a star".into(),
                        "none: the column's vertical gravity stands for the star",
                    ));
                }
            }
            SetupConfig::Snapshot { ref path } => {
                if path.is_empty() {
                    return Err(c.fail("setup.path", "\"\"".into(), "the path of a snapshot"));
                }
            }
            SetupConfig::Disk {
                n_gas,
                r_in,
                r_out,
                sigma_index,
                disk_mass,
                ..
            } => {
                c.count("setup.n_gas", n_gas, 100, 100_000_000)?;
                c.qrange("setup.r_in", r_in, 0.0, inf, true, Dimension::Length, "AU")?;
                c.qrange(
                    "setup.r_out",
                    r_out,
                    r_in,
                    inf,
                    true,
                    Dimension::Length,
                    "AU",
                )?;
                c.range("setup.sigma_index", sigma_index, -5.0, 1.999, false)?;
                c.positive("setup.disk_mass", disk_mass, Dimension::Mass, "Msun")?;
                let Some(star) = self.physics.star else {
                    return Err(c.fail(
                        "physics.star",
                        "none".into(),
                        "a star (mass, accretion_radius) for a disk setup",
                    ));
                };
                if !matches!(self.physics.eos, EosConfig::LocallyIsothermal { .. }) {
                    return Err(c.fail(
                        "physics.eos.kind",
                        "isothermal".into(),
                        "locally_isothermal for a disk setup",
                    ));
                }
                c.qrange(
                    "physics.star.accretion_radius",
                    star.accretion_radius,
                    0.0,
                    r_in,
                    false,
                    Dimension::Length,
                    "AU",
                )?;
            }
        }
        let p = &self.physics;
        match p.eos {
            EosConfig::Isothermal { sound_speed } => c.positive(
                "physics.eos.sound_speed",
                sound_speed,
                Dimension::Velocity,
                "km/s",
            )?,
            EosConfig::LocallyIsothermal { c0, q, r0, .. } => {
                c.positive("physics.eos.c0", c0, Dimension::Velocity, "km/s")?;
                c.range("physics.eos.q", q, -2.0, 2.0, false)?;
                c.positive("physics.eos.r0", r0, Dimension::Length, "AU")?;
            }
        }
        c.range(
            "physics.viscosity.alpha",
            p.viscosity.alpha,
            0.0,
            10.0,
            false,
        )?;
        c.range("physics.viscosity.beta", p.viscosity.beta, 0.0, 20.0, false)?;
        c.range("physics.eta", p.eta, 0.8, 3.0, false)?;
        c.range("physics.h_tolerance", p.h_tolerance, 0.0, 0.1, true)?;
        if let Some(d) = p.drag {
            match d.law {
                DragLawConfig::ConstantK { k, .. } => c.qrange(
                    "physics.drag.law.k",
                    k,
                    0.0,
                    inf,
                    false,
                    Dimension::DragCoefficient,
                    "code",
                )?,
                DragLawConfig::Physical {
                    mean_molecular_weight,
                    cross_section,
                    ..
                } => {
                    c.range(
                        "physics.drag.law.mean_molecular_weight",
                        mean_molecular_weight,
                        0.0,
                        1000.0,
                        true,
                    )?;
                    c.range(
                        "physics.drag.law.cross_section",
                        cross_section * crate::units::LENGTH_CM.powi(2),
                        0.0,
                        1e-10,
                        true,
                    )
                    .map_err(|e| e.in_units("cm2"))?;
                }
            }
            c.range("physics.drag.regulariser", d.regulariser, 0.0, 1.0, false)?;
            if d.back_reaction && self.physics.dust_mode == crate::simulation::DustMode::Passive {
                return Err(c.fail(
                    "physics.drag.back_reaction",
                    "true".into(),
                    "false with dust_mode: passive (test particles exert no drag; \
                     give dust_mode: paper for back-reaction)",
                ));
            }
            if d.back_reaction
                && d.coupling == Some(crate::simulation::drag_step::DragCoupling::Integrated)
            {
                // the integrated coupling's back-reaction solves each gas
                // particle with its dust exactly over one shared step
                if matches!(
                    self.integrator.timesteps,
                    crate::config::integrator::TimestepsConfig::Block { .. }
                ) {
                    return Err(c.fail(
                        "integrator.timesteps.kind",
                        "block".into(),
                        "global with back_reaction: true and coupling: integrated (each gas \
                         particle is integrated with the dust it carries over one step they \
                         share; give coupling: operator_split for block timesteps)",
                    ));
                }
                if d.scheme == crate::simulation::drag_step::DragScheme::Monaghan1997 {
                    return Err(c.fail(
                        "physics.drag.scheme",
                        "monaghan1997".into(),
                        "exponential or parcel with back_reaction: true and coupling: \
                         integrated (the gas and its dust are integrated exactly; the \
                         implicit pair scheme has no part in it)",
                    ));
                }
            }
            match d.subcycles {
                Subcycles::Fixed { count } => {
                    c.count("physics.drag.subcycles.count", count as usize, 1, 1_000_000)?
                }
                Subcycles::Auto { max_dt_over_ts } => c.range(
                    "physics.drag.subcycles.max_dt_over_ts",
                    max_dt_over_ts,
                    0.0,
                    1e6,
                    true,
                )?,
                Subcycles::Paper => {}
            }
        }
        if let Some(o) = &self.outputs {
            if let Some(e) = o.every {
                c.positive("outputs.every", e, Dimension::Time, "yr")?;
            }
            for (k, t) in o.at.iter().enumerate() {
                c.positive(&format!("outputs.at[{k}]"), *t, Dimension::Time, "yr")?;
            }
            // a run from a setup starts at t = 0 (from a snapshot, at the
            // snapshot's time: checked when it starts, or by the study)
            let from_zero = !matches!(self.setup, SetupConfig::Snapshot { .. });
            if let Some((k, t)) = o.beyond(self.integrator.t_end).filter(|_| from_zero) {
                return Err(c.fail(
                    &format!("outputs.{k}"),
                    quantity::format(t, Dimension::Time, "yr"),
                    &format!(
                        "a time within the run: at most its end, integrator.t_end = {} \
                         (outputs are counted from the start, t = 0)",
                        quantity::format(self.integrator.t_end, Dimension::Time, "yr")
                    ),
                ));
            }
        }
        if let Some(a) = &self.add_dust {
            c.range("add_dust.dust_to_gas", a.dust_to_gas, 0.0, 1e3, true)?;
            c.count("add_dust.per_gas", a.per_gas, 1, 1000)?;
            c.grains("add_dust.grains", &a.grains)?;
            for (n, sp) in a.more_species.iter().enumerate() {
                c.species(
                    &format!("add_dust.more_species[{n}]"),
                    sp.dust_to_gas,
                    1e3,
                    &sp.grains,
                )?;
            }
        }
        if p.h_floor_scale_height
            && p.star.is_none()
            && !matches!(self.setup, SetupConfig::Snapshot { .. })
        {
            return Err(c.fail(
                "physics.h_floor_scale_height",
                "true without physics.star".into(),
                "true only with a star (H = c_s / Omega_K)",
            ));
        }
        if p.dust_mode == crate::simulation::DustMode::Passive && p.h_from != HFrom::OwnPhase {
            return Err(c.fail(
                "physics.h_from",
                "all_phases with dust_mode: passive".into(),
                "own_phase with dust_mode: passive (the gas's h from the gas alone)",
            ));
        }
        if let Some(o) = p.disk_damping_orbits {
            c.range("physics.disk_damping_orbits", o, 0.0, inf, true)?;
            if p.star.is_none() {
                return Err(c.fail(
                    "physics.disk_damping_orbits",
                    format!("{o} without physics.star"),
                    "only with a star (the damping is about it)",
                ));
            }
        }
        if let (Some(_), Some(_)) = (p.uniform_field, p.star) {
            return Err(c.fail(
                "physics.uniform_field",
                "set together with physics.star".into(),
                "a uniform field only in boxes without a star",
            ));
        }
        if let Some(u) = p.uniform_field {
            for (k, a) in u.acceleration.iter().enumerate() {
                c.qrange(
                    &format!("physics.uniform_field.acceleration[{k}]"),
                    *a,
                    -inf,
                    inf,
                    false,
                    Dimension::Acceleration,
                    "code",
                )?;
            }
        }
        if let Some(s) = p.star {
            c.positive("physics.star.mass", s.mass, Dimension::Mass, "Msun")?;
            c.qrange(
                "physics.star.accretion_radius",
                s.accretion_radius,
                0.0,
                inf,
                false,
                Dimension::Length,
                "AU",
            )?;
        }
        let i = &self.integrator;
        if i.duration.is_some() {
            return Err(c.fail(
                "integrator.duration",
                quantity::format(i.duration.unwrap_or(0.0), Dimension::Time, "yr"),
                "only in a stage of a study (`stages:`); a single experiment gives `t_end`",
            ));
        }
        if i.t_end.is_nan() {
            return Err(c.fail(
                "integrator.t_end",
                "missing".into(),
                "an end time with its unit, e.g. `t_end: 8000 yr`",
            ));
        }
        c.qrange(
            "integrator.t_end",
            i.t_end,
            0.0,
            inf,
            false,
            Dimension::Time,
            "yr",
        )?;
        c.range("integrator.courant", i.courant, 0.0, 1.0, true)?;
        c.range("integrator.force_factor", i.force_factor, 0.0, 1.0, true)?;
        c.range(
            "integrator.star_dt_factor",
            i.star_dt_factor,
            0.0,
            1.0,
            true,
        )?;
        if let Some(d) = i.dt_max {
            c.positive("integrator.dt_max", d, Dimension::Time, "yr")?;
        }
        if let Some(n) = i.checkpoint_every_steps {
            c.count(
                "integrator.checkpoint_every_steps",
                n as usize,
                1,
                usize::MAX,
            )?;
        }
        c.range(
            "integrator.checkpoint_every_wall_s",
            i.checkpoint_every_wall_s,
            0.0,
            inf,
            true,
        )?;
        if let TimestepsConfig::Block {
            limiter_bins,
            max_levels,
            dust_limiter_bins,
        } = i.timesteps
        {
            c.count(
                "integrator.timesteps.limiter_bins",
                limiter_bins as usize,
                0,
                8,
            )?;
            c.count(
                "integrator.timesteps.dust_limiter_bins",
                dust_limiter_bins as usize,
                0,
                8,
            )?;
            c.count(
                "integrator.timesteps.max_levels",
                max_levels as usize,
                1,
                40,
            )?;
        }
        Ok(())
    }
}
