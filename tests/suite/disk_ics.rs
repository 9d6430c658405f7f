//! The paper's disk at t = 0: Sigma ∝ r^-3/2 (fitted slope between 5 and 250
//! AU within 0.05 of -1.5) and the vertical rms height within 5% of
//! H = c_s / Omega_K in every radial bin; the sampling is reproducible.
use crate::common::tol;
use dustsph::analysis;
use dustsph::runner;

#[test]
fn paper_disk_initial_conditions_follow_sigma_and_h() {
    let e = crate::common::paper_relax();
    let disk = runner::disk_of(&e).unwrap();
    let ic = runner::initial_conditions(&e);
    let p = &ic.particles;
    let r: Vec<f64> = p
        .pos
        .iter()
        .map(|x| (x[0] * x[0] + x[1] * x[1]).sqrt())
        .collect();
    let z: Vec<f64> = p.pos.iter().map(|x| x[2]).collect();
    let prof = analysis::radial_profile(&r, &z, &p.mass, 0.05, 2.5, 10);
    // heights in units of each particle's own H(R), so that the bin's spread
    // in R (H ∝ R^1.125 varies by 55% across a bin) does not bias the rms
    let zh: Vec<f64> = r
        .iter()
        .zip(&z)
        .map(|(&ri, &zi)| zi / disk.scale_height(ri))
        .collect();
    let prof_h = analysis::radial_profile(&r, &zh, &p.mass, 0.05, 2.5, 10);
    let lx: Vec<f64> = prof.radius.iter().map(|x| x.ln()).collect();
    let ly: Vec<f64> = prof.sigma.iter().map(|x| x.ln()).collect();
    let (slope, _) = analysis::linear_fit(&lx, &ly);
    eprintln!("Sigma slope 5-250 AU: {slope:.4} (expected -1.5)");
    assert!(
        (slope + 1.5).abs() < tol("disk_sigma_slope"),
        "slope {slope}"
    );
    for k in 0..prof.radius.len() {
        let ratio = prof_h.rms_height[k];
        eprintln!(
            "R = {:.1} AU ({} particles): rms z / (c_s/Omega) = {ratio:.4}",
            prof.radius[k] * 100.0,
            prof.count[k]
        );
        assert!(
            (ratio - 1.0).abs() < tol("disk_scale_height"),
            "bin {k}: {ratio}"
        );
    }
    // reproducible: the same seed gives the same particles
    let again = runner::initial_conditions(&e);
    assert!(again.particles.pos == p.pos && again.particles.vel == p.vel);
}

/// The quasi-random sampling (a Halton sequence in the cumulative mass
/// coordinates) follows the same profile with far less noise: the rms
/// deviation of the particle counts in 20 log annuli (5-250 AU) from the
/// exact Sigma is below a third of the random sampling's (which is ~the
/// Poisson 1/sqrt(N_bin)), and the heights keep rms z = H.
#[test]
fn quasi_random_disk_follows_sigma_with_less_noise() {
    use dustsph::config::SetupConfig;
    use dustsph::setup::disk::Sampling;
    let count_noise = |sampling: Sampling| -> (f64, f64) {
        let mut e = crate::common::paper_relax();
        if let SetupConfig::Disk { sampling: s, .. } = &mut e.setup {
            *s = sampling;
        }
        let disk = runner::disk_of(&e).unwrap();
        let p = runner::initial_conditions(&e).particles;
        let (lo, hi, nb) = (0.05f64, 2.5f64, 20);
        let edges: Vec<f64> = (0..=nb)
            .map(|k| lo * (hi / lo).powf(k as f64 / nb as f64))
            .collect();
        let mut count = vec![0.0; nb];
        let mut zh2 = 0.0;
        for x in &p.pos {
            let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
            zh2 += (x[2] / disk.scale_height(r)).powi(2);
            if let Some(k) = (0..nb).find(|&k| edges[k] <= r && r < edges[k + 1]) {
                count[k] += 1.0;
            }
        }
        // expected counts from the exact cumulative mass M(<R) ∝ R^(2 - p)
        let ex = 2.0 - 1.5;
        let (a, b) = (0.005f64.powf(ex), 3.0f64.powf(ex));
        let n = p.len() as f64;
        let rms: f64 = (0..nb)
            .map(|k| {
                let want = n * (edges[k + 1].powf(ex) - edges[k].powf(ex)) / (b - a);
                (count[k] / want - 1.0).powi(2)
            })
            .sum::<f64>()
            / nb as f64;
        (rms.sqrt(), (zh2 / n).sqrt())
    };
    let (noise_r, zr) = count_noise(Sampling::Random);
    let (noise_q, zq) = count_noise(Sampling::QuasiRandom);
    eprintln!("annulus counts, rms relative deviation: random {noise_r:.4}, quasi-random {noise_q:.4}; rms z/H {zr:.4}, {zq:.4}");
    assert!(
        noise_q < tol("disk_quasi_random_noise_ratio") * noise_r,
        "{noise_q} vs {noise_r}"
    );
    assert!((zq - 1.0).abs() < tol("disk_scale_height"), "{zq}");
}
