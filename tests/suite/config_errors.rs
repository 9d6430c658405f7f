//! Config errors name the file, the key, the value and what is allowed.
use dustsph::config::Experiment;
use std::path::Path;

const GOOD: &str = "name: x
setup: { kind: sound_wave, cells_per_wavelength: 16, cross_section: 8, amplitude: 1.0e-3, density: 1.0 }
physics:
  eos: { kind: isothermal, sound_speed: 1.0 code }
integrator: { t_end: 0.1 code }
";

fn err(text: &str) -> String {
    Experiment::from_yaml(text, Path::new("experiments/bad.yaml"))
        .unwrap_err()
        .to_string()
}

#[test]
fn good_config_parses_with_paper_defaults() {
    let e = Experiment::from_yaml(GOOD, Path::new("good.yaml")).unwrap();
    assert_eq!(e.physics.eta, 1.2);
    assert_eq!(e.physics.viscosity.alpha, 0.1);
    assert_eq!(e.physics.viscosity.beta, 0.0);
    insta::assert_snapshot!("resolved_default_config", e.to_yaml());
}

#[test]
fn unknown_key_is_an_error_naming_file_and_key() {
    let m = err(&GOOD.replace("t_end: 0.1 code", "t_end: 0.1 code, t_edn: 3"));
    assert!(
        m.contains("experiments/bad.yaml") && m.contains("t_edn"),
        "{m}"
    );
    insta::assert_snapshot!("unknown_key", m);
}

#[test]
fn out_of_range_value_names_key_value_and_allowed_range() {
    let m = err(&GOOD.replace("eos: {", "eta: 7.5\n  eos: {"));
    assert!(
        m.contains("physics.eta") && m.contains("7.5") && m.contains("allowed"),
        "{m}"
    );
    insta::assert_snapshot!("out_of_range", m);
}

#[test]
fn unknown_setup_kind_lists_the_allowed_kinds() {
    let m = err(&GOOD.replace("kind: sound_wave", "kind: sound_wav"));
    assert!(m.contains("sound_wav") && m.contains("shock_tube"), "{m}");
    insta::assert_snapshot!("unknown_setup_kind", m);
}

#[test]
fn every_verification_experiment_file_is_valid() {
    let dir = crate::common::root().join("experiments/verification");
    let mut n = 0;
    for f in std::fs::read_dir(dir).unwrap() {
        let p = f.unwrap().path();
        if p.extension().is_some_and(|e| e == "yaml") {
            Experiment::load(&p).unwrap_or_else(|e| panic!("{e}"));
            n += 1;
        }
    }
    assert!(n >= 3);
}
