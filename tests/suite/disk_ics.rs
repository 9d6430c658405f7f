//! The paper's disk at t = 0: Sigma ∝ r^-3/2 (fitted slope between 5 and 250
//! AU within 0.05 of -1.5) and the vertical rms height within 5% of
//! H = c_s / Omega_K in every radial bin; the sampling is reproducible.
use crate::common::{experiment, tol};
use dustsph::analysis;
use dustsph::runner;

#[test]
fn paper_disk_initial_conditions_follow_sigma_and_h() {
    let e = experiment("experiments/paper/disk_lowres_relax.yaml");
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
