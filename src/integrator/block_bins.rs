//! The bins of hierarchical block timesteps: pure functions of the steps
//! the particles want (the cycle's length, the power-of-two bin of a step)
//! and the parameters that bound them. The cycles themselves, which move the
//! particles, are `simulation::block`'s.

/// Parameters of the block timesteps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockParams {
    /// Most bins below the cycle: the shortest step is `T / 2^max_levels`.
    pub max_levels: u8,
    /// A gas particle's bin may be at most this many bins coarser than any
    /// neighbour's (2: steps within a factor of 4).
    pub limiter_bins: u8,
    /// The same for a dust particle (0: no coarser than any neighbour).
    pub dust_limiter_bins: u8,
    /// Rebuild the tree when the tree candidates per neighbour-list entry
    /// exceed this factor times their value after the last rebuild.
    pub rebuild_degradation: f64,
}

impl Default for BlockParams {
    fn default() -> Self {
        BlockParams {
            max_levels: 30,
            limiter_bins: 2,
            dust_limiter_bins: 0,
            rebuild_degradation: 1.5,
        }
    }
}

/// The cycle length after a synchronised force evaluation: the longest step
/// any particle wants, but no more than `dt_max` and no more than
/// `2^max_levels` of the shortest.
pub fn cycle_length(dt_wanted: &[f64], dt_max: f64, bp: BlockParams) -> f64 {
    let finite = dt_wanted.iter().copied().filter(|d| d.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, 0.0f64), |(lo, hi), d| {
        (lo.min(d), hi.max(d))
    });
    if !lo.is_finite() {
        return dt_max;
    }
    hi.min(dt_max).min(lo * 2f64.powi(bp.max_levels as i32))
}

/// The coarsest bin whose step `T / 2^k` does not exceed `dt` (at most
/// `levels`).
pub fn bin_for(dt: f64, t_cycle: f64, levels: u8) -> u8 {
    if dt >= t_cycle || dt.is_nan() {
        return 0;
    }
    let mut k = (t_cycle / dt).log2().ceil().max(0.0) as u32;
    // guard the rounding of log2 at exact powers of two
    while k > 0 && t_cycle / 2f64.powi(k as i32 - 1) <= dt {
        k -= 1;
    }
    while k < levels as u32 && t_cycle / 2f64.powi(k as i32) > dt {
        k += 1;
    }
    k.min(levels as u32) as u8
}
