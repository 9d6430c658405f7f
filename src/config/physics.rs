//! The `physics:` section: equation of state, star, drag, viscosity,
//! smoothing lengths and the switches of the test problems.

use super::quantity;
use crate::physics::viscosity::ArtificialViscosity;
use crate::simulation::drag_step::{DragScheme, Subcycles};
use crate::simulation::HFrom;
use serde::{Deserialize, Serialize};

fn d_true() -> bool {
    true
}
fn d_eta() -> f64 {
    1.2
}
fn d_htol() -> f64 {
    1e-4
}
fn d_r0() -> f64 {
    1.0
}
fn d_visc() -> ArtificialViscosity {
    ArtificialViscosity {
        alpha: 0.1,
        beta: 0.0,
    }
}
fn d_cyl() -> crate::eos::RadiusKind {
    crate::eos::RadiusKind::Cylindrical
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
        /// K, a density over a time, e.g. `0.5 code`.
        #[serde(with = "quantity::drag_coefficient_code")]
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
    pub kernel: crate::simulation::drag_step::DragKernel,
    /// How the drag enters the step: `integrated` (the default without
    /// back-reaction: each grain's drag integrated with the gas motion it
    /// couples to, so that a grain with t_s << dt moves at the terminal
    /// velocity) or `operator_split` (the paper's: drag halves around the
    /// kicks, pairs swept in turn; the default, and the only choice, with
    /// back-reaction).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coupling: Option<crate::simulation::drag_step::DragCoupling>,
    /// With the integrated coupling, the gas velocity a grain relaxes to:
    /// `kernel_weighted` (default) or `pair_projected` (eq. 16's pair sum).
    #[serde(default = "d_gas_velocity")]
    pub gas_velocity: crate::simulation::drag_step::GasVelocityAtGrain,
    /// With the integrated coupling, the rate a grain relaxes at: `law`
    /// (default: 1/t_s of the drag law in every direction) or `pair_sum`
    /// (eq. 16's projected pair sum).
    #[serde(default = "d_drag_rate")]
    pub rate: crate::simulation::drag_step::DragRate,
    /// With the integrated coupling, the gas acceleration at a grain its
    /// step's opening assumes, which sets the drift of the step's mean:
    /// `last_step` (default: the change of the gas velocity at the grain
    /// over its last step; issue 31) or `neighbours` (the neighbours' mean
    /// acceleration, the default until RESULTS_VERSION 8). Written only
    /// when not the default, so run ids name it only where a config does.
    #[serde(default, skip_serializing_if = "is_last_step")]
    pub gas_acceleration: crate::simulation::drag_step::GasAcceleration,
}

fn is_last_step(g: &crate::simulation::drag_step::GasAcceleration) -> bool {
    *g == crate::simulation::drag_step::GasAcceleration::LastStep
}

fn d_drag_rate() -> crate::simulation::drag_step::DragRate {
    crate::simulation::drag_step::DragRate::Law
}

fn d_gas_velocity() -> crate::simulation::drag_step::GasVelocityAtGrain {
    crate::simulation::drag_step::GasVelocityAtGrain::KernelWeighted
}

impl DragConfig {
    /// The coupling, resolved: as given, or by back-reaction.
    pub fn coupling(&self) -> crate::simulation::drag_step::DragCoupling {
        use crate::simulation::drag_step::DragCoupling;
        self.coupling.unwrap_or(if self.back_reaction {
            DragCoupling::OperatorSplit
        } else {
            DragCoupling::Integrated
        })
    }
}

fn d_drag_kernel() -> crate::simulation::drag_step::DragKernel {
    crate::simulation::drag_step::DragKernel::GasH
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
    /// The acceleration, e.g. `[0 code, 0 code, -1e-2 code]`.
    #[serde(with = "quantity::acceleration3_code")]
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
    /// Which grains a grain's density and h count: `all_dust` (default:
    /// every grain, the paper's one species) or `per_species` (its own
    /// species only, one fluid per grain size, as multigrain runs need:
    /// several species laid at one site would otherwise set each other's h).
    #[serde(
        default,
        skip_serializing_if = "crate::simulation::DustDensity::is_all_dust"
    )]
    pub dust_density: crate::simulation::DustDensity,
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
