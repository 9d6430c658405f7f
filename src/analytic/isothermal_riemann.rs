//! Exact solution of the Riemann problem for an isothermal gas.
//!
//! For sound speed c, a wave joining state K (density rho_K) to the star
//! state rho* changes the velocity by `f(rho*, rho_K)`:
//! `c ln(rho*/rho_K)` for a rarefaction (rho* <= rho_K) and
//! `c (rho* - rho_K) / sqrt(rho* rho_K)` for a shock (Toro 2009, ch. 4, with
//! the isothermal Rankine-Hugoniot relation j^2 = c^2 rho* rho_K). The star
//! state solves `f(rho*, rho_L) + f(rho*, rho_R) = u_L - u_R`.

/// One side of the Riemann problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Density.
    pub rho: f64,
    /// Velocity normal to the interface.
    pub u: f64,
}

/// The solved Riemann problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsothermalRiemann {
    /// Left state.
    pub left: State,
    /// Right state.
    pub right: State,
    /// Sound speed.
    pub c: f64,
    /// Star-region density.
    pub rho_star: f64,
    /// Star-region velocity.
    pub u_star: f64,
}

fn wave_jump(rho_star: f64, rho_k: f64, c: f64) -> f64 {
    if rho_star <= rho_k {
        c * (rho_star / rho_k).ln()
    } else {
        c * (rho_star - rho_k) / (rho_star * rho_k).sqrt()
    }
}

impl IsothermalRiemann {
    /// Solve for the star state by bisection in ln(rho*) (the residual is
    /// monotone), to relative precision 1e-14.
    pub fn solve(left: State, right: State, c: f64) -> Self {
        let g = |r: f64| wave_jump(r, left.rho, c) + wave_jump(r, right.rho, c) + right.u - left.u;
        let (mut lo, mut hi) = (
            left.rho.min(right.rho) * 1e-12,
            left.rho.max(right.rho) * 1e12,
        );
        for _ in 0..400 {
            let mid = (lo * hi).sqrt();
            if g(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
            if hi / lo - 1.0 < 1e-14 {
                break;
            }
        }
        let rho_star = (lo * hi).sqrt();
        let u_star = 0.5 * (left.u + right.u)
            + 0.5 * (wave_jump(rho_star, right.rho, c) - wave_jump(rho_star, left.rho, c));
        IsothermalRiemann {
            left,
            right,
            c,
            rho_star,
            u_star,
        }
    }

    /// Density and velocity at similarity coordinate `xi = (x - x0) / t`.
    pub fn sample(&self, xi: f64) -> State {
        let (l, r, c) = (self.left, self.right, self.c);
        if xi <= self.u_star {
            if self.rho_star > l.rho {
                let s = l.u - c * (self.rho_star / l.rho).sqrt();
                if xi < s {
                    l
                } else {
                    State {
                        rho: self.rho_star,
                        u: self.u_star,
                    }
                }
            } else if xi < l.u - c {
                l
            } else if xi > self.u_star - c {
                State {
                    rho: self.rho_star,
                    u: self.u_star,
                }
            } else {
                let u = xi + c;
                State {
                    rho: l.rho * ((l.u - u) / c).exp(),
                    u,
                }
            }
        } else if self.rho_star > r.rho {
            let s = r.u + c * (self.rho_star / r.rho).sqrt();
            if xi > s {
                r
            } else {
                State {
                    rho: self.rho_star,
                    u: self.u_star,
                }
            }
        } else if xi > r.u + c {
            r
        } else if xi < self.u_star + c {
            State {
                rho: self.rho_star,
                u: self.u_star,
            }
        } else {
            let u = xi - c;
            State {
                rho: r.rho * ((u - r.u) / c).exp(),
                u,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn star_state_satisfies_isothermal_rankine_hugoniot() {
        let s = IsothermalRiemann::solve(
            State { rho: 1.0, u: 0.0 },
            State { rho: 0.125, u: 0.0 },
            1.0,
        );
        // right shock: mass and momentum fluxes balance in the shock frame
        let shock = 0.0 + (s.rho_star / 0.125f64).sqrt();
        let j1 = 0.125 * (0.0 - shock);
        let j2 = s.rho_star * (s.u_star - shock);
        assert!((j1 - j2).abs() < 1e-12, "mass flux {j1} vs {j2}");
        let p1 = 0.125 * (0.0 - shock).powi(2) + 0.125;
        let p2 = s.rho_star * (s.u_star - shock).powi(2) + s.rho_star;
        assert!((p1 - p2).abs() < 1e-12, "momentum flux {p1} vs {p2}");
        // left rarefaction: Riemann invariant u + c ln rho is constant
        assert!((s.u_star + s.rho_star.ln() - (0.0 + 1.0f64.ln())).abs() < 1e-12);
    }

    #[test]
    fn symmetric_collision_has_zero_star_velocity() {
        let s =
            IsothermalRiemann::solve(State { rho: 1.0, u: 1.0 }, State { rho: 1.0, u: -1.0 }, 1.0);
        assert!(s.u_star.abs() < 1e-12);
        assert!(s.rho_star > 1.0);
    }
}
