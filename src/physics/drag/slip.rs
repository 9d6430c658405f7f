//! The drag integrated together with the gas motion it couples to: one dust
//! particle against all its gas neighbours at once, without back-reaction.
//!
//! Over a step of length `dt`, with the pair separations held fixed, the
//! dust velocity `u` obeys
//!
//! `du/dt = -sum_b m_b s_b r_b r_b^T (u - v_b(t))`,  `v_b(t) = v_b + a_b t`
//!
//! (eq. 16 summed over the grain's gas neighbours b, each gas particle
//! moving under its own hydrodynamic acceleration `a_b`; gravity, which
//! acts alike on the grain and on the gas around it, is kicked outside
//! this operator). With `A = sum m_b s_b r_b r_b^T` (symmetric, positive
//! semi-definite), `f0 = sum m_b s_b r_b (r_b . v_b)` and
//! `f1 = sum m_b s_b r_b (r_b . a_b)` this is `du/dt = -A u + f0 + f1 t`.
//!
//! Its exact solution (with `phi_k` the functions of exponential
//! integrators, `phi_1(z) = (e^z - 1)/z`, `phi_2(z) = (e^z - 1 - z)/z^2`, ...)
//!
//! `u(dt) = e^{-A dt} u0 + dt phi_1(-A dt) f0 + dt^2 phi_2(-A dt) f1`
//!
//! and its mean over the step, with which the grain drifts,
//!
//! `<u> = phi_1(-A dt) u0 + dt phi_2(-A dt) f0 + dt^2 phi_3(-A dt) f1`.
//!
//! For `t_s << dt` the grain then moves with the gas velocity at its
//! position (the A-weighted mean of its neighbours') plus the terminal slip
//! `-A^{-1} (A-weighted gas acceleration)`: the pressure support the gas
//! has and the grain lacks, times t_s (Garaud's `-Omega^2 t_s z` in a disk
//! in hydrostatic balance), in displacement as in velocity. For
//! `t_s >> dt` it is the explicit drag kick. All pairs act simultaneously,
//! so the result does not depend on their order (to round-off).
//!
//! [`backward_euler`] is the same system stepped with the implicit scheme
//! of Monaghan (1997) in `n` sub-steps (the paper's Appendix A, for all
//! pairs at once). Its terminal lag is the exact one, `A^-2 f1`, and the
//! grain drifts with the mean of each sub-step's two ends, the gas's own
//! kick-drift-kick velocity, so that its terminal drift is exact too.

use crate::particles::Vec3;
use nalgebra::{Matrix3, SymmetricEigen};

/// One grain's coupling to its gas neighbours over a step: `du/dt = -A u
/// + f0 + f1 t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// `A = sum m_b s_b r_b r_b^T` (1/time).
    pub a: Matrix3<f64>,
    /// The matrix of the implicit denominator of [`backward_euler`]: `A`,
    /// or, for the paper's one-way denominator (eq. A.16),
    /// `sum (m_b + m_dust) s_b r_b r_b^T`.
    pub a_implicit: Matrix3<f64>,
    /// `f0 = sum m_b s_b r_b (r_b . v_b)` (velocity / time).
    pub f0: Vec3,
    /// `f1 = sum m_b s_b r_b (r_b . a_b)` (velocity / time^2).
    pub f1: Vec3,
}

impl Coupling {
    /// No gas neighbours.
    pub fn zero() -> Self {
        Coupling {
            a: Matrix3::zeros(),
            a_implicit: Matrix3::zeros(),
            f0: Vec3::zeros(),
            f1: Vec3::zeros(),
        }
    }

    /// Add one dust-gas pair: gas mass `m_gas`, dust mass `m_dust`, pair
    /// factor `s`, separation `r`, the gas particle's velocity `v_gas` and
    /// hydrodynamic acceleration `a_gas`; `paper_denominator` adds
    /// `m_dust` to the implicit denominator (eq. A.16 as printed).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn add_pair(
        &mut self,
        m_gas: f64,
        m_dust: f64,
        s: f64,
        r: Vec3,
        v_gas: Vec3,
        a_gas: Vec3,
        paper_denominator: bool,
    ) {
        let c = m_gas * s;
        let rr = r * r.transpose();
        self.a += rr * c;
        self.a_implicit += rr
            * if paper_denominator {
                (m_gas + m_dust) * s
            } else {
                c
            };
        self.f0 += r * (c * r.dot(&v_gas));
        self.f1 += r * (c * r.dot(&a_gas));
    }
}

impl Coupling {
    /// Replace the pair sum's rate matrix by the isotropic `rate I` (the
    /// drag law's rate), scaling the implicit denominator alike.
    pub fn isotropic(&mut self, rate: f64) {
        let tr = self.a.trace();
        let ratio = if tr > 0.0 {
            self.a_implicit.trace() / tr
        } else {
            1.0
        };
        self.set_isotropic(rate, ratio);
    }

    /// The isotropic rate `rate I`, with the implicit denominator's matrix
    /// `ratio` times it.
    pub fn set_isotropic(&mut self, rate: f64, ratio: f64) {
        self.a = Matrix3::identity() * rate;
        self.a_implicit = self.a * ratio;
    }

    /// Relax towards a given gas velocity `v_gas + a_gas t` at the rate
    /// `A`: `f0 = A v_gas`, `f1 = A a_gas` (the kernel-weighted gas
    /// velocity at the grain in place of the pair-projected one).
    pub fn relax_to(&mut self, v_gas: Vec3, a_gas: Vec3) {
        self.f0 = self.a * v_gas;
        self.f1 = self.a * a_gas;
    }
}

/// The grain's velocity at the end of the step and its mean over the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipStep {
    /// `u(dt)`.
    pub end: Vec3,
    /// `(1/dt) int_0^dt u dt'`: the velocity the grain drifts with.
    pub mean: Vec3,
}

/// `phi_k(z)` for k = 0..=3 (`phi_0 = e^z`), z <= 0.
#[inline]
pub fn phi(z: f64) -> [f64; 4] {
    if z.abs() < 0.5 {
        // phi_k(z) = sum_m z^m / (m + k)!, 16 terms: round-off at |z| < 0.5
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate() {
            let mut fact = (1..=k).map(|x| x as f64).product::<f64>();
            let mut term = 1.0 / fact;
            let mut sum = term;
            for m in 1..16 {
                fact = (m + k) as f64;
                term *= z / fact;
                sum += term;
            }
            *o = sum;
        }
        out
    } else {
        let em1 = z.exp_m1();
        let p1 = em1 / z;
        let p2 = (em1 - z) / (z * z);
        let p3 = (em1 - z - 0.5 * z * z) / (z * z * z);
        [z.exp(), p1, p2, p3]
    }
}

/// The exact solution over `dt` (see the module documentation), in the
/// eigenbasis of `A` (eigenvalues below zero from round-off taken as 0).
pub fn exact(c: &Coupling, u0: Vec3, dt: f64) -> SlipStep {
    let eig = SymmetricEigen::new(c.a);
    let q = eig.eigenvectors;
    let (u, f0, f1) = (
        q.transpose() * u0,
        q.transpose() * c.f0,
        q.transpose() * c.f1,
    );
    let (mut end, mut mean) = (Vec3::zeros(), Vec3::zeros());
    for k in 0..3 {
        let lambda = eig.eigenvalues[k].max(0.0);
        let [p0, p1, p2, p3] = phi(-lambda * dt);
        end[k] = p0 * u[k] + dt * p1 * f0[k] + dt * dt * p2 * f1[k];
        mean[k] = p1 * u[k] + dt * p2 * f0[k] + dt * dt * p3 * f1[k];
    }
    SlipStep {
        end: q * end,
        mean: q * mean,
    }
}

/// Monaghan's (1997) implicit scheme for all pairs at once, `n` sub-steps
/// of `ds = dt / n`: `u' = u + ds (I + ds A_impl)^-1 (f0 + f1 t' - A u)`
/// (with `A_impl = A`, `(I + ds A) u' = u + ds f(t')`: backward Euler).
/// The mean is that of `(u + u') / 2` over the sub-steps: in the terminal
/// state it is the exact mean; a slip the grain starts with is carried
/// half a sub-step (first order, as the scheme).
pub fn backward_euler(c: &Coupling, u0: Vec3, dt: f64, n: u32) -> SlipStep {
    let n = n.max(1);
    let ds = dt / n as f64;
    let m = (Matrix3::identity() + c.a_implicit * ds)
        .try_inverse()
        .unwrap_or_else(Matrix3::identity);
    let mut u = u0;
    let mut sum = Vec3::zeros();
    for k in 0..n {
        let t = (k + 1) as f64 * ds;
        let next = u + m * ((c.f0 + c.f1 * t - c.a * u) * ds);
        sum += (u + next) * 0.5;
        u = next;
    }
    SlipStep {
        end: u,
        mean: sum / n as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn isotropic(rate: f64, v_gas: Vec3, a_gas: Vec3) -> Coupling {
        let a = Matrix3::identity() * rate;
        Coupling {
            a,
            a_implicit: a,
            f0: v_gas * rate,
            f1: a_gas * rate,
        }
    }

    /// The claim: phi_k matches its closed form on both sides of the
    /// series' switch, and phi_k(0) = 1/k!.
    #[test]
    fn phi_functions_are_continuous_at_the_series_switch() {
        for z in [-0.4999999, -0.5000001, -2.0, -30.0, -1e-9] {
            let [p0, p1, p2, p3] = phi(z);
            let em1 = z.exp_m1();
            assert!((p0 - z.exp()).abs() < 1e-14);
            assert!((p1 - em1 / z).abs() < 1e-12 * p1.abs().max(1.0));
            if z.abs() > 1e-3 {
                assert!((p2 - (em1 - z) / (z * z)).abs() < 1e-9);
                assert!((p3 - (em1 - z - 0.5 * z * z) / (z * z * z)).abs() < 1e-7);
            }
        }
        assert_eq!(phi(0.0), [1.0, 1.0, 0.5, 1.0 / 6.0]);
    }

    /// The claim: for an isotropic rate 1/t_s, gas at rest accelerating
    /// uniformly at g, the exact solution is
    /// u(t) = g t - g t_s (1 - e^{-t/t_s}) + u0 e^{-t/t_s} (closed form),
    /// and the mean is its time integral over t.
    #[test]
    fn exact_matches_the_scalar_closed_form() {
        let (ts, g, u0) = (0.3, Vec3::new(0.0, 0.0, -2.0), Vec3::new(1.0, 0.5, 0.0));
        let c = isotropic(1.0 / ts, Vec3::zeros(), g);
        for dt in [1e-4, 0.1, 1.0, 100.0] {
            let e = (-dt / ts).exp();
            let end = g * dt - g * ts * (1.0 - e) + u0 * e;
            let x = g * (0.5 * dt * dt) - g * ts * (dt - ts * (1.0 - e)) + u0 * (ts * (1.0 - e));
            let s = exact(&c, u0, dt);
            assert!((s.end - end).norm() < 1e-12 * (1.0 + end.norm()), "{dt}");
            assert!((s.mean * dt - x).norm() < 1e-12 * (1.0 + x.norm()), "{dt}");
        }
    }

    /// The claim: with t_s << dt the grain ends at the gas velocity less
    /// the terminal lag a t_s, and drifts with the gas's mean velocity less
    /// the same lag, whichever scheme.
    #[test]
    fn stiff_limit_is_the_terminal_velocity() {
        let (ts, dt) = (1e-6, 1.0);
        let (vg, ag) = (Vec3::new(0.3, -0.2, 0.1), Vec3::new(0.0, 0.0, 5.0));
        let c = isotropic(1.0 / ts, vg, ag);
        let end = vg + ag * dt - ag * ts;
        let mean = vg + ag * (0.5 * dt) - ag * ts;
        // the exact solution forgets any start; backward Euler from the
        // terminal state
        let u0 = Vec3::new(-1.0, 2.0, 0.0);
        for s in [exact(&c, u0, dt), backward_euler(&c, vg - ag * ts, dt, 1)] {
            assert!((s.end - end).norm() < 1e-9, "{:?}", s.end - end);
            assert!((s.mean - mean).norm() < 1e-5, "{:?}", s.mean - mean);
        }
    }

    /// The claim: backward Euler converges to the exact solution at first
    /// order in the sub-step.
    #[test]
    fn backward_euler_converges_at_first_order() {
        let c = isotropic(2.0, Vec3::new(0.1, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
        let (u0, dt) = (Vec3::new(0.0, 0.0, 1.0), 1.0);
        let ex = exact(&c, u0, dt);
        let err = |n| (backward_euler(&c, u0, dt, n).end - ex.end).norm();
        let (e1, e2) = (err(64), err(128));
        assert!((e1 / e2 - 2.0).abs() < 0.1, "{e1} {e2}");
    }

    /// The claim: a direction with no coupling (A singular) keeps its
    /// velocity: the grain there is free.
    #[test]
    fn uncoupled_direction_is_free() {
        let mut c = Coupling::zero();
        let r = Vec3::new(1.0, 0.0, 0.0);
        c.add_pair(1.0, 0.01, 50.0, r, Vec3::zeros(), Vec3::zeros(), false);
        let u0 = Vec3::new(1.0, 1.0, 1.0);
        let s = exact(&c, u0, 1.0);
        assert!((s.end[1] - 1.0).abs() < 1e-14 && (s.end[2] - 1.0).abs() < 1e-14);
        assert!(s.end[0].abs() < 1e-14);
    }
}
