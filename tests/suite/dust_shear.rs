//! A grain with stiff drag in a linear shear flow moves with the gas
//! velocity at its position: the kernel-weighted mean of its gas
//! neighbours' velocities, to a small fraction of the shear across h, and
//! the answer does not depend on the order in which its pairs are summed.
//! The paper's pair sweep (operator split, one pair after another) is
//! measured beside it: with stiff pairs each update sets the slip along
//! its own pair's axis to zero, so the grain ends with the velocity of the
//! last gas neighbours swept.
use crate::common::{open_isothermal, tol};
use dustsph::kernel::{CubicSpline, Kernel};
use dustsph::particles::{Particles, Phase, Vec3};
use dustsph::physics::drag::law::Convention;
use dustsph::physics::drag::OneWayDenominator;
use dustsph::simulation::drag_step::{
    DragCoupling, DragKernel, DragLaw, DragPairs, DragParams, DragScheme,
};
use dustsph::simulation::drag_step::{GasVelocityAtGrain, Subcycles};
use dustsph::simulation::{Params, Simulation};
use rand::{Rng, SeedableRng};

/// Shear rate: v_y = S (x - 1/2).
const SHEAR: f64 = 1.0;

fn params(
    scheme: DragScheme,
    coupling: DragCoupling,
    gas_velocity: GasVelocityAtGrain,
) -> DragParams {
    DragParams {
        // decay time ~1e-6 of the step below
        law: DragLaw::ConstantK {
            k: 1e4,
            convention: Convention::Paper,
        },
        sigma: 3.0,
        regulariser: 0.01,
        back_reaction: false,
        scheme,
        one_way: OneWayDenominator::Consistent,
        subcycles: Subcycles::Fixed { count: 1 },
        kernel: DragKernel::GasH,
        coupling,
        gas_velocity,
        rate: dustsph::simulation::drag_step::DragRate::PairSum,
        gas_acceleration: Default::default(),
    }
}

/// A 16^3 gas lattice on [0, 1)^3 in linear shear and 40 grains at random
/// places in its middle, at rest.
fn sheared_box(dp: DragParams) -> Simulation {
    let mut p = Particles::default();
    let n = 16;
    let dx = 1.0 / n as f64;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let x = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * dx;
                let v = Vec3::new(0.0, SHEAR * (x[0] - 0.5), 0.0);
                p.push(Phase::Gas, x, v, 1.0 / (n * n * n) as f64, 1.2 * dx);
            }
        }
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    for _ in 0..40 {
        let x = Vec3::new(
            0.35 + 0.3 * rng.random::<f64>(),
            0.35 + 0.3 * rng.random::<f64>(),
            0.35 + 0.3 * rng.random::<f64>(),
        );
        p.push(Phase::Dust, x, Vec3::zeros(), 1e-6, 1.2 * dx);
    }
    let params = Params {
        drag: Some(dp),
        ..Params::default()
    };
    open_isothermal(p, params)
}

/// The kernel-weighted gas velocity at particle i, with the drag kernel
/// W(r, h_gas) over every gas particle (brute force, independent of the
/// engine's pair list).
fn kernel_weighted_gas_velocity(p: &Particles, i: usize) -> Vec3 {
    let (mut w_sum, mut mv) = (0.0, Vec3::zeros());
    for j in 0..p.len() {
        if p.phase[j] != Phase::Gas {
            continue;
        }
        let w = CubicSpline::w((p.pos[i] - p.pos[j]).norm(), p.h[j]) * p.mass[j];
        w_sum += w;
        mv += p.vel[j] * w;
    }
    mv / w_sum
}

/// The same pairs, each dust particle's swept in reverse order.
fn reversed(dp: &DragPairs) -> DragPairs {
    let mut r = dp.clone();
    for i in 0..dp.start.len() - 1 {
        r.pairs[dp.start[i]..dp.start[i + 1]].reverse();
    }
    r
}

/// Dust velocities after one step of `dt` with the pairs `pairs`.
fn dust_after(sim: &Simulation, pairs: &DragPairs, dp: &DragParams, dt: f64) -> Vec<Vec3> {
    let p = &sim.particles;
    let mut vel = p.vel.clone();
    match dp.coupling {
        DragCoupling::Integrated => {
            let dts = vec![dt; p.len()];
            let (steps, _) = pairs.integrate(p, |j| p.vel[j], |_| Vec3::zeros(), &dts, dp);
            for (i, s, _) in steps {
                vel[i] = s.end;
            }
        }
        DragCoupling::OperatorSplit => {
            pairs.apply(&mut vel, &p.mass, dt, dp);
        }
    }
    (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Dust)
        .map(|i| vel[i])
        .collect()
}

/// Largest |v_dust - v_kernel-weighted| and largest order dependence, both
/// over the shear across the grain's h.
fn measure(scheme: DragScheme, coupling: DragCoupling, target: GasVelocityAtGrain) -> (f64, f64) {
    let dp = params(scheme, coupling, target);
    let sim = sheared_box(dp);
    let p = &sim.particles;
    let dust: Vec<usize> = (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Dust)
        .collect();
    let forward = dust_after(&sim, sim.drag_pairs(), &dp, 1.0);
    let backward = dust_after(&sim, &reversed(sim.drag_pairs()), &dp, 1.0);
    let (mut err, mut order) = (0.0f64, 0.0f64);
    for (k, &i) in dust.iter().enumerate() {
        let scale = SHEAR * p.h[i];
        let v_kw = kernel_weighted_gas_velocity(p, i);
        err = err.max((forward[k] - v_kw).norm() / scale);
        order = order.max((forward[k] - backward[k]).norm() / scale);
    }
    (err, order)
}

#[test]
fn stiff_grain_in_shear_moves_with_the_kernel_weighted_gas_in_any_pair_order() {
    for scheme in [DragScheme::Exponential, DragScheme::Monaghan1997] {
        let kw = GasVelocityAtGrain::KernelWeighted;
        let (err, order) = measure(scheme, DragCoupling::Integrated, kw);
        let (err_pp, order_pp) = measure(
            scheme,
            DragCoupling::Integrated,
            GasVelocityAtGrain::PairProjected,
        );
        let (err_split, order_split) = measure(scheme, DragCoupling::OperatorSplit, kw);
        eprintln!(
            "{scheme:?}: integrated |v - v_kw|/(S h) {err:.2e}, order {order:.1e}; \
             pair-projected target {err_pp:.2e}, order {order_pp:.1e}; \
             operator split {err_split:.2e}, order {order_split:.1e}"
        );
        assert!(err < tol("shear_stiff_dust_velocity"), "{scheme:?}: {err}");
        assert!(
            order < tol("drag_pair_order_roundoff"),
            "{scheme:?}: {order}"
        );
        // the pair sweep is what the integrated coupling replaces: its answer
        // depends on the order of the pairs by more than the bar above
        assert!(
            order_split > tol("shear_stiff_dust_velocity"),
            "{scheme:?}: {order_split}"
        );
    }
}
