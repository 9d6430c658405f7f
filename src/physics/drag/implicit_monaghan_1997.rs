//! Monaghan (1997) implicit pairwise drag (paper Appendix A, eqs. A.11-A.16).
//!
//! For one pair with `u = v_ij . r_ij`, the backward-Euler relative velocity
//! is `u' = u / (1 + dt (m_i + m_j) s r^2)` and the kicks are
//! `dv_i = -dt m_j s u' r`, `dv_j = +dt m_i s u' r`: the pair's momentum is
//! conserved exactly and |u'| < |u| for any dt (unconditionally stable).
//! Without back-reaction only the dust is kicked; the denominator is
//! `(m_i + m_j)` as eq. A.16 prints it, or `m_j` (the consistent one-way
//! solution), see [`OneWayDenominator`].

use super::{OneWayDenominator, PairKick, PairScheme, PairState};
use crate::particles::Vec3;

/// The scheme of Monaghan (1997).
#[derive(Debug, Clone, Copy)]
pub struct ImplicitMonaghan1997;

impl PairScheme for ImplicitMonaghan1997 {
    #[inline]
    fn update(
        st: &PairState,
        dt: f64,
        back_reaction: bool,
        one_way: OneWayDenominator,
    ) -> PairKick {
        let u = (st.v_dust - st.v_gas).dot(&st.r);
        let r2 = st.r.norm_squared();
        let m_sum = if back_reaction || one_way == OneWayDenominator::Paper {
            st.m_dust + st.m_gas
        } else {
            st.m_gas
        };
        let u_new = u / (1.0 + dt * m_sum * st.s * r2);
        let dv_dust = -st.r * (dt * st.m_gas * st.s * u_new);
        let dv_gas = if back_reaction {
            st.r * (dt * st.m_dust * st.s * u_new)
        } else {
            Vec3::zeros()
        };
        PairKick { dv_dust, dv_gas }
    }
}
