//! Measurements on simulation output: Fourier modes, fits, error norms.
//! Depends on the particle data, never on the integrator.

/// Least-squares straight line `y = a x + b`; returns `(a, b)`.
pub fn linear_fit(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    let a = sxy / sxx;
    (a, my - a * mx)
}

/// Complex Fourier coefficient `(1/N) sum_i f_i exp(-i k x_i)` as (re, im).
pub fn fourier_mode(x: &[f64], f: &[f64], k: f64) -> (f64, f64) {
    let n = x.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (xi, fi) in x.iter().zip(f) {
        re += fi * (k * xi).cos();
        im -= fi * (k * xi).sin();
    }
    (re / n, im / n)
}

/// Unwrap a sequence of phases (radians) so that successive values differ
/// by less than pi.
pub fn unwrap_phase(phases: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(phases.len());
    let mut offset = 0.0;
    for (i, &p) in phases.iter().enumerate() {
        if i > 0 {
            let prev = phases[i - 1];
            let d = p - prev;
            if d > std::f64::consts::PI {
                offset -= 2.0 * std::f64::consts::PI;
            } else if d < -std::f64::consts::PI {
                offset += 2.0 * std::f64::consts::PI;
            }
        }
        out.push(p + offset);
    }
    out
}

/// Mean absolute difference.
pub fn l1_error(values: &[f64], exact: &[f64]) -> f64 {
    values
        .iter()
        .zip(exact)
        .map(|(a, b)| (a - b).abs())
        .sum::<f64>()
        / values.len() as f64
}

/// Slope of log(err) against log(resolution): the convergence order.
pub fn convergence_order(resolutions: &[f64], errors: &[f64]) -> f64 {
    let lx: Vec<f64> = resolutions.iter().map(|r| r.ln()).collect();
    let ly: Vec<f64> = errors.iter().map(|e| e.ln()).collect();
    -linear_fit(&lx, &ly).0
}

/// Radial profile of a disk in logarithmic bins of cylindrical radius.
#[derive(Debug, Clone, PartialEq)]
pub struct RadialProfile {
    /// Mass-weighted mean radius of each bin.
    pub radius: Vec<f64>,
    /// Surface density: bin mass / annulus area.
    pub sigma: Vec<f64>,
    /// Mass-weighted rms height of each bin.
    pub rms_height: Vec<f64>,
    /// Particles per bin.
    pub count: Vec<usize>,
}

/// Bin particles (cylindrical radius `r`, height `z`, mass `m`) into `n`
/// logarithmic annuli between `r_lo` and `r_hi`.
pub fn radial_profile(
    r: &[f64],
    z: &[f64],
    m: &[f64],
    r_lo: f64,
    r_hi: f64,
    n: usize,
) -> RadialProfile {
    let (l0, l1) = (r_lo.ln(), r_hi.ln());
    let mut mass = vec![0.0; n];
    let mut mr = vec![0.0; n];
    let mut mz2 = vec![0.0; n];
    let mut count = vec![0usize; n];
    for i in 0..r.len() {
        if r[i] < r_lo || r[i] >= r_hi {
            continue;
        }
        let b = (((r[i].ln() - l0) / (l1 - l0)) * n as f64) as usize;
        let b = b.min(n - 1);
        mass[b] += m[i];
        mr[b] += m[i] * r[i];
        mz2[b] += m[i] * z[i] * z[i];
        count[b] += 1;
    }
    let edge = |k: usize| (l0 + (l1 - l0) * k as f64 / n as f64).exp();
    let mut out = RadialProfile {
        radius: vec![],
        sigma: vec![],
        rms_height: vec![],
        count: vec![],
    };
    for b in 0..n {
        if count[b] == 0 {
            continue;
        }
        let area = std::f64::consts::PI * (edge(b + 1).powi(2) - edge(b).powi(2));
        out.radius.push(mr[b] / mass[b]);
        out.sigma.push(mass[b] / area);
        out.rms_height.push((mz2[b] / mass[b]).sqrt());
        out.count.push(count[b]);
    }
    out
}

/// Median of a list, non-finite values dropped (NaN when none is left).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}
