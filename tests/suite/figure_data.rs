//! The report's Figs. 1-6 drawn from measured data (report::figures): a
//! synthetic disk's `RunFigures` through JSON and back draws the same PNG
//! and SVG bytes as from memory, NaN and infinities included; the measure
//! does not depend on the thread count; Fig. 3's contours stay open where
//! they leave the grid; Fig. 6 counts the points beyond its frame and
//! draws none on its edge; Fig. 2 draws cells without dust in the
//! no-data grey.
use crate::common::{on_threads, root};
use dustsph::analytic::disk_model::PowerLawDisk;
use dustsph::audit::snapshot_data::{PhaseData, SnapshotData};
use dustsph::audit::DustRun;
use dustsph::config::study::Study;
use dustsph::report::figures::{self, Grid, RunFigures};
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use std::path::{Path, PathBuf};

const AU: f64 = dustsph::units::AU_CM;

fn model() -> PowerLawDisk {
    let s = Study::load(&root().join("experiments/paper/lowres.yaml"), None).unwrap();
    dustsph::audit::disk_model(&s).unwrap()
}

/// `n` particles of total mass `m_g` in 10-300 AU, Gaussian in z with
/// `z_scale` times the model's scale height, Keplerian, v_z settling at
/// `settle` Omega^2 z / Omega plus noise.
fn phase(
    model: &PowerLawDisk,
    n: usize,
    m_g: f64,
    z_scale: f64,
    settle: f64,
    seed: u64,
) -> PhaseData {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut p = PhaseData::default();
    for i in 0..n {
        let r = (10.0 + 290.0 * rng.random::<f64>()) * AU;
        let phi = std::f64::consts::TAU * rng.random::<f64>();
        let om = model.omega(r);
        let hz = model.sound_speed(r) / om;
        let z = z_scale * hz * rng.sample::<f64, _>(StandardNormal);
        let vk = model.v_kepler(r);
        let vz = -settle * om * z + 2e3 * rng.sample::<f64, _>(StandardNormal);
        p.id.push(i as u64);
        p.pos.push([r * phi.cos(), r * phi.sin(), z]);
        p.vel.push([-vk * phi.sin(), vk * phi.cos(), vz]);
        p.mass.push(m_g / n as f64);
        p.h.push(0.12 * r);
    }
    p
}

fn snapshot(model: &PowerLawDisk, t_yr: f64, dust_z: f64, seed: u64) -> SnapshotData {
    SnapshotData {
        time_yr: t_yr,
        gas: phase(model, 1500, model.disk_mass, 1.0, 0.0, seed),
        dust: phase(model, 600, 0.01 * model.disk_mass, dust_z, 0.3, seed + 1),
        ..Default::default()
    }
}

/// A dust run of `size_cm` whose outputs are its first and last snapshot
/// (so that nothing is read from disk).
fn run(model: &PowerLawDisk, label: &str, size_cm: f64, seed: u64) -> DustRun {
    let t0 = 8000.0;
    DustRun {
        label: label.into(),
        size_cm,
        first: snapshot(model, t0, 1.0, seed),
        at400: snapshot(model, t0 + 400.0, 0.7, seed + 10),
        after_transient: snapshot(model, t0 + 400.0, 0.7, seed + 10),
        last: snapshot(model, t0 + 800.0, 0.5, seed + 20),
        dust_yr: 800.0,
        outputs: vec![
            (0.0, PathBuf::from("not read")),
            (800.0, PathBuf::from("not read")),
        ],
    }
}

fn measured() -> &'static Vec<RunFigures> {
    static M: std::sync::OnceLock<Vec<RunFigures>> = std::sync::OnceLock::new();
    M.get_or_init(|| {
        let m = model();
        [("1 mm", 0.1, 1), ("100 um", 0.01, 100)]
            .iter()
            .map(|&(l, s, seed)| figures::measure(&m, &run(&m, l, s, seed)).unwrap())
            .collect()
    })
}

/// A fresh directory under the test target's scratch space (left there to
/// be looked at).
fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("figure_data_{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Figs. 1-6 of `runs` into `d`; the files written.
fn draw_all(d: &Path, runs: &[RunFigures]) -> Vec<PathBuf> {
    figures::register_font();
    let r: Vec<&RunFigures> = runs.iter().collect();
    let mut files = figures::fig1(d, &r).unwrap();
    files.extend(figures::fig2(d, &r).unwrap());
    files.extend(figures::fig3(d, &r).unwrap());
    files.extend(figures::fig4(d, &r).unwrap());
    files.extend(figures::fig5(d, &r).unwrap());
    files.extend(figures::fig6(d, &r).unwrap());
    files
}

/// Draw `runs` from memory and from their JSON; every file is the same.
fn assert_redraw_identical(name: &str, runs: &[RunFigures]) {
    let json: Vec<String> = runs
        .iter()
        .map(|r| serde_json::to_string(r).unwrap())
        .collect();
    let back: Vec<RunFigures> = json
        .iter()
        .map(|j| serde_json::from_str(j).unwrap())
        .collect();
    for (j, b) in json.iter().zip(&back) {
        assert_eq!(*j, serde_json::to_string(b).unwrap(), "JSON not stable");
    }
    let (a, b) = (dir(&format!("{name}_memory")), dir(&format!("{name}_json")));
    let fa = draw_all(&a, runs);
    let fb = draw_all(&b, &back);
    assert_eq!(fa.len(), 10, "{fa:?}");
    for (x, y) in fa.iter().zip(&fb) {
        assert_eq!(x.file_name(), y.file_name());
        assert!(
            std::fs::read(x).unwrap() == std::fs::read(y).unwrap(),
            "{} differs drawn from JSON",
            y.display()
        );
    }
}

#[test]
fn figures_redrawn_from_json_are_byte_identical() {
    let runs = measured();
    let r = &runs[0];
    assert_eq!(r.face_on_rho_d_g_cm3.values.len(), 140 * 140);
    assert_eq!(r.rho_d_z_150au.len(), 2);
    assert!(!r.vz_z.z_au.is_empty());
    assert!(r.face_on_rho_d_g_cm3.values.iter().any(|&v| v > 0.0));
    assert_redraw_identical("finite", runs);
}

#[test]
fn non_finite_values_survive_json_and_draw_the_same() {
    let mut runs = measured().clone();
    let r = &mut runs[1];
    r.face_on_rho_d_g_cm3.values[0] = f64::NAN;
    r.face_on_rho_d_g_cm3.values[1] = f64::INFINITY;
    r.edge_on_rho_d_g_cm3.values[5] = f64::NAN;
    r.mu.values[3] = f64::NAN;
    r.sigma_dust_g_cm2.y[4] = f64::NAN;
    r.rho_mid_dust_g_cm3.y[2] = f64::NEG_INFINITY;
    r.rho_d_z_150au[0].rho_d_g_cm3.y[40] = f64::NAN;
    r.vz_z.vz_m_s[0] = f64::NAN;
    r.vz_z.z_au[1] = f64::INFINITY;
    r.vz_z.eq22_m_s.y[7] = -0.0;
    let j = serde_json::to_string(&*r).unwrap();
    assert!(!j.contains("null"), "a value became null");
    assert!(j.contains("\"NaN\"") && j.contains("\"inf\"") && j.contains("\"-inf\""));
    let b: RunFigures = serde_json::from_str(&j).unwrap();
    assert!(b.face_on_rho_d_g_cm3.values[0].is_nan());
    assert_eq!(b.face_on_rho_d_g_cm3.values[1], f64::INFINITY);
    assert!(b.mu.values[3].is_nan());
    assert_eq!(b.rho_mid_dust_g_cm3.y[2], f64::NEG_INFINITY);
    assert!(b.vz_z.vz_m_s[0].is_nan());
    assert_eq!(b.vz_z.eq22_m_s.y[7].to_bits(), (-0.0f64).to_bits());
    // every finite value comes back with its bits
    let bits = |r: &RunFigures| -> Vec<u64> {
        r.face_on_rho_d_g_cm3
            .values
            .iter()
            .chain(&r.edge_on_rho_d_g_cm3.values)
            .chain(&r.mu.values)
            .chain(&r.vz_z.vz_m_s)
            .filter(|v| !v.is_nan())
            .map(|v| v.to_bits())
            .collect()
    };
    assert_eq!(bits(r), bits(&b));
    assert_redraw_identical("non_finite", &runs);
}

#[test]
fn measure_does_not_depend_on_the_thread_count() {
    let m = model();
    let r = run(&m, "1 mm", 0.1, 1);
    let one = on_threads(1, || {
        serde_json::to_string(&figures::measure(&m, &r).unwrap()).unwrap()
    });
    let three = on_threads(3, || {
        serde_json::to_string(&figures::measure(&m, &r).unwrap()).unwrap()
    });
    assert!(one == three, "the measure differs on 1 and 3 threads");
    assert!(one == serde_json::to_string(&measured()[0]).unwrap());
}

/// Whether `p` is on the grid's edge, and whether on the lines through its
/// outermost cell centres.
fn on_edge(g: &Grid, (x, y): (f64, f64)) -> (bool, bool) {
    let (dx, dy) = (
        (g.x1_au - g.x0_au) / g.nx as f64,
        (g.y1_au - g.y0_au) / g.ny as f64,
    );
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    (
        near(x, g.x0_au) || near(x, g.x1_au) || near(y, g.y0_au) || near(y, g.y1_au),
        near(x, g.x0_au + 0.5 * dx)
            || near(x, g.x1_au - 0.5 * dx)
            || near(y, g.y0_au + 0.5 * dy)
            || near(y, g.y1_au - 0.5 * dy),
    )
}

#[test]
fn contours_that_leave_the_grid_are_open_and_never_run_along_its_edge() {
    let (nx, ny) = (20usize, 10usize);
    let grid = |f: &dyn Fn(f64, f64) -> f64| Grid {
        nx,
        ny,
        x0_au: 2.0,
        x1_au: 200.0,
        y0_au: 0.0,
        y1_au: 60.0,
        values: (0..nx * ny)
            .map(|k| f((k % nx) as f64 + 0.5, (k / nx) as f64 + 0.5))
            .collect(),
    };
    // above 1 in the lower left: one open line from the bottom to the left,
    // ending at the outermost cell centres, nowhere on the edge
    let g = grid(&|i, j| 3.0 - i / 5.0 - j / 3.0);
    let lines = figures::open_contours(&g, 1.0).unwrap();
    assert_eq!(lines.len(), 1, "{lines:?}");
    let l = &lines[0];
    let (a, b) = (l[0], l[l.len() - 1]);
    assert!(l.len() > 3 && a != b, "{l:?}");
    assert!(on_edge(&g, a).1 && on_edge(&g, b).1, "{l:?}");
    assert!(l.iter().all(|&p| !on_edge(&g, p).0), "{l:?}");
    // above 1 along the whole bottom: one line across, at z = 24 AU
    let g = grid(&|_, j| 2.0 - j / 4.0);
    let lines = figures::open_contours(&g, 1.0).unwrap();
    assert_eq!(lines.len(), 1, "{lines:?}");
    let l = &lines[0];
    let (a, b) = (l[0], l[l.len() - 1]);
    assert!(a.0.min(b.0) < 10.0 && a.0.max(b.0) > 190.0, "{l:?}");
    assert!(on_edge(&g, a).1 && on_edge(&g, b).1, "{l:?}");
    assert!(l.iter().all(|p| (p.1 - 24.0).abs() < 1e-9), "{l:?}");
    // a bump inside the grid: one closed line
    let g = grid(&|i, j| 2.0 - ((i - 10.0).powi(2) + (j - 5.0).powi(2)).sqrt() / 2.0);
    let lines = figures::open_contours(&g, 1.0).unwrap();
    assert_eq!(lines.len(), 1);
    assert!(lines[0][0] == lines[0][lines[0].len() - 1]);
    assert!(lines[0].iter().all(|&p| !on_edge(&g, p).0));
}

#[test]
fn fig6_counts_the_points_beyond_its_frame_and_draws_none_there() {
    figures::register_font();
    let mut runs = measured().clone();
    let s = &mut runs[0].vz_z;
    for (z, v) in [
        (1.0, 600.0),
        (-3.0, -900.0),
        (2.0, f64::INFINITY),
        (55.0, 10.0),
    ] {
        s.z_au.push(z);
        s.vz_m_s.push(v);
    }
    let d = dir("fig6_off_scale");
    let r: Vec<&RunFigures> = runs.iter().collect();
    figures::fig6(&d, &r).unwrap();
    let svg = std::fs::read_to_string(d.join("fig6_vz_z.svg")).unwrap();
    let mut shown = 0;
    for (k, r) in runs.iter().enumerate() {
        let p: Vec<(f64, f64)> = r
            .vz_z
            .z_au
            .iter()
            .copied()
            .zip(r.vz_z.vz_m_s.iter().copied())
            .collect();
        let vmax = (1.05
            * p.iter()
                .map(|p| p.1.abs())
                .filter(|v| v.is_finite())
                .fold(1.0f64, f64::max))
        .min(400.0);
        let beyond_v = p.iter().filter(|p| p.1.abs() > vmax).count();
        let beyond_z = p
            .iter()
            .filter(|p| p.1.abs() <= vmax && p.0.abs() > 40.0)
            .count();
        shown += p.len() - beyond_v - beyond_z;
        if k == 0 {
            // the 1 mm panel: the three injected beyond 400 m/s, one beyond 40 AU
            assert!(vmax == 400.0 && beyond_v >= 3 && beyond_z >= 1);
        }
        let w = |n: usize| if n == 1 { "point" } else { "points" };
        for (n, what) in [
            (beyond_v, format!("beyond ±{vmax:.0} m/s")),
            (beyond_z, "beyond ±40 AU".into()),
        ] {
            let note = format!("{n} {} {what} not shown", w(n));
            assert_eq!(svg.contains(&note), n > 0, "{note}");
        }
    }
    // every point inside the frame is drawn, plus one legend marker a panel
    assert_eq!(svg.matches("<circle").count(), shown + 2);
}

#[test]
fn fig2_draws_cells_without_dust_in_the_no_data_grey() {
    figures::register_font();
    let mut r = measured()[0].clone();
    let g = &mut r.edge_on_rho_d_g_cm3;
    let empty = g.values.iter().filter(|&&v| v == 0.0).count();
    g.values[0] = 0.0;
    let d = dir("fig2_no_data");
    figures::fig2(&d, &[&r]).unwrap();
    let img = image::open(d.join("fig2_edge_on.png")).unwrap().to_rgb8();
    let count = |c: [u8; 3]| img.pixels().filter(|p| p.0 == c).count();
    // the no-data cells and the colour bar's swatch
    assert!(count([190, 190, 190]) > 100, "{empty} empty cells");
    assert_eq!(count([20, 20, 30]), 0);
}
