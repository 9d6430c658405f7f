//! The field's own readers see in a dustsph snapshot what dustsph sees
//! (issue 23): yt's SPH projections and slices, pynbody's families and
//! profiles, and the README's recipes for h5py, yt, pynbody and sarracen,
//! each run as written. The snapshot is the smoke study's relaxed disk
//! with its 1 mm grains, 400 yr after they were added.
//!
//! Conventions the readers assume (what `scripts/readers/` does about each):
//! - yt takes `SmoothingLength` as the kernel's support radius; dustsph
//!   stores h, with the support at 2h: the gas's `smoothing_length` is
//!   redefined as 2h. yt's GADGET frontend smooths PartType0 only, so the
//!   dust is loaded as a stream dataset of its own.
//! - pynbody files PartType3 as dark matter: `scripts/readers/config.ini`
//!   makes it the `dust` family. It reads h as `smooth` and does not
//!   interpolate with it for profiles.
use crate::common::{finite_median, root, tol};
use crate::pipeline::{smoke_matrix, smoke_output};
use dustsph::audit::snapshot_data::{self, PhaseData};
use dustsph::report::maps::{sigma_profile, surface_density_map, Field};
use dustsph::units;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The relaxed smoke disk with 1 mm grains (gas, dust and the star).
fn disk_snapshot() -> PathBuf {
    let (runs, _) = smoke_matrix();
    smoke_output(runs, "1 mm", 400.0)
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dustsph_readers_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run `scripts/readers/<script> SNAPSHOT OUT.json` from scripts/readers
/// (pynbody reads its config.ini there) and parse what it wrote.
fn reader(script: &str, snapshot: &Path, extra: &[&str]) -> Value {
    let dir = scratch(script.trim_end_matches(".py"));
    let out = dir.join("out.json");
    let o = Command::new("python3")
        .current_dir(root().join("scripts/readers"))
        .arg(script)
        .arg(snapshot)
        .arg(&out)
        .args(extra)
        .output()
        .expect("python3 (run `make pydeps`)");
    assert!(
        o.status.success(),
        "{script} failed (yt, pynbody, sarracen come from `make pydeps`):\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let v = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    v
}

fn floats(v: &Value, key: &str) -> Vec<f64> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("{key} missing: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// dustsph's surface density of `phase` (mass over area) in the reader's
/// annuli, and the median of |reader / dustsph - 1| over them.
fn sigma_deviation(phase: &PhaseData, edges_au: &[f64], reader: &[f64]) -> (f64, Vec<f64>) {
    let n = edges_au.len() - 1;
    let (_, ours) = sigma_profile(
        phase,
        edges_au[0] * units::AU_CM,
        edges_au[n] * units::AU_CM,
        n,
    );
    let ratios: Vec<f64> = ours.iter().zip(reader).map(|(o, r)| r / o).collect();
    (
        finite_median(ratios.iter().map(|r| (r - 1.0).abs()).collect()),
        ratios,
    )
}

/// The mean of an `n` x `n` map over `width_au` (about its centre) in each
/// annulus, as scripts/readers/yt_maps.py averages yt's.
fn annulus_means(map: &[f64], width_au: f64, n: usize, edges_au: &[f64]) -> Vec<f64> {
    let c = |i: usize| (i as f64 + 0.5) / n as f64 * width_au - 0.5 * width_au;
    edges_au
        .windows(2)
        .map(|e| {
            let (mut s, mut k) = (0.0, 0usize);
            for row in 0..n {
                for i in 0..n {
                    let r = c(i).hypot(c(row));
                    if r >= e[0] && r < e[1] {
                        s += map[row * n + i];
                        k += 1;
                    }
                }
            }
            s / k as f64
        })
        .collect()
}

#[test]
fn yt_surface_densities_and_midplane_slice_match_dustsph_maps() {
    let snap = disk_snapshot();
    let ours = snapshot_data::read(&snap).unwrap();
    let yt = reader("yt_maps.py", &snap, &[]);
    let edges = floats(&yt, "edges_au");
    let width_cm = yt["projection_width_au"].as_f64().unwrap() * units::AU_CM;
    let n = yt["projection_pixels"].as_u64().unwrap() as usize;
    let t = tol("readers_surface_density");
    for (phase, key) in [(&ours.gas, "sigma_gas"), (&ours.dust, "sigma_dust")] {
        // dustsph's projection on yt's pixels, averaged over the same pixels
        let map = surface_density_map(phase, [0.0, 0.0], width_cm, n);
        let ring = annulus_means(&map, width_cm / units::AU_CM, n, &edges);
        let theirs = floats(&yt, key);
        let ratios: Vec<f64> = theirs.iter().zip(&ring).map(|(a, b)| a / b).collect();
        let dev = finite_median(ratios.iter().map(|r| (r - 1.0).abs()).collect());
        // beside it, the plain mass over area, which a projection smooths
        // over h (about 10% per annulus at the smoke disk's 1000 gas)
        let (plain, _) = sigma_deviation(phase, &edges, &theirs);
        eprintln!("yt {key}: median |ratio - 1| {dev:.2e} against dustsph's projection ({plain:.3} against mass over area); ratios {ratios:.4?}");
        assert!(
            dev < t,
            "yt {key} deviates by {dev:.4} (median over annuli) > {t}: {ratios:.4?}"
        );
    }
    // the midplane slice, pixel by pixel, beyond 20 AU where the gas is
    let field = Field::new(&ours.gas);
    let (x, y, rho) = (
        floats(&yt, "slice_x_au"),
        floats(&yt, "slice_y_au"),
        floats(&yt, "slice_rho"),
    );
    let devs: Vec<f64> = (0..rho.len())
        .filter(|&k| x[k].hypot(y[k]) > 20.0)
        .filter_map(|k| {
            let o = field.rho([x[k] * units::AU_CM, y[k] * units::AU_CM, 0.0]);
            (o > 0.0).then(|| (rho[k] / o - 1.0).abs())
        })
        .collect();
    let n = devs.len();
    let dev = finite_median(devs);
    let t = tol("readers_midplane_density");
    eprintln!("yt midplane slice: median |ratio - 1| {dev:.2e} over {n} pixels");
    assert!(
        dev < t,
        "yt's midplane slice deviates by {dev:.3e} (median over {n} pixels) > {t}"
    );
}

#[test]
fn pynbody_lists_the_dust_as_a_family_of_its_own_and_its_profiles_match() {
    let snap = disk_snapshot();
    let ours = snapshot_data::read(&snap).unwrap();
    let star = dustsph::io::snapshot::read(&snap).unwrap().star.unwrap();
    let pb = reader("pynbody_profile.py", &snap, &[]);
    let fams = pb["families"].as_object().unwrap();
    let count = |f: &str| fams.get(f).and_then(|v| v.as_u64());
    assert_eq!(count("gas"), Some(ours.gas.len() as u64), "{fams:?}");
    assert_eq!(count("dust"), Some(ours.dust.len() as u64), "{fams:?}");
    assert_eq!(count("star"), Some(1), "the central star: {fams:?}");
    assert_eq!(count("dm"), None, "nothing is dark matter: {fams:?}");
    let m = pb["star_mass_g"].as_f64().unwrap();
    let ours_g = star.mass * units::MASS_G;
    assert!((m / ours_g - 1.0).abs() < 1e-12, "star {m} g vs {ours_g} g");
    let edges = floats(&pb, "edges_au");
    let t = tol("readers_surface_density");
    for (phase, key) in [(&ours.gas, "sigma_gas"), (&ours.dust, "sigma_dust")] {
        let (dev, ratios) = sigma_deviation(phase, &edges, &floats(&pb, key));
        eprintln!("pynbody {key}: median |ratio - 1| {dev:.2e}; ratios {ratios:.4?}");
        assert!(
            dev < t,
            "pynbody {key} deviates by {dev:.4} > {t}: {ratios:.4?}"
        );
    }
}

/// The fenced blocks of the README's "Reading the output" section, in
/// order: (language, code).
fn readme_recipes() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = text
        .find("\n## Reading the output\n")
        .expect("README has a \"Reading the output\" section");
    let rest = &text[start + 1..];
    let section = &rest[..rest[3..].find("\n## ").map_or(rest.len(), |k| k + 3)];
    let mut blocks = vec![];
    let mut lines = section.lines();
    while let Some(l) = lines.next() {
        if let Some(lang) = l.strip_prefix("```").filter(|s| !s.is_empty()) {
            let code: Vec<&str> = lines.by_ref().take_while(|l| *l != "```").collect();
            blocks.push((lang.to_string(), code.join("\n") + "\n"));
        }
    }
    blocks
}

#[test]
fn every_recipe_in_the_readme_reading_the_output_section_runs_as_written() {
    let recipes = readme_recipes();
    let langs: Vec<&str> = recipes.iter().map(|(l, _)| l.as_str()).collect();
    assert!(
        langs.iter().filter(|l| **l == "python").count() >= 4,
        "the h5py, yt, pynbody and sarracen recipes at least: {langs:?}"
    );
    // the directory the recipes speak of: the snapshot and pynbody's config
    let dir = scratch("recipes");
    std::fs::copy(disk_snapshot(), dir.join("snapshot.h5")).unwrap();
    std::fs::copy(
        root().join("scripts/readers/config.ini"),
        dir.join("config.ini"),
    )
    .unwrap();
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_dustsph")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    for (k, (lang, code)) in recipes.iter().enumerate() {
        let (prog, file) = match lang.as_str() {
            "python" => ("python3", format!("recipe{k}.py")),
            "sh" | "bash" => ("bash", format!("recipe{k}.sh")),
            other => panic!("recipe {k} in a language the test cannot run: {other}"),
        };
        std::fs::write(dir.join(&file), code).unwrap();
        let o = Command::new(prog)
            .current_dir(&dir)
            .env("PATH", &path)
            .arg(&file)
            .output()
            .unwrap();
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success(),
            "README recipe {k} ({lang}) failed:\n{code}\n{out}{}",
            String::from_utf8_lossy(&o.stderr)
        );
        eprintln!("recipe {k} ({lang}): {}", out.lines().next().unwrap_or(""));
    }
    // the yt, sarracen and splash recipes drew their maps
    for png in [
        "gas_surface_density.png",
        "gas_sarracen.png",
        "disk_splash.png",
    ] {
        assert!(dir.join(png).exists(), "{png} not drawn");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
