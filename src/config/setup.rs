//! The `setup:` section: initial conditions (the test boxes, the settling
//! column, the disk, a snapshot), the grains and the dust laid on the gas
//! (`add_dust:`), with the grain size and density bounds validation uses.

use super::quantity;
use crate::setup::lattice::Lattice;
use serde::{Deserialize, Serialize};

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
fn d_lattice() -> Lattice {
    Lattice::Bcc
}

/// Dust particles laid on top of the gas particles, with their velocities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AddDustConfig {
    /// Grain radius and intrinsic density.
    pub grains: GrainConfig,
    /// Total dust mass over total gas mass (the paper: 0.01).
    pub dust_to_gas: f64,
    /// Dust particles per gas particle (the paper: 1).
    #[serde(default = "d_one")]
    pub per_gas: usize,
    /// Further species laid the same way, each with its grains and its own
    /// dust-to-gas ratio (default none: one species, the paper's runs).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub more_species: Vec<DustSpeciesConfig>,
}

/// One more dust species laid on the gas: its grains and its share.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DustSpeciesConfig {
    /// Grain radius and intrinsic density.
    pub grains: GrainConfig,
    /// This species' dust mass over the gas mass.
    pub dust_to_gas: f64,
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
        /// Background density, e.g. `1 code`.
        #[serde(with = "quantity::density_code")]
        density: f64,
    },
    /// Isothermal shock tube (see [`crate::setup::shocktube`]).
    ShockTube {
        /// Left-state lattice cells per unit length.
        resolution: usize,
        /// Left-state lattice cells across y and z (even).
        cross_section: usize,
        /// Left density, e.g. `1 code`; the right density is 1/8 of it.
        #[serde(with = "quantity::density_code")]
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
        /// Gas density, e.g. `1 code`.
        #[serde(with = "quantity::density_code")]
        rho_gas: f64,
        /// Dust-to-gas mass ratio.
        dust_to_gas: f64,
        /// Gas velocity, e.g. `[0 code, 0 code, 0 code]` (default zero).
        #[serde(default, with = "quantity::velocity3_code")]
        v_gas: [f64; 3],
        /// Dust velocity, e.g. `[1e-3 code, 0 code, 0 code]` (default zero).
        #[serde(default, with = "quantity::velocity3_code")]
        v_dust: [f64; 3],
        /// Shift the dust lattice by half a cell (default true).
        #[serde(default = "d_true")]
        dust_offset: bool,
        /// Grain size and density (default point grains).
        #[serde(default)]
        grains: Option<GrainConfig>,
        /// Further dust species beside the first (`grains`, `dust_to_gas`,
        /// `v_dust`), each a lattice at the same sites (default none).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        more_species: Vec<SpeciesConfig>,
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
        /// Gas density, e.g. `1 code`.
        #[serde(with = "quantity::density_code")]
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
        /// Left gas density, e.g. `1 code`; the right one is 1/8 of it.
        #[serde(with = "quantity::density_code")]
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

/// One more dust species of a box: its grains, its share of the dust and
/// its velocity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeciesConfig {
    /// Grain radius and intrinsic density.
    pub grains: GrainConfig,
    /// This species' dust-to-gas mass ratio.
    pub dust_to_gas: f64,
    /// Its velocity, e.g. `[1e-3 code, 0 code, 0 code]` (default zero).
    #[serde(default, with = "quantity::velocity3_code")]
    pub v_dust: [f64; 3],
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
