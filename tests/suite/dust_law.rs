//! The drag law on one grain: the Epstein stopping time, the regime switch
//! at s = 9 lambda / 4 with t_s continuous across it, the Stokes branches,
//! and the thermal convention's factor.
use crate::common::tol;
use dustsph::physics::drag::law::{self, Convention, GrainState, Regime};

const M_H2: f64 = 2.0 * 1.673_532_6e-24;

fn grain(size: f64, dv: f64) -> GrainState {
    GrainState {
        grain_size: size,
        grain_density: 1.0,
        rho_gas: 1e-12,
        sound_speed: 1e5,
        dv,
        molecule_mass: M_H2,
        cross_section: 2e-15,
    }
}

#[test]
fn epstein_stopping_time_is_rho_grain_s_over_rho_gas_c_s() {
    // cgs: s = 1 mm, rho_g = 1e-12 g/cm^3, c_s = 1 km/s: t_s = 0.1 / (1e-12 1e5) = 1e6 s
    let g = law::grain_drag(&grain(0.1, 1e3), Convention::Paper);
    assert_eq!(g.regime, Regime::Epstein);
    let ts = law::stopping_time(g.rate, 1e-12, 1e-14, Convention::Paper);
    assert!((ts / 1e6 - 1.0).abs() < tol("drag_law_exact"), "t_s = {ts}");
    // mean free path mu m_H / (rho sigma) = 3.347e-24 / 2e-27 cm
    assert!((g.mean_free_path / (M_H2 / (1e-12 * 2e-15)) - 1.0).abs() < tol("drag_law_exact"));
}

#[test]
fn thermal_convention_is_sqrt_8_over_pi_times_one_plus_eps_shorter() {
    let gp = law::grain_drag(&grain(0.1, 1e3), Convention::Paper);
    let gt = law::grain_drag(&grain(0.1, 1e3), Convention::Thermal);
    let eps = 0.01;
    let tp = law::stopping_time(gp.rate, 1e-12, eps * 1e-12, Convention::Paper);
    let tt = law::stopping_time(gt.rate, 1e-12, eps * 1e-12, Convention::Thermal);
    let want = (8.0 / std::f64::consts::PI).sqrt() * (1.0 + eps);
    eprintln!("paper / thermal t_s = {:.6} (expected {want:.6})", tp / tt);
    assert!((tp / tt / want - 1.0).abs() < tol("drag_law_exact"));
}

#[test]
fn regime_switches_at_nine_lambda_over_four_and_t_s_is_continuous() {
    for conv in [Convention::Paper, Convention::Thermal] {
        let lambda = law::grain_drag(&grain(1.0, 1.0), conv).mean_free_path;
        let s_switch = 9.0 * lambda / 4.0;
        let below = law::grain_drag(&grain(s_switch * (1.0 - 1e-9), 1.0), conv);
        let above = law::grain_drag(&grain(s_switch * (1.0 + 1e-9), 1.0), conv);
        assert_eq!(below.regime, Regime::Epstein, "{conv:?}");
        assert_eq!(above.regime, Regime::StokesLinear, "{conv:?}");
        let jump = (below.rate / above.rate - 1.0).abs();
        eprintln!("{conv:?}: switch at s = {s_switch:.4e} cm, relative t_s jump {jump:.2e}");
        assert!(
            jump < tol("regime_switch_ts_continuity"),
            "{conv:?}: jump {jump}"
        );
    }
}

#[test]
fn stokes_branches_follow_the_reynolds_number() {
    let lambda = law::grain_drag(&grain(1.0, 1.0), Convention::Paper).mean_free_path;
    let s = 10.0 * lambda; // Stokes
    let re_of = |dv: f64| law::reynolds(s, dv, lambda, 1e5);
    // dv giving Re = 0.5, 10, 1000
    let dv_for = |re: f64| re * lambda * 1e5 / (4.0 * s);
    for (re, want) in [
        (0.5, Regime::StokesLinear),
        (10.0, Regime::StokesIntermediate),
        (1000.0, Regime::StokesQuadratic),
    ] {
        let g = law::grain_drag(&grain(s, dv_for(re)), Convention::Paper);
        assert_eq!(g.regime, want, "Re {re}");
        assert!((g.reynolds / re_of(dv_for(re)) - 1.0).abs() < 1e-12);
        // rate = 3 C_D rho_g dv / (8 rho_grain s)
        let cd = law::stokes_cd(want, g.reynolds);
        let rate = 3.0 * cd * 1e-12 * dv_for(re) / (8.0 * s);
        assert!(
            (g.rate / rate - 1.0).abs() < tol("drag_law_exact"),
            "Re {re}"
        );
    }
    // C_D is continuous at Re = 1 and jumps by 1.2% at Re = 800 (the law as printed)
    let at1 =
        law::stokes_cd(Regime::StokesLinear, 1.0) / law::stokes_cd(Regime::StokesIntermediate, 1.0);
    assert!((at1 - 1.0).abs() < 1e-12);
    let at800 = law::stokes_cd(Regime::StokesIntermediate, 800.0)
        / law::stokes_cd(Regime::StokesQuadratic, 800.0);
    assert!((at800 - 1.0).abs() < 0.02, "{at800}");
}

#[test]
fn paper_drag_subcycles_follow_the_grain_size() {
    use dustsph::simulation::drag_step::paper_subcycles;
    // sect. 3.4: once down to 1 mm, 5x for 100 um, 25x for 10 um, 100x for 1 um
    for (s_cm, n) in [
        (1000.0, 1),
        (10.0, 1),
        (0.1, 1),
        (0.01, 5),
        (1e-3, 25),
        (1e-4, 100),
    ] {
        assert_eq!(paper_subcycles(s_cm), n, "s = {s_cm} cm");
    }
}
