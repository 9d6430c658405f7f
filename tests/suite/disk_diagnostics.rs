//! The disk diagnostics measure about the star, from its own position and
//! velocity: gas on Kepler ellipses of eccentricity 0.1 that share one
//! periapsis direction, around a star displaced from the origin and moving,
//! gives |<e>| = 0.1 in every bin (each particle's Runge-Lenz vector is the
//! orbit's own), and circular orbits give |<e>| = 0 and no rotation lag;
//! the barycentre reset of the disk setup leaves the system at rest at the
//! origin.
use crate::common::{experiment, tol};
use dustsph::diagnostics::{disk_report, ORBIT_BINS_AU};
use dustsph::particles::{Particles, Phase, Vec3};
use dustsph::runner;
use dustsph::simulation::{AccretionAccount, Star};

/// A star at `xs` moving with `vs`; gas on orbits of eccentricity `e`
/// (periapsis along +x) at radii spread over every bin, at mean anomalies
/// spread over the orbit.
fn ellipses(e: f64, xs: Vec3, vs: Vec3) -> (Particles, Star) {
    let gm = 1.0;
    let mut p = Particles::default();
    for k in 0..600 {
        // semi-major axes 0.25-2.9 code units (25-290 AU)
        let a = 0.25 + 2.65 * (k as f64 + 0.5) / 600.0;
        let nu = 2.0 * std::f64::consts::PI * ((k * 37) % 600) as f64 / 600.0;
        let ell = a * (1.0 - e * e);
        let r = ell / (1.0 + e * nu.cos());
        let x = Vec3::new(r * nu.cos(), r * nu.sin(), 0.0);
        let f = (gm / ell).sqrt();
        let v = Vec3::new(-f * nu.sin(), f * (e + nu.cos()), 0.0);
        p.push(Phase::Gas, xs + x, vs + v, 1e-6, 0.01);
    }
    (p, live_star(xs, vs, gm))
}

/// A live star of mass `gm` at `xs` moving with `vs`.
fn live_star(xs: Vec3, vs: Vec3, gm: f64) -> Star {
    Star {
        pos: xs,
        vel: vs,
        mass: gm,
        accretion_radius: 0.004,
        fixed: false,
        accreted: AccretionAccount::default(),
        test_accreted: AccretionAccount::default(),
    }
}

#[test]
fn eccentricity_and_lag_are_measured_about_the_star() {
    let (xs, vs) = (Vec3::new(0.3, -0.2, 0.05), Vec3::new(0.02, 0.01, 0.0));
    let (p, star) = ellipses(0.1, xs, vs);
    let r = disk_report(&p, &star, 0.0);
    let (pc, sc) = ellipses(0.0, xs, vs);
    let rc = disk_report(&pc, &sc, 0.0);
    print!("{}{}", r.table(), rc.table());
    for (b, c) in r.bins.iter().zip(&rc.bins) {
        assert!(b.count > 10, "bin {:?}: {} particles", b.r_au, b.count);
        assert!(
            (b.eccentricity - 0.1).abs() < tol("disk_diagnostic_exact"),
            "bin {:?}: |<e>| = {}",
            b.r_au,
            b.eccentricity
        );
        assert!(c.eccentricity < tol("disk_diagnostic_exact"));
        assert!(c.lag_median.abs() < tol("disk_diagnostic_exact"));
    }
    assert_eq!(r.bins.len(), ORBIT_BINS_AU.len());
}

#[test]
fn the_disk_setup_puts_the_barycentre_at_rest_at_the_origin() {
    let mut e = experiment("experiments/paper/disk_relax_n2500.yaml");
    e.integrator.t_end = 0.0;
    let sim = runner::build(&e).unwrap();
    let star = sim.star.unwrap();
    let r = disk_report(&sim.particles, &star, 0.0);
    let m_tot = star.mass + sim.particles.mass.iter().sum::<f64>();
    println!(
        "barycentre {:?}, momentum {:?}, star at {:?}",
        r.barycentre, r.momentum, star.pos
    );
    assert!(r.barycentre.norm() < tol("disk_diagnostic_exact"));
    assert!(r.momentum.norm() / m_tot < tol("disk_diagnostic_exact"));
    // the sampled disk alone is off-centre, so the star is moved
    assert!(star.pos.norm() > 0.0 && star.vel.norm() > 0.0);
}

/// Gas on circular orbits about a displaced, moving star, at heights
/// Gaussian in H, with a coherent m = 1 velocity pattern, a vertical
/// breathing term v_z ∝ z and the vertical shear of v_phi ∝ z^2 (all to be
/// removed by the fit), plus Gaussian velocity noise of 0.3 c_s per
/// component: the diagnostic gives 0.3 c_s in every bin and z_rms/H = 1,
/// within the sampling error; dust at half the gas's height gives
/// H_d/H_g = 0.5.
#[test]
fn dispersion_diagnostic_recovers_a_known_dispersion() {
    use rand::{Rng, SeedableRng};
    use rand_distr::StandardNormal;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
    let (xs, vs) = (Vec3::new(0.05, 0.02, 0.01), Vec3::new(0.003, -0.002, 0.0));
    let (gm, sigma) = (1.0, 0.3);
    let cs_of = |r: f64| 0.1 * r.powf(-0.375);
    let mut p = Particles::default();
    for k in 0..40_000 {
        let r = 0.4 + 2.1 * rng.random::<f64>();
        let phi = 2.0 * std::f64::consts::PI * rng.random::<f64>();
        let cs = cs_of(r);
        let h = cs / (gm / r.powi(3)).sqrt();
        let dust = k % 4 == 3;
        let z = h * rng.sample::<f64, _>(StandardNormal) * if dust { 0.5 } else { 1.0 };
        let vk = (gm / r).sqrt();
        let mut g = || sigma * cs * rng.sample::<f64, _>(StandardNormal);
        let vr = 0.2 * cs * phi.cos() + g();
        let vp = vk - 0.1 * cs + 0.15 * cs * phi.sin() - 0.5 * vk * (z / r).powi(2) + g();
        let vz = -0.2 * z * (gm / r.powi(3)).sqrt() + g();
        let (c, s) = (phi.cos(), phi.sin());
        let x = xs + Vec3::new(r * c, r * s, z);
        let v = vs + Vec3::new(vr * c - vp * s, vr * s + vp * c, vz);
        let phase = if dust { Phase::Dust } else { Phase::Gas };
        p.push(phase, x, v, 1e-7, 0.01);
        *p.sound_speed.last_mut().unwrap() = cs;
    }
    let q = dustsph::diagnostics::disk_quality(&p, &live_star(xs, vs, gm));
    print!("{}", dustsph::diagnostics::quality_table(&q));
    let tol_sigma = tol("disk_quality_dispersion");
    for b in &q {
        let (a, c, d) = b.sigma_over_cs;
        for (name, got) in [("v_R", a), ("v_phi", c), ("v_z", d)] {
            assert!(
                (got / sigma - 1.0).abs() < tol_sigma,
                "bin {:?}: sigma_{name}/c_s = {got}",
                b.r_au
            );
        }
        assert!(
            (b.z_rms_over_h - 1.0).abs() < tol("disk_quality_height"),
            "bin {:?}: z_rms/H = {}",
            b.r_au,
            b.z_rms_over_h
        );
        assert!(
            (b.dust_to_gas_height - 0.5).abs() < tol("disk_quality_height"),
            "bin {:?}: H_d/H_g = {}",
            b.r_au,
            b.dust_to_gas_height
        );
    }
}
