//! The drag's steps on the simulation's state: the operator-split halves
//! over the drag pairs, and the integrated coupling's opening (each grain's
//! velocity over its step against its gas) and closing increment. The pair
//! lists and the sweeps are [`super::drag_step`]'s.

use super::drag_step::DragCoupling;
use super::{GasVelocities, RunError, Simulation};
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
        let acc = self.acceleration_outside_drag();
        if dp.back_reaction {
            // gas and dust together, cell by cell, over the one step all
            // share (block timesteps are refused with back-reaction here)
            let step = dt.iter().copied().find(|&d| d > 0.0).unwrap_or(0.0);
            debug_assert!(dt.iter().all(|&d| d == 0.0 || d == step));
            let inc = self.drag_pairs.integrate_cells(p, acc, step);
            self.stats.drag_substeps = 1;
            let p = &mut self.particles;
            for (i, (end, mean)) in inc.into_iter().enumerate() {
                if end == Vec3::zeros() && mean == Vec3::zeros() {
                    continue;
                }
                p.acc_drag[i] = end / step;
                p.drag_dt[i] = step;
                p.vel[i] += mean;
                p.drag_close[i] = end - mean;
                // no closing correction: the cell's gas is the grain's own
                p.drag_target[i] = Vec3::repeat(f64::NAN);
            }
            return;
        }
        let (steps, most) = self.drag_pairs.integrate(p, gas_vel, acc, dt, &dp);
        self.stats.drag_substeps = most;
        let p = &mut self.particles;
        for (i, st, (target, a_rel)) in steps {
            p.acc_drag[i] = (st.end - p.vel[i]) / dt[i];
            p.drag_dt[i] = dt[i];
            p.vel[i] = st.mean;
            p.drag_close[i] = st.end - st.mean;
            p.drag_target[i] = target - st.mean;
            p.drag_gas_acc[i] = a_rel;
        }
    }

    /// Close the integrated drag of the particles `which` (all when
    /// `None`): add their due increment, corrected for the gas found at
    /// each grain now, against the gas velocities `gas_vel` names and the
    /// pairs of this tick's force evaluation
    /// ([`super::drag_step::DragPairs::close_corrections`]). The velocity
    /// receives the end's correction; the position, drifted with the mean
    /// the opening predicted, is left where the pairs found it, so that the
    /// stored velocity is that of the gas at the stored position (moving it
    /// by the mean's correction, `d dt / 2` for t_s << dt, put the grains
    /// of the settling column at Omega t_s = 1e-5 beside the gas their
    /// velocity was measured against: their stored slip read 2.6x the
    /// terminal one, against 1.05 without).
    pub(crate) fn close_drag_integrated(
        &mut self,
        which: Option<&[usize]>,
        gas_vel: GasVelocities,
    ) {
        let n = self.particles.len();
        let all: Vec<usize>;
        let idx = match which {
            Some(idx) => idx,
            None => {
                all = (0..n).collect();
                &all
            }
        };
        let p = &self.particles;
        let closing: Vec<(usize, f64, Vec3)> = idx
            .iter()
            .filter(|&&i| p.phase[i] == Phase::Dust && p.drag_target[i][0].is_finite())
            .map(|&i| (i, p.drag_dt[i], p.drag_target[i]))
            .collect();
        let corrections = match self.params.drag {
            Some(dp) if !closing.is_empty() => {
                let vel_pred = &self.vel_pred;
                let gas_vel = |j: usize| match gas_vel {
                    GasVelocities::Current => p.vel[j],
                    GasVelocities::PredictedUnless(active) if !active[j] => vel_pred[j],
                    GasVelocities::PredictedUnless(_) => p.vel[j],
                };
                let acc = self.acceleration_outside_drag();
                self.drag_pairs
                    .close_corrections(p, gas_vel, acc, &closing, &dp)
            }
            _ => Vec::new(),
        };
        let p = &mut self.particles;
        for (i, c, da) in corrections {
            let dt = p.drag_dt[i];
            p.vel[i] += c.end;
            p.acc_drag[i] += c.end / dt;
            // the gas's acceleration at the grain as the step realised it
            // (drag.gas_acceleration: last_step opens the next step with it)
            p.drag_gas_acc[i] += da;
        }
        for &i in idx {
            p.vel[i] += p.drag_close[i];
            p.drag_close[i] = Vec3::zeros();
            p.drag_target[i] = Vec3::repeat(f64::NAN);
        }
    }

    /// The accelerations kicked outside the integrated drag that the gas at
    /// a grain does not share with it (see
    /// [`super::drag_step::DragPairs::integrate`]).
    fn acceleration_outside_drag(&self) -> impl Fn(usize) -> Vec3 + Sync + '_ {
        let p = &self.particles;
        let ext = self.external_field();
        let with_ext = ext.any();
        move |i: usize| {
            if with_ext && p.phase[i] == Phase::Dust {
                let x = p.pos[i];
                p.acc_hydro[i] - (ext.at(x, Phase::Gas) - ext.at(x, Phase::Dust))
            } else {
                p.acc_hydro[i]
            }
        }
    }

    /// Back-reaction, which has only the operator-split coupling, in an
    /// external field (the star, a vertical or uniform field): refuse the
    /// run if a grain's stopping time is below its step `dt(i)`. The field
    /// kicks both phases outside the drag while the gas is held up by its
    /// pressure, and the split then moves such grains at several times
    /// their terminal velocity (the settling column: 14x), silently. The
    /// stiffest grain is named. Without a field (DUSTYBOX, DUSTYWAVE,
    /// DUSTYSHOCK) the split's stiff limit is the one verified against the
    /// exact decay and the strong-drag solution, and is allowed.
    pub(crate) fn refuse_stiff_back_reaction(
        &self,
        dt: impl Fn(usize) -> f64,
    ) -> Result<(), RunError> {
        match self.params.drag {
            Some(dp)
                if dp.back_reaction && !self.drag_integrated() && self.external_field().any() => {}
            _ => return Ok(()),
        }
        let p = &self.particles;
        let mut worst: Option<(usize, f64)> = None;
        for i in 0..p.len() {
            let (d, ts) = (dt(i), p.stopping_time[i]);
            if p.phase[i] != Phase::Dust || d.is_nan() || d <= 0.0 || !ts.is_finite() {
                continue;
            }
            let r = ts / d;
            if r < 1.0 && worst.is_none_or(|(_, w)| r < w) {
                worst = Some((i, r));
            }
        }
        match worst {
            Some((i, r)) => Err(RunError::StiffBackReaction {
                particle_id: p.id[i],
                grain_size: p.grain_size[i],
                ts_over_dt: r,
                step: self.step,
            }),
            None => Ok(()),
        }
    }
}
