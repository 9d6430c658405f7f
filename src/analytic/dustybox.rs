//! DUSTYBOX: the exact velocities of uniform gas and dust coupled by a
//! linear drag of constant coefficient K (Laibe & Price 2011, MNRAS 418,
//! 1491, sect. 3.1).
//!
//! With back-reaction the relative velocity decays as `exp(-t/t_s)` with
//! `1/t_s = K (1/rho_g + 1/rho_d)` and the barycentre velocity is constant;
//! without it the gas keeps its velocity and the dust relaxes onto it at the
//! rate `K / rho_d`.

/// A uniform gas-dust box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DustyBox {
    /// Gas density.
    pub rho_gas: f64,
    /// Dust density.
    pub rho_dust: f64,
    /// Drag coefficient K.
    pub k: f64,
    /// Initial gas velocity (one component).
    pub v_gas0: f64,
    /// Initial dust velocity (same component).
    pub v_dust0: f64,
    /// Drag of dust on gas.
    pub back_reaction: bool,
}

impl DustyBox {
    /// Decay time of the relative velocity.
    pub fn decay_time(&self) -> f64 {
        if self.back_reaction {
            1.0 / (self.k * (1.0 / self.rho_gas + 1.0 / self.rho_dust))
        } else {
            self.rho_dust / self.k
        }
    }

    /// (gas velocity, dust velocity) at time t.
    pub fn velocities(&self, t: f64) -> (f64, f64) {
        let dv = (self.v_dust0 - self.v_gas0) * (-t / self.decay_time()).exp();
        if self.back_reaction {
            let rho = self.rho_gas + self.rho_dust;
            let bary = (self.rho_gas * self.v_gas0 + self.rho_dust * self.v_dust0) / rho;
            (
                bary - self.rho_dust / rho * dv,
                bary + self.rho_gas / rho * dv,
            )
        } else {
            (self.v_gas0, self.v_gas0 + dv)
        }
    }
}
