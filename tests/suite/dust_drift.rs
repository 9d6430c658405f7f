//! Tightly coupled grains (St << 1) drift inwards through the SPH disk at a
//! measured fraction of the terminal drift v_r = -2 eta v_K St, eta from
//! the gas's rotation (src/verification/disk_drift.rs), measured against
//! tracer grains 1000 times smaller laid beside them.
//!
//! Measured on the smoke disk (1000 gas, h ~ 2H), 200 yr: 0.43-0.59 of it
//! for 10 um and 100 um in 40-80 and 80-150 AU, with the implicit scheme. The
//! gas's pressure acceleration at the grains points slightly inwards
//! there (eta_P ~ -0.007): the gas is held up by its velocity noise, and
//! the grains, which follow the kernel-weighted gas with its noise, share
//! part of that support. The test holds the drift inwards, significant,
//! and within [lo, 1] of the full-support prediction; the operator-split
//! drag's pairs part by 0.3-1.2 AU in the same 200 yr (10x the integrated
//! coupling's scatter).
use crate::common::{root, tol};
use dustsph::config::study::Study;
use dustsph::units;
use dustsph::verification::disk_drift;

#[test]
fn tightly_coupled_grains_drift_at_the_terminal_velocity_through_the_disk() {
    let s = Study::load(&root().join("experiments/paper/lowres.yaml"), Some("smoke")).unwrap();
    let relax = &s
        .runs
        .iter()
        .find(|r| r.stage == "relax")
        .unwrap()
        .experiment;
    let dust = &s
        .runs
        .iter()
        .find(|r| r.stage == "dust")
        .unwrap()
        .experiment;
    let mut ratios = Vec::new();
    for size_cm in [1e-3, 1e-2] {
        let r = disk_drift::disk_drift(
            relax,
            dust,
            units::cm_to_code(size_cm),
            200.0,
            &[(40.0, 80.0), (80.0, 150.0)],
        )
        .unwrap();
        for b in &r.bands {
            eprintln!(
                "{:.0} um, {:.0}-{:.0} AU, {} pairs, {:.0} yr: St {:.1e}, eta: gas particles {:.4}, tracers {:.4}, pressure {:.4}; drift vs tracer {:.4e} +- {:.1e} AU, terminal {:.4e} AU, ratio {:.3}",
                size_cm * 1e4, b.lo_au, b.hi_au, b.pairs, r.years, b.stokes, b.eta_rotation, b.eta_tracers, b.eta_pressure,
                b.measured_au, b.error_au, b.predicted_au, b.measured_au / b.predicted_au
            );
            ratios.push((
                size_cm,
                b.lo_au,
                b.measured_au / b.predicted_au,
                b.measured_au / b.error_au,
            ));
        }
    }
    for (size_cm, lo, ratio, sig) in ratios {
        assert!(
            ratio > tol("disk_drift_fraction_min") && ratio < 1.0,
            "{size_cm} cm from {lo} AU: {ratio}"
        );
        // the clearest case: 100 um in the outer band
        if size_cm == 1e-2 && lo == 80.0 {
            assert!(sig < -3.0, "drift not significant: {sig} standard errors");
        }
    }
}
