//! Shared test helpers: tolerances from reference/tolerances.yaml and the
//! verification experiment files.
#![allow(dead_code)]

use dustsph::config::Experiment;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One tolerance with its provenance.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerance {
    pub value: f64,
    pub source: String,
    pub reason: String,
}

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn tolerances() -> BTreeMap<String, Tolerance> {
    let path = root().join("reference/tolerances.yaml");
    let text = std::fs::read_to_string(&path).expect("reference/tolerances.yaml");
    serde_saphyr::from_str(&text).expect("tolerances parse")
}

/// The tolerance called `name`; panics if it is missing.
pub fn tol(name: &str) -> f64 {
    tolerances()
        .get(name)
        .unwrap_or_else(|| panic!("tolerance `{name}` missing from reference/tolerances.yaml"))
        .value
}

pub fn experiment(rel: &str) -> Experiment {
    let p = root().join(rel);
    Experiment::load(Path::new(&p)).unwrap_or_else(|e| panic!("{e}"))
}

/// Every particle's position, velocity, h, density and id, and the star's
/// state, as bits: two runs are the same run when these are equal.
pub fn state_bits(sim: &dustsph::simulation::Simulation) -> Vec<u64> {
    let p = &sim.particles;
    let mut v = vec![];
    for i in 0..p.len() {
        v.extend(p.pos[i].iter().chain(p.vel[i].iter()).map(|x| x.to_bits()));
        v.push(p.h[i].to_bits());
        v.push(p.rho[i].to_bits());
        v.push(p.id[i]);
    }
    if let Some(s) = sim.star {
        v.extend(s.pos.iter().chain(s.vel.iter()).map(|x| x.to_bits()));
        v.push(s.mass.to_bits());
    }
    v
}

/// The paper's low-resolution relaxation (the `relax` stage of
/// experiments/paper/lowres.yaml, as written: 25 000 gas, 8000 yr).
pub fn paper_relax() -> Experiment {
    let p = root().join("experiments/paper/lowres.yaml");
    let s = dustsph::config::study::Study::load(&p, None).unwrap_or_else(|e| panic!("{e}"));
    s.runs
        .into_iter()
        .find(|r| r.stage == "relax")
        .expect("relax stage")
        .experiment
}

/// `f` run inside a rayon pool of `threads` threads.
pub fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// A simulation of `p` in an open domain, isothermal at sound speed 1,
/// initialised (densities, forces, drag pairs).
pub fn open_isothermal(
    p: dustsph::particles::Particles,
    params: dustsph::simulation::Params,
) -> dustsph::simulation::Simulation {
    let mut sim = dustsph::simulation::Simulation::new(
        p,
        dustsph::domain::Domain::open(),
        dustsph::eos::Eos::Isothermal { sound_speed: 1.0 },
        params,
        None,
    );
    sim.initialise().unwrap();
    sim
}

/// The median of deviations that must all be finite (a NaN or an infinity
/// is a failed comparison, not a value to drop): `audit::stats::median`
/// after that assertion.
pub fn finite_median(v: Vec<f64>) -> f64 {
    assert!(
        !v.is_empty() && v.iter().all(|x| x.is_finite()),
        "deviations empty or not finite: {v:?}"
    );
    dustsph::audit::stats::median(v)
}
