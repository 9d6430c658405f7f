//! Radial drift of a grain through a pressure-supported gas disk
//! (Weidenschilling 1977; Nakagawa, Sekiya & Hayashi 1986, no
//! back-reaction): v_r = -2 eta v_K / (St + 1/St), St = Omega t_s. Its
//! magnitude peaks at St = 1, at eta v_K.

/// Radial drift velocity for Stokes number `st`, pressure support `eta`
/// and Keplerian speed `v_k`.
pub fn v_drift(st: f64, eta: f64, v_k: f64) -> f64 {
    -2.0 * eta * v_k / (st + 1.0 / st)
}

/// Of `sizes`, the one whose Stokes number `st_of(size)` gives the fastest
/// drift (closest to St = 1 in |ln St|).
pub fn fastest(sizes: &[f64], st_of: impl Fn(f64) -> f64) -> Option<f64> {
    sizes
        .iter()
        .copied()
        .min_by(|a, b| st_of(*a).ln().abs().total_cmp(&st_of(*b).ln().abs()))
}
