//! Code units: mass 1 Msun, length 100 AU, G = 1.
//!
//! The time unit follows: `t_unit = sqrt(L^3 / (G M)) = 1000 / (2 pi) yr`
//! to the precision of the constants below (one orbit at 100 AU is 2 pi
//! time units = 1000 yr). Constants: IAU 2012 (au), IAU 2015 nominal solar
//! GM, CODATA 2018 G, Julian year.

/// Gravitational constant, cm^3 g^-1 s^-2 (CODATA 2018).
pub const G_CGS: f64 = 6.674_30e-8;
/// Nominal solar mass parameter G Msun, cm^3 s^-2 (IAU 2015 B3).
pub const GM_SUN_CGS: f64 = 1.327_124_4e26;
/// Solar mass, g (G Msun / G).
pub const MSUN_G: f64 = GM_SUN_CGS / G_CGS;
/// Astronomical unit, cm (IAU 2012 B2, exact).
pub const AU_CM: f64 = 1.495_978_707e13;
/// Julian year, s.
pub const YEAR_S: f64 = 365.25 * 86_400.0;
/// Hydrogen atom mass, g.
pub const M_H_G: f64 = 1.673_532_6e-24;

/// Code length unit in cm (100 AU).
pub const LENGTH_CM: f64 = 100.0 * AU_CM;
/// Code mass unit in g (1 Msun).
pub const MASS_G: f64 = MSUN_G;

/// Code time unit in s, from G = 1.
pub fn time_s() -> f64 {
    (LENGTH_CM.powi(3) / GM_SUN_CGS).sqrt()
}
/// Code time unit in years.
pub fn time_yr() -> f64 {
    time_s() / YEAR_S
}
/// Code velocity unit in cm/s.
pub fn velocity_cm_s() -> f64 {
    LENGTH_CM / time_s()
}
/// Code density unit in g/cm^3.
pub fn density_g_cm3() -> f64 {
    MASS_G / LENGTH_CM.powi(3)
}
/// Convert years to code time.
pub fn years_to_code(t_yr: f64) -> f64 {
    t_yr / time_yr()
}
/// Convert code time to years.
pub fn code_to_years(t: f64) -> f64 {
    t * time_yr()
}
/// Code velocity unit in AU/yr.
pub fn velocity_au_yr() -> f64 {
    100.0 / time_yr()
}
/// Convert code length to AU.
pub fn code_to_au(r: f64) -> f64 {
    r * 100.0
}
/// Convert cm to code length.
pub fn cm_to_code(x_cm: f64) -> f64 {
    x_cm / LENGTH_CM
}
/// Convert g/cm^3 to code density.
pub fn g_cm3_to_code(rho: f64) -> f64 {
    rho / density_g_cm3()
}
/// Convert AU to code length.
pub fn au_to_code(r_au: f64) -> f64 {
    r_au / 100.0
}

/// `1 mm`, `10 cm`, `100 um`: a grain size in the largest unit that keeps
/// the number >= 1.
pub fn grain_label(size_code: f64) -> String {
    let cm = size_code * crate::units::LENGTH_CM;
    let (v, u) = if cm >= 100.0 {
        (cm / 100.0, "m")
    } else if cm >= 1.0 {
        (cm, "cm")
    } else if cm >= 0.1 {
        (cm * 10.0, "mm")
    } else {
        (cm * 1e4, "um")
    };
    let v: f64 = format!("{v:.6e}").parse().unwrap_or(v);
    format!("{v} {u}")
}
