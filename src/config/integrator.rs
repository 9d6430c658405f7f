//! The `integrator:` section: end time or stage duration, timestep
//! factors, checkpoints and the choice of global or block timesteps.

use super::quantity;
use serde::{Deserialize, Serialize};

fn d_courant() -> f64 {
    0.3
}
fn d_force() -> f64 {
    0.25
}
fn d_star_dt() -> f64 {
    0.05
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
