//! Checkpoints: the complete state of a run, so that a run killed at any
//! moment resumes from its last checkpoint and ends bitwise identical to the
//! uninterrupted run.
//!
//! Everything the next step reads is stored as it is in memory (engine
//! order, every per-particle field, the predicted velocities of the last
//! force evaluation, the drag pair list, the star, time, step and the next
//! timestep), so a resume recomputes nothing. The resolved
//! config is stored too; a resume with a different config is refused.
//! Written atomically (temporary file, fsync, rename), with its SHA-256 in
//! a sidecar, keeping the checkpoint it replaces as `<stem>.prev.h5`: a
//! resume verifies the digest and falls back to the previous checkpoint
//! where the latest is corrupted or cut short, and is refused with what to
//! do where neither is intact (issue 32).
//!
//! A checkpoint taken inside a block cycle (between two ticks, see
//! [`crate::simulation::Observer::mid_cycle`]) holds the cycle too, in the
//! group `Checkpoint/Cycle`: every particle's step (start and end tick, bin,
//! opening drag time, the finer pairs' acceleration), the cycle's clock
//! (length, levels, tick, ticks done, the degradation baseline, the
//! particle count at the opening) and the k-d tree's structure (the tree is
//! refitted between rebuilds, and a rebuild from the same positions would
//! order the particles differently). Its `scalars` then has 7 entries, so
//! that a dustsph older than the format (which reads 5 and knows no cycle)
//! refuses it instead of resuming from an unsynchronised state as if it
//! were synchronised. The format number is the attribute `FormatVersion`
//! (absent: 1, the synchronised checkpoints of before, still read).

use super::{atomic, checksum};
use crate::config::Experiment;
use crate::neighbours::TreeStructure;
use crate::particles::{Particles, Phase, Vec3};
use crate::simulation::drag_step::{DragPair, DragPairs};
use crate::simulation::{AccretionAccount, BlockState, CycleState, Simulation, Star};
use hdf5::types::VarLenUnicode;
use std::path::{Path, PathBuf};

type V3Get = fn(&Particles) -> &Vec<Vec3>;
type V3Set = fn(&mut Particles) -> &mut Vec<Vec3>;
type FGet = fn(&Particles) -> &Vec<f64>;
type FSet = fn(&mut Particles) -> &mut Vec<f64>;

const VEC3_FIELDS: &[(&str, V3Get, V3Set)] = &[
    ("pos", |p| &p.pos, |p| &mut p.pos),
    ("vel", |p| &p.vel, |p| &mut p.vel),
    ("acc_hydro", |p| &p.acc_hydro, |p| &mut p.acc_hydro),
    ("acc_ext", |p| &p.acc_ext, |p| &mut p.acc_ext),
    ("drag_close", |p| &p.drag_close, |p| &mut p.drag_close),
    ("drag_target", |p| &p.drag_target, |p| &mut p.drag_target),
    ("drag_gas_acc", |p| &p.drag_gas_acc, |p| &mut p.drag_gas_acc),
    ("acc_drag", |p| &p.acc_drag, |p| &mut p.acc_drag),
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
    ("drag_dt", |p| &p.drag_dt, |p| &mut p.drag_dt),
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

/// The format this version writes (and the newest it reads). Format 5
/// adds the realised drag (`acc_drag`, `drag_dt`); format 6 the integrated
/// drag's open target and realised gas acceleration (`drag_target`,
/// `drag_gas_acc`).
const FORMAT_VERSION: u32 = 6;

/// Entries of `scalars` between cycles, and inside one (the cycle's length
/// and degradation baseline appended).
const SCALARS_SYNC: usize = 5;
const SCALARS_IN_CYCLE: usize = 7;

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
    let w: Vec<f64> = dp.pairs.iter().map(|q| q.w).collect();
    g.new_dataset_builder().with_data(&w).create("pair_w")?;
    // the parcel scheme's per-grain rate and eps (written only with it)
    if !dp.parcel.is_empty() {
        let pc: Vec<f64> = dp.parcel.iter().flat_map(|&(a, b)| [a, b]).collect();
        g.new_dataset_builder()
            .with_data(&pc)
            .create("pair_parcel")?;
    }
    // the last: the candidates per list entry of the last density pass
    // (the block integrator's tree-degradation test reads it)
    let mut scalars = vec![
        sim.time,
        sim.dt_next,
        dp.max_rate,
        dp.min_grain_size_cm,
        sim.stats.candidates_per_entry,
    ];
    let cycle = sim.cycle_state();
    if let Some((b, tree)) = &cycle {
        let c = b.cycle.expect("an open cycle");
        scalars.extend([c.t_cycle, c.baseline]);
        write_cycle(&g.create_group("Cycle")?, b, &c, tree.as_ref())?;
    }
    debug_assert!([SCALARS_SYNC, SCALARS_IN_CYCLE].contains(&scalars.len()));
    g.new_dataset_builder()
        .with_data(&scalars)
        .create("scalars")?;
    g.new_attr::<u32>()
        .create("FormatVersion")?
        .write_scalar(&FORMAT_VERSION)?;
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
            st.test_accreted.mass,
            st.test_accreted.momentum[0],
            st.test_accreted.momentum[1],
            st.test_accreted.momentum[2],
            st.test_accreted.spin[0],
            st.test_accreted.spin[1],
            st.test_accreted.spin[2],
        ];
        g.new_dataset_builder().with_data(&v).create("star")?;
        g.new_dataset_builder()
            .with_data(&[st.accreted.count, st.test_accreted.count])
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

/// The open cycle's state (the clock's reals are in `scalars`).
fn write_cycle(
    g: &hdf5::Group,
    b: &BlockState,
    c: &CycleState,
    tree: Option<&TreeStructure>,
) -> hdf5::Result<()> {
    let clock = [c.levels as u64, c.tick, c.ticks_done, c.n_open];
    g.new_dataset_builder().with_data(&clock).create("clock")?;
    g.new_dataset_builder().with_data(&b.t0).create("t0")?;
    g.new_dataset_builder().with_data(&b.end).create("end")?;
    g.new_dataset_builder().with_data(&b.bin).create("bin")?;
    g.new_dataset_builder()
        .with_data(&b.drag_open)
        .create("drag_open")?;
    g.new_dataset_builder()
        .with_data(&flat(&b.acc_fine))
        .create("acc_fine")?;
    if let Some(t) = tree {
        let nodes: Vec<u32> = t.nodes.iter().flatten().copied().collect();
        g.new_dataset_builder()
            .with_data(&nodes)
            .create("tree_nodes")?;
        g.new_dataset_builder()
            .with_data(&t.order)
            .create("tree_order")?;
    }
    Ok(())
}

/// The open cycle of a checkpoint taken inside one; `reals`: the cycle's
/// length and degradation baseline.
fn read_cycle(
    g: &hdf5::Group,
    reals: [f64; 2],
) -> Result<(BlockState, Option<TreeStructure>), String> {
    let h = |e: hdf5::Error| format!("the block cycle: {e}");
    let clock: Vec<u64> = g.dataset("clock").and_then(|d| d.read_raw()).map_err(h)?;
    let [levels, tick, ticks_done, n_open] = clock[..] else {
        return Err("the block cycle: a clock of the wrong length".into());
    };
    let levels = u8::try_from(levels).map_err(|_| "the block cycle: bad levels".to_string())?;
    let acc_fine: Vec<f64> = g
        .dataset("acc_fine")
        .and_then(|d| d.read_raw())
        .map_err(h)?;
    let block = BlockState {
        cycle: Some(CycleState {
            t_cycle: reals[0],
            levels,
            tick,
            ticks_done,
            baseline: reals[1],
            n_open,
        }),
        t0: g.dataset("t0").and_then(|d| d.read_raw()).map_err(h)?,
        end: g.dataset("end").and_then(|d| d.read_raw()).map_err(h)?,
        bin: g.dataset("bin").and_then(|d| d.read_raw()).map_err(h)?,
        drag_open: g
            .dataset("drag_open")
            .and_then(|d| d.read_raw())
            .map_err(h)?,
        acc_fine: unflat(&acc_fine),
    };
    let tree = match g.dataset("tree_nodes") {
        Ok(d) => {
            let nodes: Vec<u32> = d.read_raw().map_err(h)?;
            if !nodes.len().is_multiple_of(4) {
                return Err("the block cycle: a tree of the wrong shape".into());
            }
            let order: Vec<u32> = g
                .dataset("tree_order")
                .and_then(|d| d.read_raw())
                .map_err(h)?;
            Some(TreeStructure {
                nodes: nodes
                    .chunks_exact(4)
                    .map(|c| [c[0], c[1], c[2], c[3]])
                    .collect(),
                order,
            })
        }
        Err(_) => None,
    };
    Ok((block, tree))
}

/// The previous checkpoint kept beside `path`: `<stem>.prev.h5`.
pub fn previous(path: &Path) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!("{stem}.prev.h5"))
}

/// Whether a checkpoint to resume from is there: `path` or the previous
/// one kept beside it.
pub fn exists(path: &Path) -> bool {
    path.exists() || previous(path).exists()
}

/// Remove the checkpoint at `path`, the previous one and their sidecars
/// (a finished run needs none).
pub fn remove(path: &Path) {
    for p in [path.to_path_buf(), previous(path)] {
        let _ = std::fs::remove_file(checksum::sidecar(&p));
        let _ = std::fs::remove_file(&p);
    }
}

/// Write a checkpoint of `sim` atomically, with its SHA-256 in a sidecar
/// (`checkpoint.h5.sha256`), keeping the one it replaces as
/// [`previous`] with its sidecar. At every moment `path` holds a whole
/// checkpoint, old or new; where a crash leaves `path` and its sidecar
/// disagreeing, [`read`] falls back to the previous one.
pub fn write(path: &Path, sim: &Simulation, exp: &Experiment) -> Result<(), String> {
    let tmp = atomic::temp_path(path);
    let sealed = write_file(&tmp, sim, exp)
        .map_err(|e| e.to_string())
        .and_then(|_| {
            if let Ok(fh) = std::fs::File::open(&tmp) {
                let _ = fh.sync_all();
            }
            checksum::sha256_file(&tmp)
        });
    let sha = match sealed {
        Ok(sha) => sha,
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            return Err(e);
        }
    };
    // the checkpoint being replaced becomes the previous one, if intact:
    // a hard link renamed into place (a copy where links are refused)
    if path.exists() && matches!(checksum::verify(path), Ok(checksum::Verified::Intact)) {
        let prev = previous(path);
        let prev_tmp = atomic::temp_path(&prev);
        let linked = std::fs::hard_link(path, &prev_tmp)
            .or_else(|_| std::fs::copy(path, &prev_tmp).map(|_| ()));
        if linked.is_ok() && std::fs::rename(&prev_tmp, &prev).is_ok() {
            if let Ok(Some(old)) = checksum::recorded(path) {
                checksum::write_sidecar(&prev, &old)?;
            }
        } else {
            let _ = std::fs::remove_file(&prev_tmp);
        }
    }
    std::fs::rename(&tmp, path)
        .map_err(|e| format!("rename {} -> {}: {e}", tmp.display(), path.display()))?;
    checksum::write_sidecar(path, &sha)
}

fn read_file(path: &Path, sim: &mut Simulation, exp: &Experiment) -> Result<(), String> {
    let h = |e: hdf5::Error| e.to_string();
    let f = hdf5::File::open(path).map_err(h)?;
    let g = f.group("Checkpoint").map_err(h)?;
    // absent: written before the attribute existed (format 1, always
    // between cycles)
    let version = g
        .attr("FormatVersion")
        .and_then(|a| a.read_scalar::<u32>())
        .unwrap_or(1);
    if version > FORMAT_VERSION {
        return Err(format!(
            "checkpoint format {version}, written by a newer dustsph (this one reads up to {FORMAT_VERSION}); refusing to resume"
        ));
    }
    let cfg: VarLenUnicode = g.attr("Config").and_then(|a| a.read_scalar()).map_err(h)?;
    if cfg.as_str() != exp.to_yaml() {
        return Err(
            "the checkpoint was written with a different config; refusing to resume".into(),
        );
    }
    let mut p = Particles::default();
    for (name, _, set) in VEC3_FIELDS {
        if *name == "drag_close" && version < 3 {
            // format 2 had only the operator-split drag: nothing was due
            continue;
        }
        if (*name == "drag_target" || *name == "drag_gas_acc") && version < 6 {
            // before format 6 the closing was not corrected
            continue;
        }
        if *name == "acc_drag" && version < 5 {
            // before format 5 the realised drag was not kept
            continue;
        }
        let v: Vec<f64> = g.dataset(name).and_then(|d| d.read_raw()).map_err(h)?;
        *set(&mut p) = unflat(&v);
    }
    if version < 3 {
        p.drag_close = vec![Vec3::zeros(); p.pos.len()];
    }
    if version < 5 {
        p.acc_drag = vec![Vec3::zeros(); p.pos.len()];
    }
    if version < 6 {
        p.drag_target = vec![Vec3::repeat(f64::NAN); p.pos.len()];
        p.drag_gas_acc = vec![Vec3::repeat(f64::NAN); p.pos.len()];
    }
    for (name, _, set) in F64_FIELDS {
        if *name == "drag_dt" && version < 5 {
            p.drag_dt = vec![0.0; p.pos.len()];
            continue;
        }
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
    // format 2 had no pair weights (only the operator-split drag read pairs)
    let w: Vec<f64> = if version >= 3 {
        g.dataset("pair_w").and_then(|d| d.read_raw()).map_err(h)?
    } else {
        vec![0.0; s.len()]
    };
    if w.len() != s.len() {
        return Err("inconsistent pair array lengths".into());
    }
    let sc: Vec<f64> = g.dataset("scalars").and_then(|d| d.read_raw()).map_err(h)?;
    let cycle_group = g.group("Cycle").ok();
    let in_cycle = match (sc.len(), &cycle_group) {
        (SCALARS_SYNC, None) => false,
        (SCALARS_IN_CYCLE, Some(_)) if version >= 2 => true,
        (SCALARS_SYNC | SCALARS_IN_CYCLE, _) => {
            return Err(
                "a block cycle's scalars and state do not match: a damaged checkpoint; rerun without --resume"
                    .into(),
            )
        }
        (k, _) => {
            return Err(format!(
                "{k} scalars where this version writes {SCALARS_SYNC} or {SCALARS_IN_CYCLE}: a checkpoint of an older dustsph; rerun without --resume"
            ))
        }
    };
    let cycle = match (in_cycle, cycle_group) {
        (true, Some(cg)) => Some(read_cycle(&cg, [sc[5], sc[6]])?),
        _ => None,
    };
    let step: Vec<u64> = g.dataset("step").and_then(|d| d.read_raw()).map_err(h)?;
    let parcel: Vec<(f64, f64)> = match g.dataset("pair_parcel") {
        Ok(d) => {
            let v: Vec<f64> = d.read_raw().map_err(h)?;
            v.chunks_exact(2).map(|c| (c[0], c[1])).collect()
        }
        Err(_) => Vec::new(),
    };
    let mut pairs = DragPairs {
        start: start.iter().map(|&x| x as usize).collect(),
        pairs: gas
            .iter()
            .zip(unflat(&r))
            .zip(&s)
            .zip(&w)
            .map(|(((&gas, r), &s), &w)| DragPair { gas, r, s, w })
            .collect(),
        max_rate: sc[2],
        min_grain_size_cm: sc[3],
        parcel,
        gas_start: Vec::new(),
        gas_pairs: Vec::new(),
    };
    if !pairs.parcel.is_empty() {
        if pairs.parcel.len() != pairs.start.len().saturating_sub(1) {
            return Err("inconsistent pair array lengths".into());
        }
        pairs.build_gas_side(pairs.parcel.len());
    }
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
            // format 4 adds what passive dust carried to the star
            test_accreted: if v.len() >= 23 && count.len() >= 2 {
                AccretionAccount {
                    count: count[1],
                    mass: v[16],
                    momentum: Vec3::new(v[17], v[18], v[19]),
                    spin: Vec3::new(v[20], v[21], v[22]),
                }
            } else {
                AccretionAccount::default()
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
    if let Some((block, tree)) = cycle {
        sim.restore_cycle(block, tree)
            .map_err(|e| format!("{e}; refusing to resume"))?;
    }
    Ok(())
}

/// Restore `sim` (built from the same experiment) from the checkpoint at
/// `path`, verified against its sidecar; where it is corrupted, cut short
/// or missing, from the previous one kept beside it (see [`write`]).
/// Returns the file it resumed from. Where neither is intact, the error
/// says what was found and how to go on.
pub fn read(path: &Path, sim: &mut Simulation, exp: &Experiment) -> Result<PathBuf, String> {
    let mut found = Vec::new();
    for p in [path.to_path_buf(), previous(path)] {
        if !p.exists() {
            found.push(format!("{}: missing", p.display()));
            continue;
        }
        // a corrupted file is never opened, so `sim` is left as built
        if let Err(e) = checksum::verify(&p) {
            found.push(e);
            continue;
        }
        match read_file(&p, sim, exp) {
            Ok(()) => return Ok(p),
            // written by another dustsph or another config: the previous
            // checkpoint was too, and nothing is corrupted
            Err(e) if e.contains("refusing to resume") => {
                return Err(format!("{}: {e}", p.display()))
            }
            Err(e) => found.push(format!("{}: unreadable: {e}", p.display())),
        }
    }
    let dir = path
        .parent()
        .map(|d| d.display().to_string())
        .unwrap_or_else(|| ".".into());
    Err(format!(
        "no intact checkpoint to resume from:\n  {}\nTo restart the run from its beginning, remove its checkpoints (rm {dir}/{}*) and run the same command again; what it wrote before (its initial snapshot and outputs) is rewritten",
        found.join("\n  "),
        path.file_stem().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(),
    ))
}
