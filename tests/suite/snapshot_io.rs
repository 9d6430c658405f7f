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
    // no temporary file is left behind
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 1, "{left:?}");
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
