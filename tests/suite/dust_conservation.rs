//! The drag operator on a random cloud of gas and dust with random
//! velocities, back-reaction on: it conserves linear momentum to round-off,
//! angular momentum to round-off (every impulse is along the pair's line of
//! centres), and never increases the kinetic energy, for both schemes and
//! dt/t_s from 1e-2 to 1e4.
use crate::common::{open_isothermal, tol};
use dustsph::particles::{Particles, Phase, Vec3};
use dustsph::physics::drag::law::Convention;
use dustsph::physics::drag::OneWayDenominator;
use dustsph::simulation::drag_step::{DragLaw, DragParams, DragScheme, Subcycles};
use dustsph::simulation::{Params, Simulation};
use rand::{Rng, SeedableRng};

fn cloud(scheme: DragScheme, k: f64) -> Simulation {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut p = Particles::default();
    for n in 0..1200 {
        let phase = if n % 2 == 0 { Phase::Gas } else { Phase::Dust };
        let x = Vec3::new(
            rng.random::<f64>(),
            rng.random::<f64>(),
            rng.random::<f64>(),
        );
        let v = Vec3::new(
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
        );
        let m = if phase == Phase::Gas {
            1.0 / 600.0
        } else {
            0.3 / 600.0
        };
        p.push(phase, x, v, m, 0.1);
    }
    let params = Params {
        drag: Some(DragParams {
            law: DragLaw::ConstantK {
                k,
                convention: Convention::Paper,
            },
            sigma: 3.0,
            regulariser: 0.01,
            back_reaction: true,
            scheme,
            one_way: OneWayDenominator::Consistent,
            subcycles: Subcycles::Fixed { count: 1 },
            kernel: dustsph::simulation::drag_step::DragKernel::MeanOfKernels,
            coupling: dustsph::simulation::drag_step::DragCoupling::OperatorSplit,
            gas_velocity: dustsph::simulation::drag_step::GasVelocityAtGrain::KernelWeighted,
            rate: dustsph::simulation::drag_step::DragRate::Law,
            gas_acceleration: Default::default(),
        }),
        ..Params::default()
    };
    open_isothermal(p, params)
}

#[test]
fn drag_conserves_momentum_and_angular_momentum_and_dissipates_energy() {
    for scheme in [DragScheme::Monaghan1997, DragScheme::Exponential] {
        for dt_over_ts in [1e-2, 1.0, 1e4] {
            // K = 1: dust decay time rho_d / K with rho_d ~ 0.3
            let mut sim = cloud(scheme, 1.0);
            let dt = dt_over_ts * 0.3;
            let p0 = sim.total_momentum();
            let l0 = sim.total_angular_momentum();
            let scale_p: f64 = (0..sim.particles.len())
                .map(|i| sim.particles.mass[i] * sim.particles.vel[i].norm())
                .sum();
            let scale_l: f64 = (0..sim.particles.len())
                .map(|i| {
                    sim.particles.mass[i] * sim.particles.pos[i].cross(&sim.particles.vel[i]).norm()
                })
                .sum();
            let mut ke = sim.kinetic_energy();
            let ke0 = ke;
            for _ in 0..5 {
                sim.apply_drag(dt);
                let k = sim.kinetic_energy();
                assert!(
                    k <= ke * (1.0 + 1e-15),
                    "{scheme:?}: kinetic energy rose {ke} -> {k}"
                );
                ke = k;
            }
            let dp = (sim.total_momentum() - p0).norm() / scale_p;
            let dl = (sim.total_angular_momentum() - l0).norm() / scale_l;
            eprintln!(
                "{scheme:?} dt/t_s {dt_over_ts:.0e}: |dP|/sum m|v| {dp:.1e}, |dL|/sum m|r x v| {dl:.1e}, KE {:.4} of initial",
                ke / ke0
            );
            assert!(dp < tol("drag_momentum_roundoff"), "{dp}");
            assert!(dl < tol("drag_angular_momentum_roundoff"), "{dl}");
            assert!(ke < ke0, "drag must dissipate");
        }
    }
}
