//! Tightly coupled grains (St << 1) drift inwards through the SPH disk at a
//! measured fraction of the terminal drift v_r = -2 eta v_K St, eta from
//! the gas's rotation (src/verification/disk_drift.rs), measured against
//! tracer grains 1000 times smaller laid beside them.
//!
//! The gas's pressure acceleration at the grains points slightly inwards
//! on the smoke disk (1000 gas, h ~ 2H; eta_P ~ -0.008): the gas is held
//! up by its velocity noise, and the grains, which follow the
//! kernel-weighted gas with its noise, share part of that support.
//! Measured, 200 yr, 40-80 and 80-150 AU: 0.34 +- 0.67, 0.60 +- 0.18
//! (10 um) and 0.25 +- 0.19, 0.66 +- 0.12 (100 um) of the full-support
//! prediction (RESULTS_VERSION 8); each size's inverse-variance mean over
//! the bands 0.58 +- 0.18 and 0.53 +- 0.10. One band's ratio is too noisy
//! to hold to a bound (the inner bands' 157 pairs scatter by 0.2-0.7 of
//! the prediction), so the test holds each size's mean over the bands
//! inwards, significant, and within [lo, 1]. The neighbours' mean
//! acceleration at the step's opening (`drag.gas_acceleration:
//! neighbours`, RESULTS_VERSION 7) gave 0.24 +- 0.22 and 0.39 +- 0.10; the
//! operator-split drag's pairs part by 0.3-1.2 AU in the same 200 yr (10x
//! the integrated coupling's scatter).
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
    for size_cm in [1e-3, 1e-2] {
        // inverse-variance mean of the bands' ratios, and its error
        let (mut w_sum, mut wr_sum) = (0.0, 0.0);
        for &(_, _, ratio, sig) in ratios.iter().filter(|r| r.0 == size_cm) {
            let err = (ratio / sig).abs();
            w_sum += 1.0 / (err * err);
            wr_sum += ratio / (err * err);
        }
        let (ratio, err) = (wr_sum / w_sum, w_sum.sqrt().recip());
        eprintln!(
            "{:.0} um: mean ratio over the bands {ratio:.3} +- {err:.3}",
            size_cm * 1e4
        );
        assert!(
            ratio > tol("disk_drift_fraction_min") && ratio < 1.0,
            "{size_cm} cm: {ratio} +- {err}"
        );
        assert!(
            ratio / err > 3.0,
            "{size_cm} cm: drift not significant: {ratio} +- {err}"
        );
    }
}
