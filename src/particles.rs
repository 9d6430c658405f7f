//! Particle storage as a struct of arrays.
//!
//! The hot fields that the neighbour loops read (position, velocity, mass,
//! smoothing length, density) are contiguous arrays; bookkeeping (ids,
//! phases) sits beside them. All quantities are in code units (see
//! [`crate::units`]): mass in Msun, length in 100 AU, G = 1.

use nalgebra::Vector3;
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

/// All particles of a run, struct of arrays.
#[derive(Debug, Clone, Default)]
pub struct Particles {
    /// Positions.
    pub pos: Vec<Vec3>,
    /// Velocities.
    pub vel: Vec<Vec3>,
    /// Hydrodynamic acceleration (pressure + viscosity) of the last force pass.
    pub acc_hydro: Vec<Vec3>,
    /// Acceleration from the central star at the current positions.
    pub acc_ext: Vec<Vec3>,
    /// Masses.
    pub mass: Vec<f64>,
    /// Smoothing lengths.
    pub h: Vec<f64>,
    /// Mass density of the particle's own phase.
    pub rho: Vec<f64>,
    /// Number density used to set h (h = eta n^(-1/3)).
    pub number_density: Vec<f64>,
    /// grad-h correction factor Omega = 1 + h/(3n) sum dW/dh.
    pub omega: Vec<f64>,
    /// Sound speed at the particle (gas), from the equation of state.
    pub sound_speed: Vec<f64>,
    /// Timestep wanted by the particle at the last force pass.
    pub dt_wanted: Vec<f64>,
    /// Phase of each particle.
    pub phase: Vec<Phase>,
    /// Persistent particle identifiers (unchanged by accretion or reordering).
    pub id: Vec<u64>,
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

    /// Append one particle; derived fields start at zero (h at `h_guess`).
    pub fn push(&mut self, phase: Phase, pos: Vec3, vel: Vec3, mass: f64, h_guess: f64) {
        let id = self.id.last().map_or(0, |&i| i + 1);
        self.pos.push(pos);
        self.vel.push(vel);
        self.acc_hydro.push(Vec3::zeros());
        self.acc_ext.push(Vec3::zeros());
        self.mass.push(mass);
        self.h.push(h_guess);
        self.rho.push(0.0);
        self.number_density.push(0.0);
        self.omega.push(1.0);
        self.sound_speed.push(0.0);
        self.dt_wanted.push(f64::INFINITY);
        self.phase.push(phase);
        self.id.push(id);
    }

    /// Keep only the particles for which `keep[i]` is true, preserving order.
    pub fn retain_mask(&mut self, keep: &[bool]) {
        fn filt<T: Clone>(v: &mut Vec<T>, keep: &[bool]) {
            let mut k = keep.iter();
            v.retain(|_| *k.next().expect("mask length"));
        }
        filt(&mut self.pos, keep);
        filt(&mut self.vel, keep);
        filt(&mut self.acc_hydro, keep);
        filt(&mut self.acc_ext, keep);
        filt(&mut self.mass, keep);
        filt(&mut self.h, keep);
        filt(&mut self.rho, keep);
        filt(&mut self.number_density, keep);
        filt(&mut self.omega, keep);
        filt(&mut self.sound_speed, keep);
        filt(&mut self.dt_wanted, keep);
        filt(&mut self.phase, keep);
        filt(&mut self.id, keep);
    }

    /// Reorder every array so that new index `k` holds old particle
    /// `order[k]` (e.g. the neighbour tree's order, for memory locality).
    pub fn permute(&mut self, order: &[u32]) {
        fn perm<T: Clone>(v: &mut Vec<T>, order: &[u32]) {
            *v = order.iter().map(|&i| v[i as usize].clone()).collect();
        }
        perm(&mut self.pos, order);
        perm(&mut self.vel, order);
        perm(&mut self.acc_hydro, order);
        perm(&mut self.acc_ext, order);
        perm(&mut self.mass, order);
        perm(&mut self.h, order);
        perm(&mut self.rho, order);
        perm(&mut self.number_density, order);
        perm(&mut self.omega, order);
        perm(&mut self.sound_speed, order);
        perm(&mut self.dt_wanted, order);
        perm(&mut self.phase, order);
        perm(&mut self.id, order);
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
