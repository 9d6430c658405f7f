//! The drag's steps on the simulation's state: the operator-split halves
//! over the drag pairs, and the integrated coupling's opening (each grain's
//! velocity over its step against its gas) and closing increment. The pair
//! lists and the sweeps are [`super::drag_step`]'s.

use super::drag_step::DragCoupling;
use super::{GasVelocities, Simulation};
use crate::particles::{Phase, Vec3};

impl Simulation {
    /// Integrate the dust-gas drag over `dt` at the current positions, with
    /// the pairs of the last force evaluation (velocities only).
    pub fn apply_drag(&mut self, dt: f64) {
        if let Some(dp) = self.params.drag {
            let p = &mut self.particles;
            let before = p.vel.clone();
            self.stats.drag_substeps = self.drag_pairs.apply(&mut p.vel, &p.mass, dt, &dp);
            let len = vec![dt; p.len()];
            p.record_drag(&before, &len);
        }
    }

    /// True when the drag is [`DragCoupling::Integrated`].
    pub(crate) fn drag_integrated(&self) -> bool {
        self.params
            .drag
            .is_some_and(|d| d.coupling == DragCoupling::Integrated)
    }

    /// [`DragCoupling::Integrated`]: open the steps of length `dt[i]` of
    /// the dust particles (0: none), each against its gas moving with the
    /// velocities `gas_vel` names and its hydrodynamic acceleration,
    /// relative to the grain's: the velocity is set to the step's mean,
    /// with which the grain drifts, and the closing increment `end - mean`
    /// goes to `drag_close`, to be added when the step closes
    /// ([`Self::close_drag_integrated`]).
    pub(crate) fn open_drag_integrated(&mut self, dt: &[f64], gas_vel: GasVelocities) {
        let Some(dp) = self.params.drag else {
            return;
        };
        let p = &self.particles;
        let vel_pred = &self.vel_pred;
        let gas_vel = |j: usize| match gas_vel {
            GasVelocities::Current => p.vel[j],
            GasVelocities::PredictedUnless(active) if !active[j] => vel_pred[j],
            GasVelocities::PredictedUnless(_) => p.vel[j],
        };
        // the gas field's acceleration at the grain is its hydrodynamic
        // one (interpolated) plus the external field at the grain itself,
        // which the grain feels too where it acts on both phases (the star):
        // the hydrodynamic accelerations enter, and, for a grain, whatever of
        // the external field acts on the gas and not on it (a uniform field
        // on the dust alone), with the sign of a grain acceleration
        let ext = self.external_field();
        let with_ext = ext.any();
        let acc = |i: usize| {
            if with_ext && p.phase[i] == Phase::Dust {
                let x = p.pos[i];
                p.acc_hydro[i] - (ext.at(x, Phase::Gas) - ext.at(x, Phase::Dust))
            } else {
                p.acc_hydro[i]
            }
        };
        let (steps, most) = self.drag_pairs.integrate(p, gas_vel, acc, dt, &dp);
        self.stats.drag_substeps = most;
        let p = &mut self.particles;
        for (i, st) in steps {
            p.acc_drag[i] = (st.end - p.vel[i]) / dt[i];
            p.drag_dt[i] = dt[i];
            p.vel[i] = st.mean;
            p.drag_close[i] = st.end - st.mean;
        }
    }

    /// Close the integrated drag of the particles `which` (all when
    /// `None`): add their due increment.
    pub(crate) fn close_drag_integrated(&mut self, which: Option<&[usize]>) {
        let p = &mut self.particles;
        let n = p.len();
        let mut close = |i: usize| {
            p.vel[i] += p.drag_close[i];
            p.drag_close[i] = Vec3::zeros();
        };
        match which {
            Some(idx) => idx.iter().for_each(|&i| close(i)),
            None => (0..n).for_each(close),
        }
    }
}
