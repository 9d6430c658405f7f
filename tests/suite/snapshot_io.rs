//! Snapshots follow the GADGET layout and carry their provenance.
use crate::common::experiment;
use dustsph::io::snapshot::{self, Provenance};
use dustsph::runner;

#[test]
fn snapshot_has_gadget_header_datasets_units_and_provenance() {
    let e = experiment("experiments/verification/soundwave.yaml");
    let sim = runner::build(&e).unwrap();
    let dir = std::env::temp_dir().join(format!("dustsph-snap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("s.h5");
    snapshot::write(
        &path,
        &sim,
        &e,
        &Provenance {
            command_line: "test".into(),
        },
    )
    .unwrap();
    let f = hdf5::File::open(&path).unwrap();
    let h = f.group("Header").unwrap();
    let n: Vec<u32> = h.attr("NumPart_ThisFile").unwrap().read_raw().unwrap();
    assert_eq!(n[0] as usize, sim.particles.len());
    let t: f64 = h.attr("Time").unwrap().read_scalar().unwrap();
    assert_eq!(t, 0.0);
    let g = f.group("PartType0").unwrap();
    let x = g.dataset("Coordinates").unwrap();
    assert_eq!(x.shape(), vec![sim.particles.len(), 3]);
    for name in [
        "Velocities",
        "Masses",
        "SmoothingLength",
        "Density",
        "ParticleIDs",
    ] {
        let d = g.dataset(name).unwrap();
        assert!(
            d.attr("Unit").is_ok() && d.attr("CGSConversionFactor").is_ok(),
            "{name} lacks units"
        );
    }
    let rho: Vec<f64> = g.dataset("Density").unwrap().read_raw().unwrap();
    assert_eq!(rho, sim.particles.rho);
    let pg = f.group("Provenance").unwrap();
    for a in [
        "Config",
        "GitCommit",
        "GitDirty",
        "CrateVersion",
        "Seed",
        "CommandLine",
        "Threads",
    ] {
        assert!(pg.attr(a).is_ok(), "provenance lacks {a}");
    }
    let summary = snapshot::inspect(&path).unwrap();
    assert!(
        summary.contains(&format!("{} particles", sim.particles.len())),
        "{summary}"
    );
    // no temporary file is left behind: the snapshot and its SHA-256
    let mut left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["s.h5", "s.h5.sha256"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn h5py_reads_a_snapshot() {
    // python3 and h5py come from `make deps` (pip); run via `make test`
    let dir = std::env::temp_dir().join(format!("dustsph_h5py_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut e = crate::common::experiment("experiments/verification/dustyshock.yaml");
    e.integrator.t_end = 0.0;
    let sim = dustsph::runner::build(&e).unwrap();
    let path = dir.join("snap.h5");
    dustsph::io::snapshot::write(
        &path,
        &sim,
        &e,
        &dustsph::io::snapshot::Provenance::default(),
    )
    .unwrap();
    let out = std::process::Command::new("python3")
        .arg(crate::common::root().join("scripts/read_snapshot_h5py.py"))
        .arg(&path)
        .output()
        .expect("python3 (run `make deps`)");
    let text =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    eprintln!("{text}");
    assert!(
        out.status.success(),
        "h5py could not read the snapshot: {text}"
    );
    let n = sim.particles.count(dustsph::particles::Phase::Gas);
    assert!(text.contains(&format!("gas {n}, dust {n}")), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Snapshots carry their SHA-256 (a sidecar `<file>.sha256`) and
/// reductions the gzip trailer's CRC-32: a flipped bit or a file cut short
/// is refused by every reader, with what to do, never read wrongly.
#[test]
fn a_corrupted_or_truncated_snapshot_or_reduction_is_refused_with_what_to_do() {
    use dustsph::audit::{reduction, snapshot_data};
    let e = experiment("experiments/verification/orbit.yaml");
    let sim = runner::build(&e).unwrap();
    let dir = std::env::temp_dir().join(format!("dustsph-integrity-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("s.h5");
    let prov = Provenance {
        command_line: "test".into(),
    };
    snapshot::write(&path, &sim, &e, &prov).unwrap();
    let sidecar = dir.join("s.h5.sha256");
    let line = std::fs::read_to_string(&sidecar).unwrap();
    assert!(line.ends_with("  s.h5\n"), "{line}");
    snapshot::read(&path).unwrap();
    snapshot_data::read(&path).unwrap();
    let intact = std::fs::read(&path).unwrap();
    // one particle's x doubled, through HDF5
    {
        let f = hdf5::File::open_rw(&path).unwrap();
        let d = f.dataset("PartType0/Coordinates").unwrap();
        let mut x: ndarray::Array2<f64> = d.read_2d().unwrap();
        x[[0, 0]] *= 2.0;
        d.write(&x).unwrap();
    }
    let cut = |p: &std::path::Path, b: &[u8]| std::fs::write(p, &b[..b.len() / 2]).unwrap();
    for damage in ["flipped", "truncated"] {
        if damage == "truncated" {
            cut(&path, &intact);
        }
        for err in [
            snapshot::read(&path).err(),
            snapshot_data::read(&path).err(),
            snapshot::inspect(&path).err(),
        ] {
            let err = err.unwrap_or_else(|| panic!("a {damage} snapshot was read"));
            assert!(
                err.contains("corrupted") && err.contains("run again"),
                "{err}"
            );
        }
    }
    // a reduction
    let red = dir.join("r.cbor.gz");
    let value: Vec<f64> = (0..5000).map(|i| (i as f64).sin()).collect();
    reduction::write_gz(&red, &value).unwrap();
    assert_eq!(reduction::read_gz::<Vec<f64>>(&red).unwrap(), value);
    let good = std::fs::read(&red).unwrap();
    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x10;
    for bad in [
        flipped,
        good[..good.len() / 2].to_vec(),
        good[..good.len() - 4].to_vec(),
    ] {
        std::fs::write(&red, &bad).unwrap();
        let err = reduction::read_gz::<Vec<f64>>(&red).unwrap_err();
        assert!(
            err.contains("corrupted or cut short") && err.contains("dustsph audit"),
            "{err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
