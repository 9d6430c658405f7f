//! The analytic references of the audit (src/analytic/disk_model.rs,
//! settling.rs, drift.rs) against independent values: a hand calculation
//! in cgs (python, written out below), numerical quadrature, a Runge-Kutta
//! integration of the equation of motion, and known limits.
use crate::common::tol;
use dustsph::analytic::disk_model::{self as dm, PowerLawDisk};
use dustsph::analytic::{drift, settling};

const AU: f64 = 1.495_978_707e13;
const GM_SUN: f64 = 1.327_124_4e26;

fn paper_disk() -> PowerLawDisk {
    let msun = GM_SUN / dm::G;
    let v_k100 = (GM_SUN / (100.0 * AU)).sqrt();
    PowerLawDisk {
        star_mass: msun,
        disk_mass: 0.01 * msun,
        r_in: 0.5 * AU,
        r_out: 300.0 * AU,
        p: 1.5,
        c0: 0.1 * v_k100,
        q: 0.375,
        r0: 100.0 * AU,
    }
}

/// Hand calculation (python, cgs):
/// Sigma_0 = M / (2 pi r0^1.5 2 (sqrt(r_out) - sqrt(r_in))) = 0.425585 g/cm^2;
/// H = 0.1 r0; rho_0 = Sigma_0 / (sqrt(2 pi) H) = 1.134936e-15 g/cm^3;
/// c_s = 0.1 v_K = 2.97847e4 cm/s; t_s(1 mm, 1 g/cm^3) = 2.958255e9 s =
/// 93.74 yr; Omega t_s = 0.58898; the St = 1 size 0.169784 cm.
#[test]
fn epstein_stopping_time_of_1mm_at_100_au_matches_the_hand_calculation() {
    let d = paper_disk();
    let r = 100.0 * AU;
    let t = tol("analytic_hand_calculation");
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(d.sigma0(), 0.425_585_347) < t, "{}", d.sigma0());
    assert!(rel(d.rho(r, 0.0), 1.134_935_865e-15) < t);
    let ts = dm::t_epstein(0.1, 1.0, d.rho(r, 0.0), d.sound_speed(r));
    assert!(rel(ts, 2.958_254_736e9) < t, "{ts}");
    assert!(rel(d.omega(r) * ts, 0.588_983_688) < t);
    let s1 = dm::size_stokes_one(d.rho(r, 0.0), d.sound_speed(r), 1.0, d.omega(r));
    assert!(rel(s1, 0.169_783_989) < t, "{s1}");
    // lambda = 2 m_H / (rho sigma) = 33.4707 cm at 5e-11 g/cm^3, sigma 2e-15
    assert!(rel(dm::mean_free_path(5e-11, 2.0, 2e-15), 33.470_652) < t);
}

#[test]
fn surface_density_integrates_to_the_disk_mass() {
    // Simpson in ln r, independent of the closed-form normalisation
    let d = paper_disk();
    let n = 20_000;
    let (a, b) = (d.r_in.ln(), d.r_out.ln());
    let hstep = (b - a) / n as f64;
    let f = |u: f64| {
        let r = u.exp();
        2.0 * std::f64::consts::PI * r * d.sigma(r) * r
    };
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += f(a + k as f64 * hstep) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    let m = s * hstep / 3.0;
    assert!(
        (m / d.disk_mass - 1.0).abs() < tol("analytic_quadrature"),
        "{m}"
    );
}

#[test]
fn epstein_and_stokes_agree_at_nine_quarter_lambda() {
    let (rho, cs, rho_s) = (1e-12, 3e4, 1.0);
    let lambda = dm::mean_free_path(rho, 2.0, 2e-15);
    let s = 2.25 * lambda;
    let e = dm::t_epstein(s, rho_s, rho, cs);
    let k = dm::t_stokes(s, rho_s, rho, cs, lambda);
    assert!(
        (e / k - 1.0).abs() < tol("analytic_hand_calculation"),
        "{e} {k}"
    );
    assert!(dm::t_stop(0.5 * s, rho_s, rho, cs, lambda).1);
    assert!(!dm::t_stop(2.0 * s, rho_s, rho, cs, lambda).1);
}

/// RK4 of z'' = -Omega^2 z - z'/t_s from rest.
fn rk4_height(t_end: f64, z0: f64, omega: f64, ts: f64) -> (f64, f64) {
    let n = 200_000;
    let dt = t_end / n as f64;
    let acc = |z: f64, v: f64| -omega * omega * z - v / ts;
    let (mut z, mut v) = (z0, 0.0);
    for _ in 0..n {
        let (k1z, k1v) = (v, acc(z, v));
        let (k2z, k2v) = (
            v + 0.5 * dt * k1v,
            acc(z + 0.5 * dt * k1z, v + 0.5 * dt * k1v),
        );
        let (k3z, k3v) = (
            v + 0.5 * dt * k2v,
            acc(z + 0.5 * dt * k2z, v + 0.5 * dt * k2v),
        );
        let (k4z, k4v) = (v + dt * k3v, acc(z + dt * k3z, v + dt * k3v));
        z += dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    (z, v)
}

#[test]
fn settling_solution_matches_a_runge_kutta_integration_for_both_regimes() {
    let omega = 1.0;
    // mu = 0.5 (damped oscillation, the 1-10 cm regime), 1.9, 2.1, 5 (over-damped)
    for mu in [0.5, 1.9, 2.1, 5.0, 40.0] {
        let ts = 1.0 / (omega * mu);
        for t in [0.7, 3.0, 9.0] {
            let exact = settling::height(t, 1.0, omega, ts);
            let (z, _) = rk4_height(t, 1.0, omega, ts);
            assert!(
                (exact - z).abs() < tol("analytic_ode"),
                "mu {mu} t {t}: {exact} vs {z}"
            );
        }
    }
}

#[test]
fn terminal_velocity_is_the_late_time_limit_for_large_mu() {
    // z'/z -> -Omega^2 t_s (1 + O(mu^-2)) once the transient has died
    let (omega, mu) = (1.0, 100.0);
    let ts = settling::mu(omega, 1.0) / mu;
    let (z, v) = rk4_height(5.0, 1.0, omega, ts);
    let want = settling::terminal_vz(z, omega, ts);
    assert!((v / want - 1.0).abs() < 2.0 / (mu * mu), "{v} vs {want}");
}

#[test]
fn radial_drift_peaks_at_stokes_one_at_eta_v_kepler() {
    let d = paper_disk();
    let r = 100.0 * AU;
    // eta = (1/2) (H/r)^2 * 3.375 = 0.016875 at 100 AU (H/r = 0.1)
    let eta = d.eta(r);
    assert!(
        (eta / 0.016_875 - 1.0).abs() < tol("analytic_hand_calculation"),
        "{eta}"
    );
    let vk = d.v_kepler(r);
    assert!((drift::v_drift(1.0, eta, vk) / (-eta * vk) - 1.0).abs() < 1e-15);
    // small St: -2 eta v_K St; the maximum over St is at 1
    let small = drift::v_drift(1e-4, eta, vk) / (-2.0 * eta * vk * 1e-4);
    assert!((small - 1.0).abs() < 1e-7);
    for st in [0.3, 0.9, 1.1, 3.0] {
        assert!(drift::v_drift(st, eta, vk).abs() < eta * vk);
    }
    // of the paper's sizes, the one nearest St = 1 at 100 AU is 1 mm
    let sizes = [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 1e-3, 1e-4];
    let st = |s: f64| d.omega(r) * dm::t_epstein(s, 1.0, d.rho(r, 0.0), d.sound_speed(r));
    assert_eq!(drift::fastest(&sizes, st), Some(0.1));
}
