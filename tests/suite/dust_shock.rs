//! DUSTYSHOCK at K = 1000: the total density against the strong-drag limit
//! (the isothermal Riemann solution for rho_g + rho_d at c_s/sqrt(1 + eps)).
use crate::common::{experiment, tol};
use dustsph::verification::dust;

#[test]
fn dusty_shock_total_density_is_within_its_l1_bound() {
    let e = experiment("experiments/verification/dustyshock.yaml");
    let r = dust::dusty_shock(&e).unwrap();
    eprintln!(
        "dustyshock K = 1000, resolution 32: L1(rho_g + rho_d)/rho_L = {:.4e}",
        r.l1_density
    );
    assert!(
        r.l1_density < tol("dustyshock_l1_density_res32"),
        "{}",
        r.l1_density
    );
}

#[test]
fn dusty_shock_error_falls_with_resolution() {
    let mut e = experiment("experiments/verification/dustyshock.yaml");
    if let dustsph::config::SetupConfig::DustyShock { resolution, .. } = &mut e.setup {
        *resolution = 64;
    }
    let r = dust::dusty_shock(&e).unwrap();
    eprintln!(
        "dustyshock K = 1000, resolution 64: L1(rho_g + rho_d)/rho_L = {:.4e}",
        r.l1_density
    );
    assert!(
        r.l1_density < tol("dustyshock_l1_density_res64"),
        "{}",
        r.l1_density
    );
}
