//! Config errors name the file, the key, the value and what is allowed.
use dustsph::config::Experiment;
use std::path::Path;

const GOOD: &str = "name: x
setup: { kind: sound_wave, cells_per_wavelength: 16, cross_section: 8, amplitude: 1.0e-3, density: 1.0 code }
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

// ---- studies and units (issue 13): every bad input names the file, the
// line, the key, the value and what is allowed; none panics ----

fn lowres() -> String {
    std::fs::read_to_string(crate::common::root().join("experiments/paper/lowres.yaml")).unwrap()
}

fn study_err(text: &str, profile: Option<&str>) -> String {
    dustsph::config::study::Study::from_yaml(text, Path::new("experiments/bad.yaml"), profile)
        .map(|s| format!("unexpectedly valid: {} runs", s.runs.len()))
        .unwrap_or_else(|e| e.to_string())
}

/// Replace exactly one occurrence.
fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(text.matches(from).count(), 1, "`{from}` must occur once");
    text.replacen(from, to, 1)
}

#[test]
fn bad_studies_and_units_each_give_a_clear_message() {
    let base = lowres();
    let duration = "duration: 8000 yr\n      courant: 0.3\n      # limiter";
    let cases: Vec<(&str, String, Option<&str>, Vec<&str>)> = vec![
        (
            "unknown key",
            edit(&base, "courant: 0.3\n      # limiter", "coruant: 0.3\n      # limiter"),
            None,
            vec!["@coruant: 0.3", "unknown field `coruant`", "courant"],
        ),
        (
            "missing unit",
            edit(&base, duration, "duration: 8000\n      courant: 0.3\n      # limiter"),
            None,
            vec!["@duration: 8000\n", "`8000` has no unit", "8000 code", "yr, kyr"],
        ),
        (
            "unknown unit",
            edit(&base, "r_out: 300 AU", "r_out: 300 parsec"),
            None,
            vec!["@r_out: 300 parsec", "key `r_out`", "unknown unit `parsec`", "AU, code"],
        ),
        (
            "wrong dimension",
            edit(&base, duration, "duration: 3 AU\n      courant: 0.3\n      # limiter"),
            None,
            vec!["@duration: 3 AU", "`AU` is a unit of length", "is a time", "yr"],
        ),
        (
            "zero grain size",
            edit(&base, "grain_size: [10 m,", "grain_size: [0 m,"),
            None,
            vec!["@grain_size: [0 m", "matrix.grain_size[0]", "0 cm", "[1 nm, 1 km]"],
        ),
        (
            "negative grain size",
            edit(&base, "grain_size: [10 m,", "grain_size: [-1 mm,"),
            None,
            vec!["matrix.grain_size[0]", "-0.1 cm", "[1 nm, 1 km]"],
        ),
        (
            "grain size beyond the drag law's range",
            edit(&base, "grain_size: [10 m,", "grain_size: [10 km,"),
            None,
            vec!["matrix.grain_size[0]", "1000000 cm", "own gravity"],
        ),
        (
            "stage from a stage that does not exist",
            edit(&base, "from: relax", "from: relaxx"),
            None,
            vec!["stages.dust.from", "`relaxx`", "@from: relaxx", "dust, relax"],
        ),
        (
            "dependency cycle",
            edit(
                &edit(&base, "from: relax", "from: relax2"),
                "\nmatrix:",
                "  relax2:\n    from: dust\n    physics: { eos: { kind: isothermal, sound_speed: 1 code } }\n    integrator: { duration: 1 yr }\nmatrix:",
            ),
            None,
            vec!["a cycle", "dust -> relax2 -> dust"],
        ),
        (
            "profile that does not exist",
            base.clone(),
            Some("smok"),
            vec!["--profile", "`smok`", "paper, quick, smoke"],
        ),
        (
            "matrix key the schema lacks",
            edit(&base, "\nmatrix:\n", "\nmatrix:\n  viscosity: [0.1, 0.2]\n"),
            None,
            vec!["@viscosity: [0.1", "unknown field `viscosity`", "grain_size"],
        ),
        (
            "old key with a unit in its name",
            edit(&base, "grains: { density: 1 g/cm3 }", "grains: { density: 1 g/cm3, size_cm: 0.1 }"),
            None,
            vec!["unknown field `size_cm`", "renamed `size`", "size: 1 mm"],
        ),
        (
            "bare number for a code-unit value",
            edit(&base, "c0: 0.1 code", "c0: 0.1"),
            None,
            vec!["`0.1` has no unit", "a velocity", "0.1 code"],
        ),
        (
            "t_end in a stage",
            edit(&base, duration, "t_end: 8000 yr\n      courant: 0.3\n      # limiter"),
            None,
            vec!["stages.relax.integrator", "duration", "no `t_end`"],
        ),
        (
            "profile naming a stage that does not exist",
            edit(&base, "relax: { duration: 2000 yr,", "relx: { duration: 100 yr,"),
            Some("smoke"),
            vec!["profiles.smoke.stages.relx", "relax"],
        ),
        (
            "out-of-range value inside a stage",
            edit(&base, "alpha: 0.1, beta: 0.0 }", "alpha: -1, beta: 0.0 }"),
            None,
            vec!["@alpha: -1", "stages.relax.physics.viscosity.alpha", "-1", "[0, 10]"],
        ),
    ];
    let mut table = String::new();
    for (name, text, profile, want) in &cases {
        let m = study_err(text, *profile);
        assert!(
            m.contains("experiments/bad.yaml"),
            "{name}: no file in: {m}"
        );
        for w in want {
            // `@text`: the message names the line holding `text`
            if let Some(needle) = w.strip_prefix('@') {
                let line = 1 + text
                    .split_inclusive('\n')
                    .position(|l| l.contains(needle.trim_end_matches('\n')))
                    .expect("needle in the edited file");
                assert!(
                    m.contains(&format!("line {line} ")) || m.contains(&format!(":{line}:")),
                    "{name}: line {line} missing from:\n{m}"
                );
            } else {
                assert!(m.contains(w), "{name}: `{w}` missing from:\n{m}");
            }
        }
        // the snippet serde-saphyr draws is long: the first line says it all
        table.push_str(&format!("{name}:\n  {}\n", m.lines().next().unwrap_or("")));
    }
    assert!(cases.len() >= 12);
    insta::assert_snapshot!("bad_studies", table);
}

#[test]
fn unreadable_file_is_an_error_naming_it() {
    let p = Path::new("experiments/paper/no_such_study.yaml");
    let m = dustsph::config::study::Study::load(p, None)
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("no_such_study.yaml") && m.contains("cannot read"),
        "{m}"
    );
}

#[test]
fn wrong_dimension_t_end_in_an_experiment_names_line_key_and_units() {
    let m = err(&GOOD.replace("t_end: 0.1 code", "t_end: 3 AU"));
    assert!(
        m.contains("line 5") && m.contains("`AU` is a unit of length") && m.contains("Myr"),
        "{m}"
    );
}

#[test]
fn units_convert_and_equal_values_give_one_run_id() {
    use dustsph::config::study::Study;
    let a = Study::from_yaml(&lowres(), Path::new("a.yaml"), Some("smoke")).unwrap();
    let text = lowres()
        .replace("r_out: 300 AU", "r_out: 3 code")
        .replace("1 mm, 100 um", "0.1 cm, 0.01 cm");
    let b = Study::from_yaml(&text, Path::new("b.yaml"), Some("smoke")).unwrap();
    let ids = |s: &Study| s.runs.iter().map(|r| r.id.clone()).collect::<Vec<_>>();
    assert_eq!(ids(&a), ids(&b), "one value in two units must be one run");
    let SetupConfigDisk { r_in, r_out } = disk_radii(&a);
    assert_eq!((r_in, r_out), (0.005, 3.0));
}

struct SetupConfigDisk {
    r_in: f64,
    r_out: f64,
}

fn disk_radii(s: &dustsph::config::study::Study) -> SetupConfigDisk {
    match s.runs[0].experiment.setup {
        dustsph::config::SetupConfig::Disk { r_in, r_out, .. } => SetupConfigDisk { r_in, r_out },
        _ => panic!("relax is a disk"),
    }
}

#[test]
fn changing_one_size_changes_one_run_id_and_changing_the_relaxation_changes_all() {
    use dustsph::config::study::Study;
    let ids = |t: &str| {
        Study::from_yaml(t, Path::new("x.yaml"), Some("smoke"))
            .unwrap()
            .runs
            .iter()
            .map(|r| r.id.clone())
            .collect::<Vec<_>>()
    };
    let base = ids(&lowres());
    assert_eq!(base.len(), 9, "relax + eight sizes");
    let one = ids(&lowres().replace("1 mm, 100 um", "2 mm, 100 um"));
    let changed = base.iter().zip(&one).filter(|(a, b)| a != b).count();
    assert_eq!(changed, 1, "only the changed size's run");
    let relax = ids(&lowres().replace("relax: { duration: 2000 yr", "relax: { duration: 2100 yr"));
    assert!(
        base.iter().zip(&relax).all(|(a, b)| a != b),
        "every run follows its relaxation"
    );
    // a name, a description or a checkpoint interval changes no result
    let cosmetic = ids(&lowres().replace("name: lowres", "name: other").replace(
        "checkpoint_every_wall_s: 120",
        "checkpoint_every_wall_s: 30",
    ));
    assert_eq!(base, cosmetic);
}

#[test]
fn dust_limiter_bins_is_checked_and_its_default_leaves_the_config_as_it_was() {
    let block = GOOD.replace(
        "integrator: { t_end: 0.1 code }",
        "integrator: { t_end: 0.1 code, timesteps: { kind: block } }",
    );
    let e = Experiment::from_yaml(&block, Path::new("good.yaml")).unwrap();
    assert!(
        !e.to_yaml().contains("dust_limiter_bins"),
        "{}",
        e.to_yaml()
    );
    let m = err(&block.replace("kind: block }", "kind: block, dust_limiter_bins: 9 }"));
    assert!(
        m.contains("integrator.timesteps.dust_limiter_bins") && m.contains('9'),
        "{m}"
    );
}
