//! Shipped relaxations (reference/relaxed): a relaxation's final snapshot
//! reduced to what the dust stage reads stands in for the relaxation when
//! the run cache lacks it, without changing any run id or any bit of the
//! dust runs started from it; the committed ones are the outputs of the
//! relaxations whose ids they carry.
use crate::common::root;
use crate::pipeline::scratch;
use dustsph::config::study::{run_id, Study};
use dustsph::config::Experiment;
use std::path::{Path, PathBuf};
use std::process::Command;

fn lowres() -> PathBuf {
    root().join("experiments/paper/lowres.yaml")
}

fn dustsph(args: &[&str], shipped: &Path) -> (bool, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_dustsph"))
        .args(args)
        .env("DUSTSPH_SHIPPED", shipped)
        .output()
        .unwrap();
    (
        o.status.success(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
    )
}

#[test]
fn a_dust_run_from_the_shipped_relaxation_is_bitwise_the_one_from_the_cached_relaxation() {
    let (full, _) = crate::pipeline::smoke_matrix();
    let study = Study::load(&lowres(), Some("smoke")).unwrap();
    let relax = study.runs.iter().find(|r| r.stage == "relax").unwrap();
    let mm = study
        .runs
        .iter()
        .find(|r| r.point.as_deref() == Some("grain_size = 1 mm"))
        .unwrap();
    let (shipped, runs) = (scratch("files"), scratch("runs"));
    let file = lowres();
    let file = file.to_str().unwrap();
    let (ok, out) = dustsph(
        &[
            "ship",
            file,
            "--profile",
            "smoke",
            "--runs",
            full.to_str().unwrap(),
            "--to",
            shipped.to_str().unwrap(),
        ],
        &shipped,
    );
    assert!(ok, "{out}");
    let ic = shipped.join(format!("{}.h5", relax.id));
    let full_size = std::fs::metadata(full.join(&relax.id).join("final.h5"))
        .unwrap()
        .len();
    let size = std::fs::metadata(&ic).unwrap().len();
    assert!(
        size * 2 < full_size,
        "shipped {size} B against the full {full_size} B"
    );

    let run = |runs: &Path| {
        dustsph(
            &[
                "run",
                file,
                "--profile",
                "smoke",
                "--runs",
                runs.to_str().unwrap(),
                "--only",
                "grain_size=1mm",
                "--quiet",
            ],
            &shipped,
        )
    };
    let (ok, out) = run(&runs);
    assert!(ok, "{out}");
    assert!(out.contains("shipped"), "{out}");
    assert!(
        !runs.join(&relax.id).exists(),
        "the relaxation was recomputed though shipped:\n{out}"
    );
    let a = crate::restart::fingerprint(&full.join(&mm.id).join("final.h5"));
    let b = crate::restart::fingerprint(&runs.join(&mm.id).join("final.h5"));
    assert!(
        a == b,
        "the 1 mm run from the shipped relaxation differs from the one from the cache's"
    );

    // one flipped byte in the shipped file: refused, saying what to do
    let runs2 = scratch("runs2");
    let mut bytes = std::fs::read(&ic).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 0x10;
    std::fs::write(&ic, &bytes).unwrap();
    let (ok, out) = run(&runs2);
    assert!(!ok, "a corrupted shipped relaxation was used:\n{out}");
    assert!(out.contains("restore it"), "{out}");
    for d in [shipped, runs, runs2] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn each_committed_relaxation_is_the_output_of_the_run_whose_id_it_carries() {
    // the id of a paper study's relaxation, its sidecar's and provenance's
    // digests, the file's own provenance (the config it ran, the study's
    // relaxation's; the digest of the full final.h5 it was reduced from),
    // and that it reads back as an initial condition
    let dir = root().join(dustsph::io::shipped::DIR);
    let mut ids = Vec::new();
    for (file, profile) in [("lowres.yaml", "paper"), ("highres.yaml", "paper")] {
        let s = Study::load(&root().join("experiments/paper").join(file), Some(profile)).unwrap();
        ids.extend(
            s.runs
                .iter()
                .filter(|r| r.upstream.is_none())
                .map(|r| (r.id.clone(), r.experiment.clone())),
        );
    }
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("h5") {
            continue;
        }
        let id = path.file_stem().unwrap().to_str().unwrap().to_string();
        let (_, relax) = ids
            .iter()
            .find(|(i, _)| *i == id)
            .unwrap_or_else(|| panic!("{}: not a paper study's relaxation", path.display()));
        dustsph::io::shipped::verify(&path).unwrap();
        let rec = dustsph::io::shipped::record(&path).unwrap();
        assert_eq!(rec.id, id);
        assert_eq!(
            dustsph::io::checksum::sha256_file(&path).unwrap(),
            rec.sha256
        );
        let f = hdf5::File::open(&path).unwrap();
        let prov = f.group("Provenance").unwrap();
        let text = |name: &str| -> String {
            prov.attr(name)
                .unwrap()
                .read_scalar::<hdf5::types::VarLenUnicode>()
                .unwrap()
                .as_str()
                .to_string()
        };
        assert_eq!(text("ReducedFrom"), format!("sha256:{}", rec.final_sha256));
        // the config the run wrote is the one the study resolves today
        // (physical units with 12 digits, so compared as written, not
        // hashed again)
        assert_eq!(
            text("Config"),
            relax.to_yaml(),
            "{}: ran another config than the study's relaxation",
            path.display()
        );
        assert_eq!(run_id(relax, None), id);
        let e = Experiment::from_yaml(&text("Config"), Path::new("<Provenance/Config>")).unwrap();
        let loaded = dustsph::io::snapshot::read(&path).unwrap();
        let n_gas = match e.setup {
            dustsph::config::setup::SetupConfig::Disk { n_gas, .. } => n_gas,
            _ => panic!("not a disk"),
        };
        // every particle laid is in the file or was accreted by the star
        let accreted = loaded.star.expect("the star").accreted.count as usize;
        assert_eq!(
            loaded.particles.len() + accreted,
            n_gas,
            "{}",
            path.display()
        );
        checked += 1;
    }
    assert!(checked >= 1, "no shipped relaxation in {}", dir.display());
}
