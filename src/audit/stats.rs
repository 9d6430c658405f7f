//! The audit's estimators: medians, slopes through the origin (least
//! squares and least absolute deviations) and a deterministic bootstrap.
//! Pure functions of their samples; the seed is fixed, so an audit is
//! reproducible bit for bit.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub use crate::analysis::median;

/// Weighted median of `(value, weight)`: the smallest value at which the
/// cumulative weight reaches half the total (NaN when the weights vanish).
pub fn weighted_median(mut vw: Vec<(f64, f64)>) -> f64 {
    vw.retain(|(v, w)| v.is_finite() && w.is_finite() && *w > 0.0);
    let total: f64 = vw.iter().map(|x| x.1).sum();
    if vw.is_empty() || total <= 0.0 {
        return f64::NAN;
    }
    vw.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut acc = 0.0;
    for (v, w) in &vw {
        acc += w;
        if acc >= 0.5 * total {
            return *v;
        }
    }
    vw[vw.len() - 1].0
}

/// Least-squares slope through the origin of y on x with its 95%
/// confidence half-width (Student t, n - 1 degrees of freedom).
pub fn slope_through_origin(x: &[f64], y: &[f64]) -> (f64, f64) {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    let n = x.len();
    if n < 3 {
        return (f64::NAN, f64::NAN);
    }
    let sxx: f64 = x.iter().map(|a| a * a).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| a * b).sum();
    let b = sxy / sxx;
    let rss: f64 = x.iter().zip(y).map(|(a, c)| (c - b * a).powi(2)).sum();
    let se = (rss / (n as f64 - 1.0) / sxx).sqrt();
    let t = StudentsT::new(0.0, 1.0, n as f64 - 1.0)
        .map(|d| d.inverse_cdf(0.975))
        .unwrap_or(2.0);
    (b, t * se)
}

/// Least-absolute-deviations slope through the origin: the b minimising
/// `sum |y_i - b x_i|`, which is the median of `y_i / x_i` weighted by
/// `|x_i|`. Robust to outliers in y (the gas's velocity noise, a grain
/// on an eccentric orbit); NaN without a nonzero x.
pub fn lad_slope(x: &[f64], y: &[f64]) -> f64 {
    weighted_median(
        x.iter()
            .zip(y)
            .filter(|(a, _)| **a != 0.0)
            .map(|(a, b)| (b / a, a.abs()))
            .collect(),
    )
}

/// A bootstrap seed for a check `tag` on a sample named by `x` (a grain
/// size): the same data give the same interval in every study that holds
/// them, whatever their order.
pub fn seed_for(tag: u64, x: f64) -> u64 {
    tag.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ x.to_bits()
}

/// Bootstrap resamples of an estimator: the sample indices drawn with
/// replacement `reps` times from a generator seeded with `seed`.
/// Returns the (2.5, 97.5) percentiles of the estimates.
pub fn bootstrap_interval(
    n: usize,
    reps: usize,
    seed: u64,
    est: impl Fn(&[usize]) -> f64,
) -> (f64, f64) {
    if n < 3 {
        return (f64::NAN, f64::NAN);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut vals = Vec::with_capacity(reps);
    let mut idx = vec![0usize; n];
    for _ in 0..reps {
        for k in idx.iter_mut() {
            *k = rng.random_range(0..n);
        }
        let v = est(&idx);
        if v.is_finite() {
            vals.push(v);
        }
    }
    if vals.len() < reps / 2 {
        return (f64::NAN, f64::NAN);
    }
    vals.sort_by(f64::total_cmp);
    let q = |p: f64| vals[((p * (vals.len() - 1) as f64).round() as usize).min(vals.len() - 1)];
    (q(0.025), q(0.975))
}

/// [`lad_slope`] with its bootstrap 95% interval (`reps` resamples of the
/// points).
pub fn lad_slope_interval(x: &[f64], y: &[f64], reps: usize, seed: u64) -> (f64, f64, f64) {
    let b = lad_slope(x, y);
    let (lo, hi) = bootstrap_interval(x.len(), reps, seed, |ix| {
        let xs: Vec<f64> = ix.iter().map(|&i| x[i]).collect();
        let ys: Vec<f64> = ix.iter().map(|&i| y[i]).collect();
        lad_slope(&xs, &ys)
    });
    (b, lo, hi)
}

/// The median of `v` with its bootstrap standard error (the half-width of
/// the central 68% of `reps` resampled medians).
pub fn median_with_error(v: &[f64], reps: usize, seed: u64) -> (f64, f64) {
    let m = median(v.to_vec());
    if v.len() < 3 {
        return (m, f64::NAN);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut meds = Vec::with_capacity(reps);
    let mut s = vec![0.0; v.len()];
    for _ in 0..reps {
        for x in s.iter_mut() {
            *x = v[rng.random_range(0..v.len())];
        }
        meds.push(median(s.clone()));
    }
    meds.sort_by(f64::total_cmp);
    let q = |p: f64| meds[((p * (meds.len() - 1) as f64).round() as usize).min(meds.len() - 1)];
    (m, 0.5 * (q(0.84) - q(0.16)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lad_slope_recovers_a_line_through_outliers() {
        let x: Vec<f64> = (1..=101).map(|i| i as f64 * 0.1 - 5.05).collect();
        let mut y: Vec<f64> = x.iter().map(|a| 0.7 * a).collect();
        // a fifth of the points thrown far off: least squares moves, LAD not
        for k in (0..y.len()).step_by(5) {
            y[k] += 50.0 * x[k].signum();
        }
        assert!((lad_slope(&x, &y) - 0.7).abs() < 1e-12);
        let (b_ls, _) = slope_through_origin(&x, &y);
        assert!((b_ls - 0.7).abs() > 0.1);
    }

    #[test]
    fn bootstrap_interval_covers_the_slope_and_is_reproducible() {
        let x: Vec<f64> = (0..400).map(|i| ((i * 37) % 101) as f64 - 50.0).collect();
        let y: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, a)| 2.0 * a + (((i * 53) % 17) as f64 - 8.0))
            .collect();
        let (b, lo, hi) = lad_slope_interval(&x, &y, 200, 7);
        assert!(lo <= b && b <= hi && lo < 2.0 && hi > 2.0, "{lo} {b} {hi}");
        assert_eq!(lad_slope_interval(&x, &y, 200, 7), (b, lo, hi));
    }

    #[test]
    fn weighted_median_picks_the_half_weight_point() {
        assert_eq!(
            weighted_median(vec![(1.0, 1.0), (2.0, 1.0), (3.0, 5.0)]),
            3.0
        );
        assert_eq!(median(vec![3.0, 1.0, 2.0, f64::NAN]), 2.0);
    }
}
