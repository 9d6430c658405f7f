//! What a verification figure draws: panels of measured points against
//! the exact answer's curve, as plain data (the report draws them).

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Small markers, one per particle or sample (the measurement).
    Points,
    /// A solid line (the exact answer).
    Line,
    /// A dashed line (a second reference: a slope, a discrete-SPH answer).
    Dashed,
}

/// One curve or point set.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// How it is drawn.
    pub style: Style,
}

impl Series {
    /// A series from its parts.
    pub fn new(label: &str, x: Vec<f64>, y: Vec<f64>, style: Style) -> Series {
        Series {
            label: label.into(),
            x,
            y,
            style,
        }
    }

    /// `f` sampled at `n` points over `[a, b]`.
    pub fn curve(label: &str, (a, b): (f64, f64), n: usize, f: impl Fn(f64) -> f64) -> Series {
        let x: Vec<f64> = (0..n)
            .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
            .collect();
        let y = x.iter().map(|&v| f(v)).collect();
        Series::new(label, x, y, Style::Line)
    }
}

/// One panel: axes and the series on them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Caption above the panel.
    pub title: String,
    /// Abscissa label, with units.
    pub x_label: String,
    /// Ordinate label, with units.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
    /// Logarithmic axes (both), for errors against resolution.
    pub log: bool,
}

impl Panel {
    /// A linear panel.
    pub fn new(title: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Panel {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            log: false,
        }
    }
}
