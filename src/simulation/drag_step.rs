//! The drag operator: the list of dust-gas pairs with their drag factors,
//! and the sweeps that integrate the pairs over a (sub-)step.
//!
//! Built once per force evaluation from the exact neighbour lists, the densities and the
//! smoothing lengths ([`DragPairs::build`], a gather over dust particles);
//! applied twice per step (Strang: half a step before the hydro kick, half
//! after) by [`DragPairs::apply`], which splits each half into sub-steps.
//! The pair updates themselves are the pure functions of
//! [`crate::physics::drag`].
//!
//! Determinism: the pair list is built per dust particle and flattened in
//! particle order. With back-reaction every pair is swept in that order on
//! one thread (each update reads velocities the previous one wrote); without
//! it the gas is untouched, so each dust particle sweeps its own pairs and
//! the dust particles run in parallel. Both are independent of the number
//! of threads.

use crate::domain::Domain;
use crate::kernel::{CubicSpline, Kernel};
use crate::neighbours::NeighbourLists;
use crate::particles::{Particles, Phase, Vec3, NO_REGIME};
use crate::physics::drag::cell::{self, DustParcel};
use crate::physics::drag::exponential_pair::ExponentialPair;
use crate::physics::drag::implicit_monaghan_1997::ImplicitMonaghan1997;
use crate::physics::drag::law::{self, Convention, GrainState};
use crate::physics::drag::parcel;
use crate::physics::drag::slip::{self, Coupling, SlipStep};
use crate::physics::drag::{pair, OneWayDenominator, PairScheme, PairState};
use crate::physics::gravity;
use crate::units;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

type K = CubicSpline;

/// The drag law in code units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragLaw {
    /// A constant coefficient K per unit volume.
    ConstantK {
        /// K (code density / code time).
        k: f64,
        /// How t_s is reported.
        convention: Convention,
    },
    /// Epstein or Stokes per grain.
    Physical {
        /// Which molecular speed and density define t_s.
        convention: Convention,
        /// Mass of one gas molecule, code mass.
        molecule_mass: f64,
        /// Collision cross-section, code length^2.
        cross_section: f64,
    },
}

/// Pair-update scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragScheme {
    /// Monaghan (1997) backward Euler per pair (paper Appendix A).
    Monaghan1997,
    /// Exact exponential decay per pair (Loren-Aguilar & Bate 2014).
    Exponential,
    /// Each grain against the SPH gas velocity at its position and the gas
    /// mass it displaces, exactly, the gas sharing the opposite impulse by
    /// its kernel weights ([`crate::physics::drag::parcel`]): no drag
    /// viscosity of order h^2 / t_s where t_s << h / c_s (the strong-drag
    /// dusty shock). Operator-split like the pair schemes; with the
    /// integrated coupling, which already relaxes each grain to the gas at
    /// its position, it is the exact solution as `exponential`.
    Parcel,
}

/// Sub-steps of each half-step drag operator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Subcycles {
    /// A fixed count.
    Fixed {
        /// Sub-steps (>= 1).
        count: u32,
    },
    /// The paper's hand-set counts by grain size (sect. 3.4): 1 down to
    /// 1 mm, 5 for 100 um, 25 for 10 um, 100 for 1 um (smallest grain).
    Paper,
    /// Sub-step <= `max_dt_over_ts` times the shortest relative-velocity
    /// decay time of any dust particle.
    Auto {
        /// Largest sub-step over the decay time.
        max_dt_over_ts: f64,
    },
}

/// The paper's drag sub-cycle count for a grain radius in cm.
pub fn paper_subcycles(grain_size_cm: f64) -> u32 {
    // the paper's four sizes with a factor sqrt(10) of slack on each side
    let s_um = grain_size_cm * 1e4;
    if s_um >= 1000.0 / 10f64.sqrt() {
        1
    } else if s_um >= 100.0 / 10f64.sqrt() {
        5
    } else if s_um >= 10.0 / 10f64.sqrt() {
        25
    } else {
        100
    }
}

/// Which smoothing length the dust-gas drag kernel W_ib uses (the paper
/// does not say; the pair factor must be one number per pair either way).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragKernel {
    /// W(r, h_gas): the gas particle's kernel, i.e. the gas density field
    /// sampled at the grain. Normalised however small the dust h becomes.
    GasH,
    /// (W(r, h_dust) + W(r, h_gas)) / 2, as Phantom symmetrises. Halves the
    /// drag once the dust layer is much thinner than the gas spacing (the
    /// settling column measures this).
    MeanOfKernels,
}

/// How the drag is combined with the other forces over a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragCoupling {
    /// Its own operator, Strang-split around the kicks (half a step before
    /// the hydro kick, half after), its pairs swept one after another (the
    /// paper's Appendix A; needed for back-reaction). A grain with
    /// `t_s << dt` then drifts with the slip that gravity and the gas's
    /// pressure build up between the drag halves, about `g dt / 2` instead
    /// of `g t_s`.
    OperatorSplit,
    /// Integrated with the gas motion it couples to, all of a grain's
    /// pairs at once ([`crate::physics::drag::slip`]): the grain drifts
    /// with the mean velocity of the exact (or implicit) solution over its
    /// step, and ends at its end velocity. No back-reaction.
    Integrated,
}

/// Which gas velocity a grain with the integrated coupling relaxes to
/// (its rate is eq. 16's, `A = sum m s r r^T`, either way).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GasVelocityAtGrain {
    /// The kernel-weighted mean of the gas neighbours' velocities (and
    /// hydrodynamic accelerations), `sum m W v / sum m W`: the SPH estimate
    /// of the gas velocity at the grain. The default.
    KernelWeighted,
    /// The one eq. 16's pair sum implies, `A^-1 sum m s r r^T v`: a second
    /// estimator of the same field, 2-3x noisier in a shear flow (each
    /// pair weighted by its axis' projection; tests/suite/dust_shear.rs).
    PairProjected,
}

/// The rate at which a grain with the integrated coupling relaxes to its
/// gas velocity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragRate {
    /// Eq. 16's pair sum, `A = sum m s r r^T`: the law's rate only where
    /// the gas neighbours are isotropic about the grain (the vertical part
    /// is 0.8 of it in the paper's disk, and in a stretched column).
    PairSum,
    /// The drag law's own rate, `1 / t_s` of eq. 19 at the SPH gas density,
    /// in every direction. The default.
    Law,
}

/// With the integrated coupling, the acceleration of the gas at a grain
/// that its step's opening assumes (the closing corrects the velocity for
/// the gas it then finds, so this sets the drift of the step's mean).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GasAcceleration {
    /// The mean acceleration of the grain's gas neighbours (hydrodynamic,
    /// less the grain's own). Where the SPH gas is held up in part by its
    /// particles' random motions, this is not how the gas velocity at a
    /// point changes (-0.4 g at sigma_z ~ 0.8 c_s), and the grains drift
    /// with the difference: in the smoke disk, tightly coupled grains
    /// drifted radially at 0.11-0.49 of their terminal drift (RESULTS_VERSION
    /// 7), against 0.34-0.66 with [`Self::LastStep`].
    Neighbours,
    /// The change of the gas velocity at the grain over its last step, as
    /// that step's closing found it (the neighbours' mean acceleration for
    /// a grain's first step): the acceleration of the gas flow the grain
    /// sits in, whose support it lacks. The default (RESULTS_VERSION 8).
    #[default]
    LastStep,
}

/// One integrated step's opening ([`DragPairs::integrate`]): the dust
/// particle's index, its mean and end velocities, and the gas velocity
/// assumed at the grain at the step's end with the relative acceleration
/// assumed.
pub type OpenedStep = (usize, SlipStep, (Vec3, Vec3));

/// Numerical and physical parameters of the drag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragParams {
    /// The law.
    pub law: DragLaw,
    /// sigma of eq. 16.
    pub sigma: f64,
    /// eta of the regulariser r^2 + eta^2 h^2.
    pub regulariser: f64,
    /// Drag of dust on gas.
    pub back_reaction: bool,
    /// Pair scheme.
    pub scheme: DragScheme,
    /// One-way denominator reading.
    pub one_way: OneWayDenominator,
    /// Sub-steps.
    pub subcycles: Subcycles,
    /// Smoothing length of the drag kernel.
    pub kernel: DragKernel,
    /// How the drag enters the step.
    pub coupling: DragCoupling,
    /// With the integrated coupling, the gas velocity a grain relaxes to.
    pub gas_velocity: GasVelocityAtGrain,
    /// With the integrated coupling, the rate it relaxes at.
    pub rate: DragRate,
    /// With the integrated coupling, the gas acceleration an opening assumes.
    pub gas_acceleration: GasAcceleration,
}

/// One dust-gas pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragPair {
    /// Gas particle index.
    pub gas: u32,
    /// r_dust - r_gas (minimum image).
    pub r: Vec3,
    /// Pair factor s (see [`pair::pair_factor`]).
    pub s: f64,
    /// The gas particle's weight in the gas density at the grain,
    /// `m_gas W` with the drag kernel.
    pub w: f64,
}

/// Per-dust-particle drag properties.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DustDrag {
    rho_gas: f64,
    stopping_time: f64,
    reynolds: f64,
    regime: u8,
    garaud_mu: f64,
    relative_rate: f64,
    /// The single grain's rate 1 / t_s against still gas.
    rate: f64,
    /// rho_d / rho_g at the grain (0 without back-reaction).
    eps: f64,
}

/// The pairs of every dust particle, in particle order.
#[derive(Debug, Clone, Default)]
pub struct DragPairs {
    /// `pairs[start[i]..start[i + 1]]` are particle i's pairs (empty for gas).
    pub start: Vec<usize>,
    /// All pairs.
    pub pairs: Vec<DragPair>,
    /// Largest relative-velocity decay rate of any dust particle.
    pub max_rate: f64,
    /// Smallest grain radius, cm (0 without physical grains).
    pub min_grain_size_cm: f64,
    /// [`DragScheme::Parcel`]: each particle's single-grain rate and its
    /// rho_d / rho_g (0 for gas and for grains without pairs).
    pub parcel: Vec<(f64, f64)>,
    /// [`DragScheme::Parcel`] with back-reaction, the pairs by gas
    /// particle: `gas_pairs[gas_start[b]..gas_start[b + 1]]` are the
    /// (dust particle, pair index) of gas particle b, in dust order.
    pub gas_start: Vec<usize>,
    /// See `gas_start`.
    pub gas_pairs: Vec<(u32, u32)>,
}

/// What the build needs besides the particles.
pub struct BuildContext<'a> {
    /// Domain for minimum images.
    pub domain: Domain,
    /// Star (position, mass) for Garaud's mu.
    pub star: Option<(Vec3, f64)>,
    /// The exact symmetric neighbour lists of the dust particles to build
    /// (the force pass's).
    pub lists: &'a NeighbourLists,
    /// Build only for these dust particles (block timesteps); others get no
    /// pairs and keep their drag properties.
    pub active: Option<&'a [bool]>,
}

impl DragPairs {
    /// Build the pairs and fill each dust particle's t_s, Re, regime and mu.
    pub fn build(p: &mut Particles, ctx: &BuildContext, dp: &DragParams) -> DragPairs {
        let domain = ctx.domain;
        let pr = &*p;
        let wanted = |i: usize| pr.phase[i] == Phase::Dust && ctx.active.is_none_or(|a| a[i]);
        let lists = ctx.lists;
        debug_assert!(lists.exact, "the drag pairs need exact lists");
        // the grains to build, ascending; their pairs in parallel
        let grains: Vec<usize> = (0..pr.len())
            .into_par_iter()
            .with_min_len(1024)
            .filter(|&i| wanted(i))
            .collect();
        let per: Vec<(DustDrag, Vec<DragPair>)> = grains
            .par_iter()
            .with_min_len(16)
            .map(|&i| dust_pairs(pr, i, lists.of(i), domain, ctx.star, dp))
            .collect();
        // the offsets (every particle, in order), then the pairs copied into
        // place in parallel, each grain's into its own slice
        let n = pr.len();
        let mut start = vec![0usize; n + 1];
        {
            let mut k = 0;
            for i in 0..n {
                let len = if k < grains.len() && grains[k] == i {
                    k += 1;
                    per[k - 1].1.len()
                } else {
                    0
                };
                start[i + 1] = start[i] + len;
            }
        }
        let zero = DragPair {
            gas: 0,
            r: Vec3::zeros(),
            s: 0.0,
            w: 0.0,
        };
        let mut pairs = vec![zero; start[n]];
        crate::slices::split_by_lengths(&mut pairs, per.iter().map(|(_, v)| v.len()))
            .into_par_iter()
            .zip(per.par_iter())
            .with_min_len(16)
            .for_each(|(dst, (_, v))| dst.copy_from_slice(v));
        // each grain's own rate (and eps), kept for the parcel scheme and for
        // the integrated coupling's back-reaction (`integrate_cells`)
        let parcel_scheme = dp.scheme == DragScheme::Parcel
            || (dp.back_reaction && dp.coupling == DragCoupling::Integrated);
        let mut out = DragPairs {
            start,
            pairs,
            max_rate: 0.0,
            min_grain_size_cm: f64::INFINITY,
            parcel: if parcel_scheme {
                vec![(0.0, 0.0); n]
            } else {
                Vec::new()
            },
            gas_start: Vec::new(),
            gas_pairs: Vec::new(),
        };
        for (&i, (d, _)) in grains.iter().zip(&per) {
            p.rho_other[i] = d.rho_gas;
            p.stopping_time[i] = d.stopping_time;
            p.reynolds[i] = d.reynolds;
            p.drag_regime[i] = d.regime;
            p.garaud_mu[i] = d.garaud_mu;
            if parcel_scheme {
                out.parcel[i] = (d.rate, d.eps);
            }
            out.max_rate = out.max_rate.max(d.relative_rate);
            if p.grain_size[i] > 0.0 {
                out.min_grain_size_cm = out
                    .min_grain_size_cm
                    .min(p.grain_size[i] * units::LENGTH_CM);
            }
        }
        p.drag_regime
            .par_iter_mut()
            .zip(p.phase.par_iter())
            .with_min_len(4096)
            .for_each(|(r, ph)| {
                if *ph == Phase::Gas {
                    *r = NO_REGIME;
                }
            });
        if !out.min_grain_size_cm.is_finite() {
            out.min_grain_size_cm = 0.0;
        }
        if parcel_scheme && dp.back_reaction {
            out.build_gas_side(n);
        }
        out
    }

    /// The transpose of the pairs, by gas particle, each gas particle's in
    /// dust order (a counting sort over the pairs in their order: the same
    /// for any thread count).
    pub fn build_gas_side(&mut self, n: usize) {
        let mut count = vec![0usize; n + 1];
        for pr in &self.pairs {
            count[pr.gas as usize + 1] += 1;
        }
        for b in 0..n {
            count[b + 1] += count[b];
        }
        let mut next = count.clone();
        let mut gas_pairs = vec![(0u32, 0u32); self.pairs.len()];
        for i in 0..n {
            for k in self.start[i]..self.start[i + 1] {
                let b = self.pairs[k].gas as usize;
                gas_pairs[next[b]] = (i as u32, k as u32);
                next[b] += 1;
            }
        }
        self.gas_start = count;
        self.gas_pairs = gas_pairs;
    }

    /// Sub-steps for a drag operator of length `dt`.
    pub fn substeps(&self, dt: f64, dp: &DragParams) -> u32 {
        match dp.subcycles {
            Subcycles::Fixed { count } => count.max(1),
            Subcycles::Paper => {
                if self.min_grain_size_cm > 0.0 {
                    paper_subcycles(self.min_grain_size_cm)
                } else {
                    1
                }
            }
            Subcycles::Auto { max_dt_over_ts } => {
                let n = (dt * self.max_rate / max_dt_over_ts).ceil();
                n.clamp(1.0, 1e7) as u32
            }
        }
    }

    /// Sub-steps of grain i's own integrated drag over `dt`: the paper's
    /// count for its own size (so that species sharing one gas each take
    /// their own), otherwise as [`Self::substeps`].
    pub fn substeps_of(&self, p: &Particles, i: usize, dt: f64, dp: &DragParams) -> u32 {
        match dp.subcycles {
            Subcycles::Paper if p.grain_size[i] > 0.0 => {
                paper_subcycles(p.grain_size[i] * crate::units::LENGTH_CM)
            }
            _ => self.substeps(dt, dp),
        }
    }

    /// Integrate the drag over `dt` in `substeps(dt)` sub-steps, updating
    /// the velocities in place. Returns the number of sub-steps.
    pub fn apply(&self, vel: &mut [Vec3], mass: &[f64], dt: f64, dp: &DragParams) -> u32 {
        if self.pairs.is_empty() {
            return 0;
        }
        let n = self.substeps(dt, dp);
        let ds = dt / n as f64;
        for _ in 0..n {
            match dp.scheme {
                DragScheme::Monaghan1997 => self.sweep::<ImplicitMonaghan1997>(vel, mass, ds, dp),
                DragScheme::Exponential => self.sweep::<ExponentialPair>(vel, mass, ds, dp),
                DragScheme::Parcel => self.sweep_parcel(vel, mass, |_| ds, dp),
            }
        }
        n
    }

    /// [`DragScheme::Parcel`] over one sub-step of `ds(i)` for each dust
    /// particle i (0: untouched): every grain's kick from the velocities at
    /// the sub-step's start (a gather over its pairs, in parallel), then,
    /// with back-reaction, each gas particle's share of the opposite
    /// impulses (a gather over its pairs in dust order). Each pair's
    /// momentum is conserved to round-off; the result does not depend on
    /// the thread count.
    fn sweep_parcel<D: Fn(usize) -> f64 + Sync>(
        &self,
        vel: &mut [Vec3],
        mass: &[f64],
        ds: D,
        dp: &DragParams,
    ) {
        let n_dust = self.start.len() - 1;
        let v: &[Vec3] = vel;
        // each grain's velocity change and 1 / sum w (the weights' normaliser)
        let kicks: Vec<(Vec3, f64)> = (0..n_dust)
            .into_par_iter()
            .with_min_len(256)
            .map(|i| {
                let pairs = &self.pairs[self.start[i]..self.start[i + 1]];
                let dt = if pairs.is_empty() { 0.0 } else { ds(i) };
                if dt <= 0.0 {
                    return (Vec3::zeros(), 0.0);
                }
                let (w_sum, wv) = weighted_gas_velocity(pairs, v);
                if w_sum <= 0.0 {
                    return (Vec3::zeros(), 0.0);
                }
                let (rate, eps) = self.parcel[i];
                (
                    parcel::grain_kick(v[i], wv / w_sum, rate, eps, dt),
                    1.0 / w_sum,
                )
            })
            .collect();
        let gas_dv: Vec<Vec3> = if dp.back_reaction {
            (0..n_dust)
                .into_par_iter()
                .with_min_len(256)
                .map(|b| {
                    let mut p_b = Vec3::zeros();
                    for &(i, k) in &self.gas_pairs[self.gas_start[b]..self.gas_start[b + 1]] {
                        let (dv, inv_w) = kicks[i as usize];
                        // the pair's share of the grain's impulse, opposite
                        p_b -= dv * (mass[i as usize] * self.pairs[k as usize].w * inv_w);
                    }
                    p_b / mass[b]
                })
                .collect()
        } else {
            Vec::new()
        };
        for (i, (dv, _)) in kicks.iter().enumerate() {
            vel[i] += dv;
        }
        for (b, dv) in gas_dv.iter().enumerate() {
            vel[b] += dv;
        }
    }

    /// Block timesteps: integrate each dust particle's pairs over its own
    /// `dt[i]` (zero: untouched), in `substeps(dt[i])` sub-steps. With
    /// back-reaction the dust particles are swept in index order on one
    /// thread (each sweep sees what the previous wrote); without it they run
    /// in parallel. Returns the largest sub-step count.
    pub fn apply_per_dust(
        &self,
        vel: &mut [Vec3],
        mass: &[f64],
        dt: &[f64],
        dp: &DragParams,
    ) -> u32 {
        if self.pairs.is_empty() {
            return 0;
        }
        match dp.scheme {
            DragScheme::Monaghan1997 => {
                self.sweep_per_dust::<ImplicitMonaghan1997>(vel, mass, dt, dp)
            }
            DragScheme::Exponential => self.sweep_per_dust::<ExponentialPair>(vel, mass, dt, dp),
            DragScheme::Parcel => {
                // the step's sub-steps are those of the stiffest grain woken
                let n = (0..self.start.len() - 1)
                    .filter(|&i| dt[i] > 0.0 && self.start[i + 1] > self.start[i])
                    .map(|i| self.substeps(dt[i], dp))
                    .max()
                    .unwrap_or(0);
                for _ in 0..n {
                    self.sweep_parcel(vel, mass, |i| dt[i] / n as f64, dp);
                }
                n
            }
        }
    }

    fn sweep_per_dust<S: PairScheme>(
        &self,
        vel: &mut [Vec3],
        mass: &[f64],
        dt: &[f64],
        dp: &DragParams,
    ) -> u32 {
        let ow = dp.one_way;
        let n_dust = self.start.len() - 1;
        let plan = |i: usize| -> (u32, f64) {
            if dt[i] > 0.0 && self.start[i + 1] > self.start[i] {
                let n = self.substeps(dt[i], dp);
                (n, dt[i] / n as f64)
            } else {
                (0, 0.0)
            }
        };
        let mut most = 0;
        if dp.back_reaction {
            for i in 0..n_dust {
                let (n, ds) = plan(i);
                most = most.max(n);
                for _ in 0..n {
                    self.sweep_two_way::<S>(i, vel, mass, ds, ow);
                }
            }
        } else {
            let v: &[Vec3] = vel;
            let new: Vec<(usize, Vec3, u32)> = (0..n_dust)
                .into_par_iter()
                .filter_map(|i| {
                    let (n, ds) = plan(i);
                    if n == 0 {
                        return None;
                    }
                    let mut vi = v[i];
                    for _ in 0..n {
                        vi = self.sweep_one_way::<S>(i, vi, v, mass, ds, ow);
                    }
                    Some((i, vi, n))
                })
                .collect();
            for (i, vi, n) in new {
                vel[i] = vi;
                most = most.max(n);
            }
        }
        most
    }

    /// One sweep of dust particle i's pairs over `ds` with back-reaction:
    /// each pair update reads the velocities the previous one wrote.
    #[inline]
    fn sweep_two_way<S: PairScheme>(
        &self,
        i: usize,
        vel: &mut [Vec3],
        mass: &[f64],
        ds: f64,
        ow: OneWayDenominator,
    ) {
        for pr in &self.pairs[self.start[i]..self.start[i + 1]] {
            let g = pr.gas as usize;
            let kick = S::update(
                &PairState {
                    v_dust: vel[i],
                    v_gas: vel[g],
                    m_dust: mass[i],
                    m_gas: mass[g],
                    r: pr.r,
                    s: pr.s,
                },
                ds,
                true,
                ow,
            );
            vel[i] += kick.dv_dust;
            vel[g] += kick.dv_gas;
        }
    }

    /// One sweep of dust particle i's pairs over `ds` without back-reaction,
    /// from dust velocity `vi` against the gas velocities `v`; returns the
    /// new dust velocity.
    #[inline]
    fn sweep_one_way<S: PairScheme>(
        &self,
        i: usize,
        mut vi: Vec3,
        v: &[Vec3],
        mass: &[f64],
        ds: f64,
        ow: OneWayDenominator,
    ) -> Vec3 {
        for pr in &self.pairs[self.start[i]..self.start[i + 1]] {
            let g = pr.gas as usize;
            let kick = S::update(
                &PairState {
                    v_dust: vi,
                    v_gas: v[g],
                    m_dust: mass[i],
                    m_gas: mass[g],
                    r: pr.r,
                    s: pr.s,
                },
                ds,
                false,
                ow,
            );
            vi += kick.dv_dust;
        }
        vi
    }

    /// [`DragCoupling::Integrated`]: each dust particle i with `dt[i] > 0`
    /// and pairs, integrated over `dt[i]` from its velocity in `p` against
    /// all its gas neighbours at once, gas particle b moving with velocity
    /// `gas_vel(b)` (see [`crate::physics::drag::slip`]). `acc(j)` is a
    /// particle's acceleration that the step kicks outside this operator
    /// and that the gas at a grain does not share with it: the
    /// hydrodynamic one (and, for a grain, a field on the dust alone).
    /// Following the grain, the gas velocity at its position changes at the
    /// gas's acceleration there: gravity at the grain, which the grain
    /// feels alike, plus the gas's hydrodynamic acceleration interpolated
    /// to the grain. Relative to the grain, the gas thus accelerates at
    /// that interpolated acceleration less the grain's own, and the grain's
    /// terminal slip is `t_s` times the difference: in a disk in
    /// hydrostatic balance, the pressure support the gas has and the grain
    /// lacks. (The gas particles' own gravity must not be interpolated
    /// instead: where a kernel spans a range of radii, the mean of `1/r^2`
    /// over it is not the gravity at the grain, and grains in the inner
    /// disk were flung out.)
    /// With [`GasAcceleration::LastStep`] the gas's relative acceleration
    /// is the one the grain's last step realised.
    /// Returns, in particle order, each particle's index, its mean and
    /// end velocities, the gas velocity assumed at the grain at the step's
    /// end and the relative acceleration assumed (in the frame falling with
    /// the grain's own acceleration), and the largest sub-step count (1 for
    /// the exact scheme). A gather per dust particle over its pairs in gas-index
    /// order: independent of the thread count, and of the pairs' order to
    /// round-off.
    pub fn integrate<G, A>(
        &self,
        p: &Particles,
        gas_vel: G,
        acc: A,
        dt: &[f64],
        dp: &DragParams,
    ) -> (Vec<OpenedStep>, u32)
    where
        G: Fn(usize) -> Vec3 + Sync,
        A: Fn(usize) -> Vec3 + Sync,
    {
        let n_dust = self.start.len().saturating_sub(1);
        let paper_denominator = dp.one_way == OneWayDenominator::Paper;
        let out: Vec<(usize, SlipStep, (Vec3, Vec3), u32)> = (0..n_dust)
            .into_par_iter()
            .with_min_len(256)
            .filter_map(|i| {
                let pairs = &self.pairs[self.start[i]..self.start[i + 1]];
                if dt[i].is_nan() || dt[i] <= 0.0 || pairs.is_empty() {
                    return None;
                }
                let rate = (dp.rate == DragRate::Law).then(|| law_rate(p, i, dp));
                let c = coupling(
                    p,
                    i,
                    pairs,
                    (&gas_vel, &acc),
                    paper_denominator,
                    (dp.gas_velocity, rate),
                );
                let (mut c, v_to, mut a_rel) = c;
                let last = p.drag_gas_acc[i];
                if dp.gas_acceleration == GasAcceleration::LastStep
                    && last.iter().all(|x| x.is_finite())
                {
                    a_rel = last;
                    c.relax_to(v_to, a_rel);
                }
                let (st, n) = self.step_scheme(p, i, &c, p.vel[i], dt[i], dp);
                Some((i, st, (v_to + a_rel * dt[i], a_rel), n))
            })
            .collect();
        let most = out.iter().map(|o| o.3).max().unwrap_or(0);
        (
            out.into_iter().map(|(i, s, t, _)| (i, s, t)).collect(),
            most,
        )
    }

    /// [`DragCoupling::Integrated`] with back-reaction, over one step `dt`
    /// shared by every particle: each gas particle and the dust it carries,
    /// species by species, integrated exactly together
    /// ([`crate::physics::drag::cell`]). A grain's mass is shared among its
    /// gas neighbours by their weights in the gas density at the grain; a
    /// species is the grains of one size and intrinsic density. Each grain
    /// receives, from each of its gas neighbours, its share of that cell's
    /// increment for its species, plus the evolution of its own departure
    /// from the species' mean slip there at its own rate (so that it keeps
    /// its own terminal slip where its rate differs from the parcel's); the
    /// gas receives the opposite of every such share (momentum conserved
    /// pair by pair, to round-off). `acc(j)` is the acceleration kicked outside the drag that
    /// the two phases do not share (as for [`Self::integrate`]). Returns the
    /// drag's increments of each particle's end and mean velocity over the
    /// step (zero for particles outside any pair). Gathers in particle
    /// order, by pair and by gas particle: independent of the thread count.
    pub fn integrate_cells<A>(&self, p: &Particles, acc: A, dt: f64) -> Vec<(Vec3, Vec3)>
    where
        A: Fn(usize) -> Vec3 + Sync,
    {
        let n = self.start.len().saturating_sub(1);
        let zero = (Vec3::zeros(), Vec3::zeros());
        if self.pairs.is_empty() || dt <= 0.0 || self.gas_start.len() != n + 1 {
            return vec![zero; n];
        }
        // the species (1..N by grain radius; one parcel slot each) and,
        // per grain, 1 / sum_b w_ib (0: none) and its slip against the gas
        // velocity interpolated at it, sum_b w_b v_b / sum_b w_b. A cell's
        // parcel carries the mean slip of its grains, added to its gas
        // particle's own velocity, and a grain's departure from its parcel
        // is a departure in slip: a flow whose grains move with the gas at
        // their own positions (a shear, a rotation) then has no departure
        // to damp. Damping the grains' spread of velocity about each cell's
        // mean instead erased the flow's variation across a kernel at every
        // step, a non-central exchange that took 3% of a Keplerian disk's
        // angular momentum in 400 yr (reports/issue35/global_step_flinging.txt)
        let kinds = crate::particles::dust_species(p);
        let n_sp = kinds.iter().copied().max().unwrap_or(0) as usize;
        let species = |i: usize| kinds[i].saturating_sub(1) as usize;
        let (inv_w, slip0): (Vec<f64>, Vec<Vec3>) = (0..n)
            .into_par_iter()
            .with_min_len(1024)
            .map(|i| {
                let (w, wv) =
                    weighted_gas_velocity(&self.pairs[self.start[i]..self.start[i + 1]], &p.vel);
                if w > 0.0 {
                    let inv = 1.0 / w;
                    (inv, p.vel[i] - wv * inv)
                } else {
                    (0.0, Vec3::zeros())
                }
            })
            .unzip();
        // each gas particle's cell: its parcels (mean slip and rate by
        // species) and their increments
        // (parcel, its end and mean increments, its slip against the gas at
        // the step's start and end)
        type Cell = Vec<(DustParcel, Vec3, Vec3, (Vec3, Vec3))>;
        let cells: Vec<Cell> = (0..n)
            .into_par_iter()
            .with_min_len(256)
            .map(|b| {
                let gp = &self.gas_pairs[self.gas_start[b]..self.gas_start[b + 1]];
                if gp.is_empty() || p.phase[b] != Phase::Gas {
                    return Vec::new();
                }
                let mut parcels = vec![
                    DustParcel {
                        mass_ratio: 0.0,
                        rate: 0.0,
                        vel: Vec3::zeros(),
                        acc: Vec3::zeros(),
                    };
                    n_sp
                ];
                for &(i, k) in gp {
                    let i = i as usize;
                    let m = p.mass[i] * self.pairs[k as usize].w * inv_w[i];
                    let d = &mut parcels[species(i)];
                    d.mass_ratio += m;
                    d.rate += m * self.parcel[i].0;
                    d.vel += slip0[i] * m;
                    d.acc += acc(i) * m;
                }
                for d in &mut parcels {
                    if d.mass_ratio > 0.0 {
                        let inv = 1.0 / d.mass_ratio;
                        d.rate *= inv;
                        // the parcel: the gas particle's velocity plus the
                        // mean slip of its grains
                        d.vel = p.vel[b] + d.vel * inv;
                        d.acc *= inv;
                        d.mass_ratio /= p.mass[b];
                    }
                }
                let (u0, a_g) = (p.vel[b], acc(b));
                let st = cell::cell_step(u0, a_g, &parcels, dt);
                let u1 = u0 + a_g * dt + st.gas_end;
                parcels
                    .into_iter()
                    .zip(st.dust_end)
                    .zip(st.dust_mean)
                    .map(|((d, e), m)| {
                        let s0 = d.vel - u0;
                        let s1 = d.vel + d.acc * dt + e - u1;
                        (d, e, m, (s0, s1))
                    })
                    .collect()
            })
            .collect();
        // each pair's part of the grain's velocity change (end, mean): the
        // cell's increment times the pair's share w_ib / sum w; the gas
        // particle takes m_i / m_b times its opposite
        let per_pair: Vec<(Vec3, Vec3)> = {
            let mut out = vec![zero; self.pairs.len()];
            crate::slices::split_by_lengths(
                &mut out,
                (0..n).map(|i| self.start[i + 1] - self.start[i]),
            )
            .into_par_iter()
            .enumerate()
            .with_min_len(64)
            .for_each(|(i, dst)| {
                if dst.is_empty() {
                    return;
                }
                let k_sp = species(i);
                for (slot, pr) in dst
                    .iter_mut()
                    .zip(&self.pairs[self.start[i]..self.start[i + 1]])
                {
                    let (d, end, mean, (s0, s1)) = &cells[pr.gas as usize][k_sp];
                    let share = pr.w * inv_w[i];
                    // the grain's departure from its species' mean slip in
                    // this cell, delta = (v_i - u(x_i)) - (V - u_b): with
                    // its own rate r against the parcel's r_k, d delta/dt = -r delta - (r - r_k) s(t),
                    // s the parcel's slip against the gas, taken linear over
                    // the step between the cell solution's two ends. Where
                    // the species' rates agree (a uniform mixture) this is
                    // the decay of delta alone, whose weighted sum over the
                    // cell's grains is zero; otherwise each grain keeps its
                    // own terminal slip, s r_k / r, and the gas takes the
                    // opposite of the difference, pair by pair
                    let rate = self.parcel[i].0;
                    let dev = slip0[i] - (d.vel - p.vel[pr.gas as usize]);
                    let c = rate - d.rate;
                    let [q0, q1, q2, q3] = slip::phi(-rate * dt);
                    let ds = s1 - s0;
                    let dev_end = dev * (q0 - 1.0) - (s0 * q1 + ds * q2) * (c * dt);
                    let dev_mean = dev * (q1 - 1.0) - (s0 * q2 + ds * q3) * (c * dt);
                    *slot = ((end + dev_end) * share, (mean + dev_mean) * share);
                }
            });
            out
        };
        (0..n)
            .into_par_iter()
            .with_min_len(256)
            .map(|j| {
                if p.phase[j] == Phase::Dust {
                    let (mut e, mut m) = zero;
                    for (pe, pm) in &per_pair[self.start[j]..self.start[j + 1]] {
                        e += pe;
                        m += pm;
                    }
                    (e, m)
                } else {
                    let (mut e, mut m) = zero;
                    for &(i, k) in &self.gas_pairs[self.gas_start[j]..self.gas_start[j + 1]] {
                        let w = p.mass[i as usize] / p.mass[j];
                        e -= per_pair[k as usize].0 * w;
                        m -= per_pair[k as usize].1 * w;
                    }
                    (e, m)
                }
            })
            .collect()
    }

    /// Dust particle i's drag step of `dt` with coupling `c` from `u0` by
    /// the configured scheme, and its sub-step count.
    fn step_scheme(
        &self,
        p: &Particles,
        i: usize,
        c: &slip::Coupling,
        u0: Vec3,
        dt: f64,
        dp: &DragParams,
    ) -> (SlipStep, u32) {
        match dp.scheme {
            DragScheme::Exponential | DragScheme::Parcel => (slip::exact(c, u0, dt), 1),
            DragScheme::Monaghan1997 => {
                let n = self.substeps_of(p, i, dt, dp);
                (slip::backward_euler(c, u0, dt, n), n)
            }
        }
    }

    /// [`DragCoupling::Integrated`], the closing of the steps `closing`
    /// (dust particle, its step's length, and the gas velocity its opening
    /// assumed at the step's end less the grain's drift velocity, in the
    /// frame falling with the grain's acceleration outside the drag): the
    /// correction each step's end and mean velocities receive for the gas
    /// found at the grain now (the pairs and gas velocities of this tick)
    /// instead of the gas motion its opening extrapolated.
    ///
    /// The opening relaxed the grain towards `V0 + a t`, its neighbours'
    /// velocity moved on with their mean acceleration. Where the SPH gas
    /// carries random motions (a relaxed disk's particles have sigma_z ~
    /// 0.8 c_s and are held up in part by them), the gas velocity at a
    /// point does not move with its particles' mean acceleration, which is
    /// then ~ -0.4 g: a grain with t_s << dt ended each step ~0.4 g dt
    /// behind the gas it then sat in, and snapshots stored that (issue 31).
    /// With the grain's velocity `v` before closing, its drift velocity `m`
    /// and the kicks outside the drag since `K = v - m`, the target at the
    /// end in the falling frame is `V1 - K` against the assumed `T + m`:
    /// the difference `d = V1 - v - T` enters as a target ramped over the
    /// step, `V0 + a t + d t / dt`. The scheme is linear, so the corrections
    /// are its solution from rest towards `d t / dt` alone: for t_s << dt
    /// the end moves by `d`, so the grain ends at `V1` plus its terminal
    /// slip, and the mean by `d / 2`, so its drift follows the trapezoid of
    /// the gas velocity it met. Returns, in the order of `closing`, each
    /// particle's index and its corrections (none for a particle without
    /// pairs now).
    pub fn close_corrections<G, A>(
        &self,
        p: &Particles,
        gas_vel: G,
        acc: A,
        closing: &[(usize, f64, Vec3)],
        dp: &DragParams,
    ) -> Vec<(usize, SlipStep, Vec3)>
    where
        G: Fn(usize) -> Vec3 + Sync,
        A: Fn(usize) -> Vec3 + Sync,
    {
        let paper_denominator = dp.one_way == OneWayDenominator::Paper;
        closing
            .par_iter()
            .with_min_len(256)
            .filter_map(|&(i, dt, target)| {
                let pairs = &self.pairs[self.start[i]..self.start[i + 1]];
                if dt.is_nan()
                    || dt <= 0.0
                    || pairs.is_empty()
                    || !target.iter().all(|x| x.is_finite())
                {
                    return None;
                }
                let rate = (dp.rate == DragRate::Law).then(|| law_rate(p, i, dp));
                let (mut c, v_now, _) = coupling(
                    p,
                    i,
                    pairs,
                    (&gas_vel, &acc),
                    paper_denominator,
                    (dp.gas_velocity, rate),
                );
                let d = v_now - p.vel[i] - target;
                c.relax_to(Vec3::zeros(), d / dt);
                let (st, _) = self.step_scheme(p, i, &c, Vec3::zeros(), dt, dp);
                Some((i, st, d / dt))
            })
            .collect()
    }

    /// The rate at which dust particle i's drag relaxes a uniform
    /// x-velocity difference: the pair sum's `sum m s x^2` (the operator
    /// split, or [`DragRate::PairSum`]), or the law's rate
    /// ([`DragRate::Law`] with the integrated coupling).
    pub fn relaxation_rate_x(&self, p: &Particles, i: usize, dp: &DragParams) -> f64 {
        if dp.coupling == DragCoupling::Integrated && dp.rate == DragRate::Law {
            return law_rate(p, i, dp);
        }
        self.pairs[self.start[i]..self.start[i + 1]]
            .iter()
            .map(|pr| p.mass[pr.gas as usize] * pr.s * pr.r[0] * pr.r[0])
            .sum()
    }

    fn sweep<S: PairScheme>(&self, vel: &mut [Vec3], mass: &[f64], dt: f64, dp: &DragParams) {
        let (br, ow) = (dp.back_reaction, dp.one_way);
        if br {
            for i in 0..self.start.len() - 1 {
                self.sweep_two_way::<S>(i, vel, mass, dt, ow);
            }
        } else {
            // gas untouched: each dust particle sweeps its own pairs
            let v: &[Vec3] = vel;
            let new: Vec<Vec3> = (0..v.len())
                .into_par_iter()
                .map(|i| self.sweep_one_way::<S>(i, v[i], v, mass, dt, ow))
                .collect();
            vel.copy_from_slice(&new);
        }
    }
}

/// Dust particle i's coupling to its gas over its pairs `pairs`, summed in
/// their order, and the gas motion it relaxes to: the gas velocity at the
/// grain and the gas's acceleration there relative to the grain's, `(c,
/// v, a)` with `c` relaxing to `v + a t`. `gas` gives the gas velocities
/// and the accelerations kicked outside the drag that the gas at a grain
/// does not share with it (see [`DragPairs::integrate`]); `how`,
/// the gas velocity the grain relaxes to and the isotropic rate replacing
/// the pair sum's, if any. With the law's rate and the kernel-weighted
/// velocity (the defaults) the pair sum's matrices are not needed, and not
/// summed.
///
/// The gas's acceleration at the grain, its neighbours' mean one, is the
/// acceleration of the gas velocity at the grain only where the gas has no
/// velocity dispersion: where SPH particles carry random motions and are
/// in part held up by them, the field at the grain changes otherwise, and
/// the step's closing corrects for the gas it then finds
/// ([`DragPairs::close_corrections`]).
fn coupling<G, A>(
    p: &Particles,
    i: usize,
    pairs: &[DragPair],
    gas: (&G, &A),
    paper_denominator: bool,
    how: (GasVelocityAtGrain, Option<f64>),
) -> (Coupling, Vec3, Vec3)
where
    G: Fn(usize) -> Vec3,
    A: Fn(usize) -> Vec3,
{
    let (target, rate) = how;
    let (gas_vel, gas_acc) = gas;
    let mass = &p.mass;
    let (mut w_sum, mut wv, mut wa) = (0.0, Vec3::zeros(), Vec3::zeros());
    for pr in pairs {
        let g = pr.gas as usize;
        w_sum += pr.w;
        wv += gas_vel(g) * pr.w;
        wa += gas_acc(g) * pr.w;
    }
    let kernel_weighted = target == GasVelocityAtGrain::KernelWeighted && w_sum > 0.0;
    let mut c = Coupling::zero();
    let (v_to, a_to) = match (rate, kernel_weighted) {
        (Some(rate), true) => {
            // the law's rate, isotropic; the implicit denominator's ratio
            // to it is the pairs' (1 but for the paper's one-way reading)
            let ratio = if paper_denominator {
                let (mut sum, mut sum_impl) = (0.0, 0.0);
                for pr in pairs {
                    let m_gas = mass[pr.gas as usize];
                    let r2 = pr.r.norm_squared();
                    sum += m_gas * pr.s * r2;
                    sum_impl += (m_gas + mass[i]) * pr.s * r2;
                }
                if sum > 0.0 {
                    sum_impl / sum
                } else {
                    1.0
                }
            } else {
                1.0
            };
            c.set_isotropic(rate, ratio);
            (wv / w_sum, wa / w_sum)
        }
        _ => {
            for pr in pairs {
                let g = pr.gas as usize;
                c.add_pair(
                    mass[g],
                    mass[i],
                    pr.s,
                    pr.r,
                    gas_vel(g),
                    gas_acc(g),
                    paper_denominator,
                );
            }
            // the gas velocity and acceleration the grain relaxes to
            let to = if kernel_weighted {
                (wv / w_sum, wa / w_sum)
            } else {
                match c.a.try_inverse() {
                    // A^-1 sum m s r r^T v: the velocity eq. 16's pair sum implies
                    Some(inv) => (inv * c.f0, inv * c.f1),
                    None => (
                        wv / w_sum.max(f64::MIN_POSITIVE),
                        wa / w_sum.max(f64::MIN_POSITIVE),
                    ),
                }
            };
            if let Some(rate) = rate {
                c.isotropic(rate);
            }
            to
        }
    };
    let a_rel = a_to - gas_acc(i);
    c.relax_to(v_to, a_rel);
    (c, v_to, a_rel)
}

/// The sum of a grain's pair weights `w` and of `w v` over its gas
/// neighbours' velocities `v`, in pair order: the SPH gas velocity at the
/// grain is their ratio.
#[inline]
fn weighted_gas_velocity(pairs: &[DragPair], v: &[Vec3]) -> (f64, Vec3) {
    let (mut w_sum, mut wv) = (0.0, Vec3::zeros());
    for pr in pairs {
        w_sum += pr.w;
        wv += v[pr.gas as usize] * pr.w;
    }
    (w_sum, wv)
}

/// A pair's drag-kernel weight `W` (over the gas mass), with the grain's
/// smoothing length `h_dust` and the gas particle's `h_gas`.
#[inline]
fn drag_kernel_w(kernel: DragKernel, r: f64, h_dust: f64, h_gas: f64) -> f64 {
    match kernel {
        DragKernel::GasH => K::w(r, h_gas),
        DragKernel::MeanOfKernels => 0.5 * (K::w(r, h_dust) + K::w(r, h_gas)),
    }
}

/// Dust particle i's relative-velocity decay rate without back-reaction,
/// from its stopping time (0 without drag).
fn law_rate(p: &Particles, i: usize, dp: &DragParams) -> f64 {
    let t_s = p.stopping_time[i];
    if !(t_s.is_finite() && t_s > 0.0) {
        return 0.0;
    }
    let convention = match dp.law {
        DragLaw::ConstantK { convention, .. } | DragLaw::Physical { convention, .. } => convention,
    };
    law::rate_of_stopping_time(t_s, p.rho_other[i], p.rho[i], convention)
}

/// One dust particle's pairs and drag properties (a gather over the gas
/// candidates `cand`).
fn dust_pairs(
    p: &Particles,
    i: usize,
    cand: &[u32],
    domain: Domain,
    star: Option<(Vec3, f64)>,
    dp: &DragParams,
) -> (DustDrag, Vec<DragPair>) {
    let sq = K::SUPPORT_Q;
    let (xi, hi) = (p.pos[i], p.h[i]);
    let rho_d = p.rho[i];
    // the gas density and velocity at the grain with the drag kernel over
    // the symmetric neighbours: a gather with the grain's own h finds no
    // gas at all once the dust layer is thinner than the gas spacing (seen
    // in the settling column)
    let mut near: Vec<(u32, Vec3, f64)> = Vec::with_capacity(64);
    for &j in cand {
        let ju = j as usize;
        if p.phase[ju] != Phase::Gas {
            continue;
        }
        let d = domain.min_image(xi - p.pos[ju]);
        let r2 = d.norm_squared();
        let rs = sq * hi.max(p.h[ju]);
        if r2 >= rs * rs {
            continue;
        }
        near.push((j, d, r2.sqrt()));
    }
    // sum in gas-index order: the result does not depend on the tree
    near.sort_unstable_by_key(|&(j, _, _)| j);
    let (mut rho_g, mut mv) = (0.0, Vec3::zeros());
    let mut wbar = Vec::with_capacity(near.len());
    for &(j, _, r) in &near {
        let ju = j as usize;
        let w = drag_kernel_w(dp.kernel, r, hi, p.h[ju]);
        rho_g += p.mass[ju] * w;
        mv += p.vel[ju] * (p.mass[ju] * w);
        wbar.push(w);
    }
    let dv = if rho_g > 0.0 {
        (p.vel[i] - mv / rho_g).norm()
    } else {
        0.0
    };
    // single-grain rate F/(dv m_grain) and the pair coefficient K/(rho_d rho_g)
    let (rate, convention, reynolds, regime) = match dp.law {
        DragLaw::ConstantK { k, convention } => (
            if rho_d > 0.0 { k / rho_d } else { 0.0 },
            convention,
            0.0,
            NO_REGIME,
        ),
        DragLaw::Physical {
            convention,
            molecule_mass,
            cross_section,
        } => {
            if rho_g > 0.0 && p.grain_size[i] > 0.0 {
                let g = law::grain_drag(
                    &GrainState {
                        grain_size: p.grain_size[i],
                        grain_density: p.grain_density[i],
                        rho_gas: rho_g,
                        sound_speed: p.sound_speed[i],
                        dv,
                        molecule_mass,
                        cross_section,
                    },
                    convention,
                );
                (g.rate, convention, g.reynolds, g.regime.code())
            } else {
                (0.0, convention, 0.0, NO_REGIME)
            }
        }
    };
    let stopping_time = if rate > 0.0 && rho_g > 0.0 {
        law::stopping_time(rate, rho_g, rho_d, convention)
    } else {
        f64::INFINITY
    };
    let relative_rate = if rho_g > 0.0 {
        rate * (1.0 + if dp.back_reaction { rho_d / rho_g } else { 0.0 })
    } else {
        0.0
    };
    let garaud_mu = match star {
        Some((xs, m)) if stopping_time.is_finite() => {
            let d = xi - xs;
            let big_r = (d[0] * d[0] + d[1] * d[1]).sqrt();
            law::garaud_mu(gravity::kepler_omega(big_r, m), stopping_time)
        }
        _ => 0.0,
    };
    let mut pairs = Vec::with_capacity(near.len());
    for (&(j, d, r), &w) in near.iter().zip(&wbar) {
        let ju = j as usize;
        let hj = p.h[ju];
        let k = match dp.law {
            DragLaw::ConstantK { k, .. } => k / (rho_d * p.rho[ju]),
            DragLaw::Physical { .. } => {
                if rho_g > 0.0 {
                    rate / rho_g
                } else {
                    0.0
                }
            }
        };
        let s = pair::pair_factor(dp.sigma, k, w, r * r, dp.regulariser, 0.5 * (hi + hj));
        if s > 0.0 && r > 0.0 {
            pairs.push(DragPair {
                gas: j,
                r: d,
                s,
                w: p.mass[ju] * w,
            });
        }
    }
    (
        DustDrag {
            rho_gas: rho_g,
            stopping_time,
            reynolds,
            regime,
            garaud_mu,
            relative_rate,
            rate,
            eps: if dp.back_reaction && rho_g > 0.0 {
                rho_d / rho_g
            } else {
                0.0
            },
        },
        pairs,
    )
}
