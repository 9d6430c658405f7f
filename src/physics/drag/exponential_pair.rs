//! Exact exponential decay of each pair's relative velocity along r_ij
//! (the pairwise analytic scheme of Loren-Aguilar & Bate 2014, for a linear
//! drag law).
//!
//! With the pair's positions fixed, `du/dt = -(m_i + m_j) s r^2 u` has the
//! solution `u(dt) = u exp(-x)`, `x = dt (m_i + m_j) s r^2`; the kicks split
//! `u - u(dt)` in inverse proportion to the masses, so the pair's momentum is
//! conserved. Without back-reaction `x = dt m_j s r^2` and only the dust
//! moves (the one-way denominator reading does not apply: the exact
//! solution has no denominator).

use super::{OneWayDenominator, PairKick, PairScheme, PairState};
use crate::particles::Vec3;

/// The exponential pair scheme.
#[derive(Debug, Clone, Copy)]
pub struct ExponentialPair;

impl PairScheme for ExponentialPair {
    #[inline]
    fn update(
        st: &PairState,
        dt: f64,
        back_reaction: bool,
        _one_way: OneWayDenominator,
    ) -> PairKick {
        let u = (st.v_dust - st.v_gas).dot(&st.r);
        let m_sum = if back_reaction {
            st.m_dust + st.m_gas
        } else {
            st.m_gas
        };
        // (1 - e^-x) / r^2 = dt m_sum s (1 - e^-x)/x: finite as r -> 0
        let x = dt * m_sum * st.s * st.r.norm_squared();
        let f = if x > 1e-12 {
            -(-x).exp_m1() / x
        } else {
            1.0 - 0.5 * x
        };
        let du_per_r2 = dt * m_sum * st.s * u * f; // (u - u') / r^2
        let dv_dust = -st.r * (du_per_r2 * st.m_gas / m_sum);
        let dv_gas = if back_reaction {
            st.r * (du_per_r2 * st.m_dust / m_sum)
        } else {
            Vec3::zeros()
        };
        PairKick { dv_dust, dv_gas }
    }
}
