//! `dustsph verification`: the verification tests drawn against their
//! exact answers, and their errors against resolution, into
//! `<reports>/verification/` (PNG and SVG per figure, `report.md`,
//! `index.html`).
//!
//! Each test runs its experiment file from `experiments/verification/`: the
//! convergence studies at three resolutions or more (the figure of the test
//! is the finest; DUSTYBOX's in the step), the settling column at the
//! file's own.

use super::figures::{err, finish, register_font, temp, FONT};
use crate::config::Experiment;
use crate::verification::convergence::{self, Convergence};
use crate::verification::figure::{Panel, Series, Style};
use crate::verification::{dust, figure};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Markers drawn per series at most (the SVG stays small).
const MAX_POINTS: usize = 3000;

/// A convergence study of the suite: its file, resolutions, the errors
/// drawn and the order expected of them, with its source.
struct Study {
    file: &'static str,
    /// In the step (steps per decay time, a dusty box) instead of the
    /// resolution.
    in_dt: bool,
    resolutions: &'static [usize],
    drawn: &'static [usize],
    expected: f64,
    why: &'static str,
    /// How its order is judged in tests/suite/convergence.rs.
    judge: Judge,
}

/// The bar a study's order meets (the tolerances of
/// `reference/tolerances.yaml` that tests/suite/convergence.rs applies).
#[derive(Clone, Copy)]
enum Judge {
    /// The fitted order of error 0 within the tolerance of `expected`.
    Fitted(&'static str),
    /// The observed order of the finest three of error 0 within it.
    Observed(&'static str),
    /// The fitted order of every drawn error above the tolerance.
    AtLeast(&'static str),
    /// Not asserted (shown beside another scheme's).
    Shown,
}

const STUDIES: &[Study] = &[
    Study {
        file: "dustybox.yaml",
        in_dt: true,
        resolutions: &[5, 10, 20, 40],
        drawn: &[0, 1],
        expected: 1.0,
        why: "one backward-Euler drag step per half step (Monaghan 1997) is first order in dt; against the continuum rate the error falls to the lattice drag sum's offset",
        judge: Judge::Fitted("convergence_order_dustybox_dt"),
    },
    Study {
        file: "soundwave.yaml",
        in_dt: false,
        resolutions: &[16, 32, 64],
        drawn: &[0],
        expected: 2.0,
        why: "smooth flow: the kernel's O(h^2) and the leapfrog's O(dt^2); the speed converges at it to an offset, the M4 lattice stiffness at eta = 1.2 (the observed order of the finest three, Roache 1998)",
        judge: Judge::Observed("convergence_order_smooth"),
    },
    Study {
        file: "shocktube.yaml",
        in_dt: false,
        resolutions: &[16, 32, 64],
        drawn: &[0, 1],
        expected: 1.0,
        why: "a captured discontinuity converges at most at first order in L1 (LeVeque 2002, sect. 8.7)",
        judge: Judge::AtLeast("convergence_order_shock_min"),
    },
    Study {
        file: "dustyshock.yaml",
        in_dt: false,
        resolutions: &[16, 32, 64],
        drawn: &[0, 1],
        expected: 1.0,
        why: "as the shock tube: the strong-drag limit is a single isothermal gas with c_s / sqrt(1 + eps) (Laibe & Price 2012a)",
        judge: Judge::AtLeast("convergence_order_shock_min"),
    },
    Study {
        file: "dustywave_parcel.yaml",
        in_dt: false,
        resolutions: &[16, 32, 64],
        drawn: &[0, 1],
        expected: 2.0,
        why: "smooth flow; the phase speed converges to the gas's lattice offset, as the sound wave's",
        judge: Judge::Fitted("convergence_order_smooth"),
    },
    Study {
        file: "dustywave.yaml",
        in_dt: false,
        resolutions: &[8, 16, 32],
        drawn: &[0, 1],
        expected: 2.0,
        why: "smooth flow; the pair drag's damping converges at first order only (the parcel drag's at second)",
        judge: Judge::Shown,
    },
];

/// `(lo, hi)` of the finite values of `v` (positive ones on a log axis),
/// padded by 5% (a decade's 5% on a log axis).
fn range(v: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v.filter(|x| x.is_finite() && (!log || *x > 0.0)) {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if log {
        let (a, b) = (lo.log10(), hi.log10().max(lo.log10() + 0.1));
        let pad = 0.05 * (b - a);
        return (10f64.powf(a - pad), 10f64.powf(b + pad));
    }
    let pad = 0.05 * (hi - lo).max(1e-12 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// Labelled points of a log axis over `(lo, hi)`: 1, 2 and 5 times the
/// powers of ten inside it, and the ends where that leaves fewer than three.
fn log_keys((lo, hi): (f64, f64)) -> Vec<f64> {
    let mut k = Vec::new();
    let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    for e in a..=b {
        for m in [1.0, 2.0, 5.0] {
            let v = m * 10f64.powi(e);
            if v >= lo && v <= hi {
                k.push(v);
            }
        }
    }
    if k.len() < 3 {
        k.clear();
        for e in a..=b {
            for m in [1.0, 1.5, 2.0, 3.0, 5.0, 7.0] {
                let v = m * 10f64.powi(e);
                if v >= lo && v <= hi {
                    k.push(v);
                }
            }
        }
    }
    k
}

/// A tick label: an integer as such, otherwise three significant digits.
fn tick(v: &f64) -> String {
    if (v - v.round()).abs() < 1e-9 * v.abs().max(1.0) && v.abs() < 1e6 {
        format!("{}", v.round())
    } else if v.abs() >= 1e-2 && v.abs() < 1e4 {
        format!("{}", (v * 1e3).round() / 1e3)
    } else {
        format!("{v:.1e}")
    }
}

fn colour(k: usize) -> RGBColor {
    const C: [RGBColor; 6] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
        RGBColor(23, 190, 207),
    ];
    C[k % C.len()]
}

/// One panel into `area`.
fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &Panel) -> Result<(), String> {
    let xs = range(p.series.iter().flat_map(|s| s.x.iter().copied()), p.log);
    let ys = range(p.series.iter().flat_map(|s| s.y.iter().copied()), p.log);
    let mut b = ChartBuilder::on(area);
    b.caption(&p.title, (FONT, 16))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70);
    // the colour of each series: an exact curve takes the colour of the
    // measurement before it where one is, so that the pair reads as one
    let mut colours = Vec::with_capacity(p.series.len());
    let mut k_meas = 0;
    for s in &p.series {
        match s.style {
            Style::Points => {
                colours.push(colour(k_meas));
                k_meas += 1;
            }
            Style::Line => colours.push(BLACK),
            Style::Dashed => colours.push(RGBColor(120, 120, 120)),
        }
    }
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .x_desc(p.x_label.as_str())
                .y_desc(p.y_label.as_str())
                .label_style((FONT, 12))
                .axis_desc_style((FONT, 13))
                .draw()
                .map_err(err)?;
            for (s, &c) in p.series.iter().zip(&colours) {
                let pts: Vec<(f64, f64)> =
                    s.x.iter()
                        .zip(&s.y)
                        .filter(|(x, y)| {
                            x.is_finite() && y.is_finite() && (!p.log || (**x > 0.0 && **y > 0.0))
                        })
                        .map(|(&x, &y)| (x, y))
                        .collect();
                match s.style {
                    Style::Points => {
                        // at most MAX_POINTS markers (every k-th particle:
                        // a tube's particles overlap along x anyway)
                        let stride = pts.len().div_ceil(MAX_POINTS).max(1);
                        let pts: Vec<(f64, f64)> = pts.into_iter().step_by(stride).collect();
                        let r = if pts.len() > 1000 { 1 } else { 3 };
                        chart
                            .draw_series(
                                pts.iter().map(|&q| Circle::new(q, r, c.mix(0.6).filled())),
                            )
                            .map_err(err)?
                            .label(s.label.clone())
                            .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
                    }
                    Style::Line => {
                        chart
                            .draw_series(std::iter::once(PathElement::new(pts, c.stroke_width(2))))
                            .map_err(err)?
                            .label(s.label.clone())
                            .legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                            });
                    }
                    Style::Dashed => {
                        chart
                            .draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))
                            .map_err(err)?
                            .label(s.label.clone())
                            .legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(1))
                            });
                    }
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font((FONT, 12))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(err)?;
        }};
    }
    if p.log {
        // the resolutions run on the x axis: they are its ticks
        let mut xk: Vec<f64> = p
            .series
            .iter()
            .filter(|s| s.style == Style::Points)
            .flat_map(|s| s.x.iter().copied())
            .collect();
        xk.sort_by(f64::total_cmp);
        xk.dedup();
        if xk.len() > 8 || xk.len() < 2 {
            xk = log_keys(xs);
        }
        let yk = log_keys(ys);
        body!(b
            .build_cartesian_2d(
                (xs.0..xs.1).log_scale().with_key_points(xk),
                (ys.0..ys.1).log_scale().with_key_points(yk)
            )
            .map_err(err)?);
    } else {
        body!(b.build_cartesian_2d(xs.0..xs.1, ys.0..ys.1).map_err(err)?);
    }
    Ok(())
}

fn draw_all<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Panel],
) -> Result<(), String> {
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((1, panels.len().max(1)));
    for (a, p) in areas.iter().zip(panels) {
        draw_panel(a, p)?;
    }
    Ok(())
}

/// `panels` side by side into `<dir>/<stem>.png` and `.svg` (each written
/// beside its name, then renamed).
pub fn draw(dir: &Path, stem: &str, panels: &[Panel]) -> Result<Vec<PathBuf>, String> {
    register_font();
    let size = (560 * panels.len().max(1) as u32, 460);
    let mut out = Vec::new();
    for ext in ["png", "svg"] {
        let path = dir.join(format!("{stem}.{ext}"));
        let tmp = temp(&path);
        if ext == "png" {
            let root = BitMapBackend::new(&tmp, size).into_drawing_area();
            draw_all(&root, panels)?;
            root.present().map_err(err)?;
        } else {
            let root = SVGBackend::new(&tmp, size).into_drawing_area();
            draw_all(&root, panels)?;
            root.present().map_err(err)?;
        }
        finish(&tmp, &path)?;
        out.push(path);
    }
    Ok(out)
}

/// One section of the report: its heading, text and figure stems.
struct Section {
    heading: String,
    text: String,
    figures: Vec<String>,
}

fn convergence_text(c: &Convergence, s: &Study) -> String {
    // a quantity's own bars (|v - v_exact|) escaped inside the table
    let cell = |q: &str| q.replace('|', "\\|");
    let mut t = format!("| {} |", cell(c.axis));
    for q in &c.quantities {
        let _ = write!(t, " {} |", cell(q));
    }
    t += "\n|---|";
    t += &"---|".repeat(c.quantities.len());
    t += "\n";
    for p in &c.points {
        let _ = write!(t, "| {} |", p.resolution);
        for e in &p.errors {
            let _ = write!(t, " {e:.3e} |");
        }
        t += "\n";
    }
    t += "| fitted order |";
    for q in 0..c.quantities.len() {
        let _ = write!(t, " {:.2} |", c.order(q));
    }
    t += "\n| observed order, finest three |";
    for q in 0..c.quantities.len() {
        let _ = write!(t, " {:.2} |", c.observed_order(q));
    }
    t += "\n| ... converging to an error of |";
    for q in 0..c.quantities.len() {
        let _ = write!(t, " {:.2e} |", c.limit(q));
    }
    t += "\n";
    if let Some(last) = c.points.last() {
        if !last.static_errors.is_empty() {
            let st: Vec<String> = last
                .static_errors
                .iter()
                .map(|e| format!("{e:.3e}"))
                .collect();
            let f = crate::tolerances::tol("dustyshock_fraction_of_static");
            let ratio = last.errors[0] / last.static_errors[0];
            let _ = write!(
                t,
                "\nA state that does not move scores {} at the finest resolution; the run's {} is {ratio:.2} of it (bar: at most {f:.2}, {}).\n",
                st.join(", "),
                c.quantities[0],
                if ratio <= f { "pass" } else { "FAIL" }
            );
        }
    }
    let _ = write!(t, "\nExpected order {}: {}.\n", s.expected, s.why);
    let tol = crate::tolerances::tol;
    let verdict = |ok: bool| if ok { "pass" } else { "FAIL" };
    let line = match s.judge {
        Judge::Fitted(name) | Judge::Observed(name) => {
            let (kind, p) = match s.judge {
                Judge::Fitted(_) => ("fitted", c.order(0)),
                _ => ("observed", c.observed_order(0)),
            };
            format!(
                "Bar: {kind} order of {} within {} of {}: {p:.2}, {}.",
                c.quantities[0],
                tol(name),
                s.expected,
                verdict((p - s.expected).abs() < tol(name))
            )
        }
        Judge::AtLeast(name) => {
            let ps: Vec<f64> = s.drawn.iter().map(|&q| c.order(q)).collect();
            let shown: Vec<String> = ps.iter().map(|p| format!("{p:.2}")).collect();
            format!(
                "Bar: fitted orders above {}: {}, {}.",
                tol(name),
                shown.join(", "),
                verdict(ps.iter().all(|&p| p > tol(name)))
            )
        }
        Judge::Shown => "Not asserted: shown beside the parcel drag's.".into(),
    };
    t + "\n" + &line + "\n"
}

/// Run the suite's tests, draw them and write the report into
/// `<reports>/verification/`. Returns the files written.
pub fn write(reports: &Path, root: &Path) -> Result<Vec<PathBuf>, String> {
    let dir = reports.join("verification");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let exp_dir = root.join("experiments/verification");
    let load = |f: &str| Experiment::load(&exp_dir.join(f)).map_err(|e| e.to_string());
    let mut sections = Vec::new();
    let mut files = Vec::new();
    for s in STUDIES {
        let exp = load(s.file)?;
        eprintln!("verification: {} at {:?}", s.file, s.resolutions);
        let c = if s.in_dt {
            convergence::run_in_dt(&exp, s.resolutions)?
        } else {
            convergence::run(&exp, s.resolutions)?
        };
        let stem = exp.name.clone();
        files.extend(draw(&dir, &stem, &c.finest)?);
        let conv = format!("{stem}_convergence");
        files.extend(draw(&dir, &conv, &[c.panel(s.drawn, s.expected)])?);
        sections.push(Section {
            heading: format!(
                "{} (`experiments/verification/{}`)",
                exp.description, s.file
            ),
            text: convergence_text(&c, s),
            figures: vec![stem, conv],
        });
    }
    // the settling column at its file's resolution
    let st = load("settling.yaml")?;
    eprintln!("verification: settling.yaml");
    let r = dust::settling(&st, 3.0, 1.5, st.integrator.t_end / 8.0, true)
        .map_err(|e| e.to_string())?;
    let panel = figure::Panel::new(
        "settling column: rms height of the grains",
        "t [code]",
        "z_rms / H",
        vec![
            Series::new(
                "SPH dust",
                r.time.clone(),
                r.measured.clone(),
                Style::Points,
            ),
            Series::new(
                "terminal-velocity settling",
                r.time.clone(),
                r.predicted.clone(),
                Style::Line,
            ),
            Series::new(
                "full equation of motion",
                r.time.clone(),
                r.predicted_full.clone(),
                Style::Dashed,
            ),
        ],
    );
    files.extend(draw(&dir, "settling", &[panel])?);
    sections.push(Section {
        heading: format!("{} (`experiments/verification/settling.yaml`)", st.description),
        text: format!(
            "Largest relative error against terminal-velocity settling {:.3e}, against the full equation {:.3e} (Stokes number at the midplane {:.3e}, {} grains).\n",
            r.max_relative_error, r.max_relative_error_full, r.stokes_midplane, r.tracked
        ),
        figures: vec!["settling".into()],
    });
    files.extend(write_pages(&dir, &sections)?);
    Ok(files)
}

fn write_pages(dir: &Path, sections: &[Section]) -> Result<Vec<PathBuf>, String> {
    let mut md = String::from(
        "# Verification: each test against its exact answer\n\n\
         Drawn by `dustsph verification` (`make reproduce`) from the experiment files in \
         `experiments/verification/`. Each convergence study runs at three resolutions; \
         its first figure is the finest run against the exact answer, its second the \
         errors against resolution on log axes with the expected slope dashed. The \
         same numbers are asserted by `tests/suite/convergence.rs` with the tolerances \
         of `reference/tolerances.yaml`.\n",
    );
    let mut html = String::from(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>dustsph verification</title>\
         <style>body{font-family:sans-serif;max-width:1200px;margin:auto}img{max-width:100%}\
         table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px}</style></head><body>\n\
         <h1>Verification: each test against its exact answer</h1>\n\
         <p>Drawn by <code>dustsph verification</code> (<code>make reproduce</code>); the numbers are \
         asserted by <code>tests/suite/convergence.rs</code>. <a href=\"report.md\">report.md</a></p>\n",
    );
    for s in sections {
        let _ = write!(md, "\n## {}\n\n{}\n", s.heading, s.text);
        let _ = write!(
            html,
            "<h2>{}</h2>\n{}\n",
            escape(&s.heading),
            md_table_to_html(&s.text)
        );
        for f in &s.figures {
            let _ = writeln!(md, "![{f}]({f}.png)\n");
            let _ = writeln!(
                html,
                "<p><a href=\"{f}.svg\"><img src=\"{f}.png\" alt=\"{f}\"></a></p>"
            );
        }
    }
    html += "</body></html>\n";
    let mut out = Vec::new();
    for (name, text) in [("report.md", md), ("index.html", html)] {
        let path = dir.join(name);
        crate::io::atomic::write_bytes(&path, text.as_bytes())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        out.push(path);
    }
    Ok(out)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('`', "")
}

/// The section's markdown (a pipe table and paragraphs) as HTML.
fn md_table_to_html(text: &str) -> String {
    let mut out = String::new();
    let mut in_table = false;
    for line in text.lines() {
        if line.starts_with('|') {
            if line.starts_with("|---") {
                continue;
            }
            if !in_table {
                out += "<table>\n";
                in_table = true;
            }
            // split on the pipes that are not escaped
            let inner = line.trim().trim_start_matches('|').trim_end_matches('|');
            let cells: Vec<String> = inner
                .replace("\\|", "\u{1}")
                .split('|')
                .map(|c| c.trim().replace('\u{1}', "|"))
                .collect();
            out += "<tr>";
            for c in cells {
                let _ = write!(out, "<td>{}</td>", escape(&c));
            }
            out += "</tr>\n";
        } else {
            if in_table {
                out += "</table>\n";
                in_table = false;
            }
            if !line.trim().is_empty() {
                let _ = writeln!(out, "<p>{}</p>", escape(line));
            }
        }
    }
    if in_table {
        out += "</table>\n";
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_and_a_log_panel_are_drawn_to_png_and_svg_with_nothing_left_beside() {
        let dir = std::env::temp_dir().join(format!("dustsph_vfig_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let x: Vec<f64> = (1..=50).map(|k| k as f64 / 50.0).collect();
        let lin = Panel::new(
            "lin",
            "x",
            "y",
            vec![
                Series::new(
                    "measured",
                    x.clone(),
                    x.iter().map(|v| v * v).collect(),
                    Style::Points,
                ),
                Series::curve("exact", (0.0, 1.0), 32, |v| v * v),
            ],
        );
        let log = Panel {
            log: true,
            ..Panel::new(
                "log",
                "n",
                "error",
                vec![Series::new(
                    "e",
                    vec![16.0, 32.0, 64.0],
                    vec![4e-2, 1e-2, 2.5e-3],
                    Style::Points,
                )],
            )
        };
        let files = draw(&dir, "t", &[lin, log]).unwrap();
        assert_eq!(files.len(), 2);
        for f in &files {
            assert!(
                std::fs::metadata(f).unwrap().len() > 1000,
                "{}",
                f.display()
            );
        }
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with('.'))
            .collect();
        assert!(left.is_empty(), "{left:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_sections_pipe_table_becomes_an_html_table() {
        let h = md_table_to_html("| n | e |\n|---|---|\n| 16 | 1e-2 |\n\nExpected order 2.\n");
        assert!(
            h.contains("<table>")
                && h.contains("<td>16</td>")
                && h.contains("<p>Expected order 2.</p>")
        );
        assert!(!h.contains("---"));
    }

    #[test]
    fn log_ticks_are_the_one_two_fives_inside_the_range() {
        assert_eq!(log_keys((0.015, 0.6)), vec![0.02, 0.05, 0.1, 0.2, 0.5]);
        assert!(log_keys((0.02, 0.04)).len() >= 2);
    }
}
