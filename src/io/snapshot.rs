//! HDF5 snapshots in the GADGET/SWIFT layout, readable by h5py, yt and
//! pynbody.
//!
//! - `/Header` attributes: `Time`, `NumPart_ThisFile`, `NumPart_Total`,
//!   `NumPart_Total_HighWord`, `MassTable`, `BoxSize`, `NumFilesPerSnapshot`,
//!   `Redshift`, `Omega0`, `OmegaLambda`, `HubbleParam`, `Flag_*`.
//! - `/Units`: the code units in cgs, under SWIFT's names (`Unit length in
//!   cgs (U_L)`, ...) and GADGET's (`UnitLength_in_cm`, `UnitMass_in_g`,
//!   `UnitVelocity_in_cm_per_s`, `UnitTime_in_s`, which pynbody reads).
//! - `/PartType0` gas, `/PartType3` dust: one dataset per [`SCHEMA`] row,
//!   each with `Unit`, `CGSConversionFactor` and `Description` attributes.
//! - `/PartType4`: the central star as one particle (GADGET's star type:
//!   `Coordinates`, `Velocities`, `Masses`, `ParticleIDs` = [`STAR_ID`]), so
//!   that yt and pynbody list it beside the gas and dust; `/Star` stays the
//!   complete record and the one [`read`] uses.
//!
//! `SmoothingLength` is h, with the cubic spline's support at 2h (the
//! convention of Monaghan and Phantom). GADGET's readers, yt's included,
//! take the stored value as the support radius: give them 2h.
//! - `/Provenance`: the resolved config, git commit and dirty flag, crate
//!   version, seed, command line and thread count.
//! - `/Star`: the central star and what it accreted.
//!
//! Files are written to a temporary name and renamed into place.

use super::schema::{Column, SCHEMA};
use super::{atomic, checksum};
use crate::config::Experiment;
use crate::particles::Phase;
use crate::simulation::Simulation;
use crate::units;
use hdf5::types::VarLenUnicode;
use std::path::Path;

/// Where and how a snapshot was made.
#[derive(Debug, Clone, Default)]
pub struct Provenance {
    /// The command line.
    pub command_line: String,
}

impl Provenance {
    /// Provenance of the current process.
    pub fn current() -> Self {
        Provenance {
            command_line: std::env::args().collect::<Vec<_>>().join(" "),
        }
    }
}

/// `ParticleIDs` of the star in `/PartType4`: no gas or dust particle has it.
pub const STAR_ID: u64 = u64::MAX;

/// GADGET part type of the star.
pub const STAR_PART_TYPE: usize = 4;

/// GADGET part type of a phase.
pub fn part_type(phase: Phase) -> usize {
    match phase {
        Phase::Gas => 0,
        Phase::Dust => 3,
    }
}

fn vstr(s: &str) -> hdf5::Result<VarLenUnicode> {
    s.parse::<VarLenUnicode>()
        .map_err(|e| hdf5::Error::from(e.to_string().as_str()))
}

fn attr_str(loc: &hdf5::Location, name: &str, value: &str) -> hdf5::Result<()> {
    loc.new_attr::<VarLenUnicode>()
        .create(name)?
        .write_scalar(&vstr(value)?)
}

fn attr_f64(loc: &hdf5::Location, name: &str, value: f64) -> hdf5::Result<()> {
    loc.new_attr::<f64>().create(name)?.write_scalar(&value)
}

fn attr_arr<T: hdf5::H5Type + Copy>(
    loc: &hdf5::Location,
    name: &str,
    value: &[T],
) -> hdf5::Result<()> {
    loc.new_attr_builder()
        .with_data(value)
        .create(name)
        .map(|_| ())
}

fn write_file(
    path: &Path,
    sim: &Simulation,
    exp: &Experiment,
    prov: &Provenance,
) -> hdf5::Result<()> {
    let f = hdf5::File::create(path)?;
    let state = State {
        particles: &sim.particles,
        star: sim.star.as_ref(),
        time: sim.time,
        domain: sim.domain,
    };
    write_state(&f, &state, None)?;
    let pg = f.create_group("Provenance")?;
    attr_str(&pg, "Config", &exp.to_yaml())?;
    attr_str(&pg, "GitCommit", env!("DUSTSPH_GIT_COMMIT"))?;
    attr_str(&pg, "GitDirty", env!("DUSTSPH_GIT_DIRTY"))?;
    attr_str(&pg, "CrateVersion", env!("CARGO_PKG_VERSION"))?;
    pg.new_attr::<u64>()
        .create("Seed")?
        .write_scalar(&exp.seed)?;
    attr_str(&pg, "CommandLine", &prov.command_line)?;
    pg.new_attr::<u64>()
        .create("Threads")?
        .write_scalar(&(rayon::current_num_threads() as u64))?;
    pg.new_attr::<u64>()
        .create("Step")?
        .write_scalar(&sim.step)?;
    f.close()?;
    Ok(())
}

/// What a snapshot holds besides its provenance.
struct State<'a> {
    particles: &'a crate::particles::Particles,
    star: Option<&'a crate::simulation::Star>,
    time: f64,
    domain: crate::domain::Domain,
}

/// The header, units, particle groups and star of a snapshot; with
/// `only`, just those fields of the schema, compressed (shuffle + deflate).
fn write_state(f: &hdf5::File, st: &State, only: Option<&[&str]>) -> hdf5::Result<()> {
    let p = st.particles;
    let mut counts = [0u32; 6];
    let mut idx: [Vec<usize>; 6] = Default::default();
    for i in 0..p.len() {
        let t = part_type(p.phase[i]);
        counts[t] += 1;
        idx[t].push(i);
    }
    if st.star.is_some() {
        counts[STAR_PART_TYPE] = 1;
    }
    let header = f.create_group("Header")?;
    attr_f64(&header, "Time", st.time)?;
    attr_arr(&header, "NumPart_ThisFile", &counts)?;
    attr_arr(&header, "NumPart_Total", &counts)?;
    attr_arr(&header, "NumPart_Total_HighWord", &[0u32; 6])?;
    attr_arr(&header, "MassTable", &[0.0f64; 6])?;
    let boxsize: Vec<f64> = (0..3)
        .map(|d| {
            if st.domain.periodic[d] {
                st.domain.length(d)
            } else {
                0.0
            }
        })
        .collect();
    attr_arr(&header, "BoxSize", &boxsize)?;
    header
        .new_attr::<i32>()
        .create("NumFilesPerSnapshot")?
        .write_scalar(&1)?;
    header
        .new_attr::<i32>()
        .create("Dimension")?
        .write_scalar(&3)?;
    for (k, v) in [
        ("Redshift", 0.0),
        ("Omega0", 0.0),
        ("OmegaLambda", 0.0),
        ("HubbleParam", 1.0),
    ] {
        attr_f64(&header, k, v)?;
    }
    for k in [
        "Flag_Sfr",
        "Flag_Cooling",
        "Flag_Feedback",
        "Flag_StellarAge",
        "Flag_Metals",
        "Flag_DoublePrecision",
    ] {
        let v: i32 = if k == "Flag_DoublePrecision" { 1 } else { 0 };
        header.new_attr::<i32>().create(k)?.write_scalar(&v)?;
    }
    // a fixed-length byte string, as GADGET and SWIFT write it: yt's
    // GADGET frontend decodes this attribute as bytes
    let code = hdf5::types::FixedAscii::<16>::from_ascii("dustsph")
        .map_err(|e| hdf5::Error::from(e.to_string().as_str()))?;
    header
        .new_attr::<hdf5::types::FixedAscii<16>>()
        .create("Code")?
        .write_scalar(&code)?;

    let u = f.create_group("Units")?;
    attr_f64(&u, "Unit length in cgs (U_L)", units::LENGTH_CM)?;
    attr_f64(&u, "Unit mass in cgs (U_M)", units::MASS_G)?;
    attr_f64(&u, "Unit time in cgs (U_t)", units::time_s())?;
    attr_f64(&u, "Unit current in cgs (U_I)", 1.0)?;
    attr_f64(&u, "Unit temperature in cgs (U_T)", 1.0)?;
    attr_f64(&u, "UnitLength_in_cm", units::LENGTH_CM)?;
    attr_f64(&u, "UnitMass_in_g", units::MASS_G)?;
    attr_f64(&u, "UnitVelocity_in_cm_per_s", units::velocity_cm_s())?;
    attr_f64(&u, "UnitTime_in_s", units::time_s())?;

    for t in [0usize, 3] {
        if counts[t] == 0 {
            continue;
        }
        let g = f.create_group(&format!("PartType{t}"))?;
        for field in SCHEMA {
            if only.is_some_and(|o| !o.contains(&field.name)) {
                continue;
            }
            // a shipped initial condition (`only`) is compressed
            let packed = only.is_some();
            macro_rules! create {
                ($data:expr) => {{
                    let b = g.new_dataset_builder().with_data($data);
                    if packed {
                        b.shuffle().deflate(9).create(field.name)?
                    } else {
                        b.create(field.name)?
                    }
                }};
            }
            let ds = match (field.extract)(p, &idx[t]) {
                Column::F64(v) => create!(&v),
                Column::U64(v) => create!(&v),
                Column::Vec3(v) => {
                    let flat: Vec<f64> = v.iter().flat_map(|a| a.iter().copied()).collect();
                    let arr = ndarray::Array2::from_shape_vec((v.len(), 3), flat)
                        .map_err(|e| hdf5::Error::from(e.to_string().as_str()))?;
                    create!(&arr)
                }
            };
            describe(&ds, field.unit, (field.cgs)(), field.description)?;
        }
    }

    if let Some(s) = st.star {
        write_star_particle(f, s)?;
        let g = f.create_group("Star")?;
        attr_arr(&g, "Position", s.pos.as_slice())?;
        attr_arr(&g, "Velocity", s.vel.as_slice())?;
        attr_f64(&g, "Mass", s.mass)?;
        attr_f64(&g, "AccretionRadius", s.accretion_radius)?;
        attr_f64(&g, "AccretedMass", s.accreted.mass)?;
        g.new_attr::<u64>()
            .create("AccretedCount")?
            .write_scalar(&s.accreted.count)?;
        attr_arr(&g, "AccretedMomentum", s.accreted.momentum.as_slice())?;
        attr_arr(&g, "AccretedSpin", s.accreted.spin.as_slice())?;
        // passive dust (test particles): what reached the accretion radius,
        // recorded and not added to the star
        let t = &s.test_accreted;
        attr_f64(&g, "TestParticlesAccretedMass", t.mass)?;
        g.new_attr::<u64>()
            .create("TestParticlesAccretedCount")?
            .write_scalar(&t.count)?;
        attr_arr(&g, "TestParticlesAccretedMomentum", t.momentum.as_slice())?;
    }
    Ok(())
}

/// The fields [`read`] takes from a snapshot to start a run from it: all a
/// later stage needs of the stage before (a shipped relaxation holds only
/// these, [`write_initial_condition`]).
pub const READ_FIELDS: &[&str] = &[
    "Coordinates",
    "Velocities",
    "Masses",
    "SmoothingLength",
    "ParticleIDs",
    "GrainSize",
    "GrainDensity",
    "SoundSpeed",
];

/// Write, atomically and sealed with its SHA-256 sidecar, the initial
/// condition a later stage starts from: the snapshot `from` reduced to
/// [`READ_FIELDS`], compressed, with its provenance (the run's config,
/// commit, seed, ...) copied and `ReducedFrom` recording the SHA-256 of
/// `from`. [`read`] gives bitwise the particles and star it gives for
/// `from`. Returns the SHA-256 of the new file and of `from`.
pub fn write_initial_condition(from: &Path, to: &Path) -> Result<(String, String), String> {
    let loaded = read(from)?;
    let digest = checksum::sha256_file(from)?;
    let _ = std::fs::remove_file(checksum::sidecar(to));
    atomic::write_with(to, |tmp| -> hdf5::Result<()> {
        let src = hdf5::File::open(from)?;
        let f = hdf5::File::create(tmp)?;
        let state = State {
            particles: &loaded.particles,
            star: loaded.star.as_ref(),
            time: loaded.time,
            domain: loaded.domain,
        };
        write_state(&f, &state, Some(READ_FIELDS))?;
        let pg = f.create_group("Provenance")?;
        let sp = src.group("Provenance")?;
        for name in [
            "Config",
            "GitCommit",
            "GitDirty",
            "CrateVersion",
            "CommandLine",
        ] {
            attr_str(&pg, name, &read_str(&sp, name))?;
        }
        for name in ["Seed", "Threads", "Step"] {
            let v: u64 = sp.attr(name)?.read_scalar()?;
            pg.new_attr::<u64>().create(name)?.write_scalar(&v)?;
        }
        attr_str(&pg, "ReducedFrom", &format!("sha256:{digest}"))?;
        attr_str(&pg, "ReducedTo", &READ_FIELDS.join(" "))?;
        f.close()?;
        Ok(())
    })?;
    Ok((checksum::seal(to)?, digest))
}

/// A code unit in the EAGLE/GADGET notation that pynbody parses from a
/// dataset's `VarDescription` (`U_M U_L^-3 [g cm^-3]`: powers of the
/// `/Units` group's base units, then the cgs unit in brackets).
pub fn var_description(unit: &str) -> &'static str {
    match unit {
        "100 AU" => "U_L [cm]",
        "Msun" => "U_M [g]",
        "1000/(2 pi) yr" => "U_T [s]",
        "100 AU / (1000/(2 pi) yr)" => "U_V [cm s^-1]",
        "100 AU / (1000/(2 pi) yr)^2" => "U_V U_T^-1 [cm s^-2]",
        "Msun / (100 AU)^3" => "U_M U_L^-3 [g cm^-3]",
        "(100 AU)^-3" => "U_L^-3 [cm^-3]",
        "dimensionless" => "",
        other => panic!("the snapshot unit `{other}` has no VarDescription: add it"),
    }
}

/// A dataset's attributes: its unit (text and the factor to cgs; the
/// same as `VarDescription` for pynbody), what it is, and the cosmological scale exponents, zero (EAGLE's
/// `aexp-scale-exponent`, `h-scale-exponent`: pynbody reads them, and
/// without them assumes comoving h^-1 units because the header has
/// `HubbleParam`).
fn describe(ds: &hdf5::Dataset, unit: &str, cgs: f64, what: &str) -> hdf5::Result<()> {
    attr_str(ds, "Unit", unit)?;
    attr_str(ds, "VarDescription", var_description(unit))?;
    attr_f64(ds, "CGSConversionFactor", cgs)?;
    attr_str(ds, "Description", what)?;
    attr_f64(ds, "aexp-scale-exponent", 0.0)?;
    attr_f64(ds, "h-scale-exponent", 0.0)
}

/// The star as the one particle of `/PartType4`, with the units and
/// descriptions of the gas's datasets.
fn write_star_particle(f: &hdf5::File, s: &crate::simulation::Star) -> hdf5::Result<()> {
    let g = f.create_group(&format!("PartType{STAR_PART_TYPE}"))?;
    let row = |v: &crate::particles::Vec3| {
        ndarray::Array2::from_shape_vec((1, 3), v.iter().copied().collect()).expect("1 x 3")
    };
    let ds = g
        .new_dataset_builder()
        .with_data(&row(&s.pos))
        .create("Coordinates")?;
    describe(
        &ds,
        "100 AU",
        units::LENGTH_CM,
        "Position of the central star",
    )?;
    let ds = g
        .new_dataset_builder()
        .with_data(&row(&s.vel))
        .create("Velocities")?;
    describe(
        &ds,
        "100 AU / (1000/(2 pi) yr)",
        units::velocity_cm_s(),
        "Velocity of the central star",
    )?;
    let ds = g
        .new_dataset_builder()
        .with_data(&[s.mass])
        .create("Masses")?;
    describe(&ds, "Msun", units::MASS_G, "Mass of the central star")?;
    let ds = g
        .new_dataset_builder()
        .with_data(&[STAR_ID])
        .create("ParticleIDs")?;
    describe(
        &ds,
        "dimensionless",
        1.0,
        "The star's id (u64::MAX: no gas or dust particle has it)",
    )?;
    Ok(())
}

/// Write a snapshot atomically, with its SHA-256 in a sidecar
/// (`<file>.sha256`, [`super::checksum`]), which every read verifies.
pub fn write(
    path: &Path,
    sim: &Simulation,
    exp: &Experiment,
    prov: &Provenance,
) -> Result<(), String> {
    // a sidecar of the file being replaced no longer applies
    let _ = std::fs::remove_file(checksum::sidecar(path));
    atomic::write_with(path, |tmp| write_file(tmp, sim, exp, prov))?;
    checksum::seal(path).map(|_| ())
}

/// Verify a snapshot against its sidecar before it is read (one without a
/// sidecar, written before checksums were kept or copied without it, is
/// read as it is): a corrupted or cut-short snapshot is an error that says
/// how to go on.
pub fn verify(path: &Path) -> Result<(), String> {
    checksum::verify(path).map(|_| ()).map_err(|e| {
        format!(
            "{e}; not read. Restore the file, or remove its run's directory from the run cache and run again to recompute it"
        )
    })
}

fn read_str(loc: &hdf5::Location, name: &str) -> String {
    loc.attr(name)
        .and_then(|a| a.read_scalar::<VarLenUnicode>())
        .map(|s| s.as_str().to_string())
        .unwrap_or_else(|_| "?".into())
}

/// A human-readable summary of a snapshot.
pub fn inspect(path: &Path) -> Result<String, String> {
    verify(path)?;
    let go = || -> hdf5::Result<String> {
        let f = hdf5::File::open(path)?;
        let h = f.group("Header")?;
        let time: f64 = h.attr("Time")?.read_scalar()?;
        let counts: Vec<u32> = h.attr("NumPart_ThisFile")?.read_raw()?;
        let mut s = String::new();
        s += &format!("snapshot  {}\n", path.display());
        s += &format!(
            "time      {time:.6e} code units = {:.3} yr\n",
            units::code_to_years(time)
        );
        for (t, name) in [(0usize, "gas"), (3, "dust")] {
            if counts[t] == 0 {
                continue;
            }
            let g = f.group(&format!("PartType{t}"))?;
            let m: Vec<f64> = g.dataset("Masses")?.read_raw()?;
            let rho: Vec<f64> = g.dataset("Density")?.read_raw()?;
            let h: Vec<f64> = g.dataset("SmoothingLength")?.read_raw()?;
            let mm = |v: &[f64]| {
                v.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                        (a.min(x), b.max(x))
                    })
            };
            let (r0, r1) = mm(&rho);
            let (h0, h1) = mm(&h);
            s += &format!(
                "PartType{t} ({name}): {} particles, mass {:.6e} Msun, density [{r0:.3e}, {r1:.3e}], h [{h0:.3e}, {h1:.3e}]\n",
                counts[t],
                m.iter().sum::<f64>()
            );
            let names = g.member_names()?;
            s += &format!("  datasets: {}\n", names.join(", "));
        }
        if let Ok(st) = f.group("Star") {
            let m: f64 = st.attr("Mass")?.read_scalar()?;
            let am: f64 = st.attr("AccretedMass")?.read_scalar()?;
            s += &format!("star      mass {m:.6e} Msun, accreted {am:.6e} Msun\n");
        }
        let pg = f.group("Provenance")?;
        s += &format!(
            "provenance commit {} (dirty: {}), dustsph {}, threads {}\n  command: {}\n",
            read_str(&pg, "GitCommit"),
            read_str(&pg, "GitDirty"),
            read_str(&pg, "CrateVersion"),
            pg.attr("Threads")
                .and_then(|a| a.read_scalar::<u64>())
                .unwrap_or(0),
            read_str(&pg, "CommandLine")
        );
        Ok(s)
    };
    go().map_err(|e| format!("{}: {e}", path.display()))
}

/// What a snapshot holds to start a run from: particles, the domain, the
/// star and the time.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// Particles (derived fields are recomputed by the run).
    pub particles: crate::particles::Particles,
    /// Open, or periodic with the snapshot's BoxSize.
    pub domain: crate::domain::Domain,
    /// The star and its accretion account.
    pub star: Option<crate::simulation::Star>,
    /// Snapshot time.
    pub time: f64,
}

/// Read a snapshot written by [`write`] to start a run from it.
pub fn read(path: &Path) -> Result<Loaded, String> {
    use crate::particles::{Particles, Vec3};
    verify(path)?;
    let go = || -> hdf5::Result<Loaded> {
        let f = hdf5::File::open(path)?;
        let h = f.group("Header")?;
        let time: f64 = h.attr("Time")?.read_scalar()?;
        let boxsize: Vec<f64> = h.attr("BoxSize")?.read_raw()?;
        let domain = if boxsize.iter().all(|&b| b == 0.0) {
            crate::domain::Domain::open()
        } else {
            return Err(hdf5::Error::from(
                "periodic snapshots are not read back yet",
            ));
        };
        let mut p = Particles::default();
        let mut ids = vec![];
        for (t, phase) in [(0usize, Phase::Gas), (3, Phase::Dust)] {
            let Ok(g) = f.group(&format!("PartType{t}")) else {
                continue;
            };
            let x: ndarray::Array2<f64> = g.dataset("Coordinates")?.read_2d()?;
            let v: ndarray::Array2<f64> = g.dataset("Velocities")?.read_2d()?;
            let m: Vec<f64> = g.dataset("Masses")?.read_raw()?;
            let hh: Vec<f64> = g.dataset("SmoothingLength")?.read_raw()?;
            let id: Vec<u64> = g.dataset("ParticleIDs")?.read_raw()?;
            let gs: Vec<f64> = g.dataset("GrainSize")?.read_raw()?;
            let gd: Vec<f64> = g.dataset("GrainDensity")?.read_raw()?;
            // for the diagnostics; a run recomputes it
            let cs: Vec<f64> = match g.dataset("SoundSpeed") {
                Ok(d) => d.read_raw()?,
                Err(_) => vec![0.0; m.len()],
            };
            for i in 0..m.len() {
                p.push(
                    phase,
                    Vec3::new(x[[i, 0]], x[[i, 1]], x[[i, 2]]),
                    Vec3::new(v[[i, 0]], v[[i, 1]], v[[i, 2]]),
                    m[i],
                    hh[i],
                );
                if phase == Phase::Dust {
                    p.set_last_grain(gs[i], gd[i]);
                }
                if let Some(c) = p.sound_speed.last_mut() {
                    *c = cs[i];
                }
                ids.push(id[i]);
            }
        }
        p.set_ids(ids);
        let star = match f.group("Star") {
            Ok(st) => {
                let v3 = |name: &str| -> hdf5::Result<Vec3> {
                    let a: Vec<f64> = st.attr(name)?.read_raw()?;
                    Ok(Vec3::new(a[0], a[1], a[2]))
                };
                Some(crate::simulation::Star {
                    pos: v3("Position")?,
                    vel: v3("Velocity")?,
                    mass: st.attr("Mass")?.read_scalar()?,
                    accretion_radius: st.attr("AccretionRadius")?.read_scalar()?,
                    fixed: false,
                    accreted: crate::simulation::AccretionAccount {
                        count: st.attr("AccretedCount")?.read_scalar()?,
                        mass: st.attr("AccretedMass")?.read_scalar()?,
                        momentum: v3("AccretedMomentum")?,
                        spin: v3("AccretedSpin")?,
                    },
                    // absent before passive dust existed
                    test_accreted: crate::simulation::AccretionAccount {
                        count: st
                            .attr("TestParticlesAccretedCount")
                            .and_then(|a| a.read_scalar())
                            .unwrap_or(0),
                        mass: st
                            .attr("TestParticlesAccretedMass")
                            .and_then(|a| a.read_scalar())
                            .unwrap_or(0.0),
                        momentum: v3("TestParticlesAccretedMomentum").unwrap_or_default(),
                        spin: Vec3::zeros(),
                    },
                })
            }
            Err(_) => None,
        };
        Ok(Loaded {
            particles: p,
            domain,
            star,
            time,
        })
    };
    go().map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_schema_unit_has_a_var_description_of_its_cgs_factor() {
        // pynbody checks the VarDescription's powers of U_L, U_M, U_V, U_T
        // against CGSConversionFactor; the same check here
        let base = |name: &str| match name {
            "U_L" => units::LENGTH_CM,
            "U_M" => units::MASS_G,
            "U_V" => units::velocity_cm_s(),
            "U_T" => units::time_s(),
            other => panic!("unknown base unit {other}"),
        };
        for field in SCHEMA {
            let d = var_description(field.unit);
            let expr = d.split('[').next().unwrap();
            let factor: f64 = expr
                .split_whitespace()
                .map(|t| match t.split_once('^') {
                    Some((b, p)) => base(b).powi(p.parse().unwrap()),
                    None => base(t),
                })
                .product();
            let cgs = (field.cgs)();
            assert!(
                (factor / cgs - 1.0).abs() < 1e-12,
                "{}: {d} gives {factor:e}, CGSConversionFactor {cgs:e}",
                field.name
            );
        }
    }
}
