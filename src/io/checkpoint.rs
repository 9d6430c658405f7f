//! Checkpoints: the complete state of a run, so that a run killed at any
//! moment resumes from its last checkpoint and ends bitwise identical to the
//! uninterrupted run.
//!
//! Everything the next step reads is stored as it is in memory (engine
//! order, every per-particle field, the predicted velocities of the last
//! force evaluation, the drag pair list, the star, time, step and the next
//! timestep), so a resume recomputes nothing. The resolved
//! config is stored too; a resume with a different config is refused.
//! Written atomically (temporary file, fsync, rename).

use super::atomic;
use crate::config::Experiment;
use crate::drag_step::{DragPair, DragPairs};
use crate::particles::{Particles, Phase, Vec3};
use crate::simulation::{AccretionAccount, Simulation, Star};
use hdf5::types::VarLenUnicode;
use std::path::Path;

type V3Get = fn(&Particles) -> &Vec<Vec3>;
type V3Set = fn(&mut Particles) -> &mut Vec<Vec3>;
type FGet = fn(&Particles) -> &Vec<f64>;
type FSet = fn(&mut Particles) -> &mut Vec<f64>;

const VEC3_FIELDS: &[(&str, V3Get, V3Set)] = &[
    ("pos", |p| &p.pos, |p| &mut p.pos),
    ("vel", |p| &p.vel, |p| &mut p.vel),
    ("acc_hydro", |p| &p.acc_hydro, |p| &mut p.acc_hydro),
    ("acc_ext", |p| &p.acc_ext, |p| &mut p.acc_ext),
];

const F64_FIELDS: &[(&str, FGet, FSet)] = &[
    ("mass", |p| &p.mass, |p| &mut p.mass),
    ("h", |p| &p.h, |p| &mut p.h),
    ("rho", |p| &p.rho, |p| &mut p.rho),
    ("rho_other", |p| &p.rho_other, |p| &mut p.rho_other),
    (
        "number_density",
        |p| &p.number_density,
        |p| &mut p.number_density,
    ),
    ("omega", |p| &p.omega, |p| &mut p.omega),
    ("sound_speed", |p| &p.sound_speed, |p| &mut p.sound_speed),
    (
        "volume_fraction",
        |p| &p.volume_fraction,
        |p| &mut p.volume_fraction,
    ),
    ("dt_wanted", |p| &p.dt_wanted, |p| &mut p.dt_wanted),
    ("grain_size", |p| &p.grain_size, |p| &mut p.grain_size),
    (
        "grain_density",
        |p| &p.grain_density,
        |p| &mut p.grain_density,
    ),
    (
        "stopping_time",
        |p| &p.stopping_time,
        |p| &mut p.stopping_time,
    ),
    ("reynolds", |p| &p.reynolds, |p| &mut p.reynolds),
    ("garaud_mu", |p| &p.garaud_mu, |p| &mut p.garaud_mu),
];

fn flat(v: &[Vec3]) -> Vec<f64> {
    v.iter().flat_map(|a| [a[0], a[1], a[2]]).collect()
}

fn unflat(v: &[f64]) -> Vec<Vec3> {
    v.chunks_exact(3)
        .map(|c| Vec3::new(c[0], c[1], c[2]))
        .collect()
}

fn write_file(path: &Path, sim: &Simulation, exp: &Experiment) -> hdf5::Result<()> {
    let f = hdf5::File::create(path)?;
    let g = f.create_group("Checkpoint")?;
    let p = &sim.particles;
    for (name, get, _) in VEC3_FIELDS {
        g.new_dataset_builder()
            .with_data(&flat(get(p)))
            .create(*name)?;
    }
    for (name, get, _) in F64_FIELDS {
        g.new_dataset_builder()
            .with_data(get(p).as_slice())
            .create(*name)?;
    }
    g.new_dataset_builder()
        .with_data(&p.drag_regime)
        .create("drag_regime")?;
    g.new_dataset_builder()
        .with_data(&flat(&sim.vel_pred))
        .create("vel_pred")?;
    let phase: Vec<u8> = p.phase.iter().map(|ph| ph.code()).collect();
    g.new_dataset_builder().with_data(&phase).create("phase")?;
    g.new_dataset_builder().with_data(&p.id).create("id")?;
    let dp = &sim.drag_pairs;
    let start: Vec<u64> = dp.start.iter().map(|&s| s as u64).collect();
    g.new_dataset_builder()
        .with_data(&start)
        .create("pair_start")?;
    let gas: Vec<u32> = dp.pairs.iter().map(|q| q.gas).collect();
    g.new_dataset_builder().with_data(&gas).create("pair_gas")?;
    let r: Vec<Vec3> = dp.pairs.iter().map(|q| q.r).collect();
    g.new_dataset_builder()
        .with_data(&flat(&r))
        .create("pair_r")?;
    let s: Vec<f64> = dp.pairs.iter().map(|q| q.s).collect();
    g.new_dataset_builder().with_data(&s).create("pair_s")?;
    // the last: the block integrator's tree-degradation baseline
    let scalars = [
        sim.time,
        sim.dt_next,
        dp.max_rate,
        dp.min_grain_size_cm,
        sim.stats.candidates_per_entry,
    ];
    g.new_dataset_builder()
        .with_data(&scalars)
        .create("scalars")?;
    g.new_dataset_builder()
        .with_data(&[sim.step])
        .create("step")?;
    if let Some(st) = sim.star {
        let v = [
            st.pos[0],
            st.pos[1],
            st.pos[2],
            st.vel[0],
            st.vel[1],
            st.vel[2],
            st.mass,
            st.accretion_radius,
            if st.fixed { 1.0 } else { 0.0 },
            st.accreted.mass,
            st.accreted.momentum[0],
            st.accreted.momentum[1],
            st.accreted.momentum[2],
            st.accreted.spin[0],
            st.accreted.spin[1],
            st.accreted.spin[2],
        ];
        g.new_dataset_builder().with_data(&v).create("star")?;
        g.new_dataset_builder()
            .with_data(&[st.accreted.count])
            .create("star_accreted_count")?;
    }
    let cfg: VarLenUnicode = exp
        .to_yaml()
        .parse()
        .map_err(|e: hdf5::types::StringError| hdf5::Error::from(e.to_string().as_str()))?;
    g.new_attr::<VarLenUnicode>()
        .create("Config")?
        .write_scalar(&cfg)?;
    f.close()
}

/// Write a checkpoint of `sim` atomically.
pub fn write(path: &Path, sim: &Simulation, exp: &Experiment) -> Result<(), String> {
    atomic::write_with(path, |tmp| write_file(tmp, sim, exp))
}

fn read_file(path: &Path, sim: &mut Simulation, exp: &Experiment) -> Result<(), String> {
    let h = |e: hdf5::Error| e.to_string();
    let f = hdf5::File::open(path).map_err(h)?;
    let g = f.group("Checkpoint").map_err(h)?;
    let cfg: VarLenUnicode = g.attr("Config").and_then(|a| a.read_scalar()).map_err(h)?;
    if cfg.as_str() != exp.to_yaml() {
        return Err(
            "the checkpoint was written with a different config; refusing to resume".into(),
        );
    }
    let mut p = Particles::default();
    for (name, _, set) in VEC3_FIELDS {
        let v: Vec<f64> = g.dataset(name).and_then(|d| d.read_raw()).map_err(h)?;
        *set(&mut p) = unflat(&v);
    }
    for (name, _, set) in F64_FIELDS {
        *set(&mut p) = g.dataset(name).and_then(|d| d.read_raw()).map_err(h)?;
    }
    p.drag_regime = g
        .dataset("drag_regime")
        .and_then(|d| d.read_raw())
        .map_err(h)?;
    let phase: Vec<u8> = g.dataset("phase").and_then(|d| d.read_raw()).map_err(h)?;
    p.phase = phase
        .iter()
        .map(|&c| if c == 0 { Phase::Gas } else { Phase::Dust })
        .collect();
    let ids: Vec<u64> = g.dataset("id").and_then(|d| d.read_raw()).map_err(h)?;
    if ids.len() != p.pos.len() {
        return Err("inconsistent array lengths".into());
    }
    p.set_ids(ids);
    let start: Vec<u64> = g
        .dataset("pair_start")
        .and_then(|d| d.read_raw())
        .map_err(h)?;
    let gas: Vec<u32> = g
        .dataset("pair_gas")
        .and_then(|d| d.read_raw())
        .map_err(h)?;
    let r: Vec<f64> = g.dataset("pair_r").and_then(|d| d.read_raw()).map_err(h)?;
    let s: Vec<f64> = g.dataset("pair_s").and_then(|d| d.read_raw()).map_err(h)?;
    let sc: Vec<f64> = g.dataset("scalars").and_then(|d| d.read_raw()).map_err(h)?;
    if sc.len() != 5 {
        return Err(format!(
            "{} scalars where this version writes 5: a checkpoint of an older dustsph; rerun without --resume",
            sc.len()
        ));
    }
    let step: Vec<u64> = g.dataset("step").and_then(|d| d.read_raw()).map_err(h)?;
    let pairs = DragPairs {
        start: start.iter().map(|&x| x as usize).collect(),
        pairs: gas
            .iter()
            .zip(unflat(&r))
            .zip(&s)
            .map(|((&gas, r), &s)| DragPair { gas, r, s })
            .collect(),
        max_rate: sc[2],
        min_grain_size_cm: sc[3],
    };
    let n = p.pos.len();
    let lens = [
        p.vel.len(),
        p.mass.len(),
        p.phase.len(),
        p.id.len(),
        p.drag_regime.len(),
    ];
    if lens.iter().any(|&l| l != n) || (!pairs.start.is_empty() && pairs.start.len() != n + 1) {
        return Err("inconsistent array lengths".into());
    }
    if let Ok(d) = g.dataset("star") {
        let v: Vec<f64> = d.read_raw().map_err(h)?;
        let count: Vec<u64> = g
            .dataset("star_accreted_count")
            .and_then(|d| d.read_raw())
            .map_err(h)?;
        sim.star = Some(Star {
            pos: Vec3::new(v[0], v[1], v[2]),
            vel: Vec3::new(v[3], v[4], v[5]),
            mass: v[6],
            accretion_radius: v[7],
            fixed: v[8] != 0.0,
            accreted: AccretionAccount {
                count: count[0],
                mass: v[9],
                momentum: Vec3::new(v[10], v[11], v[12]),
                spin: Vec3::new(v[13], v[14], v[15]),
            },
        });
    }
    sim.time = sc[0];
    sim.dt_next = sc[1];
    sim.stats.candidates_per_entry = sc[4];
    sim.step = step[0];
    let vel_pred: Vec<f64> = g
        .dataset("vel_pred")
        .and_then(|d| d.read_raw())
        .map_err(|_| {
            "no vel_pred: a checkpoint of an older dustsph; rerun without --resume".to_string()
        })?;
    let vel_pred = unflat(&vel_pred);
    if vel_pred.len() != n {
        return Err("inconsistent array lengths".into());
    }
    sim.restore(p, pairs, Some(vel_pred));
    Ok(())
}

/// Restore `sim` (built from the same experiment) from a checkpoint.
pub fn read(path: &Path, sim: &mut Simulation, exp: &Experiment) -> Result<(), String> {
    read_file(path, sim, exp).map_err(|e| format!("{}: {e}", path.display()))
}
