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
            // a verification study (stored_slip.yaml: a relaxation and a
            // dust stage) is checked as a study
            let text = std::fs::read_to_string(&p).unwrap();
            if dustsph::config::study::is_study(&text) {
                dustsph::config::study::Study::load(&p, None).unwrap_or_else(|e| panic!("{e}"));
            } else {
                Experiment::load(&p).unwrap_or_else(|e| panic!("{e}"));
            }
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
            vec!["@r_out: 300 parsec", "key `stages.relax.setup.r_out`", "unknown unit `parsec`", "AU, code"],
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

// ---- issue 23: units in every dimensioned key, the project's message for
// type errors, outputs within their run ----

fn verification(file: &str) -> String {
    std::fs::read_to_string(
        crate::common::root()
            .join("experiments/verification")
            .join(file),
    )
    .unwrap()
}

#[test]
fn a_bare_number_for_a_dimensioned_key_of_a_setup_is_refused_naming_key_value_and_units() {
    use dustsph::config::quantity::Dimension;
    let with_field = edit(
        GOOD,
        "integrator:",
        "  uniform_field: { phase: dust, acceleration: [0 code, 0 code, -1.0e-2] }\nintegrator:",
    );
    // (name, file text with one bare number, key path, value, dimension)
    let cases: Vec<(&str, String, &str, &str, Dimension)> = vec![
        (
            "sound_wave.density",
            edit(GOOD, "density: 1.0 code", "density: 1.0"),
            "setup.density",
            "`1`",
            Dimension::Density,
        ),
        (
            "shock_tube.rho_left",
            edit(
                &verification("shocktube.yaml"),
                "rho_left: 1.0 code",
                "rho_left: 2.5",
            ),
            "setup.rho_left",
            "`2.5`",
            Dimension::Density,
        ),
        (
            "dusty_box.rho_gas",
            edit(
                &verification("dustybox.yaml"),
                "rho_gas: 1.0 code",
                "rho_gas: 1.0",
            ),
            "setup.rho_gas",
            "`1`",
            Dimension::Density,
        ),
        (
            "dusty_box.v_dust",
            edit(&verification("dustybox.yaml"), "[1.0e-3 code,", "[1.0e-3,"),
            "setup.v_dust[0]",
            "`0.001`",
            Dimension::Velocity,
        ),
        (
            "dusty_box.v_gas",
            edit(
                &verification("dustybox.yaml"),
                "v_gas: [0.0 code, 0.0 code,",
                "v_gas: [0.0 code, 0.5,",
            ),
            "setup.v_gas[1]",
            "`0.5`",
            Dimension::Velocity,
        ),
        (
            "dusty_wave.rho_gas",
            edit(
                &verification("dustywave.yaml"),
                "rho_gas: 1.0 code",
                "rho_gas: 3.0",
            ),
            "setup.rho_gas",
            "`3`",
            Dimension::Density,
        ),
        (
            "dusty_shock.rho_left",
            edit(
                &verification("dustyshock.yaml"),
                "rho_left: 1.0 code",
                "rho_left: 1.5",
            ),
            "setup.rho_left",
            "`1.5`",
            Dimension::Density,
        ),
        (
            "constant_k drag coefficient",
            edit(&verification("dustywave.yaml"), "k: 1.0 code", "k: 0.7"),
            "physics.drag.law.k",
            "`0.7`",
            Dimension::DragCoefficient,
        ),
        (
            "uniform field",
            with_field,
            "physics.uniform_field.acceleration[2]",
            "`-0.01`",
            Dimension::Acceleration,
        ),
    ];
    let mut table = String::new();
    for (name, text, key, value, dim) in &cases {
        let m = err(text);
        let first = m.lines().next().unwrap_or("");
        for w in [
            "experiments/bad.yaml",
            &format!("key `{key}`"),
            &format!("{value} has no unit"),
            &format!("units allowed: {}", dim.allowed()),
        ] {
            assert!(first.contains(w), "{name}: `{w}` missing from:\n{m}");
        }
        table.push_str(&format!("{name}:\n  {first}\n"));
    }
    insta::assert_snapshot!("bare_numbers_refused", table);
}

#[test]
fn a_dimensionless_key_given_a_unit_is_refused_naming_file_line_key_value_and_a_bare_number() {
    let cases: Vec<(&str, String, &str, &str, &str)> = vec![
        (
            "a physics key",
            edit(GOOD, "eos: {", "eta: 1.2 code\n  eos: {"),
            "experiments/bad.yaml:4:8",
            "key `physics.eta` has value `1.2 code`",
            "a dimensionless number",
        ),
        (
            "a setup key (inside the tagged setup)",
            edit(GOOD, "amplitude: 1.0e-3", "amplitude: 2.0e-4 code"),
            "experiments/bad.yaml:2:",
            "key `setup.amplitude` has value `2.0e-4 code`",
            "a dimensionless number",
        ),
        (
            "an integer key",
            edit(
                GOOD,
                "cells_per_wavelength: 16",
                "cells_per_wavelength: 16 cells",
            ),
            "experiments/bad.yaml:2:",
            "key `setup.cells_per_wavelength` has value `16 cells`",
            "a whole number",
        ),
        (
            "a flow-mapping key",
            edit(
                GOOD,
                "t_end: 0.1 code }",
                "t_end: 0.1 code, courant: 0.3 yr }",
            ),
            "experiments/bad.yaml:5:",
            "key `integrator.courant` has value `0.3 yr`",
            "a dimensionless number",
        ),
    ];
    let mut table = String::new();
    for (name, text, at, kv, allowed) in &cases {
        let m = err(text);
        for w in [at, kv, allowed, &"without a unit"] {
            assert!(m.contains(w), "{name}: `{w}` missing from:\n{m}");
        }
        assert!(!m.contains("invalid type"), "{name}: serde's message:\n{m}");
        table.push_str(&format!("{name}:\n  {m}\n"));
    }
    // in a study: the key's path from the top of the file
    let m = study_err(&edit(&lowres(), "q: 0.375", "q: 0.375 code"), None);
    assert!(
        m.contains("key `stages.relax.physics.eos.q` has value `0.375 code`")
            && m.contains("a dimensionless number"),
        "{m}"
    );
    table.push_str(&format!("a key of a study stage:\n  {m}\n"));
    insta::assert_snapshot!("dimensionless_with_unit", table);
}

#[test]
fn a_velocity_vector_takes_three_quantities_in_any_velocity_unit() {
    let dusty_box = verification("dustybox.yaml");
    let kms = edit(
        &dusty_box,
        "v_dust: [1.0e-3 code, 0.0 code, 0.0 code]",
        "v_dust: [1 km/s, 0 m/s, -2 cm/s]",
    );
    let e = Experiment::from_yaml(&kms, Path::new("a.yaml")).unwrap();
    let dustsph::config::SetupConfig::DustyBox { v_dust, .. } = e.setup else {
        panic!("a dusty box")
    };
    let v = dustsph::units::velocity_cm_s();
    assert_eq!(v_dust, [1e5 / v, 0.0, -2.0 / v]);
    let two = edit(
        &dusty_box,
        "v_dust: [1.0e-3 code, 0.0 code, 0.0 code]",
        "v_dust: [1.0e-3 code, 0.0 code]",
    );
    let m = err(&two);
    assert!(m.contains("3 components") && m.contains("not 2"), "{m}");
}

#[test]
fn an_output_after_the_end_of_a_single_experiment_is_refused_and_one_at_the_end_is_not() {
    let late = format!("{GOOD}outputs: {{ at: [0.05 code, 0.2 code] }}\n");
    let m = err(&late);
    assert!(
        m.contains("experiments/bad.yaml:6:")
            && m.contains("key `outputs.at[1]`")
            && m.contains("at most its end, integrator.t_end"),
        "{m}"
    );
    let every = format!("{GOOD}outputs: {{ every: 0.5 code }}\n");
    assert!(
        err(&every).contains("key `outputs.every`"),
        "{}",
        err(&every)
    );
    let at_end = format!("{GOOD}outputs: {{ at: [0.1 code], every: 0.1 code }}\n");
    Experiment::from_yaml(&at_end, Path::new("good.yaml")).unwrap();
    insta::assert_snapshot!("output_after_the_end", m);
}

#[test]
fn an_output_after_a_study_stage_s_duration_is_refused_though_before_its_absolute_end() {
    use dustsph::config::study::Study;
    // the dust stage starts at t = 8000 yr and ends at 16000 yr: 9000 yr
    // counts from its start, so it is 1000 yr after the end
    let base = lowres();
    let late = edit(
        &base,
        "\n    outputs: { at: [400 yr]",
        "\n    outputs: { at: [9000 yr]",
    );
    let m = study_err(&late, None);
    for w in [
        "experiments/bad.yaml:",
        "key `stages.dust.outputs.at[0]` has value 9000 yr",
        "at most its duration, 8000 yr",
        "t = 8000 yr",
    ] {
        assert!(m.contains(w), "`{w}` missing from:\n{m}");
    }
    let at_end = edit(
        &base,
        "\n    outputs: { at: [400 yr]",
        "\n    outputs: { at: [8000 yr]",
    );
    Study::from_yaml(&at_end, Path::new("good.yaml"), None).unwrap();
    // a profile that shortens the stage and names its own outputs
    let short = edit(
        &base,
        "outputs: { every: 200 yr }",
        "outputs: { every: 500 yr }",
    );
    let p = study_err(&short, Some("smoke"));
    assert!(
        p.contains("key `profiles.smoke.stages.dust.outputs.every` has value 500 yr")
            && p.contains("at most its duration, 400 yr"),
        "{p}"
    );
    insta::assert_snapshot!("output_after_the_stage", format!("{m}\n{p}"));
}

#[test]
fn the_paper_studies_keep_the_run_ids_of_their_committed_results() {
    use dustsph::config::study::Study;
    let ids = |file: &str, profile: Option<&str>| {
        let p = crate::common::root().join("experiments/paper").join(file);
        Study::load(&p, profile)
            .unwrap()
            .runs
            .iter()
            .map(|r| format!("{} {}", r.id, r.label()))
            .collect::<Vec<_>>()
    };
    // RESULTS_VERSIONs 7 and 8 (issue 31) renamed every run: reports/paper
    // holds 8's reductions of the runs made again (issue 32) and 5's of the
    // others, which stand in for them; the 25 000-gas relaxation of 8 is
    // bitwise that of 5 (and is shipped, reference/relaxed)
    let paper = ids("lowres.yaml", Some("paper"));
    for want in [
        "e251a5b5115967eb relax",
        "83b1f5dfe379d460 dust[grain_size = 10 m]",
        "11a2c74a5225edf2 dust[grain_size = 10 cm]",
        "c8701bc96b763e7f dust[grain_size = 1 mm]",
        "938bd2a8382d8f8c dust[grain_size = 100 um]",
        "6e7ce4756be8bfb1 dust[grain_size = 10 um]",
        "31cd45e24fe5dd9a dust[grain_size = 1 um]",
    ] {
        assert!(paper.iter().any(|r| r == want), "{want} not in {paper:?}");
    }
    assert!(ids("highres.yaml", None).contains(&"be113d823f202124 relax".to_string()));
    assert!(ids("lowres.yaml", Some("smoke")).contains(&"eab474bab276615b relax".to_string()));
}

#[test]
fn a_relaxation_keys_on_the_gas_results_version_and_a_dust_run_on_the_whole_one() {
    // a change of the drag alone raises RESULTS_VERSION and renames every
    // dust run, but must not rename (and so recompute) a relaxation
    use dustsph::config::study::{results_version, Study, GAS_RESULTS_VERSION, RESULTS_VERSION};
    let p = crate::common::root().join("experiments/paper/lowres.yaml");
    let study = Study::load(&p, Some("smoke")).unwrap();
    let mut seen = (0, 0);
    for r in &study.runs {
        let want = if r.stage == "relax" {
            seen.0 += 1;
            GAS_RESULTS_VERSION
        } else {
            seen.1 += 1;
            RESULTS_VERSION
        };
        assert_eq!(results_version(&r.experiment), want, "{}", r.label());
    }
    assert!(seen.0 == 1 && seen.1 >= 1, "{seen:?}");
}

#[test]
fn every_resolved_config_parses_back_as_the_snapshot_stores_it() {
    // a snapshot's /Provenance/Config is `Experiment::to_yaml` of the run's
    // resolved config (physical units, `null` for what is unset): a user
    // or a tool (the Phantom export reads eta from it) must be able to
    // load it again (`dt_max: null` did not parse)
    use dustsph::config::study::Study;
    let dir = crate::common::root().join("experiments");
    let mut checked = 0;
    for sub in ["verification", "paper", "multigrain"] {
        for entry in std::fs::read_dir(dir.join(sub)).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().and_then(|e| e.to_str()) != Some("yaml") {
                continue;
            }
            let exps: Vec<Experiment> = match Study::load(&path, None) {
                Ok(study) => study.runs.iter().map(|r| r.experiment.clone()).collect(),
                Err(e) => panic!("{}: {e}", path.display()),
            };
            for e in exps {
                let text = e.to_yaml();
                let back = Experiment::from_yaml(&text, Path::new("<Provenance/Config>"))
                    .unwrap_or_else(|err| {
                        panic!(
                            "{}: written back, does not parse:\n{err}\n{text}",
                            path.display()
                        )
                    });
                // the same experiment to the digits written: physical units
                // keep 12 significant digits (the run id hashes the exact
                // code values, so a config read back from a snapshot is
                // the run to ~1e-12, not bitwise)
                assert_eq!(
                    back.to_yaml(),
                    text,
                    "{}: written back and read, another experiment",
                    path.display()
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 20, "{checked} configs");
}
