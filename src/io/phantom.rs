//! Export of a dustsph snapshot as a Phantom binary full dump, for the
//! Phantom tools (splash, sarracen, plonk, Phantom's own analysis).
//!
//! # The format
//!
//! Phantom's full dump is a Fortran unformatted sequential file: every
//! record is framed by a 4-byte byte count before and after it. We write
//! native little-endian, default integers 4 bytes and default reals
//! 8 bytes (Phantom compiled in double precision, its default), in the
//! order the current Phantom's `write_fulldump_fortran` writes them
//! (`src/main/readwrite_dumps_fortran.F90`, `fill_header` in
//! `readwrite_dumps_common.F90`, `dump_utils.f90`) and sarracen's
//! `read_phantom` reads them (`sarracen/readers/read_phantom.py`):
//!
//! 1. The capture pattern `60769, 60878.0, 60878, iversion = 1, 690706`
//!    (int, real, int, int, int), from which readers learn the int and real
//!    sizes and the byte order.
//! 2. A 100-character file identifier, `FT:Phantom:...`: `F` full dump, `T`
//!    tagged; readers look for `Phantom` in it.
//! 3. The header: eight blocks, one per data type in Phantom's order (int,
//!    int*1, int*2, int*4, int*8, real, real*4, real*8), each the record of
//!    its count, then (when not 0) a record of 16-character tags and one of
//!    the values. Written: int `nparttot`, `ntypes`, `npartoftype`
//!    (`ntypes` values), `nblocks` (1), `nptmass`, `ndustlarge`,
//!    `ndustsmall` (0), `idust` (7); int*8 `nparttot`, `ntypes`,
//!    `npartoftype` (as Phantom repeats them); int*4 `iexternalforce` (0:
//!    the star is a sink particle); real `time`, `hfact`, `massoftype`
//!    (`ntypes` values), `gamma` (1: isothermal), and with dust
//!    `grainsize` and `graindens` (one per dust species); real*8 `udist`,
//!    `umass`, `utime` (cgs). Not written: Phantom's run parameters
//!    (`dtmax`, `rhozero`, `tolh`, `C_cour`, `alpha`, ..., `umagfd`).
//! 4. The record `nblockarrays` = 2 (one MPI block: the particles and the
//!    sink particles), the two block headers (int*8 length, then eight
//!    int*4 counts of arrays per type), then each block's arrays as a tag
//!    record and a data record, grouped by type in the order above.
//!    Block 1 (particles): int*1 `itype`, int*8 `iorig` (our particle
//!    ids), real `x y z vx vy vz`, real*4 `h`. Block 2 (sinks): the star,
//!    real `x y z m h hsoft maccreted spinx spiny spinz tlast lum Teff Reff
//!    mdotloss mdotav mprev massenc J2 Rstrom rate_ion tbirth` (Phantom's
//!    22 `xyzmh_ptmass` properties: `h` is the accretion radius, `maccreted`
//!    and `spin*` the star's accreted mass and spin, the rest 0) and
//!    `vx vy vz`.
//!
//! # Particle types and units
//!
//! Gas is Phantom's `igas = 1`. Each dust species, a distinct grain size
//! among the dust particles (in ascending size), is one of Phantom's
//! large-grain dust types `idust = 7, 8, ...` (Phantom's `part.F90`),
//! with its `grainsize` and `graindens`; at most Phantom's default
//! `maxdustlarge = 11` species, and `ntypes = 7 + 2 maxdustlarge - 1 = 28`.
//! Phantom stores one mass per type (`massoftype`): a type whose particles
//! do not all have one mass (to a relative 1e-12) is refused.
//!
//! Phantom's code units are ours: `udist` = 100 AU, `umass` = 1 Msun in
//! g, `utime = sqrt(udist^3 / (G umass))` (G = 1), so every value is
//! written as dustsph holds it (`crate::units`). Point grains (infinite
//! grain density) keep `graindens = inf`.
//!
//! # Density and smoothing length
//!
//! Phantom does not store densities: its readers rebuild them from h as
//! `rho = massoftype (hfact / h)^3`. A dustsph h counts the neighbours of
//! both phases (`h = eta n^(-1/3)`, n the number density of gas and dust:
//! `h_from: all_phases`), while the density a particle carries is that of
//! its own phase, so `m (eta / h)^3 = m n` overstates it by `n / n_own`
//! (about 2 with one dust particle per gas particle; [`Export::raw_h`]
//! measures it). The dump therefore holds, per particle, the h that gives
//! the own-phase SPH density back: `h = hfact (m / rho_own)^(1/3)` with
//! `hfact = eta` (`physics.eta` of the snapshot's config), so that the
//! densities and density maps of splash and sarracen are dustsph's. (A
//! dustsph dust density is that of all the dust: in a snapshot with several
//! grain sizes each dust type's rebuilt density is the total dust density,
//! as in the snapshot.) The surface density map hardly depends on the
//! choice: sarracen's column map of the exported smoke disks is dustsph's
//! SPH map to 3e-4 (relaxed gas, where both h agree) and 1.1% median, 2.3%
//! worst annulus over 20-250 AU (gas of the 1 mm run, whose dump h is
//! larger). A midplane slice does depend on it, through the kernel width:
//! the larger h smooths the thin disk's vertical profile more, and the
//! slice is 7-17% below dustsph's raw-h map at the smoke resolution (1000
//! gas particles, h comparable to the scale height).
//!
//! The snapshot is read with [`crate::io::snapshot::read`] (open domains
//! only) plus its `Density` datasets; the dump is written atomically
//! ([`crate::io::atomic`]).

use super::atomic;
use super::snapshot;
use crate::particles::Phase;
use std::path::Path;

/// Phantom's gas type.
pub const IGAS: i8 = 1;
/// Phantom's first large-grain dust type.
pub const IDUST: i8 = 7;
/// Phantom's default maximum number of large-grain dust types.
pub const MAXDUSTLARGE: usize = 11;
/// Phantom's number of particle types with [`MAXDUSTLARGE`].
pub const NTYPES: usize = 7 + 2 * MAXDUSTLARGE - 1;
/// Phantom's sink properties (`xyzmh_ptmass_label`, current Phantom).
pub const SINK_PROPERTIES: [&str; 22] = [
    "x",
    "y",
    "z",
    "m",
    "h",
    "hsoft",
    "maccreted",
    "spinx",
    "spiny",
    "spinz",
    "tlast",
    "lum",
    "Teff",
    "Reff",
    "mdotloss",
    "mdotav",
    "mprev",
    "massenc",
    "J2",
    "Rstrom",
    "rate_ion",
    "tbirth",
];

/// One dust species: one grain size, one Phantom type.
#[derive(Debug, Clone, PartialEq)]
pub struct Species {
    /// Phantom type (7, 8, ...).
    pub itype: i8,
    /// Grain radius, code length.
    pub grain_size: f64,
    /// Intrinsic grain density, code density.
    pub grain_density: f64,
}

/// The star as a sink particle.
#[derive(Debug, Clone, PartialEq)]
pub struct Sink {
    /// Position.
    pub pos: [f64; 3],
    /// Velocity.
    pub vel: [f64; 3],
    /// Mass.
    pub mass: f64,
    /// Accretion radius (Phantom's sink `h`).
    pub accretion_radius: f64,
    /// Mass accreted.
    pub accreted_mass: f64,
    /// Spin (angular momentum) accreted.
    pub accreted_spin: [f64; 3],
}

/// `m (hfact / h_raw)^3 / rho_own` over the particles of one type: what a
/// Phantom reader's density would be with dustsph's raw h.
#[derive(Debug, Clone, PartialEq)]
pub struct RawHDensity {
    /// Phantom type.
    pub itype: i8,
    /// Particles.
    pub n: usize,
    /// Median ratio.
    pub median: f64,
    /// Smallest ratio.
    pub min: f64,
    /// Largest ratio.
    pub max: f64,
}

/// What a dump holds, in Phantom's (= dustsph's) code units.
#[derive(Debug, Clone, PartialEq)]
pub struct Export {
    /// Simulated time.
    pub time: f64,
    /// `hfact` = dustsph's eta.
    pub hfact: f64,
    /// Length unit, cm.
    pub udist: f64,
    /// Mass unit, g.
    pub umass: f64,
    /// Time unit, s.
    pub utime: f64,
    /// Phantom type of each particle.
    pub itype: Vec<i8>,
    /// Particle ids.
    pub iorig: Vec<i64>,
    /// Positions.
    pub pos: Vec<[f64; 3]>,
    /// Velocities.
    pub vel: Vec<[f64; 3]>,
    /// Smoothing lengths as written: `hfact (m / rho_own)^(1/3)`.
    pub h: Vec<f32>,
    /// Mass of each type (index itype - 1).
    pub massoftype: [f64; NTYPES],
    /// Count of each type (index itype - 1).
    pub npartoftype: [i64; NTYPES],
    /// Dust species in type order.
    pub species: Vec<Species>,
    /// The star.
    pub sink: Option<Sink>,
    /// The density a Phantom reader would rebuild from the raw h, per type.
    pub raw_h: Vec<RawHDensity>,
}

fn median_min_max(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let med = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    (med, v[0], v[n - 1])
}

/// Build the dump's contents from particles read back from a snapshot,
/// their own-phase SPH densities `rho_own` (in particle order), the
/// snapshot's eta and time.
pub fn from_loaded(l: &snapshot::Loaded, rho_own: &[f64], eta: f64) -> Result<Export, String> {
    let p = &l.particles;
    let n = p.len();
    if rho_own.len() != n {
        return Err(format!("{} densities for {n} particles", rho_own.len()));
    }
    if !(eta.is_finite() && eta > 0.0) {
        return Err(format!("eta = {eta}: not a positive number"));
    }
    // species: distinct grain sizes among the dust, ascending
    let mut sizes: Vec<f64> = (0..n)
        .filter(|&i| p.phase[i] == Phase::Dust)
        .map(|i| p.grain_size[i])
        .collect();
    sizes.sort_by(f64::total_cmp);
    sizes.dedup_by(|a, b| a.to_bits() == b.to_bits());
    if sizes.len() > MAXDUSTLARGE {
        return Err(format!(
            "{} grain sizes among the dust: Phantom's default build has {MAXDUSTLARGE} large-grain dust types (maxdustlarge)",
            sizes.len()
        ));
    }
    let itype_of = |i: usize| -> i8 {
        match p.phase[i] {
            Phase::Gas => IGAS,
            Phase::Dust => {
                let k = sizes
                    .iter()
                    .position(|s| s.to_bits() == p.grain_size[i].to_bits())
                    .expect("size listed");
                IDUST + k as i8
            }
        }
    };
    let itype: Vec<i8> = (0..n).map(itype_of).collect();
    let mut massoftype = [0.0; NTYPES];
    let mut npartoftype = [0i64; NTYPES];
    let mut species: Vec<Species> = sizes
        .iter()
        .enumerate()
        .map(|(k, &s)| Species {
            itype: IDUST + k as i8,
            grain_size: s,
            grain_density: f64::NAN,
        })
        .collect();
    for i in 0..n {
        let t = (itype[i] - 1) as usize;
        let m = p.mass[i];
        if npartoftype[t] == 0 {
            massoftype[t] = m;
        } else if (m - massoftype[t]).abs() > 1e-12 * massoftype[t].abs() {
            return Err(format!(
                "Phantom stores one mass per particle type (massoftype), and the particles of type {} ({}) have masses {:e} and {:e} (particle id {}): not exportable",
                itype[i],
                if itype[i] == IGAS { "gas".to_string() } else {
                    format!("dust of grain size {:e} code", p.grain_size[i])
                },
                massoftype[t],
                m,
                p.id[i]
            ));
        }
        npartoftype[t] += 1;
        if p.phase[i] == Phase::Dust {
            let sp = &mut species[(itype[i] - IDUST) as usize];
            let d = p.grain_density[i];
            if sp.grain_density.is_nan() {
                sp.grain_density = d;
            } else if d.to_bits() != sp.grain_density.to_bits() {
                return Err(format!(
                    "dust of grain size {:e} code has grain densities {:e} and {:e}: Phantom has one graindens per dust type",
                    sp.grain_size, sp.grain_density, d
                ));
            }
        }
    }
    let mut h = Vec::with_capacity(n);
    let mut ratios: Vec<Vec<f64>> = vec![vec![]; NTYPES];
    for i in 0..n {
        let (m, rho) = (p.mass[i], rho_own[i]);
        if !(rho.is_finite() && rho > 0.0) {
            return Err(format!(
                "particle id {} has density {rho:e}: no smoothing length gives it back",
                p.id[i]
            ));
        }
        h.push((eta * (m / rho).cbrt()) as f32);
        ratios[(itype[i] - 1) as usize].push(m * (eta / p.h[i]).powi(3) / rho);
    }
    let raw_h = ratios
        .into_iter()
        .enumerate()
        .filter(|(_, v)| !v.is_empty())
        .map(|(t, v)| {
            let n = v.len();
            let (median, min, max) = median_min_max(v);
            RawHDensity {
                itype: (t + 1) as i8,
                n,
                median,
                min,
                max,
            }
        })
        .collect();
    let sink = l.star.as_ref().map(|s| Sink {
        pos: s.pos.into(),
        vel: s.vel.into(),
        mass: s.mass,
        accretion_radius: s.accretion_radius,
        accreted_mass: s.accreted.mass,
        accreted_spin: s.accreted.spin.into(),
    });
    Ok(Export {
        time: l.time,
        hfact: eta,
        udist: crate::units::LENGTH_CM,
        umass: crate::units::MASS_G,
        utime: crate::units::time_s(),
        itype,
        iorig: p.id.iter().map(|&i| i as i64).collect(),
        pos: p.pos.iter().map(|&x| x.into()).collect(),
        vel: p.vel.iter().map(|&v| v.into()).collect(),
        h,
        massoftype,
        npartoftype,
        species,
        sink,
        raw_h,
    })
}

/// The eta of a snapshot: `physics.eta` of the resolved config in its
/// provenance (read as plain YAML: the resolved config is not an input
/// file), else the median of `h n^(1/3)` over its particles.
fn snapshot_eta(f: &hdf5::File) -> Result<f64, String> {
    use hdf5::types::VarLenUnicode;
    let from_config = f
        .group("Provenance")
        .and_then(|g| g.attr("Config"))
        .and_then(|a| a.read_scalar::<VarLenUnicode>())
        .ok()
        .and_then(|t| serde_saphyr::from_str::<serde_json::Value>(t.as_str()).ok())
        .and_then(|v| v["physics"]["eta"].as_f64());
    if let Some(eta) = from_config {
        return Ok(eta);
    }
    let mut v = vec![];
    for t in [0usize, 3] {
        if let Ok(g) = f.group(&format!("PartType{t}")) {
            let read = |name: &str| -> Result<Vec<f64>, String> {
                g.dataset(name).and_then(|d| d.read_raw()).map_err(|e| {
                    format!("no physics.eta in Provenance/Config, and PartType{t}/{name}: {e}")
                })
            };
            let (h, n) = (read("SmoothingLength")?, read("NumberDensity")?);
            v.extend(h.iter().zip(&n).map(|(h, n)| h * n.cbrt()));
        }
    }
    if v.is_empty() {
        return Err("no particles".into());
    }
    Ok(median_min_max(v).0)
}

/// Read a snapshot and build the dump's contents.
pub fn from_snapshot(path: &Path) -> Result<Export, String> {
    let l = snapshot::read(path)?;
    let go = || -> Result<(Vec<f64>, f64), String> {
        let f = hdf5::File::open(path).map_err(|e| e.to_string())?;
        // the order of snapshot::read: gas, then dust
        let mut rho = Vec::with_capacity(l.particles.len());
        for t in [0usize, 3] {
            if let Ok(g) = f.group(&format!("PartType{t}")) {
                let r: Vec<f64> = g
                    .dataset("Density")
                    .and_then(|d| d.read_raw())
                    .map_err(|e| format!("PartType{t}/Density: {e}"))?;
                rho.extend(r);
            }
        }
        Ok((rho, snapshot_eta(&f)?))
    };
    let (rho, eta) = go().map_err(|e| format!("{}: {e}", path.display()))?;
    from_loaded(&l, &rho, eta).map_err(|e| format!("{}: {e}", path.display()))
}

/// Fortran unformatted sequential records.
struct Records(Vec<u8>);

impl Records {
    fn record(&mut self, bytes: &[u8]) {
        let n = u32::try_from(bytes.len()).expect("record under 4 GiB");
        self.0.extend_from_slice(&n.to_le_bytes());
        self.0.extend_from_slice(bytes);
        self.0.extend_from_slice(&n.to_le_bytes());
    }
    fn tags(&mut self, tags: &[&str]) {
        let mut b = Vec::with_capacity(16 * tags.len());
        for t in tags {
            b.extend_from_slice(&tag16(t));
        }
        self.record(&b);
    }
}

fn tag16(t: &str) -> [u8; 16] {
    assert!(t.len() <= 16 && t.is_ascii(), "tag {t}");
    let mut b = [b' '; 16];
    b[..t.len()].copy_from_slice(t.as_bytes());
    b
}

fn le<T: Copy, const N: usize>(v: &[T], f: impl Fn(T) -> [u8; N]) -> Vec<u8> {
    v.iter().flat_map(|&x| f(x)).collect()
}

/// One header block: tags with their values (one tag per value).
struct HeaderBlock<T> {
    tags: Vec<String>,
    vals: Vec<T>,
}

impl<T: Copy> HeaderBlock<T> {
    fn new() -> Self {
        HeaderBlock {
            tags: vec![],
            vals: vec![],
        }
    }
    fn add(&mut self, tag: &str, vals: &[T]) {
        for &v in vals {
            self.tags.push(tag.to_string());
            self.vals.push(v);
        }
    }
    fn write<const N: usize>(&self, r: &mut Records, f: impl Fn(T) -> [u8; N]) {
        r.record(&(self.vals.len() as i32).to_le_bytes());
        if !self.vals.is_empty() {
            let t: Vec<&str> = self.tags.iter().map(|s| s.as_str()).collect();
            r.tags(&t);
            r.record(&le(&self.vals, f));
        }
    }
}

fn empty_block(r: &mut Records) {
    r.record(&0i32.to_le_bytes());
}

/// The dump's bytes.
pub fn encode(e: &Export) -> Vec<u8> {
    let mut r = Records(Vec::new());
    // capture pattern: default int i32, default real f64
    let mut cap = Vec::new();
    cap.extend_from_slice(&60769i32.to_le_bytes());
    cap.extend_from_slice(&60878f64.to_le_bytes());
    cap.extend_from_slice(&60878i32.to_le_bytes());
    cap.extend_from_slice(&1i32.to_le_bytes());
    cap.extend_from_slice(&690706i32.to_le_bytes());
    r.record(&cap);
    let mut id = format!(
        "FT:Phantom:dustsph {} export:{} (hydro{})",
        env!("CARGO_PKG_VERSION"),
        env!("DUSTSPH_GIT_COMMIT"),
        if e.species.is_empty() { "" } else { "+dust" }
    )
    .into_bytes();
    id.resize(100, b' ');
    r.record(&id);

    let n = e.itype.len();
    let nd = e.species.len();
    let nptmass = e.sink.is_some() as i32;
    // default int
    let mut hi = HeaderBlock::<i32>::new();
    hi.add("nparttot", &[n as i32]);
    hi.add("ntypes", &[NTYPES as i32]);
    let npt32: Vec<i32> = e.npartoftype.iter().map(|&c| c as i32).collect();
    hi.add("npartoftype", &npt32);
    hi.add("nblocks", &[1]);
    hi.add("nptmass", &[nptmass]);
    hi.add("ndustlarge", &[nd as i32]);
    hi.add("ndustsmall", &[0]);
    hi.add("idust", &[IDUST as i32]);
    hi.write(&mut r, i32::to_le_bytes);
    empty_block(&mut r); // int*1
    empty_block(&mut r); // int*2
    let mut hi4 = HeaderBlock::<i32>::new();
    hi4.add("iexternalforce", &[0]);
    hi4.write(&mut r, i32::to_le_bytes);
    let mut hi8 = HeaderBlock::<i64>::new();
    hi8.add("nparttot", &[n as i64]);
    hi8.add("ntypes", &[NTYPES as i64]);
    hi8.add("npartoftype", &e.npartoftype);
    hi8.write(&mut r, i64::to_le_bytes);
    // default real
    let mut hr = HeaderBlock::<f64>::new();
    hr.add("time", &[e.time]);
    hr.add("hfact", &[e.hfact]);
    hr.add("massoftype", &e.massoftype);
    hr.add("gamma", &[1.0]);
    if nd > 0 {
        let gs: Vec<f64> = e.species.iter().map(|s| s.grain_size).collect();
        let gd: Vec<f64> = e.species.iter().map(|s| s.grain_density).collect();
        hr.add("grainsize", &gs);
        hr.add("graindens", &gd);
    }
    hr.write(&mut r, f64::to_le_bytes);
    empty_block(&mut r); // real*4
    let mut hr8 = HeaderBlock::<f64>::new();
    hr8.add("udist", &[e.udist]);
    hr8.add("umass", &[e.umass]);
    hr8.add("utime", &[e.utime]);
    hr8.write(&mut r, f64::to_le_bytes);

    // arrays: one MPI block of two array lengths (particles, sinks)
    r.record(&2i32.to_le_bytes());
    // counts per type: int, int*1, int*2, int*4, int*8, real, real*4, real*8
    let block_header = |r: &mut Records, len: i64, nums: [i32; 8]| {
        let mut b = len.to_le_bytes().to_vec();
        b.extend(le(&nums, i32::to_le_bytes));
        r.record(&b);
    };
    block_header(&mut r, n as i64, [0, 1, 0, 0, 1, 6, 1, 0]);
    if nptmass > 0 {
        block_header(&mut r, 1, [0, 0, 0, 0, 0, 25, 0, 0]);
    } else {
        block_header(&mut r, 0, [0; 8]);
    }
    let array = |r: &mut Records, tag: &str, bytes: Vec<u8>| {
        r.tags(&[tag]);
        r.record(&bytes);
    };
    array(&mut r, "itype", e.itype.iter().map(|&t| t as u8).collect());
    array(&mut r, "iorig", le(&e.iorig, i64::to_le_bytes));
    for (d, tag) in ["x", "y", "z"].iter().enumerate() {
        let v: Vec<f64> = e.pos.iter().map(|x| x[d]).collect();
        array(&mut r, tag, le(&v, f64::to_le_bytes));
    }
    for (d, tag) in ["vx", "vy", "vz"].iter().enumerate() {
        let v: Vec<f64> = e.vel.iter().map(|x| x[d]).collect();
        array(&mut r, tag, le(&v, f64::to_le_bytes));
    }
    array(&mut r, "h", le(&e.h, f32::to_le_bytes));
    if let Some(s) = &e.sink {
        let mut props = [0.0f64; 22];
        props[..3].copy_from_slice(&s.pos);
        props[3] = s.mass;
        props[4] = s.accretion_radius;
        props[6] = s.accreted_mass;
        props[7..10].copy_from_slice(&s.accreted_spin);
        for (tag, v) in SINK_PROPERTIES.iter().zip(props) {
            array(&mut r, tag, v.to_le_bytes().to_vec());
        }
        for (tag, v) in ["vx", "vy", "vz"].iter().zip(s.vel) {
            array(&mut r, tag, v.to_le_bytes().to_vec());
        }
    }
    r.0
}

/// Write a dump atomically.
pub fn write(path: &Path, e: &Export) -> Result<(), String> {
    atomic::write_bytes(path, &encode(e))
}

/// Export the snapshot `snapshot` as the Phantom dump `dump`.
pub fn export(snapshot: &Path, dump: &Path) -> Result<Export, String> {
    let e = from_snapshot(snapshot)?;
    write(dump, &e)?;
    Ok(e)
}

impl Export {
    /// A summary: the types, the units and the density convention.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "Phantom full dump: time {:.6e} (code units), hfact {} (= eta), udist {:e} cm, umass {:e} g, utime {:e} s\n",
            self.time, self.hfact, self.udist, self.umass, self.utime
        );
        for t in 0..NTYPES {
            if self.npartoftype[t] == 0 {
                continue;
            }
            let it = (t + 1) as i8;
            let what = match self.species.iter().find(|sp| sp.itype == it) {
                Some(sp) => format!(
                    "dust, grainsize {:e} (= {:.4e} cm), graindens {:e} (= {:.4e} g/cm3)",
                    sp.grain_size,
                    sp.grain_size * self.udist,
                    sp.grain_density,
                    sp.grain_density * self.umass / self.udist.powi(3)
                ),
                None => "gas".into(),
            };
            s += &format!(
                "  itype {it:>2}: {} particles of mass {:e}, {what}\n",
                self.npartoftype[t], self.massoftype[t]
            );
        }
        if let Some(k) = &self.sink {
            s += &format!(
                "  sink: mass {:e}, accretion radius {:e}\n",
                k.mass, k.accretion_radius
            );
        }
        s += "h written = hfact (m / rho_own)^(1/3): a Phantom reader's m (hfact/h)^3 is dustsph's own-phase SPH density.\n";
        s += "With dustsph's raw h (gas and dust neighbours) that density would be, / rho_own:\n";
        for d in &self.raw_h {
            s += &format!(
                "  itype {:>2}: median {:.4}, range [{:.4}, {:.4}] over {} particles\n",
                d.itype, d.median, d.min, d.max, d.n
            );
        }
        s
    }
}
