//! Experiment files: the YAML schema, its defaults and its validation.
//!
//! Every struct denies unknown keys. Parse errors carry serde-saphyr's
//! location and snippet; validation errors name the file, the key, the value
//! and what is allowed. `dustsph config --example` prints a commented
//! default.

pub use crate::drag_step::{DragScheme, Subcycles};
use crate::physics::viscosity::ArtificialViscosity;
use crate::setup::lattice::Lattice;
pub use crate::simulation::HFrom;
use quantity::Dimension;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};

pub mod quantity;
pub mod study;

/// A configuration error: where, which key, which value, what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub enum ConfigError {
    /// The file could not be read.
    Io {
        /// File.
        file: PathBuf,
        /// OS message.
        message: String,
    },
    /// YAML syntax, an unknown key, a missing key or a wrong type.
    Parse {
        /// File.
        file: PathBuf,
        /// serde-saphyr's message, with location.
        message: String,
    },
    /// A value outside its allowed range.
    Invalid {
        /// File.
        file: PathBuf,
        /// Dotted key path, e.g. `physics.eta`.
        key: String,
        /// The value found.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConfigError::Io { file, message } => {
                write!(f, "{}: cannot read: {message}", file.display())
            }
            ConfigError::Parse { file, message } => write!(f, "{}: {message}", file.display()),
            ConfigError::Invalid {
                file,
                key,
                value,
                allowed,
            } => {
                write!(
                    f,
                    "{}: key `{key}` has value {value}; allowed: {allowed}",
                    file.display()
                )
            }
        }
    }
}

impl std::error::Error for ConfigError {}

impl ConfigError {
    /// An `Invalid` error's file with the line and column of its key, when
    /// the text holds it: the dotted key's segments are looked for in
    /// order, each at or after the line of the one before.
    pub fn located(self, text: &str) -> Self {
        self.map_invalid(|file, key, value, allowed| {
            let file = match locate_key(text, &key) {
                Some((l, c)) => PathBuf::from(format!("{}:{l}:{c}", file.display())),
                None => file,
            };
            (file, key, value, allowed)
        })
    }

    /// An `Invalid` error with its parts mapped (file, key, value,
    /// allowed); other errors unchanged.
    pub fn map_invalid(
        self,
        f: impl FnOnce(PathBuf, String, String, String) -> (PathBuf, String, String, String),
    ) -> Self {
        match self {
            ConfigError::Invalid {
                file,
                key,
                value,
                allowed,
            } => {
                let (file, key, value, allowed) = f(file, key, value, allowed);
                ConfigError::Invalid {
                    file,
                    key,
                    value,
                    allowed,
                }
            }
            e => e,
        }
    }

    /// Say the unit of an `Invalid` error's value and bounds.
    fn in_units(self, unit: &str) -> Self {
        self.map_invalid(|f, k, v, a| (f, k, format!("{v} {unit}"), format!("{a} {unit}")))
    }
}

/// Line and column (1-based) of a dotted key in YAML text, if found.
pub fn locate_key(text: &str, key: &str) -> Option<(usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut from = 0usize;
    let mut at = None;
    for seg in key.split('.') {
        let seg = seg.split('[').next().unwrap_or(seg);
        if seg.is_empty() || seg.starts_with('-') {
            continue;
        }
        let pat = format!("{seg}:");
        let mut found = None;
        for (i, l) in lines.iter().enumerate().skip(from) {
            let code = l.split('#').next().unwrap_or("");
            let mut start = 0;
            while let Some(c) = code[start..].find(&pat) {
                let c = start + c;
                let before = code[..c].chars().last();
                if before.is_none_or(|b| b == ' ' || b == '{' || b == ',') {
                    found = Some((i, c));
                    break;
                }
                start = c + 1;
            }
            if found.is_some() {
                break;
            }
        }
        match found {
            Some((i, c)) => {
                from = i;
                at = Some((i + 1, c + 1));
            }
            None => return at.filter(|_| false),
        }
    }
    at
}

/// Keys renamed when values took their units (`size_cm: 0.1` became
/// `size: 1 mm`): an old key's error names the new one.
pub const RENAMED_KEYS: [(&str, &str, &str); 5] = [
    ("size_cm", "size", "1 mm"),
    ("density_g_cm3", "density", "1 g/cm3"),
    ("radius_au", "radius", "50 AU"),
    ("surface_density_g_cm2", "surface_density", "1.2 g/cm2"),
    ("cross_section_cm2", "cross_section", "2e-15 cm2"),
];

/// serde-saphyr's message, with a hint for a renamed key, and the line
/// and key of a value whose error serde reports at its enclosing map (the
/// fields of an internally tagged enum, e.g. `setup: { kind: disk, .. }`).
pub fn parse_message(e: &impl fmt::Display, text: &str) -> String {
    let mut m = e.to_string();
    if let Some(rest) = m.strip_prefix("error: ") {
        m = rest.to_string();
    }
    if let Some(v) = m
        .split('`')
        .nth(1)
        .filter(|_| m.contains("unit") && m.contains("line "))
    {
        let reported = m
            .split("line ")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .and_then(|n| n.parse::<usize>().ok());
        let lines: Vec<&str> = text.lines().collect();
        let order: Vec<usize> = reported
            .filter(|r| (1..=lines.len()).contains(r))
            .map(|r| r - 1)
            .into_iter()
            .chain(0..lines.len())
            .collect();
        for i in order {
            let code = lines[i].split('#').next().unwrap_or("");
            let Some(c) = code.find(v) else { continue };
            // a value: right after `key:`, or an element of `key: [..]`
            let before = code[..c].trim_end();
            let key_end = if before.ends_with(':') {
                Some(before.len() - 1)
            } else if before.ends_with('[') || before.ends_with(',') {
                before.rfind(": [").or_else(|| before.rfind(":["))
            } else {
                None
            };
            let Some(k_end) = key_end else { continue };
            let key = code[..k_end]
                .rsplit([',', '{', '[', ' '])
                .next()
                .unwrap_or("")
                .trim();
            if key.is_empty() {
                continue;
            }
            if let Some(r) = m.strip_prefix("line ") {
                if let Some((_, rest)) = r.split_once(": ") {
                    m = rest.to_string();
                }
            }
            m = format!("line {} column {}: key `{key}`: {m}", i + 1, c + 1);
            break;
        }
    }
    for (old, new, example) in RENAMED_KEYS {
        if m.contains(&format!("unknown field `{old}`")) {
            return format!(
                "{m}\n  `{old}` was renamed `{new}`: a value with its unit, e.g. `{new}: {example}`"
            );
        }
    }
    m
}

/// Smallest grain radius accepted, cm: 1 nm, a few molecular diameters
/// (the H2 cross-section 2e-15 cm^2 is a 0.25 nm molecule); below it a
/// "grain" is a molecule and the drag of a solid sphere (Epstein's
/// specular/diffuse reflection) does not describe it.
pub const GRAIN_SIZE_MIN_CM: f64 = 1e-7;
/// Largest grain radius accepted, cm: 1 km. Above it a body's own gravity
/// (escape speed ~1 m/s at 1 km for 1 g/cm^3, the order of the gas-dust
/// slip) and gravitational focusing matter, which a drag-only test
/// particle leaves out; the Stokes C_D = 0.44 branch itself has no upper
/// bound.
pub const GRAIN_SIZE_MAX_CM: f64 = 1e5;
/// What a grain size may be, and why.
pub const GRAIN_SIZE_RANGE: &str =
    "a grain radius in [1 nm, 1 km]: below 1 nm a grain is a molecule and \
     Epstein's drag of a solid sphere does not apply; above 1 km the body's own gravity \
     matters, which a drag-only particle leaves out";
/// Largest intrinsic grain density, g/cm^3: above that of any solid
/// (osmium, 22.6 g/cm^3).
pub const GRAIN_DENSITY_MAX_G_CM3: f64 = 30.0;

fn d_true() -> bool {
    true
}
fn d_eta() -> f64 {
    1.2
}
fn d_htol() -> f64 {
    1e-4
}
fn d_courant() -> f64 {
    0.3
}
fn d_force() -> f64 {
    0.25
}
fn d_star_dt() -> f64 {
    0.05
}
fn d_r0() -> f64 {
    1.0
}
fn d_seed() -> u64 {
    1
}
fn d_visc() -> ArtificialViscosity {
    ArtificialViscosity {
        alpha: 0.1,
        beta: 0.0,
    }
}
fn d_lattice() -> Lattice {
    Lattice::Bcc
}
fn d_cyl() -> crate::eos::RadiusKind {
    crate::eos::RadiusKind::Cylindrical
}

/// One experiment: a setup, its physics, how long to run, what to write.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Short name, used for output files.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Seed of every random number drawn by the setup.
    #[serde(default = "d_seed")]
    pub seed: u64,
    /// Initial conditions.
    pub setup: SetupConfig,
    /// Physics.
    pub physics: PhysicsConfig,
    /// Integration.
    pub integrator: IntegratorConfig,
    /// Dust added on top of the gas at the start (the paper's protocol).
    #[serde(default)]
    pub add_dust: Option<AddDustConfig>,
    /// Snapshots besides the initial and final ones, counted from the
    /// start (default none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<OutputsConfig>,
}

/// An output schedule, counted from the run's start: `{ every: 400 yr }`,
/// `{ at: [400 yr, 2000 yr] }` or both.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputsConfig {
    /// A snapshot every this long.
    #[serde(
        default,
        with = "quantity::time_yr::option",
        skip_serializing_if = "Option::is_none"
    )]
    pub every: Option<f64>,
    /// Snapshots at these times.
    #[serde(
        default,
        with = "quantity::time_list",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub at: Vec<f64>,
}

impl OutputsConfig {
    /// The output times after `t_start` and before `t_end` (absolute,
    /// sorted, without duplicates; the final snapshot is written anyway).
    pub fn times(&self, t_start: f64, t_end: f64) -> Vec<f64> {
        let span = t_end - t_start;
        let mut v: Vec<f64> = self.at.clone();
        if let Some(e) = self.every.filter(|e| *e > 0.0) {
            let n = (span / e * (1.0 + 1e-12)).floor() as u64;
            v.extend((1..=n).map(|k| k as f64 * e));
        }
        v.retain(|&t| t > 0.0 && t < span * (1.0 - 1e-12));
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * span);
        v.into_iter().map(|t| t_start + t).collect()
    }
}

/// Dust particles laid on top of the gas particles, with their velocities.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AddDustConfig {
    /// Grain radius and intrinsic density.
    pub grains: GrainConfig,
    /// Total dust mass over total gas mass (the paper: 0.01).
    pub dust_to_gas: f64,
    /// Dust particles per gas particle (the paper: 1).
    #[serde(default = "d_one")]
    pub per_gas: usize,
}

fn d_zmax() -> f64 {
    3.0
}

fn d_one() -> usize {
    1
}

/// The initial conditions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SetupConfig {
    /// Travelling sound wave in a periodic box (see [`crate::setup::soundwave`]).
    SoundWave {
        /// Lattice cells per wavelength.
        cells_per_wavelength: usize,
        /// Lattice type (default bcc).
        #[serde(default = "d_lattice")]
        lattice: Lattice,
        /// Lattice cells across y and z.
        cross_section: usize,
        /// Relative density amplitude.
        amplitude: f64,
        /// Background density.
        density: f64,
    },
    /// Isothermal shock tube (see [`crate::setup::shocktube`]).
    ShockTube {
        /// Left-state lattice cells per unit length.
        resolution: usize,
        /// Left-state lattice cells across y and z (even).
        cross_section: usize,
        /// Left density; the right density is 1/8 of it.
        rho_left: f64,
        /// Lattice type (default bcc).
        #[serde(default = "d_lattice")]
        lattice: Lattice,
    },
    /// Uniform gas and dust, each with its own velocity (see
    /// [`crate::setup::dusty_box`]).
    DustyBox {
        /// Lattice cells per side, per phase.
        cells: usize,
        /// Gas density.
        rho_gas: f64,
        /// Dust-to-gas mass ratio.
        dust_to_gas: f64,
        /// Gas velocity.
        #[serde(default)]
        v_gas: [f64; 3],
        /// Dust velocity.
        #[serde(default)]
        v_dust: [f64; 3],
        /// Shift the dust lattice by half a cell (default true).
        #[serde(default = "d_true")]
        dust_offset: bool,
        /// Grain size and density (default point grains).
        #[serde(default)]
        grains: Option<GrainConfig>,
    },
    /// Linear gas + dust wave, the least-damped eigenmode (see
    /// [`crate::setup::dusty_wave`]); needs a constant_k drag law.
    DustyWave {
        /// Lattice cells per wavelength, per phase.
        cells_per_wavelength: usize,
        /// Lattice cells across y and z.
        cross_section: usize,
        /// Relative gas density amplitude.
        amplitude: f64,
        /// Gas density.
        rho_gas: f64,
        /// Dust-to-gas ratio.
        dust_to_gas: f64,
    },
    /// The shock tube with dust (see [`crate::setup::dusty_shock`]).
    DustyShock {
        /// Left-state lattice cells per unit length.
        resolution: usize,
        /// Left-state lattice cells across y and z (even).
        cross_section: usize,
        /// Left gas density; the right one is 1/8 of it.
        rho_left: f64,
        /// Dust-to-gas ratio.
        dust_to_gas: f64,
        /// Lattice type (default bcc).
        #[serde(default = "d_lattice")]
        lattice: Lattice,
    },
    /// A vertical disk column for dust settling (see
    /// [`crate::setup::settling_column`]): local vertical gravity, periodic
    /// in x and y; needs `physics.eos` isothermal with c_s = H Omega.
    SettlingColumn {
        /// Radius of the column (sets Omega with `star_mass`), e.g. `50 AU`.
        #[serde(with = "quantity::length_au")]
        radius: f64,
        /// Star mass, e.g. `1 Msun`.
        #[serde(with = "quantity::mass_msun")]
        star_mass: f64,
        /// H / R.
        aspect_ratio: f64,
        /// Gas surface density, e.g. `1.2 g/cm2`.
        #[serde(with = "quantity::surface_density_g_cm2")]
        surface_density: f64,
        /// Columns across x and y.
        nxy: usize,
        /// Gas particles per column.
        nz: usize,
        /// Truncation |z| < z_max_h H (default 3).
        #[serde(default = "d_zmax")]
        z_max_h: f64,
        /// Dust grains.
        grains: GrainConfig,
        /// Dust-to-gas mass ratio.
        dust_to_gas: f64,
        /// Shift the dust half a column spacing off the gas (default true).
        #[serde(default = "d_true")]
        dust_offset: bool,
    },
    /// Start from a snapshot written by an earlier run (e.g. the relaxed gas
    /// disk that every grain size reuses); the star and the time come from
    /// the snapshot, `integrator.t_end` is absolute.
    Snapshot {
        /// Path of the snapshot (relative to the working directory).
        path: String,
    },
    /// Gas disk around the star (see [`crate::setup::disk`]).
    Disk {
        /// Number of gas particles.
        n_gas: usize,
        /// Inner radius, e.g. `0.5 AU`.
        #[serde(with = "quantity::length_au")]
        r_in: f64,
        /// Outer radius, e.g. `300 AU`.
        #[serde(with = "quantity::length_au")]
        r_out: f64,
        /// Sigma ∝ R^-sigma_index.
        sigma_index: f64,
        /// Gas mass, e.g. `0.01 Msun`.
        #[serde(with = "quantity::mass_msun")]
        disk_mass: f64,
        /// Pressure-corrected v_phi (the paper: false).
        #[serde(default)]
        pressure_corrected: bool,
        /// How the particles sample the mass coordinates (default random).
        #[serde(default)]
        sampling: crate::setup::disk::Sampling,
    },
}

/// Grain radius and intrinsic density.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GrainConfig {
    /// Grain radius, e.g. `1 mm` (code units once read).
    #[serde(with = "quantity::length_cm")]
    pub size: f64,
    /// Intrinsic density, e.g. `1 g/cm3`, the paper's (code units once read).
    #[serde(with = "quantity::density_g_cm3")]
    pub density: f64,
}

/// Equation of state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EosConfig {
    /// Constant sound speed.
    Isothermal {
        /// Sound speed, e.g. `1 code` or `0.5 km/s`.
        #[serde(with = "quantity::velocity_km_s")]
        sound_speed: f64,
    },
    /// c_s = c0 (r / r0)^-q.
    LocallyIsothermal {
        /// Sound speed at r0, e.g. `0.1 code` (the paper's H/r = 0.1 at 100 AU).
        #[serde(with = "quantity::velocity_km_s")]
        c0: f64,
        /// Index q.
        q: f64,
        /// Reference radius (default `100 AU` = 1 code).
        #[serde(default = "d_r0", with = "quantity::length_au")]
        r0: f64,
        /// spherical or cylindrical (default).
        #[serde(default = "d_cyl")]
        radius: crate::eos::RadiusKind,
    },
}

/// The central star.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StarConfig {
    /// Mass, e.g. `1 Msun`.
    #[serde(with = "quantity::mass_msun")]
    pub mass: f64,
    /// Accretion radius, e.g. `0.4 AU`.
    #[serde(with = "quantity::length_au")]
    pub accretion_radius: f64,
    /// A fixed star does not move.
    #[serde(default)]
    pub fixed: bool,
}

fn d_sigma() -> SigmaReading {
    SigmaReading::Dimension
}
fn d_eta_r() -> f64 {
    0.01
}
fn d_mu_mol() -> f64 {
    2.0
}
fn d_cross() -> f64 {
    2.0e-15 / (crate::units::LENGTH_CM * crate::units::LENGTH_CM)
}
fn d_one_way() -> crate::physics::drag::OneWayDenominator {
    crate::physics::drag::OneWayDenominator::Consistent
}
fn d_subcycles() -> Subcycles {
    Subcycles::Fixed { count: 1 }
}

/// sigma in the SPH drag term (paper eq. 16).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SigmaReading {
    /// sigma = D = 3: the continuum limit (dimensional analysis, Phantom).
    Dimension,
    /// sigma = 1/D = 1/3: the OCR text of eq. 16.
    InverseDimension,
}

impl SigmaReading {
    /// The number.
    pub fn value(self) -> f64 {
        match self {
            SigmaReading::Dimension => 3.0,
            SigmaReading::InverseDimension => 1.0 / 3.0,
        }
    }
}

/// The drag law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DragLawConfig {
    /// A constant drag coefficient K per unit volume (the test problems).
    ConstantK {
        /// K, code units (density / time).
        k: f64,
        /// How t_s is reported: `paper` rho_d/K, `thermal`
        /// rho_g rho_d / (K (rho_g + rho_d)).
        #[serde(default = "d_convention")]
        convention: crate::physics::drag::law::Convention,
    },
    /// Epstein or Stokes from each grain's size, picked per particle.
    Physical {
        /// `paper` (c_s, rho_g) or `thermal` (sqrt(8/pi) c_s, rho_g + rho_d).
        #[serde(default = "d_convention")]
        convention: crate::physics::drag::law::Convention,
        /// Mean molecular weight of the gas molecules (default 2: H2, as the paper).
        #[serde(default = "d_mu_mol")]
        mean_molecular_weight: f64,
        /// Collision cross-section (default `2e-15 cm2`: H2).
        #[serde(default = "d_cross", with = "quantity::area_cm2")]
        cross_section: f64,
    },
}

fn d_convention() -> crate::physics::drag::law::Convention {
    crate::physics::drag::law::Convention::Paper
}

/// Dust-gas drag.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragConfig {
    /// The drag law.
    pub law: DragLawConfig,
    /// sigma of eq. 16 (default `dimension`, sigma = 3).
    #[serde(default = "d_sigma")]
    pub sigma: SigmaReading,
    /// eta of the (r^2 + eta^2 h^2) regulariser (default 0.01).
    #[serde(default = "d_eta_r")]
    pub regulariser: f64,
    /// Drag of dust on gas (default false, as in the paper's runs).
    #[serde(default)]
    pub back_reaction: bool,
    /// Pair scheme (default monaghan1997).
    #[serde(default = "d_scheme")]
    pub scheme: DragScheme,
    /// Without back-reaction: `paper` (eq. A.16) or `consistent` denominator.
    #[serde(default = "d_one_way")]
    pub one_way_denominator: crate::physics::drag::OneWayDenominator,
    /// Sub-steps of each half-step drag operator (default fixed 1).
    #[serde(default = "d_subcycles")]
    pub subcycles: Subcycles,
    /// Smoothing length of the drag kernel: `gas_h` (default) or `mean_of_kernels`.
    #[serde(default = "d_drag_kernel")]
    pub kernel: crate::drag_step::DragKernel,
    /// How the drag enters the step: `integrated` (the default without
    /// back-reaction: each grain's drag integrated with the gas motion it
    /// couples to, so that a grain with t_s << dt moves at the terminal
    /// velocity) or `operator_split` (the paper's: drag halves around the
    /// kicks, pairs swept in turn; the default, and the only choice, with
    /// back-reaction).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coupling: Option<crate::drag_step::DragCoupling>,
    /// With the integrated coupling, the gas velocity a grain relaxes to:
    /// `kernel_weighted` (default) or `pair_projected` (eq. 16's pair sum).
    #[serde(default = "d_gas_velocity")]
    pub gas_velocity: crate::drag_step::GasVelocityAtGrain,
    /// With the integrated coupling, the rate a grain relaxes at: `law`
    /// (default: 1/t_s of the drag law in every direction) or `pair_sum`
    /// (eq. 16's projected pair sum).
    #[serde(default = "d_drag_rate")]
    pub rate: crate::drag_step::DragRate,
}

fn d_drag_rate() -> crate::drag_step::DragRate {
    crate::drag_step::DragRate::Law
}

fn d_gas_velocity() -> crate::drag_step::GasVelocityAtGrain {
    crate::drag_step::GasVelocityAtGrain::KernelWeighted
}

impl DragConfig {
    /// The coupling, resolved: as given, or by back-reaction.
    pub fn coupling(&self) -> crate::drag_step::DragCoupling {
        use crate::drag_step::DragCoupling;
        self.coupling.unwrap_or(if self.back_reaction {
            DragCoupling::OperatorSplit
        } else {
            DragCoupling::Integrated
        })
    }
}

fn d_drag_kernel() -> crate::drag_step::DragKernel {
    crate::drag_step::DragKernel::GasH
}

fn d_scheme() -> DragScheme {
    DragScheme::Monaghan1997
}

fn d_h_from() -> HFrom {
    HFrom::AllPhases
}

/// A uniform acceleration on one phase (test problems).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniformFieldConfig {
    /// Which phase feels it.
    pub phase: crate::particles::Phase,
    /// The acceleration, code units.
    pub acceleration: [f64; 3],
}

/// Physics switches and parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicsConfig {
    /// Equation of state.
    pub eos: EosConfig,
    /// Monaghan (1992) viscosity (default alpha 0.1, beta 0: the paper).
    #[serde(default = "d_visc")]
    pub viscosity: ArtificialViscosity,
    /// h = eta n^(-1/3) (default 1.2).
    #[serde(default = "d_eta")]
    pub eta: f64,
    /// Relative tolerance of the h solve (default 1e-4).
    #[serde(default = "d_htol")]
    pub h_tolerance: f64,
    /// grad-h correction terms (default true).
    #[serde(default = "d_true")]
    pub grad_h: bool,
    /// Central star (none for test boxes).
    #[serde(default)]
    pub star: Option<StarConfig>,
    /// Dust-gas drag (none: dust only feels gravity and mixed pressure).
    #[serde(default)]
    pub drag: Option<DragConfig>,
    /// Which neighbours set h (default all_phases, the paper).
    #[serde(default = "d_h_from")]
    pub h_from: HFrom,
    /// What the dust does to the gas and the star without back-reaction:
    /// `paper` (default: a particle set like the gas) or `passive` (test
    /// particles; needs `h_from: own_phase` and `back_reaction: false`).
    #[serde(default)]
    pub dust_mode: crate::simulation::DustMode,
    /// A uniform acceleration on one phase (default none).
    #[serde(default)]
    pub uniform_field: Option<UniformFieldConfig>,
    /// The paper's h_code = max(H, h), H = c_s/Omega_K (default false; needs a star).
    #[serde(default)]
    pub h_floor_scale_height: bool,
    /// Relaxation damping of the gas's radial and vertical velocity about
    /// the star, with the time scale of this many local orbits (default
    /// none; needs a star; for a gas-only relaxation, not the dust phase).
    #[serde(default)]
    pub disk_damping_orbits: Option<f64>,
}

/// Time integration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorConfig {
    /// End time, absolute, e.g. `8000 yr` (code units once read). In a
    /// stage of a study: leave it out and give `duration`.
    #[serde(default = "d_nan", with = "quantity::time_yr")]
    pub t_end: f64,
    /// Length of a stage of a study (counted from its start), e.g. `8000 yr`;
    /// resolved into `t_end`.
    #[serde(
        default,
        with = "quantity::time_yr::option",
        skip_serializing_if = "Option::is_none"
    )]
    pub duration: Option<f64>,
    /// Courant factor (default 0.3).
    #[serde(default = "d_courant")]
    pub courant: f64,
    /// Force-condition factor (default 0.25).
    #[serde(default = "d_force")]
    pub force_factor: f64,
    /// Star sub-cycle step as a fraction of 1/Omega_K (default 0.05).
    #[serde(default = "d_star_dt")]
    pub star_dt_factor: f64,
    /// Largest timestep (default none), e.g. `16 yr`.
    #[serde(default, with = "quantity::time_yr::option")]
    pub dt_max: Option<f64>,
    /// Write a checkpoint every this many steps (default: by wall time only).
    #[serde(default)]
    pub checkpoint_every_steps: Option<u64>,
    /// Write a checkpoint when this many wall seconds have passed since the
    /// last one (default 120).
    #[serde(default = "d_ckpt_s")]
    pub checkpoint_every_wall_s: f64,
    /// One global timestep (default) or hierarchical block timesteps.
    #[serde(default)]
    pub timesteps: TimestepsConfig,
}

/// How particles share timesteps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TimestepsConfig {
    /// Every particle takes the smallest step any particle needs.
    #[default]
    Global,
    /// Power-of-two bins, one per particle, with the Saitoh & Makino limiter.
    Block {
        /// A gas particle's step may be at most 2^limiter_bins times any
        /// neighbour's (default 2).
        #[serde(default = "d_limiter_bins")]
        limiter_bins: u8,
        /// Most bins below the longest step (default 30).
        #[serde(default = "d_max_levels")]
        max_levels: u8,
        /// A dust particle's step may be at most 2^dust_limiter_bins times
        /// any neighbour's (default 0: no coarser than any; written only
        /// when set, so the default leaves run ids as they were).
        #[serde(default, skip_serializing_if = "is_zero_u8")]
        dust_limiter_bins: u8,
    },
}

fn is_zero_u8(v: &u8) -> bool {
    *v == 0
}

fn d_limiter_bins() -> u8 {
    2
}

fn d_max_levels() -> u8 {
    30
}

fn d_nan() -> f64 {
    f64::NAN
}

fn d_ckpt_s() -> f64 {
    120.0
}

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
                "a {} in {}{}, {}]",
                dim.name(),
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
            &format!("a {} > 0", dim.name()),
        ))
    }
    /// Grain size and density within the drag law's range.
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
    /// Read, parse and validate an experiment file.
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Io {
            file: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Self::from_yaml(&text, path)
    }

    /// Parse and validate YAML text; `path` names it in errors.
    pub fn from_yaml(text: &str, path: &Path) -> Result<Self, ConfigError> {
        let e: Experiment = serde_saphyr::from_str(text).map_err(|e| ConfigError::Parse {
            file: path.to_path_buf(),
            message: parse_message(&e, text),
        })?;
        e.validate(path).map_err(|e| e.located(text))?;
        Ok(e)
    }

    /// The fully resolved config (defaults filled in) as YAML.
    pub fn to_yaml(&self) -> String {
        serde_saphyr::to_string(self).unwrap_or_else(|e| format!("# could not serialise: {e}"))
    }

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
                c.range("setup.density", density, 0.0, inf, true)?;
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
                c.range("setup.rho_left", rho_left, 0.0, inf, true)?;
            }
            SetupConfig::DustyBox {
                cells,
                rho_gas,
                dust_to_gas,
                v_gas,
                v_dust,
                grains,
                ..
            } => {
                c.count("setup.cells", cells, 5, 1024)?;
                c.range("setup.rho_gas", rho_gas, 0.0, inf, true)?;
                c.range("setup.dust_to_gas", dust_to_gas, 0.0, inf, true)?;
                for k in 0..3 {
                    c.range(&format!("setup.v_gas[{k}]"), v_gas[k], -inf, inf, false)?;
                    c.range(&format!("setup.v_dust[{k}]"), v_dust[k], -inf, inf, false)?;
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
                c.range("setup.rho_gas", rho_gas, 0.0, inf, true)?;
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
                c.range("setup.rho_left", rho_left, 0.0, inf, true)?;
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
                DragLawConfig::ConstantK { k, .. } => {
                    c.range("physics.drag.law.k", k, 0.0, inf, false)?
                }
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
            if d.back_reaction && d.coupling == Some(crate::drag_step::DragCoupling::Integrated) {
                return Err(c.fail(
                    "physics.drag.coupling",
                    "integrated".into(),
                    "operator_split with back_reaction: true (the integrated coupling moves \
                     the dust only; give back_reaction: false for it)",
                ));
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
        }
        if let Some(a) = self.add_dust {
            c.range("add_dust.dust_to_gas", a.dust_to_gas, 0.0, 1e3, true)?;
            c.count("add_dust.per_gas", a.per_gas, 1, 1000)?;
            c.grains("add_dust.grains", &a.grains)?;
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
                c.range(
                    &format!("physics.uniform_field.acceleration[{k}]"),
                    *a,
                    -inf,
                    inf,
                    false,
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

/// `dustsph config --example disk`: the paper's low-resolution study, commented.
pub const EXAMPLE_DISK: &str = include_str!("../../experiments/paper/lowres.yaml");
/// `dustsph config --example experiment`: a single experiment (the settling column).
pub const EXAMPLE_EXPERIMENT: &str = include_str!("../../experiments/verification/settling.yaml");

/// `dustsph check`: each run's resolved config in physical units, and every
/// dimensioned value of it in code units.
pub fn check_report(study: &study::Study) -> String {
    use quantity::{with_style, Style};
    let mut s = format!(
        "# {}: {} run(s){}\n",
        study.file.display(),
        study.runs.len(),
        study
            .profile
            .as_ref()
            .map_or(String::new(), |p| format!(", profile {p}"))
    );
    for r in &study.runs {
        s.push_str(&format!(
            "---\n# run {} ({}){}\n",
            r.id,
            r.label(),
            r.upstream
                .as_ref()
                .map_or(String::new(), |u| format!(", from run {u}"))
        ));
        s.push_str(&r.experiment.to_yaml());
        let phys = serde_json::to_value(&r.experiment).unwrap_or_default();
        let code =
            with_style(Style::Code, || serde_json::to_value(&r.experiment)).unwrap_or_default();
        let mut lines = Vec::new();
        diff_values("", &phys, &code, &mut lines);
        s.push_str(
            "# the same values in code units (Msun, 100 AU, G = 1; time unit 1000/(2 pi) yr):\n",
        );
        for (k, p, c) in lines {
            s.push_str(&format!("#   {k}: {p} = {c}\n"));
        }
    }
    s
}

fn diff_values(
    path: &str,
    a: &serde_json::Value,
    b: &serde_json::Value,
    out: &mut Vec<(String, String, String)>,
) {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                if let Some(w) = y.get(k) {
                    let p = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    diff_values(&p, v, w, out);
                }
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, (v, w)) in x.iter().zip(y).enumerate() {
                diff_values(&format!("{path}[{i}]"), v, w, out);
            }
        }
        (Value::String(x), Value::String(y)) if x != y => {
            out.push((path.to_string(), x.clone(), y.clone()))
        }
        _ => {}
    }
}
