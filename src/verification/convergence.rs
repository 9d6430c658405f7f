//! Convergence with resolution: one verification experiment run at several
//! resolutions, each run's errors against its exact answer, and the order
//! fitted to them (the least-squares slope of log error against log
//! resolution, sign flipped: 2 for an error falling as 1/N^2).

use super::figure::{Panel, Series, Style};
use super::{dust, shock_tube, sound_wave};
use crate::config::{Experiment, SetupConfig};

/// One resolution's errors.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The setup's resolution parameter (lattice cells per unit length or
    /// per wavelength).
    pub resolution: usize,
    /// Each error, in the order of [`Convergence::quantities`].
    pub errors: Vec<f64>,
    /// What a state that does not move scores, where the test has one.
    pub static_errors: Vec<f64>,
}

/// An experiment's errors over resolutions, and their fitted orders.
#[derive(Debug, Clone, PartialEq)]
pub struct Convergence {
    /// The experiment's name.
    pub name: String,
    /// The names of the errors.
    pub quantities: Vec<&'static str>,
    /// The runs, in increasing resolution.
    pub points: Vec<Point>,
    /// The finest run against its exact answer.
    pub finest: Vec<Panel>,
    /// What the resolution counts, with its unit.
    pub axis: &'static str,
}

impl Convergence {
    /// The fitted order of error `q` over all the points.
    pub fn order(&self, q: usize) -> f64 {
        let n: Vec<f64> = self.points.iter().map(|p| p.resolution as f64).collect();
        let e: Vec<f64> = self.points.iter().map(|p| p.errors[q]).collect();
        fitted_order(&n, &e)
    }

    /// The observed order of error `q` from the three finest points
    /// (Roache 1998): with a constant refinement ratio r and errors
    /// `e1 > e2 > e3` falling towards a limit `e_inf` as `C / N^p`,
    /// `p = ln((e1 - e2) / (e2 - e3)) / ln r`. Where the scheme converges
    /// to a limit other than the exact answer (a sound speed set off by the
    /// kernel's lattice sum), this is the order it converges at, and
    /// [`Self::limit`] the offset it converges to. NaN unless the last
    /// three resolutions have one ratio and the differences one sign.
    pub fn observed_order(&self, q: usize) -> f64 {
        match self.last_three(q) {
            Some((r, e)) => {
                let ratio = (e[0] - e[1]) / (e[1] - e[2]);
                if ratio > 0.0 {
                    ratio.ln() / r.ln()
                } else {
                    f64::NAN
                }
            }
            None => f64::NAN,
        }
    }

    /// The error `q` converges to at [`Self::observed_order`]:
    /// `e3 - (e2 - e3) / (r^p - 1)` (NaN where the order is).
    pub fn limit(&self, q: usize) -> f64 {
        let p = self.observed_order(q);
        match self.last_three(q) {
            Some((r, e)) if p.is_finite() => e[2] - (e[1] - e[2]) / (r.powf(p) - 1.0),
            _ => f64::NAN,
        }
    }

    fn last_three(&self, q: usize) -> Option<(f64, [f64; 3])> {
        let k = self.points.len();
        if k < 3 {
            return None;
        }
        let pts = &self.points[k - 3..];
        let n: Vec<f64> = pts.iter().map(|p| p.resolution as f64).collect();
        let r = n[1] / n[0];
        if ((n[2] / n[1]) - r).abs() > 1e-9 * r {
            return None;
        }
        Some((r, [pts[0].errors[q], pts[1].errors[q], pts[2].errors[q]]))
    }

    /// A table: one line per resolution, then the fitted orders.
    pub fn table(&self) -> String {
        let mut s = format!(
            "{}: convergence with resolution\n{:<30}",
            self.name, "resolution"
        );
        for q in &self.quantities {
            s += &format!("  {q:>22}");
        }
        s += "\n";
        for p in &self.points {
            s += &format!("{:<30}", p.resolution);
            for e in &p.errors {
                s += &format!("  {e:>22.4e}");
            }
            if !p.static_errors.is_empty() {
                let st: Vec<String> = p.static_errors.iter().map(|e| format!("{e:.4e}")).collect();
                s += &format!("   (static: {})", st.join(", "));
            }
            s += "\n";
        }
        s += &format!("{:<30}", "fitted order");
        for q in 0..self.quantities.len() {
            s += &format!("  {:>22.3}", self.order(q));
        }
        s += &format!("\n{:<30}", "observed order (finest three)");
        for q in 0..self.quantities.len() {
            s += &format!("  {:>22.3}", self.observed_order(q));
        }
        s += &format!("\n{:<30}", "... converging to an error of");
        for q in 0..self.quantities.len() {
            s += &format!("  {:>22.3e}", self.limit(q));
        }
        s + "\n"
    }
}

impl Convergence {
    /// The errors `quantities` against resolution on log axes, each with a
    /// dashed line of slope `-expected` through its finest point.
    pub fn panel(&self, quantities: &[usize], expected: f64) -> Panel {
        let n: Vec<f64> = self.points.iter().map(|p| p.resolution as f64).collect();
        let mut series = Vec::new();
        for &q in quantities {
            let e: Vec<f64> = self.points.iter().map(|p| p.errors[q]).collect();
            series.push(Series::new(
                &format!("{} (order {:.2})", self.quantities[q], self.order(q)),
                n.clone(),
                e.clone(),
                Style::Points,
            ));
            // where the error converges to an offset (a lattice stiffness),
            // the error less that offset, at the observed order
            let (p, lim) = (self.observed_order(q), self.limit(q));
            if p.is_finite() && lim > 0.1 * e.last().copied().unwrap_or(0.0) {
                series.push(Series::new(
                    &format!("less its limit {lim:.2e} (observed order {p:.2})"),
                    n.clone(),
                    e.iter().map(|v| v - lim).collect(),
                    Style::Points,
                ));
            }
            if let (Some(&nf), Some(&ef)) = (n.last(), e.last()) {
                let ref_y: Vec<f64> = n.iter().map(|&v| ef * (nf / v).powf(expected)).collect();
                series.push(Series::new(
                    &format!("slope -{expected}"),
                    n.clone(),
                    ref_y,
                    Style::Dashed,
                ));
            }
        }
        Panel {
            title: format!("{}: error against resolution", self.name),
            x_label: self.axis.into(),
            y_label: "error".into(),
            series,
            log: true,
        }
    }
}

/// The least-squares order `-d log e / d log n` (NaN with fewer than two
/// points or a non-positive error).
pub fn fitted_order(n: &[f64], e: &[f64]) -> f64 {
    if n.len() < 2 || n.len() != e.len() || e.iter().chain(n).any(|&x| x.is_nan() || x <= 0.0) {
        return f64::NAN;
    }
    let x: Vec<f64> = n.iter().map(|v| v.ln()).collect();
    let y: Vec<f64> = e.iter().map(|v| v.ln()).collect();
    let (slope, _) = crate::analysis::linear_fit(&x, &y);
    -slope
}

/// `exp` with its setup's resolution set to `n`: the lattice cells per unit
/// length (shock tubes) or per wavelength (waves).
pub fn at_resolution(exp: &Experiment, n: usize) -> Result<Experiment, String> {
    let mut e = exp.clone();
    match &mut e.setup {
        SetupConfig::ShockTube { resolution, .. } | SetupConfig::DustyShock { resolution, .. } => {
            *resolution = n
        }
        SetupConfig::SoundWave {
            cells_per_wavelength,
            ..
        }
        | SetupConfig::DustyWave {
            cells_per_wavelength,
            ..
        } => *cells_per_wavelength = n,
        _ => {
            return Err(format!(
                "{}: convergence in resolution is defined for sound_wave, shock_tube, dusty_wave and dusty_shock setups",
                exp.name
            ))
        }
    }
    e.name = format!("{}_n{n}", exp.name);
    Ok(e)
}

/// The names, values and static values of one run's errors.
type Errors = (Vec<&'static str>, Vec<f64>, Vec<f64>);

/// The errors of one run, and its panels against the exact answer.
fn errors(exp: &Experiment) -> Result<(Errors, Vec<Panel>), String> {
    let e = |e: crate::simulation::RunError| e.to_string();
    Ok(match exp.setup {
        SetupConfig::ShockTube { .. } => {
            let r = shock_tube(exp).map_err(e)?;
            (
                (
                    vec!["L1(rho)/rho_L", "L1(v)/c_s"],
                    vec![r.l1_density, r.l1_velocity],
                    vec![],
                ),
                r.panels,
            )
        }
        SetupConfig::DustyShock { .. } => {
            let r = dust::dusty_shock(exp).map_err(e)?;
            (
                (
                    vec!["L1(rho_g+rho_d)/rho_L", "L1(v_g)/c_eff"],
                    vec![r.l1_density, r.l1_velocity],
                    vec![r.l1_density_static, r.l1_velocity_static],
                ),
                r.panels,
            )
        }
        SetupConfig::SoundWave { .. } => {
            let r = sound_wave(exp).map_err(e)?;
            let discrete = (r.speed - r.discrete_speed).abs() / r.discrete_speed;
            (
                (
                    vec!["|c - c_s|/c_s", "|c - c_discrete|/c"],
                    vec![r.relative_error, discrete],
                    vec![],
                ),
                r.panels,
            )
        }
        SetupConfig::DustyWave { .. } => {
            let r = dust::dusty_wave(exp).map_err(e)?;
            (
                (
                    vec![
                        "damping error",
                        "phase-speed error",
                        "damping (discrete c)",
                        "speed (discrete c)",
                    ],
                    vec![
                        r.damping_error,
                        r.speed_error,
                        r.damping_error_discrete,
                        r.speed_error_discrete,
                    ],
                    vec![],
                ),
                r.panels,
            )
        }
        _ => return Err(at_resolution(exp, 0).err().unwrap_or_default()),
    })
}

/// Run `exp` at each of `resolutions` (sorted ascending) and measure.
pub fn run(exp: &Experiment, resolutions: &[usize]) -> Result<Convergence, String> {
    let mut res = resolutions.to_vec();
    res.sort_unstable();
    res.dedup();
    let mut points = Vec::with_capacity(res.len());
    let mut quantities = Vec::new();
    let mut finest = Vec::new();
    for &n in &res {
        let e = at_resolution(exp, n)?;
        let ((q, errors, static_errors), panels) = errors(&e)?;
        quantities = q;
        finest = panels;
        points.push(Point {
            resolution: n,
            errors,
            static_errors,
        });
    }
    Ok(Convergence {
        name: exp.name.clone(),
        quantities,
        points,
        finest,
        axis: "resolution [lattice cells per unit length or per wavelength]",
    })
}

/// DUSTYBOX in time: `exp` run with one drag sub-step per half step and
/// its step fixed at each of `steps` per decay time of the relative
/// velocity; the errors are the largest |v - v_exact| / |dv0| against the
/// exact decay at the discrete SPH rate (the time integration alone) and
/// at the continuum rate. The "resolution" of each point is its steps per
/// decay time.
pub fn run_in_dt(exp: &Experiment, steps: &[usize]) -> Result<Convergence, String> {
    let SetupConfig::DustyBox { .. } = exp.setup else {
        return Err(format!(
            "{}: convergence in dt is defined for dusty_box setups",
            exp.name
        ));
    };
    let mut st = steps.to_vec();
    st.sort_unstable();
    st.dedup();
    let decay = dust::exact_box(exp)
        .map_err(|e| e.to_string())?
        .decay_time();
    let mut points = Vec::with_capacity(st.len());
    let mut finest = Vec::new();
    for &n in &st {
        let mut e = exp.clone();
        e.name = format!("{}_dt{n}", exp.name);
        e.integrator.dt_max = Some(decay / n as f64);
        if let Some(d) = e.physics.drag.as_mut() {
            d.subcycles = crate::simulation::drag_step::Subcycles::Fixed { count: 1 };
        }
        let r = dust::dusty_box(&e).map_err(|e| e.to_string())?;
        finest = r.panels;
        points.push(Point {
            resolution: n,
            errors: vec![r.max_velocity_error_discrete, r.max_velocity_error],
            static_errors: vec![],
        });
    }
    Ok(Convergence {
        name: format!("{} (in dt: steps per decay time)", exp.name),
        quantities: vec!["|v - v_exact|/|dv0|, discrete rate", "same, continuum rate"],
        points,
        finest,
        axis: "steps per decay time of the relative velocity",
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_error_falling_as_n_squared_has_order_two() {
        let n = [16.0, 32.0, 64.0];
        let e: Vec<f64> = n.iter().map(|v: &f64| 3.0 / (v * v)).collect();
        assert!((fitted_order(&n, &e) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn an_error_falling_to_an_offset_has_its_observed_order_and_limit() {
        let n = [16usize, 32, 64];
        let c = Convergence {
            finest: vec![],
            axis: "n",
            name: "t".into(),
            quantities: vec!["e"],
            points: n
                .iter()
                .map(|&v| Point {
                    resolution: v,
                    errors: vec![0.02 + 5.0 / (v as f64).powi(2)],
                    static_errors: vec![],
                })
                .collect(),
        };
        assert!((c.observed_order(0) - 2.0).abs() < 1e-9);
        assert!((c.limit(0) - 0.02).abs() < 1e-12);
        // the fitted order is dragged down by the offset
        assert!(c.order(0) < 1.5);
    }

    #[test]
    fn an_order_needs_two_positive_errors() {
        assert!(fitted_order(&[16.0], &[1.0]).is_nan());
        assert!(fitted_order(&[16.0, 32.0], &[1.0, 0.0]).is_nan());
    }
}
