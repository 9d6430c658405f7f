//! Particle storage as a struct of arrays.
//!
//! The hot fields that the neighbour loops read (position, velocity, mass,
//! smoothing length, density) are contiguous arrays; bookkeeping (ids,
//! phases) sits beside them. All quantities are in code units (see
//! [`crate::units`]): mass in Msun, length in 100 AU, G = 1.

use nalgebra::Vector3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// 3-vector of f64 in code units.
pub type Vec3 = Vector3<f64>;

/// Which fluid a particle belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Gas: feels pressure, viscosity, drag from dust (back-reaction).
    Gas,
    /// Dust: pressureless, feels drag from gas.
    Dust,
}

impl Phase {
    /// Integer code written to snapshots (0 gas, 1 dust).
    pub fn code(self) -> u8 {
        match self {
            Phase::Gas => 0,
            Phase::Dust => 1,
        }
    }
}

/// Calls `$m!` with every per-particle field name, so that reordering and
/// removal cannot forget one.
macro_rules! for_each_field {
    ($m:ident, $($arg:tt)*) => {
        $m!($($arg)*; pos, vel, acc_hydro, acc_ext, mass, h, rho, rho_other,
            number_density, omega, sound_speed, volume_fraction, dt_wanted,
            grain_size, grain_density, stopping_time, reynolds, drag_regime,
            garaud_mu, drag_close, drag_target, drag_gas_acc, acc_drag, drag_dt, phase, id);
    };
}

/// Value of `drag_regime` for particles without drag (gas, or no drag law).
pub const NO_REGIME: u8 = 255;

/// All particles of a run, struct of arrays.
#[derive(Debug, Clone, Default)]
pub struct Particles {
    /// Positions.
    pub pos: Vec<Vec3>,
    /// Velocities.
    pub vel: Vec<Vec3>,
    /// Hydrodynamic acceleration (pressure, viscosity, mixed pressure) of
    /// the last force pass.
    pub acc_hydro: Vec<Vec3>,
    /// Acceleration from the central star (and any uniform field) at the
    /// current positions.
    pub acc_ext: Vec<Vec3>,
    /// Masses.
    pub mass: Vec<f64>,
    /// Smoothing lengths.
    pub h: Vec<f64>,
    /// Mass density of the particle's own phase.
    pub rho: Vec<f64>,
    /// Mass density of the other phase at the particle: at a gas particle
    /// the dust density with the gas particle's h; at a dust particle (with
    /// drag) the gas density with the pair-symmetrised kernel, as the drag
    /// law uses it.
    pub rho_other: Vec<f64>,
    /// Number density used to set h (h = eta n^(-1/3)).
    pub number_density: Vec<f64>,
    /// grad-h correction factor Omega = 1 + h/(3n) sum dW/dh.
    pub omega: Vec<f64>,
    /// Sound speed at the particle, from the equation of state.
    pub sound_speed: Vec<f64>,
    /// Void fraction theta of the particle's phase: gas `1 - rho_d/rho_grain`,
    /// dust `rho_d / rho_grain` (paper sect. 2).
    pub volume_fraction: Vec<f64>,
    /// Timestep wanted by the particle at the last force pass.
    pub dt_wanted: Vec<f64>,
    /// Grain radius s (dust; 0 for gas), code length.
    pub grain_size: Vec<f64>,
    /// Intrinsic grain density (dust; 0 for gas), code density. Infinite
    /// for point grains that occupy no volume (the test problems).
    pub grain_density: Vec<f64>,
    /// Stopping time of the drag convention (dust; infinite without drag).
    pub stopping_time: Vec<f64>,
    /// Reynolds number of the grain's motion through the gas (dust).
    pub reynolds: Vec<f64>,
    /// Drag regime code ([`crate::physics::drag::law::Regime::code`]), or
    /// [`NO_REGIME`].
    pub drag_regime: Vec<u8>,
    /// Garaud's mu = 1/(Omega t_s) (dust, with a star; else 0).
    pub garaud_mu: Vec<f64>,
    /// The integrated drag's velocity change still due when the particle's
    /// current step closes (`end - mean` of [`crate::physics::drag::slip`];
    /// zero for gas, between steps, and with the operator-split drag).
    pub drag_close: Vec<Vec3>,
    /// The integrated drag's open step: the gas velocity at the grain its
    /// opening assumed for the step's end, in the frame that falls with
    /// the grain's own acceleration outside the drag, less the velocity the
    /// grain drifts with (NaN between steps). The closing compares it with
    /// the gas found at the grain when the step ends
    /// ([`crate::simulation::drag_step::DragPairs::close_corrections`]).
    pub drag_target: Vec<Vec3>,
    /// The integrated drag: the gas's acceleration at the grain relative to
    /// the grain's own outside the drag, as the grain's last step realised
    /// it (the change of the gas velocity at its position; NaN before its
    /// first step).
    pub drag_gas_acc: Vec<Vec3>,
    /// Mean drag acceleration over the particle's last drag step, the
    /// velocity change the drag operator made divided by that step's
    /// length (dust; zero for gas and before the first drag step): the
    /// coupling as the integrator realised it, which the audit divides by
    /// the slip it measures (`reference/paper.yaml`, issue 21).
    pub acc_drag: Vec<Vec3>,
    /// Length of the particle's last drag step (dust; 0 before the first).
    pub drag_dt: Vec<f64>,
    /// Phase of each particle.
    pub phase: Vec<Phase>,
    /// Persistent particle identifiers (unchanged by accretion or reordering).
    pub id: Vec<u64>,
    /// The id the next pushed particle gets (one more than any id so far).
    pub next_id: u64,
}

macro_rules! retain_fields {
    ($s:ident, $keep:ident; $($f:ident),*) => {
        // one field per task: each is compacted on its own, in order
        rayon::scope(|sc| {
            $( {
                let f = &mut $s.$f;
                sc.spawn(move |_| {
                    let mut k = $keep.iter();
                    f.retain(|_| *k.next().expect("mask length"));
                });
            } )*
        });
    };
}

macro_rules! permute_fields {
    ($s:ident, $order:ident; $($f:ident),*) => {
        $( $s.$f = $order.par_iter().with_min_len(4096).map(|&i| $s.$f[i as usize].clone()).collect(); )*
    };
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Append one gas particle, or a dust particle with no grain properties
    /// (set them with [`Particles::set_grain`]); derived fields start at
    /// zero (h at `h_guess`).
    pub fn push(&mut self, phase: Phase, pos: Vec3, vel: Vec3, mass: f64, h_guess: f64) {
        let id = self.next_id;
        self.next_id += 1;
        self.pos.push(pos);
        self.vel.push(vel);
        self.acc_hydro.push(Vec3::zeros());
        self.acc_ext.push(Vec3::zeros());
        self.mass.push(mass);
        self.h.push(h_guess);
        self.rho.push(0.0);
        self.rho_other.push(0.0);
        self.number_density.push(0.0);
        self.omega.push(1.0);
        self.sound_speed.push(0.0);
        self.volume_fraction
            .push(if phase == Phase::Gas { 1.0 } else { 0.0 });
        self.dt_wanted.push(f64::INFINITY);
        self.grain_size.push(0.0);
        self.grain_density.push(if phase == Phase::Gas {
            0.0
        } else {
            f64::INFINITY
        });
        self.stopping_time.push(f64::INFINITY);
        self.reynolds.push(0.0);
        self.drag_regime.push(NO_REGIME);
        self.garaud_mu.push(0.0);
        self.drag_close.push(Vec3::zeros());
        self.drag_target.push(Vec3::repeat(f64::NAN));
        self.drag_gas_acc.push(Vec3::repeat(f64::NAN));
        self.acc_drag.push(Vec3::zeros());
        self.drag_dt.push(0.0);
        self.phase.push(phase);
        self.id.push(id);
    }

    /// Record the realised drag of the dust particles that a drag operator
    /// of lengths `dt` (0: not stepped) just moved from the velocities
    /// `before` ([`Particles::acc_drag`], [`Particles::drag_dt`]).
    pub fn record_drag(&mut self, before: &[Vec3], dt: &[f64]) {
        for i in 0..self.len() {
            if self.phase[i] == Phase::Dust && dt[i] > 0.0 {
                self.acc_drag[i] = (self.vel[i] - before[i]) / dt[i];
                self.drag_dt[i] = dt[i];
            }
        }
    }

    /// Set the grain radius and intrinsic density of the last pushed
    /// particle (code units; density infinite for point grains).
    pub fn set_last_grain(&mut self, grain_size: f64, grain_density: f64) {
        let i = self.len() - 1;
        self.grain_size[i] = grain_size;
        self.grain_density[i] = grain_density;
    }

    /// Set every id (e.g. read from a file); later pushes continue above
    /// the largest.
    pub fn set_ids(&mut self, ids: Vec<u64>) {
        assert_eq!(ids.len(), self.len(), "one id per particle");
        self.next_id = ids.iter().copied().max().map_or(0, |m| m + 1);
        self.id = ids;
    }

    /// Keep only the particles for which `keep[i]` is true, preserving order.
    pub fn retain_mask(&mut self, keep: &[bool]) {
        for_each_field!(retain_fields, self, keep);
    }

    /// Reorder every array so that new index `k` holds old particle
    /// `order[k]` (e.g. the neighbour tree's order, for memory locality).
    pub fn permute(&mut self, order: &[u32]) {
        for_each_field!(permute_fields, self, order);
    }

    /// Number of particles of the given phase.
    pub fn count(&self, phase: Phase) -> usize {
        self.phase.iter().filter(|&&p| p == phase).count()
    }

    /// Total mass.
    pub fn total_mass(&self) -> f64 {
        self.mass.iter().sum()
    }
}

/// Each particle's dust species: 1, 2, ... by ascending grain radius, then
/// intrinsic density, among the distinct (radius, density) of the dust in
/// `p`; 0 for gas.
pub fn dust_species(p: &Particles) -> Vec<u64> {
    let key = |i: usize| (p.grain_size[i], p.grain_density[i]);
    let mut keys: Vec<(f64, f64)> = (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Dust)
        .map(key)
        .collect();
    keys.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    keys.dedup();
    (0..p.len())
        .map(|i| {
            if p.phase[i] != Phase::Dust {
                return 0;
            }
            let k = key(i);
            keys.binary_search_by(|x| x.0.total_cmp(&k.0).then(x.1.total_cmp(&k.1)))
                .map_or(0, |j| j as u64 + 1)
        })
        .collect()
}
