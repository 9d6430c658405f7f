//! Passive dust (`physics.dust_mode: passive`): test particles the gas and
//! the star never see. On a short relaxation of the smoke disk, the gas of
//! a run with 1 mm passive dust is the dust-free gas up to the round-off of
//! its neighbour sums' order, where the paper's reading (h from gas and
//! dust, dust in the gas's bins, the star pulled by the dust) moves it at
//! order one; and gas + star keep their momentum to round-off.
use crate::common::tol;
use dustsph::config::study::Study;
use dustsph::config::Experiment;
use dustsph::particles::{Phase, Vec3};
use dustsph::runner;
use dustsph::simulation::{DustMode, HFrom, Simulation};
use std::collections::HashMap;

/// The smoke study's relaxation (100 yr) and its dust stage.
fn stages() -> (Experiment, Experiment) {
    let s = Study::load(
        &crate::common::root().join("experiments/paper/lowres.yaml"),
        Some("smoke"),
    )
    .unwrap();
    let mut relax = s
        .runs
        .iter()
        .find(|r| r.stage == "relax")
        .unwrap()
        .experiment
        .clone();
    relax.integrator.t_end = dustsph::units::years_to_code(100.0);
    let dust = s
        .runs
        .iter()
        .find(|r| r.stage == "dust" && r.experiment.add_dust.is_some())
        .unwrap()
        .experiment
        .clone();
    (relax, dust)
}

/// The relaxed gas, then 200 yr of the dust stage's settings with `mode`
/// (passive: h from each phase alone), with or without the stage's dust.
fn run(gas: &Simulation, dust: &Experiment, mode: DustMode, with_dust: bool) -> Simulation {
    let size = dust.add_dust.as_ref().unwrap().grains.size * dustsph::units::LENGTH_CM;
    let sizes: &[f64] = if with_dust { &[size] } else { &[] };
    species_run(gas, dust, mode, sizes).0
}

/// Gas position (by id) and h.
fn gas_of(sim: &Simulation) -> HashMap<u64, (Vec3, f64)> {
    let p = &sim.particles;
    (0..p.len())
        .filter(|&i| p.phase[i] == Phase::Gas)
        .map(|i| (p.id[i], (p.pos[i], p.h[i])))
        .collect()
}

/// Median over the gas beyond `r_min` (code units, about the origin) of
/// |x - x_ref| / h_ref, against the dust-free run.
fn median_shift(sim: &Simulation, reference: &Simulation, r_min: f64) -> f64 {
    let a = gas_of(sim);
    let mut d: Vec<f64> = gas_of(reference)
        .iter()
        .filter(|(_, (x, _))| (x[0] * x[0] + x[1] * x[1]).sqrt() >= r_min)
        .filter_map(|(id, (x, h))| a.get(id).map(|(y, _)| (y - x).norm() / h))
        .collect();
    assert!(d.len() > 100, "too few gas particles compared: {}", d.len());
    d.sort_by(f64::total_cmp);
    d[d.len() / 2]
}

/// Gas + star momentum (the star's includes what it accreted).
fn gas_star_momentum(sim: &Simulation) -> (Vec3, f64) {
    let p = &sim.particles;
    let (mut s, mut scale) = (Vec3::zeros(), 0.0);
    for i in (0..p.len()).filter(|&i| p.phase[i] == Phase::Gas) {
        s += p.vel[i] * p.mass[i];
        scale += p.vel[i].norm() * p.mass[i];
    }
    let st = sim.star.unwrap();
    (s + st.vel * st.mass, scale)
}

#[test]
fn passive_dust_leaves_the_gas_and_the_star_as_without_dust() {
    let (relax, dust) = stages();
    let mut gas = runner::build(&relax).unwrap();
    gas.run_until(relax.integrator.t_end, &mut []).unwrap();
    let alone = run(&gas, &dust, DustMode::Passive, false);
    let passive = run(&gas, &dust, DustMode::Passive, true);
    // the gas's own sensitivity to round-off: every gas position moved by
    // one part in 1e15
    let mut nudged = gas.clone();
    for x in nudged.particles.pos.iter_mut() {
        *x *= 1.0 + 1e-15;
    }
    let roundoff = median_shift(&run(&nudged, &dust, DustMode::Passive, false), &alone, 0.4);
    let paper = run(&gas, &dust, DustMode::Paper, true);
    // beyond 40 AU, the trusted zone at low resolution
    let r_min = 0.4;
    let (s_passive, s_paper) = (
        median_shift(&passive, &alone, r_min),
        median_shift(&paper, &alone, r_min),
    );
    let n_dust = passive
        .particles
        .phase
        .iter()
        .filter(|&&p| p == Phase::Dust)
        .count();
    let st = passive.star.unwrap();
    eprintln!(
        "gas beyond 40 AU after 200 yr, median |x - x_dust-free| / h: passive {s_passive:.3e}, paper reading {s_paper:.3e}, the dust-free gas nudged by 1e-15 {roundoff:.3e}; {n_dust} grains left, {} reached the star (recorded: {:.3e} Msun)",
        st.test_accreted.count, st.test_accreted.mass
    );
    let bound = tol("passive_gas_vs_roundoff") * roundoff;
    assert!(
        s_passive < bound,
        "passive dust moved the gas by {s_passive:.3e} h, more than {bound:.3e} h ({} x a 1e-15 nudge)",
        tol("passive_gas_vs_roundoff")
    );
    assert!(
        s_paper > bound,
        "the paper's reading ({s_paper:.3e} h) must fail the same bound: else this test sees nothing"
    );
    // the star took none of the test particles' mass
    let accreted_gas = st.accreted.mass;
    assert!(
        st.test_accreted.count > 0,
        "the test must accrete some grains"
    );
    assert!(
        (st.mass - gas.star.unwrap().mass - (accreted_gas - gas.star.unwrap().accreted.mass)).abs()
            < 1e-15 * st.mass,
        "the star's mass grew by more than the gas it accreted"
    );
    let (p0, _) = gas_star_momentum(&alone);
    let (p1, scale) = gas_star_momentum(&passive);
    // the relaxed gas has no dust: its gas + star momentum is the total
    let (q0, _) = gas_star_momentum(&gas);
    let drift = (p1 - q0).norm() / scale;
    eprintln!(
        "gas + star momentum change over 200 yr / sum m|v|: passive {drift:.3e}, dust-free {:.3e}",
        (p0 - q0).norm() / scale
    );
    assert!(
        drift < tol("passive_gas_star_momentum"),
        "gas + star momentum moved by {drift:.3e} of sum m|v|"
    );
}

/// Passive dust with h from all phases, or with back-reaction, is refused,
/// naming the key, the value and what is allowed.
#[test]
fn passive_dust_refuses_h_from_all_phases_and_back_reaction() {
    let base =
        std::fs::read_to_string(crate::common::root().join("experiments/paper/bench_disk.yaml"))
            .unwrap();
    let with = |extra: &str| {
        base.replace(
            "  h_floor_scale_height: false",
            &format!("  h_floor_scale_height: false\n{extra}"),
        )
    };
    let path = std::path::Path::new("passive.yaml");
    let err = Experiment::from_yaml(&with("  dust_mode: passive"), path)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("physics.h_from") && err.contains("own_phase"),
        "{err}"
    );
    let ok = Experiment::from_yaml(&with("  dust_mode: passive\n  h_from: own_phase"), path);
    assert!(ok.is_ok(), "{:?}", ok.err());
    let br = with("  dust_mode: passive\n  h_from: own_phase").replace(
        "drag: { law: { kind: physical }, subcycles: { kind: paper } }",
        "drag: { law: { kind: physical }, subcycles: { kind: paper }, back_reaction: true, coupling: operator_split }",
    );
    let err = Experiment::from_yaml(&br, path).unwrap_err().to_string();
    assert!(
        err.contains("physics.drag.back_reaction") && err.contains("passive"),
        "{err}"
    );
}

/// The relaxed gas plus one species per grain size (cm) in `sizes_cm`,
/// 200 yr of the dust stage with `mode` (passive: h from each phase alone);
/// returns the simulation and, per species, the ids of its grains in the
/// order they were laid (one per gas particle).
fn species_run(
    gas: &Simulation,
    dust: &Experiment,
    mode: DustMode,
    sizes_cm: &[f64],
) -> (Simulation, Vec<Vec<u64>>) {
    let mut e = dust.clone();
    e.physics.dust_mode = mode;
    if mode == DustMode::Passive {
        e.physics.h_from = HFrom::OwnPhase;
    }
    let mut p = gas.particles.clone();
    let mut ids = Vec::new();
    for &a in sizes_cm {
        let mut ad = e.add_dust.clone().unwrap();
        ad.grains.size = a / dustsph::units::LENGTH_CM;
        let before = p.len();
        runner::add_dust(&mut p, &ad);
        ids.push(p.id[before..].to_vec());
    }
    let mut sim = Simulation::new(
        p,
        gas.domain,
        runner::eos_of(&e.physics.eos),
        runner::params_of(&e),
        gas.star,
    );
    sim.time = gas.time;
    sim.initialise().unwrap();
    sim.run_until(sim.time + dustsph::units::years_to_code(200.0), &mut [])
        .unwrap();
    (sim, ids)
}

/// Passive species on the relaxed gas (see [`species_run`]).
fn fused(gas: &Simulation, dust: &Experiment, sizes_cm: &[f64]) -> (Simulation, Vec<Vec<u64>>) {
    species_run(gas, dust, DustMode::Passive, sizes_cm)
}

/// Median over one species' grains beyond 40 AU in `b` of |x_a - x_b| / h_b,
/// grains matched by the order they were laid in.
fn species_shift(a: &Simulation, ids_a: &[u64], b: &Simulation, ids_b: &[u64]) -> f64 {
    let at = |s: &Simulation| -> HashMap<u64, (Vec3, f64)> {
        let p = &s.particles;
        (0..p.len())
            .map(|i| (p.id[i], (p.pos[i], p.h[i])))
            .collect()
    };
    let (ma, mb) = (at(a), at(b));
    let mut d: Vec<f64> = ids_a
        .iter()
        .zip(ids_b)
        .filter_map(|(ia, ib)| match (ma.get(ia), mb.get(ib)) {
            (Some((xa, _)), Some((xb, hb))) if (xb[0] * xb[0] + xb[1] * xb[1]).sqrt() >= 0.4 => {
                Some((xa - xb).norm() / hb)
            }
            _ => None,
        })
        .collect();
    assert!(d.len() > 100, "too few grains compared: {}", d.len());
    d.sort_by(f64::total_cmp);
    d[d.len() / 2]
}

/// Two passive species sharing one gas (1 mm and 1 um, the paper's two
/// extremes of drag) each move as they do alone on that gas: the fused
/// run's grains are the solo runs' up to the round-off of the neighbour
/// sums, as a 1e-15 nudge of the gas moves them.
#[test]
fn passive_species_sharing_one_gas_move_as_they_do_alone() {
    let (relax, dust) = stages();
    let mut gas = runner::build(&relax).unwrap();
    gas.run_until(relax.integrator.t_end, &mut []).unwrap();
    let (both, ids) = fused(&gas, &dust, &[0.1, 1e-4]);
    let mut worst: f64 = 0.0;
    for (k, &a) in [0.1, 1e-4].iter().enumerate() {
        let (solo, solo_ids) = fused(&gas, &dust, &[a]);
        let mut nudged_gas = gas.clone();
        for x in nudged_gas.particles.pos.iter_mut() {
            *x *= 1.0 + 1e-15;
        }
        let (nudged, nudged_ids) = fused(&nudged_gas, &dust, &[a]);
        let s_fused = species_shift(&both, &ids[k], &solo, &solo_ids[0]);
        let s_nudge = species_shift(&nudged, &nudged_ids[0], &solo, &solo_ids[0]);
        eprintln!(
            "{a} cm grains beyond 40 AU after 200 yr, median |x_fused - x_solo| / h: {s_fused:.3e}; a 1e-15 nudge of the gas: {s_nudge:.3e}"
        );
        worst = worst.max(s_fused / s_nudge);
        assert!(
            s_fused < tol("passive_gas_vs_roundoff") * s_nudge,
            "{a} cm: the fused species moved by {s_fused:.3e} h against its solo run"
        );
    }
    eprintln!("largest fused / nudge ratio {worst:.2}");
}
