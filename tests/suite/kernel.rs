//! The cubic spline: normalisation and derivatives.
use crate::common::tol;
use dustsph::kernel::{CubicSpline as C, Kernel};

#[test]
fn cubic_spline_integrates_to_one_in_3d() {
    for &h in &[1e-3, 0.37, 1.0, 250.0] {
        // composite Simpson on [0, 2h] with the break at q = 1 on a node
        let n = 20_000;
        let dr = 2.0 * h / n as f64;
        let f = |r: f64| 4.0 * std::f64::consts::PI * r * r * C::w(r, h);
        let mut s = f(0.0) + f(2.0 * h);
        for i in 1..n {
            s += f(i as f64 * dr) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        let integral = s * dr / 3.0;
        assert!(
            (integral - 1.0).abs() < tol("kernel_normalisation"),
            "h = {h}: integral {integral}"
        );
    }
}

#[test]
fn cubic_spline_derivatives_match_finite_differences() {
    let t = tol("kernel_derivative_fd");
    for &h in &[0.01, 1.0, 3.7] {
        let scale = C::dw_dr(h, h).abs();
        for k in 1..400 {
            let r = k as f64 * 2.0 * h / 400.0;
            let e = 1e-6 * h;
            let fd_r = (C::w(r + e, h) - C::w(r - e, h)) / (2.0 * e);
            let fd_h = (C::w(r, h + e) - C::w(r, h - e)) / (2.0 * e);
            assert!(
                (fd_r - C::dw_dr(r, h)).abs() < t * scale,
                "dW/dr at r/h={}",
                r / h
            );
            assert!(
                (fd_h - C::dw_dh(r, h)).abs() < t * scale * 3.0,
                "dW/dh at r/h={}",
                r / h
            );
        }
    }
}

#[test]
fn cubic_spline_vanishes_beyond_support_and_is_continuous_at_q1() {
    assert_eq!(C::w(2.0, 1.0), 0.0);
    assert_eq!(C::w(5.0, 1.0), 0.0);
    assert!((C::f(1.0 - 1e-12) - C::f(1.0)).abs() < 1e-11);
    assert!((C::df_dq(1.0 - 1e-12) - C::df_dq(1.0)).abs() < 1e-11);
}
