//! The code units (Msun, 100 AU, G = 1) against known constants.
use crate::common::tol;
use dustsph::units;
use std::f64::consts::PI;

#[test]
fn one_orbit_at_100_au_is_1000_years() {
    // Kepler: P = a^1.5 yr (a in AU, M = 1 Msun); the time unit is P(100 AU) / 2 pi.
    // The astronomical year of Kepler's law is the sidereal year, 365.25636 d;
    // the code uses the Julian year (365.25 d), so 2 pi t_unit = 1000 x 365.25636/365.25 yr.
    let period_yr = 2.0 * PI * units::time_yr();
    let sidereal_over_julian = 365.256_363 / 365.25;
    eprintln!("orbit at 100 AU = {period_yr:.4} Julian yr");
    assert!(
        (period_yr / (1000.0 * sidereal_over_julian) - 1.0).abs() < tol("units_known_constants")
    );
    assert!((units::years_to_code(1000.0) - 2.0 * PI / sidereal_over_julian).abs() < 1e-3);
}

#[test]
fn velocity_and_density_units_match_known_values() {
    // Earth's mean orbital speed 29.78 km/s at 1 AU; at 100 AU the Kepler speed
    // is 10x smaller and is the code velocity unit (v_K = sqrt(G M / r) = 1).
    let v = units::velocity_cm_s();
    assert!(
        (v / 2.978_5e5 - 1.0).abs() < tol("units_known_constants_4_digits"),
        "{v}"
    );
    // and 2 pi 100 AU per 1000 sidereal years in AU/yr
    let v_au_yr = 2.0 * PI * 100.0 / (1000.0 * 365.256_363 / 365.25);
    assert!((units::velocity_au_yr() / v_au_yr - 1.0).abs() < tol("units_known_constants"));
    // Msun / (100 AU)^3 = 1.989e33 g / (1.496e15 cm)^3 = 5.94e-13 g/cm^3
    let rho = units::density_g_cm3();
    assert!(
        (rho / (1.988_41e33 / 1.495_978_707e15f64.powi(3)) - 1.0).abs()
            < tol("units_known_constants_4_digits"),
        "{rho}"
    );
    assert!((units::MSUN_G / 1.988_41e33 - 1.0).abs() < tol("units_known_constants_4_digits"));
    // round trips
    assert!((units::code_to_au(units::au_to_code(37.0)) - 37.0).abs() < 1e-12);
    assert!((units::cm_to_code(units::LENGTH_CM) - 1.0).abs() < 1e-15);
    assert!((units::g_cm3_to_code(rho) - 1.0).abs() < 1e-15);
    assert!((units::code_to_years(units::years_to_code(8000.0)) - 8000.0).abs() < 1e-9);
}
