//! The isothermal shock tube against the exact Riemann solution.
use crate::common::{experiment, tol};
use dustsph::config::SetupConfig;
use dustsph::verification;

#[test]
fn isothermal_shock_tube_matches_exact_solution_and_converges() {
    let base = experiment("experiments/verification/shocktube.yaml");
    let mut l1 = vec![];
    for res in [32usize, 64] {
        let mut e = base.clone();
        if let SetupConfig::ShockTube { resolution, .. } = &mut e.setup {
            *resolution = res;
        }
        let r = verification::shock_tube(&e).unwrap();
        eprintln!(
            "shock tube: resolution {res}: L1(rho)/rho_L = {:.4e}, L1(v)/c_s = {:.4e} over {} particles",
            r.l1_density, r.l1_velocity, r.compared
        );
        l1.push(r.l1_density);
    }
    assert!(
        l1[0] < tol("shock_tube_l1_density_res32"),
        "res 32: {}",
        l1[0]
    );
    assert!(
        l1[1] < tol("shock_tube_l1_density_res64"),
        "res 64: {}",
        l1[1]
    );
    assert!(l1[1] < l1[0], "L1 must fall with resolution: {l1:?}");
}
