//! `dustsph export phantom` (issue 23): the dump reads back through
//! sarracen (scripts/readers/phantom_export_check.py) with dustsph's particles,
//! units, dust types and star; its density map is dustsph's; each grain
//! size is one Phantom dust type; a type without one mass is refused; and
//! splash draws it.
use crate::common::{finite_median, root, tol};
use dustsph::config::study::Study;
use dustsph::io::phantom;
use dustsph::io::snapshot::{self, Provenance};
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dustsph_phantom_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `dustsph export phantom SNAPSHOT -o DUMP`: its output.
fn export_cli(snap: &Path, dump: &Path) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_dustsph"))
        .args(["export", "phantom"])
        .arg(snap)
        .arg("-o")
        .arg(dump)
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "export failed:\n{text}");
    text
}

/// scripts/readers/phantom_export_check.py on a dump and its snapshot: its JSON.
fn sarracen_check(
    dump: &Path,
    snap: &Path,
    annuli: Option<(f64, f64, usize)>,
) -> serde_json::Value {
    let mut c = Command::new("python3");
    c.arg(root().join("scripts/readers/phantom_export_check.py"))
        .arg(dump)
        .arg(snap);
    if let Some((a, b, n)) = annuli {
        c.args([a.to_string(), b.to_string(), n.to_string()]);
    }
    let o = c
        .output()
        .expect("python3 with sarracen (pip install sarracen)");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        o.status.success(),
        "sarracen could not read the dump:\n{err}"
    );
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {err}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The smoke matrix's run of `stage` (and matrix `point`): its final snapshot.
fn smoke_final(stage: &str, point: Option<&str>) -> PathBuf {
    let (runs, _) = crate::pipeline::smoke_matrix();
    let study = Study::load(&root().join("experiments/paper/lowres.yaml"), Some("smoke")).unwrap();
    let r = study
        .runs
        .iter()
        .find(|r| r.stage == stage && r.point.as_deref() == point)
        .unwrap();
    runs.join(&r.id).join("final.h5")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn sarracen_reads_back_positions_velocities_masses_h_types_sink_and_units() {
    let snap = smoke_final("dust", Some("grain_size = 1 mm"));
    let dir = scratch("roundtrip");
    let dump = dir.join("dust_00000");
    let out = export_cli(&snap, &dump);
    eprintln!("{out}");
    let e = phantom::from_snapshot(&snap).unwrap();
    let l = snapshot::read(&snap).unwrap();
    let j = sarracen_check(&dump, &snap, None);
    eprintln!("{j}");
    // every particle, matched by id; positions, velocities, masses bitwise
    assert_eq!(j["matched"], j["snapshot_particles"]);
    assert_eq!(j["matched"].as_u64().unwrap() as usize, l.particles.len());
    for k in ["pos", "vel", "mass"] {
        assert_eq!(f(&j["max_error"][k]), 0.0, "{k}: {j}");
    }
    // h is hfact (m / rho_own)^(1/3) to single precision, so that the
    // density sarracen rebuilds, m (hfact / h)^3, is the snapshot's Density
    assert!(
        f(&j["max_error"]["h"]) <= tol("phantom_export_h_single"),
        "{j}"
    );
    assert!(
        f(&j["max_error"]["rho"]) <= tol("phantom_export_density_rebuilt"),
        "{j}"
    );
    // gas itype 1, the one grain size itype 7
    let n_gas = l.particles.count(dustsph::particles::Phase::Gas);
    let n_dust = l.particles.len() - n_gas;
    assert_eq!(j["types"]["1"].as_u64().unwrap() as usize, n_gas, "{j}");
    assert_eq!(j["types"]["7"].as_u64().unwrap() as usize, n_dust, "{j}");
    assert_eq!(j["wrong_type"].as_u64(), Some(0));
    // header: units, hfact = eta, time, one dust species with its size and density
    let p = &j["params"];
    assert_eq!(f(&p["udist"]), dustsph::units::LENGTH_CM);
    assert_eq!(f(&p["umass"]), dustsph::units::MASS_G);
    assert_eq!(f(&p["utime"]), dustsph::units::time_s());
    assert_eq!(f(&p["hfact"]), 1.2);
    assert_eq!(f(&p["time"]), l.time);
    assert_eq!(f(&p["ndustlarge"]), 1.0);
    assert_eq!(f(&p["idust"]), 7.0);
    let gs = p["grainsize"].as_array().unwrap();
    let gd = p["graindens"].as_array().unwrap();
    assert_eq!(gs.len(), 1);
    // 1 mm and 1 g/cm^3, in code units through udist and umass
    assert!(rel(f(&gs[0]) * f(&p["udist"]), 0.1) < 1e-12, "{gs:?}");
    assert!(
        rel(f(&gd[0]) * f(&p["umass"]) / f(&p["udist"]).powi(3), 1.0) < 1e-12,
        "{gd:?}"
    );
    // the star as the sink
    let s = l.star.unwrap();
    let k = &j["sink"];
    assert_eq!(f(&k["m"]), s.mass);
    assert_eq!(f(&k["h"]), s.accretion_radius);
    for (d, c) in ["x", "y", "z"].iter().enumerate() {
        assert_eq!(f(&k[c]), s.pos[d], "{c}");
    }
    for (d, c) in ["vx", "vy", "vz"].iter().enumerate() {
        assert_eq!(f(&k[c]), s.vel[d], "{c}");
    }
    // with dustsph's raw h (gas and dust neighbours) a Phantom reader's
    // density would be about n_all / n_own = 2 times too high: measured
    for d in &e.raw_h {
        eprintln!(
            "raw h: itype {} density / rho_own median {:.4} [{:.4}, {:.4}]",
            d.itype, d.median, d.min, d.max
        );
        assert!(d.median > 1.5, "{d:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// dustsph's own surface density map of the gas (SPH interpolation,
/// `report::maps::Field`, integrated over z), averaged over logarithmic
/// annuli about the star, cgs.
fn dustsph_sigma_map(
    gas: &dustsph::audit::snapshot_data::PhaseData,
    r_lo: f64,
    r_hi: f64,
    n: usize,
) -> Vec<f64> {
    let field = dustsph::report::maps::Field::new(gas);
    let h_max = gas.h.iter().cloned().fold(0.0, f64::max);
    let z_max = gas.pos.iter().map(|p| p[2].abs()).fold(0.0, f64::max) + 2.0 * h_max;
    // z nodes crowded at the midplane: z = z_max sinh(a u) / sinh(a)
    let nz = 600;
    let a = 6.0f64;
    let zs: Vec<f64> = (0..=nz)
        .map(|k| z_max * (a * (2.0 * k as f64 / nz as f64 - 1.0)).sinh() / a.sinh())
        .collect();
    let (l0, l1) = (r_lo.ln(), r_hi.ln());
    let (n_r, n_phi) = (6, 48);
    (0..n)
        .map(|b| {
            let (e0, e1) = (
                (l0 + (l1 - l0) * b as f64 / n as f64).exp(),
                (l0 + (l1 - l0) * (b + 1) as f64 / n as f64).exp(),
            );
            // area-weighted mean over the annulus: uniform in R^2
            let mut pts = vec![];
            for i in 0..n_r {
                let r = (e0 * e0 + (e1 * e1 - e0 * e0) * (i as f64 + 0.5) / n_r as f64).sqrt();
                for k in 0..n_phi {
                    let phi = (k as f64 + 0.5) * std::f64::consts::TAU / n_phi as f64;
                    for &z in &zs {
                        pts.push([r * phi.cos(), r * phi.sin(), z]);
                    }
                }
            }
            let rho = field.on(&pts);
            let mut sum = 0.0;
            for col in rho.chunks(zs.len()) {
                for w in 0..nz {
                    sum += 0.5 * (col[w] + col[w + 1]) * (zs[w + 1] - zs[w]);
                }
            }
            sum / (n_r * n_phi) as f64
        })
        .collect()
}

#[test]
fn sarracen_surface_density_map_of_the_relaxed_disk_is_dustsphs_beyond_20_au() {
    // the relaxed gas disk, and the gas of the 1 mm run 400 yr after the
    // dust was added (where the dump's h is not dustsph's raw h)
    let dir = scratch("map");
    for (stage, point) in [("relax", None), ("dust", Some("grain_size = 1 mm"))] {
        let snap = smoke_final(stage, point);
        eprintln!("{stage} {point:?}:");
        sigma_map_agrees(&snap, &dir.join(format!("{stage}_00000")));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

fn sigma_map_agrees(snap: &Path, dump: &Path) {
    let (snap, dump) = (snap.to_path_buf(), dump.to_path_buf());
    export_cli(&snap, &dump);
    let (r_lo, r_hi, n) = (20.0, 250.0, 8);
    let j = sarracen_check(&dump, &snap, Some((r_lo, r_hi, n)));
    let data = dustsph::audit::snapshot_data::read(&snap).unwrap();
    let au = dustsph::units::AU_CM;
    let ours = dustsph_sigma_map(&data.gas, r_lo * au, r_hi * au, n);
    let (_, binned) = dustsph::report::maps::sigma_profile(&data.gas, r_lo * au, r_hi * au, n);
    let theirs: Vec<f64> = j["sigma_cgs"].as_array().unwrap().iter().map(f).collect();
    let dev: Vec<f64> = theirs.iter().zip(&ours).map(|(t, o)| t / o - 1.0).collect();
    let dev_binned: Vec<f64> = theirs
        .iter()
        .zip(&binned)
        .map(|(t, o)| t / o - 1.0)
        .collect();
    eprintln!(
        "annuli {r_lo}-{r_hi} AU, {n} logarithmic: Sigma sarracen / dustsph map - 1 = {dev:+.4?}"
    );
    eprintln!("  sarracen / dustsph sigma_profile (binned masses) - 1 = {dev_binned:+.4?}");
    let mid_ours: Vec<f64> = {
        let field = dustsph::report::maps::Field::new(&data.gas);
        let (l0, l1) = ((r_lo * au).ln(), (r_hi * au).ln());
        (0..n)
            .map(|b| {
                let r = (l0 + (l1 - l0) * (b as f64 + 0.5) / n as f64).exp();
                field.azimuthal(r, 0.0, 64)
            })
            .collect()
    };
    let mid: Vec<f64> = j["rho_mid_cgs"].as_array().unwrap().iter().map(f).collect();
    let dev_mid: Vec<f64> = mid
        .iter()
        .zip(&mid_ours)
        .map(|(t, o)| t / o - 1.0)
        .collect();
    eprintln!("  midplane density, sarracen slice / dustsph map (raw h) - 1 = {dev_mid:+.4?} (not judged: the dump's h is larger where there is dust)");
    let med = finite_median(dev.iter().map(|d| d.abs()).collect());
    let worst = dev.iter().map(|d| d.abs()).fold(0.0, f64::max);
    eprintln!("  median |dev| {med:.4}, worst annulus {worst:.4}");
    assert!(
        med <= tol("phantom_export_sigma_map"),
        "median |Sigma_sarracen / Sigma_dustsph - 1| = {med} over {dev:?}"
    );
}

/// A small disk with two grain sizes (1 mm from the experiment, 1 cm laid
/// on top), initialised and written as a snapshot.
fn two_size_snapshot(dir: &Path) -> PathBuf {
    let mut e = crate::common::experiment("experiments/paper/bench_disk.yaml");
    if let dustsph::config::SetupConfig::Disk { n_gas, .. } = &mut e.setup {
        *n_gas = 400;
    }
    let mut sim = dustsph::runner::build(&e).unwrap();
    let mut second = e.add_dust.clone().unwrap();
    second.grains.size = dustsph::units::cm_to_code(1.0);
    dustsph::runner::add_dust(&mut sim.particles, &second);
    sim.initialise().unwrap();
    let path = dir.join("two.h5");
    snapshot::write(&path, &sim, &e, &Provenance::default()).unwrap();
    path
}

#[test]
fn two_grain_sizes_are_dust_types_7_and_8_with_their_grainsize_list() {
    let dir = scratch("two");
    let snap = two_size_snapshot(&dir);
    let dump = dir.join("two_00000");
    let out = export_cli(&snap, &dump);
    eprintln!("{out}");
    let j = sarracen_check(&dump, &snap, None);
    eprintln!("{j}");
    assert_eq!(j["types"]["1"].as_u64(), Some(400), "{j}");
    assert_eq!(j["types"]["7"].as_u64(), Some(400), "{j}");
    assert_eq!(j["types"]["8"].as_u64(), Some(400), "{j}");
    assert_eq!(j["wrong_type"].as_u64(), Some(0), "{j}");
    let p = &j["params"];
    assert_eq!(f(&p["ndustlarge"]), 2.0);
    assert_eq!(f(&p["udist"]), dustsph::units::LENGTH_CM);
    assert_eq!(f(&p["umass"]), dustsph::units::MASS_G);
    assert_eq!(f(&p["utime"]), dustsph::units::time_s());
    assert_eq!(j["sink"]["m"].as_f64(), Some(1.0), "{j}");
    let gs: Vec<f64> = p["grainsize"].as_array().unwrap().iter().map(f).collect();
    let gd: Vec<f64> = p["graindens"].as_array().unwrap().iter().map(f).collect();
    assert_eq!(gs.len(), 2);
    let cm = |s: f64| s * f(&p["udist"]);
    assert!(
        rel(cm(gs[0]), 0.1) < 1e-12 && rel(cm(gs[1]), 1.0) < 1e-12,
        "{gs:?}"
    );
    assert_eq!(gd[0], gd[1]);
    assert!(
        f(&j["max_error"]["rho"]) <= tol("phantom_export_density_rebuilt"),
        "{j}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_particle_type_without_one_mass_is_refused() {
    let dir = scratch("mass");
    let snap = two_size_snapshot(&dir);
    let mut l = snapshot::read(&snap).unwrap();
    let rho = vec![1.0; l.particles.len()];
    phantom::from_loaded(&l, &rho, 1.2).unwrap();
    let i = l.particles.len() - 1;
    l.particles.mass[i] *= 1.5;
    let err = phantom::from_loaded(&l, &rho, 1.2).unwrap_err();
    assert!(err.contains("one mass per particle type"), "{err}");
    let o = Command::new(env!("CARGO_BIN_EXE_dustsph"))
        .args(["export", "phantom", "/nonexistent.h5", "-o"])
        .arg(dir.join("x"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(!dir.join("x").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn splash_renders_the_dump_to_a_png_that_shows_the_disk() {
    let Ok(splash) = which("splash") else {
        eprintln!("splash is not on PATH: the splash test is SKIPPED (apt-get install splash)");
        return;
    };
    let dir = scratch("splash");
    let snap = two_size_snapshot(&dir);
    let dump = dir.join("disk_00000");
    export_cli(&snap, &dump);
    // non-interactive: x, y, render column 6 (density), to a PNG device
    let o = Command::new(splash)
        .current_dir(&dir)
        .args([
            "-phantom",
            "disk_00000",
            "-x",
            "1",
            "-y",
            "2",
            "-r",
            "6",
            "-dev",
            "out.png",
        ])
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    eprintln!("{text}");
    assert!(o.status.success(), "{text}");
    assert!(text.contains("n(gas) =  400"), "{text}");
    let png = dir.join("out.png");
    let img = image::open(&png)
        .unwrap_or_else(|e| panic!("{}: {e}\n{text}", png.display()))
        .to_rgb8();
    // inside the plot frame (left of the colour bar, above the axis labels):
    // the rendered disk, in many colours of the colour map
    let (w, h) = img.dimensions();
    let mut colours = std::collections::BTreeSet::new();
    for y in (h / 20)..(h * 88 / 100) {
        for x in (w / 5)..(w * 3 / 4) {
            let p = img.get_pixel(x, y).0;
            if !(p[0] == p[1] && p[1] == p[2]) {
                colours.insert(p);
            }
        }
    }
    eprintln!("{} distinct colours in the frame", colours.len());
    assert!(
        colours.len() > 50,
        "{} colours: blank render?",
        colours.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn which(name: &str) -> Result<PathBuf, ()> {
    std::env::var_os("PATH")
        .and_then(|p| {
            std::env::split_paths(&p)
                .map(|d| d.join(name))
                .find(|c| c.is_file())
        })
        .ok_or(())
}
