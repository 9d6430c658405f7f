//! Multigrain dust with back-reaction, the integrated coupling: three
//! species with stopping times over 100x in one box follow the exact
//! solution of the linear (N+1)-velocity system at any step, stiff or not,
//! with momentum conserved to round-off.
use crate::common::{experiment, tol};
use dustsph::config::Experiment;
use dustsph::verification::multigrain::multigrain_box;

/// The box at dt = `ratio` t_s,min, run to 3 t_s,max (at least 4 steps).
fn at_ratio(ratio: f64) -> Experiment {
    let mut e = experiment("experiments/verification/dustybox_multigrain.yaml");
    let probe = multigrain_box(&{
        let mut p = e.clone();
        p.integrator.t_end = 0.0;
        p
    })
    .expect("probe");
    let ts = &probe.stopping_times;
    let dt = ratio * ts[0];
    e.integrator.dt_max = Some(dt);
    e.integrator.t_end = (3.0 * ts[ts.len() - 1]).max(4.0 * dt);
    e
}

#[test]
fn three_species_follow_the_exact_multigrain_box_at_any_step() {
    let bound = tol("multigrain_dustybox_velocity");
    let dp_bound = tol("multigrain_dustybox_momentum");
    for ratio in [0.1, 10.0, 1000.0] {
        let r = multigrain_box(&at_ratio(ratio)).expect("run");
        eprintln!(
            "dt/t_s,min {:.3e}: t_s {:?} (spread {:.1e}), {} steps, max |v - exact|/|dv0| {:.3e}, |dP|/sum m|v| {:.3e}",
            r.dt_over_ts_min, r.stopping_times, r.stopping_time_spread, r.steps, r.max_velocity_error, r.momentum_drift
        );
        let (lo, hi) = (r.stopping_times[0], r.stopping_times[2]);
        assert!(hi / lo > 99.0, "the species' t_s span only {:.1}x", hi / lo);
        assert!(
            (r.dt_over_ts_min / ratio - 1.0).abs() < 1e-6,
            "dt/t_s,min {}",
            r.dt_over_ts_min
        );
        assert!(
            r.max_velocity_error < bound,
            "dt/t_s,min {ratio}: max |v - v_exact|/|dv0| = {:.3e} > {bound:.1e}",
            r.max_velocity_error
        );
        assert!(
            r.momentum_drift < dp_bound,
            "dt/t_s,min {ratio}: |dP|/sum m|v| = {:.3e} > {dp_bound:.1e}",
            r.momentum_drift
        );
    }
}

/// The settling column with back-reaction for grains of `size_cm` at
/// dust-to-gas `eps`, sampled at Omega t = 0.25, 1 and 3.
fn mixture(
    size_cm: f64,
    eps: f64,
) -> dustsph::verification::settling_mixture::MixtureSettlingResult {
    use dustsph::config::SetupConfig;
    let mut e = experiment("experiments/verification/settling_mixture.yaml");
    if let SetupConfig::SettlingColumn {
        grains,
        dust_to_gas,
        ..
    } = &mut e.setup
    {
        grains.size = size_cm / dustsph::units::LENGTH_CM;
        *dust_to_gas = eps;
    }
    let r = dustsph::verification::settling_mixture::mixture_settling(&e, 3.0, &[0.25, 1.0, 3.0])
        .expect("run");
    eprintln!(
        "{size_cm:e} cm, eps {eps}: St_mid {:.3e}, Omega dt {:.3}, {} grains; slip / mixture's at Omega t {:?}: {:?}; / passive prediction: {:?}; a_p / Omega^2 z {:?}",
        r.stokes_midplane, r.omega_dt, r.grains, r.omega_t, r.median_ratio, r.median_ratio_passive, r.support
    );
    r
}

#[test]
fn small_grains_at_dust_to_gas_one_slip_at_the_mixtures_terminal_velocity() {
    let bound = tol("settling_mixture_terminal");
    let r = mixture(9.537434430138293e-4, 1.0);
    for (wt, q) in r.omega_t.iter().zip(&r.median_ratio) {
        assert!(
            (q - 1.0).abs() < bound,
            "Omega t {wt:.2}: slip / mixture's {q:.4}, bound {bound}"
        );
    }
    // the prediction without back-reaction is twice the slip: the test
    // tells the mixture from passive dust
    for q in &r.median_ratio_passive {
        assert!(
            (q - 0.5).abs() < bound,
            "slip / passive prediction {q:.4}, not 1/(1 + eps)"
        );
    }
}

#[test]
fn the_mixture_settles_at_its_terminal_velocity_at_both_ratios_and_sizes() {
    // 10 um at dust-to-gas 0.01 (the tolerance of the bar), 1 mm at 0.01
    // and 1 (Omega t_s ~ 0.2: a wider band, see the tolerance)
    let cases = [
        (9.537434430138293e-4, 0.01, tol("settling_mixture_terminal")),
        (0.1, 0.01, tol("settling_mixture_terminal_large_stokes")),
        (0.1, 1.0, tol("settling_mixture_terminal_large_stokes")),
    ];
    for (size, eps, bound) in cases {
        let r = mixture(size, eps);
        for (wt, q) in r.omega_t.iter().zip(&r.median_ratio) {
            assert!(
                (q - 1.0).abs() < bound,
                "{size} cm, eps {eps}, Omega t {wt:.2}: slip / mixture's {q:.4}, bound {bound}"
            );
        }
    }
}

/// The two-species wave at `cells` per wavelength: Epstein grains of
/// 1 g/cm3 with t_s = rho_s s / (rho_g c_s) ~ 1 and ~0.1 (omega t_s ~ 5
/// and 0.5) in the box's units, dust-to-gas 0.5 each, back-reaction on,
/// the integrated coupling.
fn two_species_wave(cells: usize) -> dustsph::verification::multigrain::MultigrainWaveResult {
    use dustsph::config::{DragLawConfig, SetupConfig};
    use dustsph::physics::drag::law::Convention;
    use dustsph::setup::dusty_box::Grains;
    use dustsph::simulation::drag_step::{DragCoupling, DragScheme};
    use dustsph::units::{LENGTH_CM, MASS_G};
    let mut e = experiment("experiments/verification/dustywave_parcel.yaml");
    if let SetupConfig::DustyWave {
        cells_per_wavelength,
        ..
    } = &mut e.setup
    {
        *cells_per_wavelength = cells;
    }
    let d = e.physics.drag.as_mut().unwrap();
    d.law = DragLawConfig::Physical {
        convention: Convention::Paper,
        mean_molecular_weight: 2.0,
        cross_section: 2e-15 / (LENGTH_CM * LENGTH_CM),
    };
    d.back_reaction = true;
    d.coupling = Some(DragCoupling::Integrated);
    d.scheme = DragScheme::Exponential;
    let rho_s = LENGTH_CM.powi(3) / MASS_G;
    let species = [
        (
            Grains {
                size: 1.0 / rho_s,
                density: rho_s,
            },
            0.5,
        ),
        (
            Grains {
                size: 0.1 / rho_s,
                density: rho_s,
            },
            0.5,
        ),
    ];
    let r = dustsph::verification::multigrain::multigrain_wave(&e, &species).expect("run");
    eprintln!(
        "{cells} cells, t_s {:?}: s measured {:.5}, exact {:.5}, discrete-c {:.5}; damping error {:.3e} ({:.3e} discrete), speed error {:.3e} ({:.3e} discrete)",
        r.stopping_times, r.measured, r.exact, r.exact_discrete, r.damping_error, r.damping_error_discrete, r.speed_error, r.speed_error_discrete
    );
    r
}

#[test]
fn two_species_dustywave_damps_and_travels_as_its_dispersion_relation() {
    let (coarse, r) = (two_species_wave(16), two_species_wave(32));
    assert!(r.stopping_times[0] / r.stopping_times[1] > 9.0);
    let bd = tol("multigrain_dustywave_damping_vs_discrete");
    let (bs, bs_disc) = (tol("dustywave_speed"), tol("dustywave_speed_vs_discrete"));
    assert!(
        r.damping_error_discrete < bd,
        "damping error vs discrete c {:.3e} > {bd}",
        r.damping_error_discrete
    );
    assert!(
        r.speed_error < bs,
        "speed error {:.3e} > {bs}",
        r.speed_error
    );
    assert!(
        r.speed_error_discrete < bs_disc,
        "speed error vs discrete c {:.3e} > {bs_disc}",
        r.speed_error_discrete
    );
    // the damping error falls with resolution (at order 1.2 from 16 to 32
    // cells: the tolerance's reason says why no longer at 2)
    assert!(
        r.damping_error_discrete < coarse.damping_error_discrete,
        "damping error vs discrete c: {:.3e} at 32 cells, {:.3e} at 16",
        r.damping_error_discrete,
        coarse.damping_error_discrete
    );
}

#[test]
fn snapshots_name_each_particles_species_by_ascending_grain_size() {
    use dustsph::io::snapshot::{self, Provenance};
    let e = experiment("experiments/verification/dustybox_multigrain.yaml");
    let sim = dustsph::runner::build(&e).unwrap();
    let dir = std::env::temp_dir().join(format!("dustsph-species-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("s.h5");
    snapshot::write(&path, &sim, &e, &Provenance::default()).unwrap();
    let f = hdf5::File::open(&path).unwrap();
    let dust = f.group("PartType3").unwrap();
    let species: Vec<u64> = dust.dataset("DustSpecies").unwrap().read_raw().unwrap();
    let size: Vec<f64> = dust.dataset("GrainSize").unwrap().read_raw().unwrap();
    let gas: Vec<u64> = f
        .group("PartType0")
        .unwrap()
        .dataset("DustSpecies")
        .unwrap()
        .read_raw()
        .unwrap();
    drop(f);
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(gas.iter().all(|&s| s == 0), "gas must be species 0");
    // three species of 125 grains each, numbered 1-3 by ascending size
    for k in 1..=3u64 {
        let of: Vec<f64> = (0..species.len())
            .filter(|&i| species[i] == k)
            .map(|i| size[i])
            .collect();
        assert_eq!(of.len(), 125, "species {k}");
        assert!(of.iter().all(|&s| s == of[0]), "species {k} mixes sizes");
    }
    let first = |k: u64| size[species.iter().position(|&s| s == k).unwrap()];
    assert!(first(1) < first(2) && first(2) < first(3));
}

#[test]
fn back_reaction_in_an_orbiting_annulus_conserves_angular_momentum() {
    // the gas annulus of experiments/verification/orbit.yaml around its live
    // star, with 10 um and 1 cm grains laid on it at 1% each, back-reaction
    // on: the drag exchanges momentum between dust and gas and must not
    // torque the whole (the exchange along each grain's departure in
    // velocity, not in slip, took 3% of a disk's angular momentum in 400 yr)
    use dustsph::config::{AddDustConfig, DragConfig, DustSpeciesConfig, GrainConfig};
    use dustsph::simulation::drag_step::{DragCoupling, DragScheme};
    let mut e = experiment("experiments/verification/orbit.yaml");
    let d = experiment("experiments/verification/settling_mixture.yaml")
        .physics
        .drag
        .unwrap();
    e.physics.drag = Some(DragConfig {
        coupling: Some(DragCoupling::Integrated),
        scheme: DragScheme::Exponential,
        back_reaction: true,
        ..d
    });
    e.physics.h_from = dustsph::simulation::HFrom::OwnPhase;
    e.physics.dust_density = dustsph::simulation::DustDensity::PerSpecies;
    let rho_s = 1.0 / (dustsph::units::MASS_G / dustsph::units::LENGTH_CM.powi(3));
    let grains = |cm: f64| GrainConfig {
        size: cm / dustsph::units::LENGTH_CM,
        density: rho_s,
    };
    e.add_dust = Some(AddDustConfig {
        grains: grains(1e-3),
        dust_to_gas: 0.01,
        per_gas: 1,
        more_species: vec![DustSpeciesConfig {
            grains: grains(1.0),
            dust_to_gas: 0.01,
        }],
    });
    let mut sim = dustsph::runner::build(&e).unwrap();
    let lz = |s: &dustsph::simulation::Simulation| s.total_angular_momentum()[2];
    let l0 = lz(&sim);
    sim.run_until(2.0 * std::f64::consts::PI, &mut []).unwrap();
    let drift = (lz(&sim) - l0).abs() / l0.abs();
    let bound = tol("back_reaction_annulus_angular_momentum");
    eprintln!(
        "annulus with back-reaction, one orbit, {} steps: |dLz|/Lz {drift:.3e} (bound {bound:.1e})",
        sim.step
    );
    assert!(drift < bound, "|dLz|/Lz = {drift:.3e} over one orbit");
}
