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
