//! Smoothing kernels.
//!
//! A kernel is written as `W(r, h) = C_norm / h^3 * f(q)` with `q = r / h`, so
//! that every kernel provides its dimensionless shape `f(q)`, its derivative
//! `f'(q)` and the 3D normalisation `C_norm`. The support radius is
//! `support_q * h` (2h for the cubic spline).
//!
//! Parameters: `r` and `h` in code units (lengths); `W` has units length^-3.

mod cubic;

pub use cubic::CubicSpline;

/// A 3D SPH smoothing kernel with compact support.
pub trait Kernel: Sync + Send {
    /// Support radius in units of h (2 for the cubic spline).
    const SUPPORT_Q: f64;
    /// 3D normalisation constant `C_norm` in `W = C_norm / h^3 f(q)`.
    const NORM_3D: f64;
    /// Dimensionless shape `f(q)`; zero for `q >= SUPPORT_Q`.
    fn f(q: f64) -> f64;
    /// Derivative `df/dq`.
    fn df_dq(q: f64) -> f64;

    /// `W(r, h)` in 3D.
    #[inline]
    fn w(r: f64, h: f64) -> f64 {
        let hinv = 1.0 / h;
        Self::NORM_3D * hinv * hinv * hinv * Self::f(r * hinv)
    }

    /// `dW/dr (r, h)` in 3D.
    #[inline]
    fn dw_dr(r: f64, h: f64) -> f64 {
        let hinv = 1.0 / h;
        Self::NORM_3D * hinv * hinv * hinv * hinv * Self::df_dq(r * hinv)
    }

    /// `dW/dh (r, h)` at fixed r, in 3D: `-C/h^4 (3 f + q f')`.
    #[inline]
    fn dw_dh(r: f64, h: f64) -> f64 {
        let hinv = 1.0 / h;
        let q = r * hinv;
        -Self::NORM_3D * hinv * hinv * hinv * hinv * (3.0 * Self::f(q) + q * Self::df_dq(q))
    }

    /// `W` given `1/h` (for loops that hold h fixed: no division per pair).
    #[inline(always)]
    fn w_hinv(r: f64, hinv: f64) -> f64 {
        Self::NORM_3D * hinv * hinv * hinv * Self::f(r * hinv)
    }

    /// `dW/dr` given `1/h`.
    #[inline(always)]
    fn dw_dr_hinv(r: f64, hinv: f64) -> f64 {
        let h2 = hinv * hinv;
        Self::NORM_3D * h2 * h2 * Self::df_dq(r * hinv)
    }

    /// `dW/dh` given `1/h`.
    #[inline(always)]
    fn dw_dh_hinv(r: f64, hinv: f64) -> f64 {
        let q = r * hinv;
        let h2 = hinv * hinv;
        -Self::NORM_3D * h2 * h2 * (3.0 * Self::f(q) + q * Self::df_dq(q))
    }

    /// Support radius `SUPPORT_Q * h`.
    #[inline]
    fn support_radius(h: f64) -> f64 {
        Self::SUPPORT_Q * h
    }
}
