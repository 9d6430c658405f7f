//! The paper's figures and the figures it lacks, one function per figure,
//! one style: DejaVu Sans (committed, `assets/fonts`), labelled axes with
//! units, legends, colour bars. Lines go to PNG and SVG, maps to PNG. Every
//! file is written beside its final name and renamed (atomic).

use super::maps::{sigma_profile, Field};
use super::RunData;
use crate::analytic::disk_model::{self as dm, PowerLawDisk};
use crate::analytic::drift;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use std::path::{Path, PathBuf};

const AU: f64 = crate::units::AU_CM;
const FONT: &str = "sans-serif";

/// Register the committed font (idempotent).
pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            include_bytes!("../../assets/fonts/DejaVuSans.ttf"),
        );
    });
}

type Res = Result<(), String>;
/// A labelled curve.
type Curve = (String, Vec<(f64, f64)>);
/// A labelled set of polylines (contours).
type Contours = (String, Vec<Vec<(f64, f64)>>);
/// A panel: title, points, line.
type Panel = (String, Vec<(f64, f64)>, Vec<(f64, f64)>);

/// The legend, one style for every figure.
macro_rules! legend {
    ($chart:expr) => {
        $chart
            .configure_series_labels()
            .label_font((FONT, 12))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?
    };
}

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}

/// Temp name with the final extension (the encoders read it).
fn temp(path: &Path) -> PathBuf {
    let stem = path.file_stem().unwrap_or_default().to_string_lossy();
    let ext = path.extension().unwrap_or_default().to_string_lossy();
    path.with_file_name(format!(".{stem}.{}.tmp.{ext}", std::process::id()))
}

fn finish(tmp: &Path, path: &Path) -> Res {
    std::fs::rename(tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Draw with `$f` on one backend into `$path` (temp file, then rename).
macro_rules! draw_to {
    ($backend:ident, $path:expr, $size:expr, $f:ident, $($arg:expr),*) => {{
        let t = temp(&$path);
        {
            let root = $backend::new(&t, $size).into_drawing_area();
            root.fill(&WHITE).map_err(err)?;
            $f(&root, $($arg),*)?;
            root.present().map_err(err)?;
        }
        finish(&t, &$path)?;
    }};
}

macro_rules! png_and_svg {
    ($dir:expr, $stem:expr, $size:expr, $f:ident, $($arg:expr),*) => {{
        let png = $dir.join(format!("{}.png", $stem));
        draw_to!(BitMapBackend, png, $size, $f, $($arg),*);
        let svg = $dir.join(format!("{}.svg", $stem));
        draw_to!(SVGBackend, svg, $size, $f, $($arg),*);
        Ok::<Vec<PathBuf>, String>(vec![png, svg])
    }};
}

macro_rules! png_only {
    ($dir:expr, $stem:expr, $size:expr, $f:ident, $($arg:expr),*) => {{
        let png = $dir.join(format!("{}.png", $stem));
        draw_to!(BitMapBackend, png, $size, $f, $($arg),*);
        Ok::<Vec<PathBuf>, String>(vec![png])
    }};
}

fn palette(k: usize, n: usize) -> RGBColor {
    let t = if n <= 1 {
        0.0
    } else {
        k as f32 / (n - 1) as f32
    };
    ViridisRGB.get_color(0.9 * t)
}

/// A log-density map: cells of `values` (log10, NaN = empty) on a grid.
struct Map {
    nx: usize,
    ny: usize,
    x: (f64, f64),
    y: (f64, f64),
    log_rho: Vec<f64>,
    title: String,
}

fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &Map,
    range: (f64, f64),
    xl: &str,
    yl: &str,
) -> Res {
    let mut chart = ChartBuilder::on(area)
        .caption(&m.title, (FONT, 16))
        .margin(6)
        .x_label_area_size(34)
        .y_label_area_size(44)
        .build_cartesian_2d(m.x.0..m.x.1, m.y.0..m.y.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(xl)
        .y_desc(yl)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()
        .map_err(err)?;
    let (dx, dy) = ((m.x.1 - m.x.0) / m.nx as f64, (m.y.1 - m.y.0) / m.ny as f64);
    chart
        .draw_series(
            (0..m.ny)
                .flat_map(|j| (0..m.nx).map(move |i| (i, j)))
                .map(|(i, j)| {
                    let v = m.log_rho[j * m.nx + i];
                    let c = if v.is_finite() {
                        ViridisRGB.get_color_normalized(v as f32, range.0 as f32, range.1 as f32)
                    } else {
                        RGBColor(20, 20, 30)
                    };
                    let x0 = m.x.0 + i as f64 * dx;
                    let y0 = m.y.0 + j as f64 * dy;
                    Rectangle::new([(x0, y0), (x0 + dx, y0 + dy)], c.filled())
                }),
        )
        .map_err(err)?;
    Ok(())
}

fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    range: (f64, f64),
    label: &str,
) -> Res {
    let mut chart = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(40)
        .margin_right(10)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..1.0, range.0..range.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(label)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()
        .map_err(err)?;
    let n = 100;
    let step = (range.1 - range.0) / n as f64;
    chart
        .draw_series((0..n).map(|k| {
            let v = range.0 + k as f64 * step;
            Rectangle::new(
                [(0.0, v), (1.0, v + step)],
                ViridisRGB
                    .get_color_normalized(v as f32, range.0 as f32, range.1 as f32)
                    .filled(),
            )
        }))
        .map_err(err)?;
    Ok(())
}

fn log_range(maps: &[Map], decades: f64) -> (f64, f64) {
    let hi = maps
        .iter()
        .flat_map(|m| m.log_rho.iter().copied())
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    (hi - decades, hi)
}

fn draw_panels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    maps: &[Map],
    cols: usize,
    xl: &str,
    yl: &str,
    title: &str,
) -> Res {
    let root = root.titled(title, (FONT, 20)).map_err(err)?;
    let (main, bar) = root.split_horizontally(root.dim_in_pixel().0 - 110);
    let rows = maps.len().div_ceil(cols);
    let range = log_range(maps, 5.0);
    for (m, a) in maps.iter().zip(main.split_evenly((rows, cols))) {
        draw_map(&a, m, range, xl, yl)?;
    }
    colour_bar(&bar, range, "log10 rho_d [g/cm^3]")
}

fn face_on_maps(runs: &[&RunData]) -> Vec<Map> {
    let n = 140;
    let half = 300.0;
    runs.iter()
        .map(|r| {
            let f = Field::new(&r.last.dust);
            let pts: Vec<[f64; 3]> = (0..n * n)
                .map(|k| {
                    let (i, j) = (k % n, k / n);
                    let x = -half + (i as f64 + 0.5) * 2.0 * half / n as f64;
                    let y = -half + (j as f64 + 0.5) * 2.0 * half / n as f64;
                    [x * AU, y * AU, 0.0]
                })
                .collect();
            let rho = f.on(&pts);
            Map {
                nx: n,
                ny: n,
                x: (-half, half),
                y: (-half, half),
                log_rho: rho
                    .iter()
                    .map(|&v| if v > 0.0 { v.log10() } else { f64::NAN })
                    .collect(),
                title: format!("{} at t + {:.0} yr", r.label, r.dust_yr),
            }
        })
        .collect()
}

fn edge_on_maps(runs: &[&RunData]) -> Vec<Map> {
    let (nr, nz) = (120, 60);
    let (rmax, zmax) = (300.0, 75.0);
    runs.iter()
        .map(|r| {
            let f = Field::new(&r.last.dust);
            let rho: Vec<f64> = {
                use rayon::prelude::*;
                (0..nr * nz)
                    .into_par_iter()
                    .map(|k| {
                        let (i, j) = (k % nr, k / nr);
                        let rr = (i as f64 + 0.5) * rmax / nr as f64;
                        let z = -zmax + (j as f64 + 0.5) * 2.0 * zmax / nz as f64;
                        f.azimuthal(rr * AU, z * AU, 8)
                    })
                    .collect()
            };
            Map {
                nx: nr,
                ny: nz,
                x: (0.0, rmax),
                y: (-zmax, zmax),
                log_rho: rho
                    .iter()
                    .map(|&v| if v > 0.0 { v.log10() } else { f64::NAN })
                    .collect(),
                title: format!("{} at t + {:.0} yr", r.label, r.dust_yr),
            }
        })
        .collect()
}

fn fig_maps<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    maps: &[Map],
    xl: &str,
    yl: &str,
    title: &str,
) -> Res {
    draw_panels(root, maps, 4, xl, yl, title)
}

/// Fig. 1: face-on dust density (midplane slice) at the end of the
/// low-resolution runs, one panel per grain size.
pub fn fig1(dir: &Path, low: &[&RunData]) -> Result<Vec<PathBuf>, String> {
    let maps = face_on_maps(low);
    let rows = maps.len().div_ceil(4) as u32;
    png_only!(
        dir,
        "fig1_face_on",
        (1400, 60 + 330 * rows),
        fig_maps,
        &maps,
        "x [AU]",
        "y [AU]",
        "Fig. 1: dust density in the midplane, face-on (low resolution)"
    )
}

/// Fig. 2: the same, edge-on (azimuthal average in r-z).
pub fn fig2(dir: &Path, low: &[&RunData]) -> Result<Vec<PathBuf>, String> {
    let maps = edge_on_maps(low);
    let rows = maps.len().div_ceil(4) as u32;
    png_only!(
        dir,
        "fig2_edge_on",
        (1400, 60 + 260 * rows),
        fig_maps,
        &maps,
        "r [AU]",
        "z [AU]",
        "Fig. 2: dust density, edge-on (azimuthal average; low resolution)"
    )
}

/// The mu(R, z) grid of one run and the contour at `level`.
fn mu_contour(
    model: &PowerLawDisk,
    r: &RunData,
    level: f64,
) -> Result<Vec<Vec<(f64, f64)>>, String> {
    let (nr, nz) = (100usize, 40usize);
    let (r0, r1, z1) = (2.0, 200.0, 60.0);
    let gas = Field::new(&r.last.gas);
    let s = r.size_cm;
    let vals: Vec<f64> = {
        use rayon::prelude::*;
        (0..nr * nz)
            .into_par_iter()
            .map(|k| {
                let (i, j) = (k % nr, k / nr);
                let rr = (r0 + (i as f64 + 0.5) * (r1 - r0) / nr as f64) * AU;
                let z = (j as f64 + 0.5) * z1 / nz as f64 * AU;
                let rho = gas.azimuthal(rr, z, 8).max(1e-30);
                let cs = model.sound_speed(rr);
                let (ts, _) = dm::t_stop_h2(s, 1.0, rho, cs);
                1.0 / (model.omega(rr) * ts)
            })
            .collect()
    };
    let b = contour::ContourBuilder::new(nr, nz, true)
        .x_origin(r0 + 0.5 * (r1 - r0) / nr as f64)
        .x_step((r1 - r0) / nr as f64)
        .y_origin(0.5 * z1 / nz as f64)
        .y_step(z1 / nz as f64);
    let lines = b.lines(&vals, &[level]).map_err(err)?;
    let mut out = Vec::new();
    for l in lines {
        for ls in &l.geometry().0 {
            out.push(ls.0.iter().map(|c| (c.x, c.y)).collect());
        }
    }
    Ok(out)
}

fn fig3_draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, sets: &[Contours]) -> Res {
    let mut chart = ChartBuilder::on(root)
        .caption(
            "Fig. 3: the mu = 1 contours (mu = 0.5 for 10 cm), high resolution",
            (FONT, 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..200.0, 0.0..60.0)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("r [AU]")
        .y_desc("z [AU]")
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .draw()
        .map_err(err)?;
    for (k, (label, lines)) in sets.iter().enumerate() {
        let c = palette(k, sets.len());
        let mut first = true;
        for l in lines {
            let s = chart
                .draw_series(LineSeries::new(l.iter().copied(), c.stroke_width(2)))
                .map_err(err)?;
            if first {
                s.label(label.clone()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
                first = false;
            }
        }
    }
    legend!(chart);
    Ok(())
}

/// Fig. 3: mu = 1 contours (mu = 0.5 for 10 cm) from the gas density at the
/// end of the high-resolution runs; inside a contour drag dominates.
pub fn fig3(dir: &Path, model: &PowerLawDisk, high: &[&RunData]) -> Result<Vec<PathBuf>, String> {
    let mut sets = Vec::new();
    for r in high {
        let level = if (r.size_cm - 10.0).abs() < 1e-9 {
            0.5
        } else {
            1.0
        };
        if [0.01, 0.1, 1.0, 10.0]
            .iter()
            .any(|s| (r.size_cm - s).abs() < 1e-9)
        {
            sets.push((
                format!("{} (mu = {level})", r.label),
                mu_contour(model, r, level)?,
            ));
        }
    }
    png_and_svg!(dir, "fig3_mu_contours", (900, 500), fig3_draw, &sets)
}

fn log_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    curves: &[Curve],
    x: (f64, f64),
    y: (f64, f64),
    xl: &str,
    yl: &str,
) -> Res {
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d((x.0..x.1).log_scale(), (y.0..y.1).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(xl)
        .y_desc(yl)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(err)?;
    for (k, (label, pts)) in curves.iter().enumerate() {
        let c = if k == 0 {
            BLACK
        } else {
            palette(k - 1, curves.len() - 1)
        };
        let pts: Vec<(f64, f64)> = pts
            .iter()
            .copied()
            .filter(|p| p.1 > 0.0 && p.1.is_finite())
            .collect();
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(2)))
            .map_err(err)?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    legend!(chart);
    Ok(())
}

fn fig4_draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sig: &[Curve],
    rho: &[Curve],
) -> Res {
    let (a, b) = root.split_vertically(root.dim_in_pixel().1 / 2);
    let yr = |c: &[Curve]| {
        let v: Vec<f64> = c
            .iter()
            .flat_map(|x| x.1.iter().map(|p| p.1))
            .filter(|v| *v > 0.0)
            .collect();
        let hi = v.iter().copied().fold(0.0f64, f64::max);
        (hi * 1e-4, hi * 2.0)
    };
    log_lines(
        &a,
        "Fig. 4 (top): surface density, gas and dust x100",
        sig,
        (1.0, 300.0),
        yr(sig),
        "r [AU]",
        "Sigma [g/cm^2]",
    )?;
    log_lines(
        &b,
        "Fig. 4 (bottom): midplane density, gas and dust x100",
        rho,
        (1.0, 300.0),
        yr(rho),
        "r [AU]",
        "rho [g/cm^3]",
    )
}

/// Fig. 4: Sigma(r) and midplane rho(r) at the end of the high-resolution
/// runs, gas beside dust x100.
pub fn fig4(dir: &Path, high: &[&RunData]) -> Result<Vec<PathBuf>, String> {
    let Some(first) = high.first() else {
        return Ok(vec![]);
    };
    let radii: Vec<f64> = (0..40)
        .map(|k| 10f64.powf(k as f64 / 39.0 * (300f64).log10()))
        .collect();
    let mut sig = Vec::new();
    let mut rho = Vec::new();
    let (rc, sg) = sigma_profile(&first.last.gas, 1.0 * AU, 300.0 * AU, 30);
    sig.push((
        "gas".to_string(),
        rc.iter().zip(&sg).map(|(r, s)| (r / AU, *s)).collect(),
    ));
    let gf = Field::new(&first.last.gas);
    rho.push((
        "gas".to_string(),
        radii
            .iter()
            .map(|&r| (r, gf.azimuthal(r * AU, 0.0, 8)))
            .collect(),
    ));
    for r in high {
        let (rc, sd) = sigma_profile(&r.last.dust, 1.0 * AU, 300.0 * AU, 30);
        sig.push((
            format!("dust x100, {}", r.label),
            rc.iter()
                .zip(&sd)
                .map(|(x, s)| (x / AU, 100.0 * s))
                .collect(),
        ));
        let df = Field::new(&r.last.dust);
        rho.push((
            format!("dust x100, {}", r.label),
            radii
                .iter()
                .map(|&x| (x, 100.0 * df.azimuthal(x * AU, 0.0, 8)))
                .collect(),
        ));
    }
    png_and_svg!(dir, "fig4_sigma_rho", (900, 900), fig4_draw, &sig, &rho)
}

#[allow(clippy::too_many_arguments)]
fn lin_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    curves: &[Curve],
    x: (f64, f64),
    y: (f64, f64),
    xl: &str,
    yl: &str,
    light_to_dark: bool,
) -> Res {
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(xl)
        .y_desc(yl)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .draw()
        .map_err(err)?;
    let n = curves.len();
    for (k, (label, pts)) in curves.iter().enumerate() {
        let c = if light_to_dark {
            let t = if n <= 1 {
                1.0
            } else {
                k as f64 / (n - 1) as f64
            };
            let g = (210.0 * (1.0 - t)) as u8;
            RGBColor(g, g, (g as f64 * 0.6 + 80.0 * (1.0 - t)) as u8)
        } else {
            palette(k, n)
        };
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
            .map_err(err)?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    legend!(chart);
    Ok(())
}

fn fig5_draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[Curve],
    ymax: f64,
) -> Res {
    // in units of 10^e g/cm^3 (plotters' ticks fail on a range of 1e-16)
    let e = ymax.log10().floor();
    let unit = 10f64.powf(e);
    let scaled: Vec<Curve> = curves
        .iter()
        .map(|(l, p)| (l.clone(), p.iter().map(|&(z, r)| (z, r / unit)).collect()))
        .collect();
    lin_lines(
        root,
        "Fig. 5: 100 um dust density at r = 150 AU, lightest = injection, darkest = end",
        &scaled,
        (-50.0, 50.0),
        (0.0, ymax / unit),
        "z [AU]",
        &format!("rho_d [1e{e:.0} g/cm^3]"),
        true,
    )
}

/// Fig. 5: rho_d(z) at r = 150 AU for 100 um at successive times.
pub fn fig5(dir: &Path, high: &[&RunData]) -> Result<Vec<PathBuf>, String> {
    let Some(r) = high.iter().find(|r| (r.size_cm - 0.01).abs() < 1e-9) else {
        return Ok(vec![]);
    };
    let mut curves = Vec::new();
    let mut ymax = 0.0f64;
    for (t, s) in &r.load_all()? {
        let f = Field::new(&s.dust);
        let pts: Vec<(f64, f64)> = (0..81)
            .map(|k| {
                let z = -50.0 + k as f64 * 100.0 / 80.0;
                (z, f.azimuthal(150.0 * AU, z * AU, 16))
            })
            .collect();
        ymax = pts.iter().map(|p| p.1).fold(ymax, f64::max);
        curves.push((format!("t + {t:.0} yr"), pts));
    }
    png_and_svg!(
        dir,
        "fig5_rho_z_150au",
        (900, 560),
        fig5_draw,
        &curves,
        ymax * 1.1
    )
}

fn fig6_draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, panels: &[Panel]) -> Res {
    let areas = root.split_evenly((1, panels.len().max(1)));
    for ((title, pts, line), a) in panels.iter().zip(areas) {
        let vmax = pts
            .iter()
            .map(|p| p.1.abs())
            .fold(1.0f64, f64::max)
            .min(400.0);
        let mut chart = ChartBuilder::on(&a)
            .caption(title, (FONT, 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(-40.0..40.0, -vmax..vmax)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("z [AU]")
            .y_desc("v_z [m/s]")
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 13))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(
                pts.iter()
                    .map(|&(z, v)| Circle::new((z, v), 2, RGBColor(70, 100, 170).filled())),
            )
            .map_err(err)?
            .label("dust particles, 130-170 AU")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, RGBColor(70, 100, 170).filled()));
        chart
            .draw_series(LineSeries::new(line.iter().copied(), RED.stroke_width(2)))
            .map_err(err)?
            .label("eq. 22: -z Omega / mu (simulated gas)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
        legend!(chart);
    }
    Ok(())
}

/// Fig. 6: v_z against z for 1 mm and 100 um ~400 yr after the dust is
/// added, beside eq. 22 with the simulated gas density and c_s(r).
pub fn fig6(dir: &Path, model: &PowerLawDisk, runs: &[&RunData]) -> Result<Vec<PathBuf>, String> {
    let mut panels = Vec::new();
    for size in [0.1, 0.01] {
        let Some(r) = runs.iter().find(|r| (r.size_cm - size).abs() < 1e-9) else {
            continue;
        };
        let s = &r.at400;
        let mut pts = Vec::new();
        for i in 0..s.dust.len() {
            let rr = s.dust.r(i);
            if (130.0 * AU..170.0 * AU).contains(&rr) {
                pts.push((s.dust.pos[i][2] / AU, s.dust.vel[i][2] / 100.0));
            }
        }
        let gas = Field::new(&s.gas);
        let rc = 150.0 * AU;
        let (om, cs) = (model.omega(rc), model.sound_speed(rc));
        let line: Vec<(f64, f64)> = (0..81)
            .map(|k| {
                let z = -40.0 + k as f64;
                let rho = gas.azimuthal(rc, z * AU, 16).max(1e-30);
                let (ts, _) = dm::t_stop_h2(size, 1.0, rho, cs);
                // terminal velocity, capped where Omega t_s > 1 (no terminal regime)
                (
                    z,
                    crate::analytic::settling::terminal_vz(z * AU, om, ts.min(1.0 / om)) / 100.0,
                )
            })
            .collect();
        panels.push((
            format!(
                "Fig. 6: {} at t + {:.0} yr",
                r.label,
                s.time_yr - r.first.time_yr
            ),
            pts,
            line,
        ));
    }
    png_and_svg!(dir, "fig6_vz_z", (1200, 520), fig6_draw, &panels)
}

fn fig7_draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, bands: &[Panel]) -> Res {
    let areas = root.split_evenly((1, bands.len().max(1)));
    for ((title, meas, an), a) in bands.iter().zip(areas) {
        let vmax = meas
            .iter()
            .chain(an.iter())
            .map(|p| p.1.abs())
            .fold(1e-3f64, f64::max)
            * 1.3;
        let mut chart = ChartBuilder::on(&a)
            .caption(title, (FONT, 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d((1e-4f64..1e3).log_scale(), -vmax..vmax * 0.3)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("grain radius [cm]")
            .y_desc("dr/dt, dust - gas [AU/kyr]")
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 13))
            .x_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(an.iter().copied(), RED.stroke_width(2)))
            .map_err(err)?
            .label("Nakagawa / Weidenschilling, disk model")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
        chart
            .draw_series(meas.iter().map(|&p| Circle::new(p, 5, BLUE.filled())))
            .map_err(err)?
            .label("measured: median v_R, dust - gas, after the transient")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, BLUE.filled()));
        legend!(chart);
    }
    Ok(())
}

/// Migration rate against grain size in two radius bands, with the
/// analytic drift curve (a figure the paper lacks; claim 18): the audit's
/// drift table ([`crate::audit::drift`]).
pub fn fig7(
    dir: &Path,
    model: &PowerLawDisk,
    rows: &[crate::audit::drift::DriftRow],
) -> Result<Vec<PathBuf>, String> {
    let mut bands = Vec::new();
    let akyr = AU / (1000.0 * crate::units::YEAR_S);
    for &(lo, hi) in &crate::audit::DRIFT_BANDS {
        let meas: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.band_au == (lo, hi) && r.measured.is_finite())
            .map(|r| (r.size_cm, r.measured / akyr))
            .collect();
        let rc = (lo * hi).sqrt() * AU;
        let rho = model.rho(rc, 0.0);
        let an: Vec<(f64, f64)> = (0..=140)
            .map(|k| {
                let s = 10f64.powf(-4.0 + 7.0 * k as f64 / 140.0);
                let (ts, _) = dm::t_stop_h2(s, 1.0, rho, model.sound_speed(rc));
                (
                    s,
                    drift::v_drift(model.omega(rc) * ts, model.eta(rc), model.v_kepler(rc)) / akyr,
                )
            })
            .collect();
        bands.push((format!("migration, {lo:.0}-{hi:.0} AU"), meas, an));
    }
    png_and_svg!(
        dir,
        "fig7_migration_vs_size",
        (1200, 520),
        fig7_draw,
        &bands
    )
}

fn fig8_draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sets: &[(String, Vec<(f64, f64)>)],
) -> Res {
    let all: Vec<f64> = sets
        .iter()
        .flat_map(|s| s.1.iter().flat_map(|p| [p.0, p.1]))
        .filter(|v| *v > 0.0)
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min) * 0.5;
    let hi = all.iter().copied().fold(0.0f64, f64::max) * 2.0;
    let mut chart = ChartBuilder::on(root)
        .caption(
            "realised t_s (drag acceleration / slip, per size and (R, z) bin) vs eq. 19 at the SPH gas density",
            (FONT, 15),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((lo..hi).log_scale(), (lo..hi).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("t_s, eq. 19 [yr]")
        .y_desc("t_s, measured from the drag [yr]")
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            vec![(lo, lo), (hi, hi)],
            BLACK.stroke_width(1),
        ))
        .map_err(err)?
        .label("equality")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    for (k, (label, pts)) in sets.iter().enumerate() {
        let c = if k + 1 == sets.len() {
            RGBColor(150, 150, 150)
        } else {
            palette(k, sets.len() - 1)
        };
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))
            .map_err(err)?
            .label(label.clone())
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    Ok(())
}

/// The stopping time the engine realised in the disk against eq. 19 (a
/// figure the paper lacks): the audit's coupling table
/// ([`crate::audit::coupling`]), one point per size and (R, z) bin, the
/// measured t_s (realised drag / slip) against eq. 19 at the audit's SPH
/// gas density (filled, per size) and at the disk model's density (grey).
pub fn fig8(
    dir: &Path,
    rows: &[crate::audit::coupling::CouplingRow],
) -> Result<Vec<PathBuf>, String> {
    let mut sets: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for r in rows {
        if !(r.t_s_measured_yr.is_finite() && r.t_s_measured_yr > 0.0) {
            continue;
        }
        match sets.iter_mut().find(|s| s.0 == r.size) {
            Some(s) => s.1.push((r.t_s_sph_yr, r.t_s_measured_yr)),
            None => sets.push((r.size.clone(), vec![(r.t_s_sph_yr, r.t_s_measured_yr)])),
        }
    }
    let model: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| {
            r.t_s_measured_yr.is_finite() && r.t_s_measured_yr > 0.0 && r.t_s_model_yr > 0.0
        })
        .map(|r| (r.t_s_model_yr, r.t_s_measured_yr))
        .collect();
    sets.push(("vs eq. 19 at the model's density".into(), model));
    png_and_svg!(dir, "fig8_ts_vs_eq19", (900, 700), fig8_draw, &sets)
}
