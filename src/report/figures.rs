//! The paper's figures and the figures it lacks, one function per figure,
//! one style: DejaVu Sans (committed, `assets/fonts`), labelled axes with
//! units, legends, colour bars. Lines go to PNG and SVG, maps to PNG. Every
//! file is written beside its final name and renamed (atomic).
//!
//! Figs. 1-6 draw from [`RunFigures`], what [`measure`] took from a dust
//! run's snapshots (storable: a redraw needs no snapshot); Figs. 7 and 8
//! draw the audit's tables. Nothing off a frame is drawn on its edge:
//! Figs. 4-6 cut a curve where it leaves the frame, and Fig. 6 counts the
//! points it leaves out.

pub use super::figure_data::{measure, Grid, RhoZ, RunFigures, Series, VzScatter};

use crate::analytic::disk_model::{self as dm, PowerLawDisk};
use crate::analytic::drift;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::{Path, PathBuf};

const AU: f64 = crate::units::AU_CM;
pub(super) const FONT: &str = "sans-serif";
/// Map cells without dust (density zero or not finite), Figs. 1 and 2.
const NO_DATA: RGBColor = RGBColor(190, 190, 190);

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

pub(super) fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}

/// Temp name with the final extension (the encoders read it).
pub(super) fn temp(path: &Path) -> PathBuf {
    let stem = path.file_stem().unwrap_or_default().to_string_lossy();
    let ext = path.extension().unwrap_or_default().to_string_lossy();
    path.with_file_name(format!(".{stem}.{}.tmp.{ext}", std::process::id()))
}

pub(super) fn finish(tmp: &Path, path: &Path) -> Res {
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

/// The pieces of the polyline `pts` inside `lo <= y <= hi`, each cut where
/// it crosses the bound (interpolated in log10 where an axis is
/// logarithmic); a point that is not finite (or not positive on a log
/// axis) breaks the line.
fn clip_y(
    pts: &[(f64, f64)],
    (lo, hi): (f64, f64),
    log_x: bool,
    log_y: bool,
) -> Vec<Vec<(f64, f64)>> {
    let fx = |x: f64| if log_x { x.log10() } else { x };
    let fy = |y: f64| if log_y { y.log10() } else { y };
    let gx = |u: f64| if log_x { 10f64.powf(u) } else { u };
    let gy = |u: f64| if log_y { 10f64.powf(u) } else { u };
    let ok = |(x, y): (f64, f64)| fx(x).is_finite() && fy(y).is_finite();
    let (ulo, uhi) = (fy(lo), fy(hi));
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let flush = |cur: &mut Vec<(f64, f64)>, out: &mut Vec<Vec<(f64, f64)>>| {
        if cur.len() > 1 {
            out.push(std::mem::take(cur));
        }
        cur.clear();
    };
    // whether `cur` ends at the start of the next segment
    let mut open = false;
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(ok(a) && ok(b)) {
            flush(&mut cur, &mut out);
            open = false;
            continue;
        }
        let (ua, ub) = (fy(a.1), fy(b.1));
        let (t0, t1) = if ua == ub {
            if (ulo..=uhi).contains(&ua) {
                (0.0, 1.0)
            } else {
                (1.0, 0.0)
            }
        } else {
            let (s0, s1) = ((ulo - ua) / (ub - ua), (uhi - ua) / (ub - ua));
            (s0.min(s1).max(0.0), s0.max(s1).min(1.0))
        };
        if t0 > t1 {
            flush(&mut cur, &mut out);
            open = false;
            continue;
        }
        let at = |t: f64| {
            if t == 0.0 {
                a
            } else if t == 1.0 {
                b
            } else {
                let (xa, xb) = (fx(a.0), fx(b.0));
                (gx(xa + t * (xb - xa)), gy(ua + t * (ub - ua)))
            }
        };
        if !(open && t0 == 0.0) {
            flush(&mut cur, &mut out);
            cur.push(at(t0));
        }
        cur.push(at(t1));
        open = t1 == 1.0;
        if !open {
            flush(&mut cur, &mut out);
        }
    }
    flush(&mut cur, &mut out);
    out
}

/// A log-density map: cells of `log_rho` (log10, not finite = no dust) on
/// a grid.
struct Map {
    nx: usize,
    ny: usize,
    x: (f64, f64),
    y: (f64, f64),
    log_rho: Vec<f64>,
    title: String,
}

impl Map {
    fn new(g: &Grid, title: String) -> Self {
        Map {
            nx: g.nx,
            ny: g.ny,
            x: (g.x0_au, g.x1_au),
            y: (g.y0_au, g.y1_au),
            log_rho: g
                .values
                .iter()
                .map(|&v| if v > 0.0 { v.log10() } else { f64::NAN })
                .collect(),
            title,
        }
    }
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
                        NO_DATA
                    };
                    let x0 = m.x.0 + i as f64 * dx;
                    let y0 = m.y.0 + j as f64 * dy;
                    Rectangle::new([(x0, y0), (x0 + dx, y0 + dy)], c.filled())
                }),
        )
        .map_err(err)?;
    Ok(())
}

/// Width of the colour bar's column, px.
const BAR_W: u32 = 140;
/// Its tick labels and description, right of the bar, px.
const BAR_LABELS: u32 = 72;
/// Space between the panels and the bar, px.
const BAR_GAP: u32 = 22;

/// The colour bar of `range` (the lowest colour also below it), ticks and
/// description on its right, away from the panels; under it the no-dust
/// swatch.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    range: (f64, f64),
    label: &str,
) -> Res {
    if !(range.0.is_finite() && range.1.is_finite() && range.1 > range.0) {
        return Err(format!("colour bar `{label}`: no finite range {range:?}"));
    }
    let mut chart = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(50)
        .margin_left(BAR_GAP)
        .margin_right(4)
        .right_y_label_area_size(BAR_LABELS)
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
    let (w, h) = area.dim_in_pixel();
    let (x0, x1) = (BAR_GAP as i32, (w - 4 - BAR_LABELS) as i32);
    let (y0, y1) = (h as i32 - 34, h as i32 - 20);
    area.draw(&Rectangle::new([(x0, y0), (x1, y1)], NO_DATA.filled()))
        .map_err(err)?;
    area.draw(&Rectangle::new([(x0, y0), (x1, y1)], BLACK))
        .map_err(err)?;
    area.draw(&Text::new(
        "no dust",
        (x1 + 6, (y0 + y1) / 2),
        TextStyle::from((FONT, 12)).pos(Pos::new(HPos::Left, VPos::Center)),
    ))
    .map_err(err)?;
    Ok(())
}

fn log_range(maps: &[Map], decades: f64) -> (f64, f64) {
    let hi = maps
        .iter()
        .flat_map(|m| m.log_rho.iter().copied())
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    // no map with dust (no run done or reduced): any finite range, so that
    // the colour bar's axis has key points (plotters looped on an infinite
    // range, and `dustsph report` with every run missing never finished)
    let hi = if hi.is_finite() { hi } else { 0.0 };
    (hi - decades, hi)
}

fn fig_maps<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    maps: &[Map],
    xl: &str,
    yl: &str,
    title: &str,
) -> Res {
    let cols = 4;
    let root = root.titled(title, (FONT, 20)).map_err(err)?;
    let (main, bar) = root.split_horizontally(root.dim_in_pixel().0 - BAR_W);
    let rows = maps.len().div_ceil(cols);
    let range = log_range(maps, 5.0);
    for (m, a) in maps.iter().zip(main.split_evenly((rows, cols))) {
        draw_map(&a, m, range, xl, yl)?;
    }
    colour_bar(&bar, range, "log10 rho_d [g/cm^3]")
}

fn map_title(r: &RunFigures) -> String {
    format!("{} at t + {:.0} yr", r.label, r.dust_yr)
}

/// Fig. 1: face-on dust density (midplane slice) at the end of the
/// low-resolution runs, one panel per run.
pub fn fig1(dir: &Path, low: &[&RunFigures]) -> Result<Vec<PathBuf>, String> {
    let maps: Vec<Map> = low
        .iter()
        .map(|r| Map::new(&r.face_on_rho_d_g_cm3, map_title(r)))
        .collect();
    let rows = maps.len().div_ceil(4) as u32;
    png_only!(
        dir,
        "fig1_face_on",
        (1430, 60 + 330 * rows),
        fig_maps,
        &maps,
        "x [AU]",
        "y [AU]",
        "Fig. 1: dust density in the midplane, face-on (low resolution)"
    )
}

/// Fig. 2: the same, edge-on (azimuthal average in r-z).
pub fn fig2(dir: &Path, low: &[&RunFigures]) -> Result<Vec<PathBuf>, String> {
    let maps: Vec<Map> = low
        .iter()
        .map(|r| Map::new(&r.edge_on_rho_d_g_cm3, map_title(r)))
        .collect();
    let rows = maps.len().div_ceil(4) as u32;
    png_only!(
        dir,
        "fig2_edge_on",
        (1430, 60 + 260 * rows),
        fig_maps,
        &maps,
        "r [AU]",
        "z [AU]",
        "Fig. 2: dust density, edge-on (azimuthal average; low resolution)"
    )
}

/// The contour lines of `g` at `level`, in the grid's units (AU), open
/// where they leave the grid. The contour builder takes outside the grid
/// as below the level, so a line that leaves the grid comes back along its
/// edge (half a cell out, where nothing was sampled): the segments that
/// touch that edge are dropped, and such a line ends at the outermost cell
/// centres. Segments with a non-finite end are dropped too.
pub fn open_contours(g: &Grid, level: f64) -> Result<Vec<Vec<(f64, f64)>>, String> {
    let lines = contour::ContourBuilder::new(g.nx, g.ny, true)
        .lines(&g.values, &[level])
        .map_err(err)?;
    // ring coordinates: cell (i, j) spans [i, i + 1] x [j, j + 1]
    let (nx, ny) = (g.nx as f64, g.ny as f64);
    let edge = |c: &contour::Pt| c.x == 0.0 || c.x == nx || c.y == 0.0 || c.y == ny;
    let drop = |a: &contour::Pt, b: &contour::Pt| {
        edge(a)
            || edge(b)
            || !(a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite())
    };
    let to_au = |c: &contour::Pt| {
        (
            g.x0_au + c.x * (g.x1_au - g.x0_au) / nx,
            g.y0_au + c.y * (g.y1_au - g.y0_au) / ny,
        )
    };
    // the builder repeats some points; one of each
    let push = |cur: &mut Vec<(f64, f64)>, c: &contour::Pt| {
        let q = to_au(c);
        if cur.last() != Some(&q) {
            cur.push(q);
        }
    };
    let mut out = Vec::new();
    for l in lines {
        for ls in &l.geometry().0 {
            let p = &ls.0;
            let n = p.len();
            if n < 2 {
                continue;
            }
            let closed = p[0] == p[n - 1];
            // segment k runs p[k] -> p[k + 1]; on a closed ring start after
            // a dropped one, so that no kept run is split at the seam
            let start = if closed {
                match (0..n - 1).find(|&k| drop(&p[k], &p[k + 1])) {
                    None => {
                        let mut ring = Vec::with_capacity(n);
                        p.iter().for_each(|c| push(&mut ring, c));
                        out.push(ring);
                        continue;
                    }
                    Some(k) => k + 1,
                }
            } else {
                0
            };
            let mut cur: Vec<(f64, f64)> = Vec::new();
            for s in 0..n - 1 {
                let k = (start + s) % (n - 1);
                let (a, b) = (&p[k], &p[k + 1]);
                if drop(a, b) {
                    if cur.len() > 1 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    continue;
                }
                if cur.is_empty() {
                    push(&mut cur, a);
                }
                push(&mut cur, b);
            }
            if cur.len() > 1 {
                out.push(cur);
            }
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
        chart
            .draw_series(
                lines
                    .iter()
                    .map(|l| PathElement::new(l.clone(), c.stroke_width(2))),
            )
            .map_err(err)?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    legend!(chart);
    Ok(())
}

/// Fig. 3: mu = 1 contours (mu = 0.5 for 10 cm) from the gas density at the
/// end of the high-resolution runs of 100 um to 10 cm; inside a contour
/// drag dominates. A contour that leaves the grid (R 2-200 AU, z 0-60 AU)
/// is drawn open, ending at the outermost cell centres.
pub fn fig3(dir: &Path, high: &[&RunFigures]) -> Result<Vec<PathBuf>, String> {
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
                open_contours(&r.mu, level)?,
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
        chart
            .draw_series(
                clip_y(pts, y, true, true)
                    .into_iter()
                    .map(|p| PathElement::new(p, c.stroke_width(2))),
            )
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
        let hi = c
            .iter()
            .flat_map(|x| x.1.iter().map(|p| p.1))
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max);
        // no curve (no run done or reduced): an empty frame
        let hi = if hi > 0.0 { hi } else { 1.0 };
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
/// runs, the first run's gas beside each run's dust x100; a curve below
/// the frame (four decades under the highest value) is cut there.
pub fn fig4(dir: &Path, high: &[&RunFigures]) -> Result<Vec<PathBuf>, String> {
    let Some(first) = high.first() else {
        return Ok(vec![]);
    };
    let x100 = |s: &Series| -> Vec<(f64, f64)> {
        s.points()
            .into_iter()
            .map(|(x, y)| (x, 100.0 * y))
            .collect()
    };
    let mut sig = vec![("gas".to_string(), first.sigma_gas_g_cm2.points())];
    let mut rho = vec![("gas".to_string(), first.rho_mid_gas_g_cm3.points())];
    for r in high {
        sig.push((format!("dust x100, {}", r.label), x100(&r.sigma_dust_g_cm2)));
        rho.push((
            format!("dust x100, {}", r.label),
            x100(&r.rho_mid_dust_g_cm3),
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
            .draw_series(
                clip_y(pts, y, false, false)
                    .into_iter()
                    .map(|p| PathElement::new(p, c.stroke_width(2))),
            )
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

/// Fig. 5: rho_d(z) at r = 150 AU for 100 um at every output.
pub fn fig5(dir: &Path, high: &[&RunFigures]) -> Result<Vec<PathBuf>, String> {
    let Some(r) = high.iter().find(|r| (r.size_cm - 0.01).abs() < 1e-9) else {
        return Ok(vec![]);
    };
    let curves: Vec<Curve> = r
        .rho_d_z_150au
        .iter()
        .map(|p| (format!("t + {:.0} yr", p.t_yr), p.rho_d_g_cm3.points()))
        .collect();
    let ymax = curves
        .iter()
        .flat_map(|c| c.1.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    // no dust there: an empty frame of 1 g/cm^3
    let ymax = if ymax > 0.0 { ymax } else { 1.0 / 1.1 };
    png_and_svg!(
        dir,
        "fig5_rho_z_150au",
        (900, 560),
        fig5_draw,
        &curves,
        ymax * 1.1
    )
}

/// Fig. 6's frame: |z| up to this, AU.
const FIG6_Z_AU: f64 = 40.0;
/// Its |v_z| at most, m/s.
const FIG6_V_M_S: f64 = 400.0;

fn fig6_draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, panels: &[Panel]) -> Res {
    let areas = root.split_evenly((1, panels.len().max(1)));
    for ((title, pts, line), a) in panels.iter().zip(areas) {
        // 5% above the largest |v_z| (none on the frame's edge), at most 400 m/s
        let vmax = (1.05
            * pts
                .iter()
                .map(|p| p.1.abs())
                .filter(|v| v.is_finite())
                .fold(1.0f64, f64::max))
        .min(FIG6_V_M_S);
        let (mut beyond_v, mut beyond_z, mut nan) = (0usize, 0usize, 0usize);
        let mut shown = Vec::with_capacity(pts.len());
        for &(z, v) in pts {
            if z.is_nan() || v.is_nan() {
                nan += 1;
            } else if v.abs() > vmax {
                beyond_v += 1;
            } else if z.abs() > FIG6_Z_AU {
                beyond_z += 1;
            } else {
                shown.push((z, v));
            }
        }
        let mut chart = ChartBuilder::on(&a)
            .caption(title, (FONT, 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(-FIG6_Z_AU..FIG6_Z_AU, -vmax..vmax)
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
                shown
                    .iter()
                    .map(|&(z, v)| Circle::new((z, v), 2, RGBColor(70, 100, 170).filled())),
            )
            .map_err(err)?
            .label("dust particles, 130-170 AU")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, RGBColor(70, 100, 170).filled()));
        chart
            .draw_series(
                clip_y(line, (-vmax, vmax), false, false)
                    .into_iter()
                    .map(|p| PathElement::new(p, RED.stroke_width(2))),
            )
            .map_err(err)?
            .label("eq. 22: -z Omega / mu (simulated gas)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
        legend!(chart);
        let plural = |n: usize| if n == 1 { "point" } else { "points" };
        let notes: Vec<String> = [
            (beyond_v, format!("beyond ±{vmax:.0} m/s")),
            (beyond_z, format!("beyond ±{FIG6_Z_AU:.0} AU")),
            (nan, "not finite".to_string()),
        ]
        .into_iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, w)| format!("{n} {} {w} not shown", plural(n)))
        .collect();
        let style = TextStyle::from((FONT, 12)).pos(Pos::new(HPos::Right, VPos::Top));
        for (k, s) in notes.iter().enumerate() {
            chart
                .plotting_area()
                .draw(
                    &(EmptyElement::at((FIG6_Z_AU, vmax))
                        + Text::new(s.clone(), (-8, 6 + 16 * k as i32), style.clone())),
                )
                .map_err(err)?;
        }
    }
    Ok(())
}

/// Fig. 6: v_z against z for 1 mm and 100 um ~400 yr after the dust is
/// added, beside eq. 22 with the simulated gas density and c_s(r); |v_z|
/// up to 5% above the largest measured, at most 400 m/s, the points beyond
/// (and beyond |z| = 40 AU) counted in the panel, not drawn.
pub fn fig6(dir: &Path, runs: &[&RunFigures]) -> Result<Vec<PathBuf>, String> {
    let mut panels = Vec::new();
    for size in [0.1, 0.01] {
        let Some(r) = runs.iter().find(|r| (r.size_cm - size).abs() < 1e-9) else {
            continue;
        };
        let s = &r.vz_z;
        panels.push((
            format!("Fig. 6: {} at t + {:.0} yr", r.label, s.t_yr),
            s.z_au
                .iter()
                .copied()
                .zip(s.vz_m_s.iter().copied())
                .collect(),
            s.eq22_m_s.points(),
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
    // no point (no run done or reduced): an empty frame of 0.01-100 yr
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else {
        (1e-2, 1e2)
    };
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
