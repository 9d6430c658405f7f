//! The cubic spline (M4) kernel of Monaghan & Lattanzio (1985).
//!
//! `f(q) = 1 - 3/2 q^2 + 3/4 q^3` for `0 <= q < 1`, `1/4 (2 - q)^3` for
//! `1 <= q < 2`, zero beyond; normalised in 3D by `1/pi`. Support radius 2h.

use super::Kernel;

/// The M4 cubic spline.
#[derive(Debug, Clone, Copy, Default)]
pub struct CubicSpline;

impl Kernel for CubicSpline {
    const SUPPORT_Q: f64 = 2.0;
    const NORM_3D: f64 = std::f64::consts::FRAC_1_PI;

    // Both pieces are evaluated and one is selected, without a branch: in
    // a neighbour loop q < 1 is a coin toss, and a mispredicted branch
    // costs more than the few flops of the other piece.
    #[inline]
    fn f(q: f64) -> f64 {
        let inner = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
        let t = (2.0 - q).max(0.0);
        let outer = 0.25 * t * t * t;
        if q < 1.0 {
            inner
        } else {
            outer
        }
    }

    #[inline]
    fn df_dq(q: f64) -> f64 {
        let inner = -3.0 * q + 2.25 * q * q;
        let t = (2.0 - q).max(0.0);
        let outer = -0.75 * t * t;
        if q < 1.0 {
            inner
        } else {
            outer
        }
    }
}
