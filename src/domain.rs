//! The simulation domain: open, or periodic along chosen axes.
//!
//! Periodic axes use the minimum-image convention; a periodic box must be
//! wider than two kernel supports of its largest h so that each neighbour
//! appears once.

use crate::particles::Vec3;
use serde::{Deserialize, Serialize};

/// An axis-aligned box whose axes may each be periodic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Domain {
    /// Lower corner.
    pub lo: [f64; 3],
    /// Upper corner.
    pub hi: [f64; 3],
    /// Which axes wrap around.
    pub periodic: [bool; 3],
}

impl Domain {
    /// An unbounded, non-periodic domain.
    pub fn open() -> Self {
        Domain {
            lo: [f64::NEG_INFINITY; 3],
            hi: [f64::INFINITY; 3],
            periodic: [false; 3],
        }
    }

    /// A box periodic along all three axes.
    pub fn periodic_box(lo: [f64; 3], hi: [f64; 3]) -> Self {
        Domain {
            lo,
            hi,
            periodic: [true; 3],
        }
    }

    /// Box length along axis `d` (infinite for an open axis).
    #[inline]
    pub fn length(&self, d: usize) -> f64 {
        self.hi[d] - self.lo[d]
    }

    /// Minimum-image separation vector.
    #[inline]
    pub fn min_image(&self, mut dx: Vec3) -> Vec3 {
        for d in 0..3 {
            if self.periodic[d] {
                let l = self.length(d);
                if dx[d] > 0.5 * l {
                    dx[d] -= l;
                } else if dx[d] < -0.5 * l {
                    dx[d] += l;
                }
            }
        }
        dx
    }

    /// Wrap a position back into the box along periodic axes.
    #[inline]
    pub fn wrap(&self, mut x: Vec3) -> Vec3 {
        for d in 0..3 {
            if self.periodic[d] {
                let l = self.length(d);
                // rem_euclid, not a loop: a runaway or non-finite coordinate
                // must reach the finite check, not hang here
                if x[d].is_finite() && (x[d] < self.lo[d] || x[d] >= self.hi[d]) {
                    let mut y = self.lo[d] + (x[d] - self.lo[d]).rem_euclid(l);
                    if y >= self.hi[d] {
                        y = self.lo[d];
                    }
                    x[d] = y;
                }
            }
        }
        x
    }

    /// True if any axis is periodic.
    pub fn any_periodic(&self) -> bool {
        self.periodic.iter().any(|&p| p)
    }
}
