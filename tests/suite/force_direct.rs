//! The engine's force pass against a direct O(N^2) summation written out
//! here independently: P_i/(Omega_i rho_i^2) grad W(h_i) + the same for j,
//! plus Monaghan (1992) viscosity with pair-mean h, c and rho.
use crate::common::{experiment, tol};
use dustsph::config::SetupConfig;
use dustsph::runner;
use std::f64::consts::PI;

fn dwdr(r: f64, h: f64) -> f64 {
    let q = r / h;
    let f = if q < 1.0 {
        -3.0 * q + 2.25 * q * q
    } else if q < 2.0 {
        -0.75 * (2.0 - q) * (2.0 - q)
    } else {
        0.0
    };
    f / (PI * h.powi(4))
}

#[test]
fn force_pass_matches_direct_summation_with_viscosity() {
    let mut e = experiment("experiments/verification/soundwave.yaml");
    if let SetupConfig::SoundWave {
        cells_per_wavelength,
        amplitude,
        ..
    } = &mut e.setup
    {
        *cells_per_wavelength = 16;
        *amplitude = 0.05;
    }
    e.physics.viscosity.alpha = 1.0;
    e.physics.viscosity.beta = 2.0;
    let sim = runner::build(&e).unwrap();
    let p = &sim.particles;
    let c = 1.0;
    let mut worst: f64 = 0.0;
    for i in (0..p.len()).step_by(7) {
        let mut a = [0.0; 3];
        for j in 0..p.len() {
            if i == j {
                continue;
            }
            let d = sim.domain.min_image(p.pos[i] - p.pos[j]);
            let r = d.norm();
            let (hi, hj) = (p.h[i], p.h[j]);
            if r >= 2.0 * hi.max(hj) {
                continue;
            }
            let pi_ = c * c / (p.omega[i] * p.rho[i]);
            let pj_ = c * c / (p.omega[j] * p.rho[j]);
            let mut s = -p.mass[j] * (pi_ * dwdr(r, hi) + pj_ * dwdr(r, hj));
            let vdotr = (p.vel[i] - p.vel[j]).dot(&d);
            if vdotr < 0.0 {
                let hm = 0.5 * (hi + hj);
                let mu = hm * vdotr / (r * r + 0.01 * hm * hm);
                let (alpha, beta) = (1.0, 2.0);
                let visc = (-alpha * c * mu + beta * mu * mu) / (0.5 * (p.rho[i] + p.rho[j]));
                s -= p.mass[j] * visc * 0.5 * (dwdr(r, hi) + dwdr(r, hj));
            }
            for k in 0..3 {
                a[k] += s * d[k] / r;
            }
        }
        let scale = 2.0 * PI * 0.05; // the wave's acceleration amplitude c^2 A k
        for (k, ak) in a.iter().enumerate() {
            worst = worst.max((ak - p.acc_hydro[i][k]).abs() / scale);
        }
    }
    eprintln!("force vs direct sum: worst difference {worst:.3e} of the wave's acceleration");
    assert!(worst < tol("force_direct_sum"), "worst {worst}");
}
