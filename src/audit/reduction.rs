//! The reduced results of a run: everything the audit's checks read of
//! it, measured once from its snapshots ([`measure_run`],
//! [`measure_relaxed`]) and kept as a small gzipped CBOR file beside the
//! report (`<reports>/<profile>/reduced/<run id>.audit.cbor.gz`: CBOR,
//! which carries f32 and f64 exactly, NaN and infinities included). The
//! checks are judged from these ([`super::judge`]) whether they were just
//! measured or read back, so a study whose runs are gone is re-audited
//! from its committed reductions to the same bytes.
//!
//! A reduction holds the per-grain samples the checks' statistics need
//! (single precision, each formed in double first), the per-output drift
//! samples and the claims' measured quantities; no raw snapshot.

use super::{claims, coupling, drift, settling, verification, DustRun};
use crate::analytic::disk_model::PowerLawDisk;
use crate::pipeline::cache::Manifest;
use serde::{de::DeserializeOwned, Deserialize, Serialize};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// The layout of the reductions; a reduction of another version is not
/// read (rerun the audit from the runs to remake it).
pub const REDUCTION_VERSION: u32 = 2;

/// One dust run, reduced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunReduction {
    /// [`REDUCTION_VERSION`].
    pub version: u32,
    /// The run's manifest (provenance: config, commit, wall time).
    pub manifest: Manifest,
    /// The commit of the code that measured it (`git describe`): a
    /// reduction read back was measured by this code, whatever judges it.
    pub measured_at: String,
    /// Grain size label, `1 mm`.
    pub label: String,
    /// Grain radius, cm.
    pub size_cm: f64,
    /// Years of dust phase.
    pub dust_yr: f64,
    /// The coupling checks' samples.
    pub coupling: coupling::CouplingSamples,
    /// The settling checks' samples.
    pub settling: settling::SettlingSamples,
    /// The drift checks' samples.
    pub drift: drift::DriftSamples,
    /// The claims' measurements.
    pub claims: claims::ClaimSamples,
    /// The drag-free grains' orbital energies (None without such grains).
    pub star_mass: Option<verification::StarMassSamples>,
}

/// The relaxed gas disk, reduced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RelaxedReduction {
    /// [`REDUCTION_VERSION`].
    pub version: u32,
    /// The relaxation's manifest.
    pub manifest: Manifest,
    /// The commit of the code that measured it.
    pub measured_at: String,
    /// Gas particles.
    pub n_gas: usize,
    /// The EOS check's measurement.
    pub eos: Option<verification::EosSamples>,
    /// Claims 4-6.
    pub claims: claims::RelaxedClaims,
    /// The gas disk's state per radial bin (the report's table).
    pub state: Vec<super::disk_state::GasStateRow>,
}

/// Measure one dust run (`r_trust`: the inner edge of the disk the paper
/// trusts at the study's resolution, cm).
pub fn measure_run(
    model: &PowerLawDisk,
    d: &DustRun,
    manifest: Manifest,
    r_trust: f64,
) -> Result<RunReduction, String> {
    let first = super::gas_at_grains(model, &d.first);
    let at400 = super::gas_at_grains(model, &d.at400);
    let last = super::gas_at_grains(model, &d.last);
    Ok(RunReduction {
        version: REDUCTION_VERSION,
        manifest,
        measured_at: crate::pipeline::cache::current_commit(),
        label: d.label.clone(),
        size_cm: d.size_cm,
        dust_yr: d.dust_yr,
        coupling: coupling::measure(model, d, &at400),
        settling: settling::measure(model, d, &at400),
        drift: drift::measure(model, d)?,
        claims: claims::measure(model, d, &at400, &last, r_trust),
        star_mass: verification::measure_star_mass(model, d, &first, &last),
    })
}

/// Measure the relaxed disk.
pub fn measure_relaxed(
    model: &PowerLawDisk,
    relaxed: &super::snapshot_data::SnapshotData,
    manifest: Manifest,
) -> RelaxedReduction {
    RelaxedReduction {
        version: REDUCTION_VERSION,
        manifest,
        measured_at: crate::pipeline::cache::current_commit(),
        n_gas: relaxed.gas.len(),
        eos: verification::measure_eos(model, relaxed),
        claims: claims::measure_relaxed(model, relaxed),
        state: super::disk_state::gas_state(model, relaxed),
    }
}

fn to_cbor<T: Serialize>(v: &T) -> Result<Vec<u8>, String> {
    let mut b = Vec::new();
    ciborium::into_writer(v, &mut b).map_err(|e| format!("encoding a reduction: {e}"))?;
    Ok(b)
}

/// A value through its encoding and back: what is judged or drawn is what
/// a reduction file holds, to the bit, whether it was just measured or
/// read back.
pub fn through_encoding<T: Serialize + DeserializeOwned>(v: &T) -> Result<T, String> {
    ciborium::from_reader(&to_cbor(v)?[..]).map_err(|e| format!("decoding a reduction: {e}"))
}

/// The id whose reductions in `dir` stand in for run `run` of `study`
/// when `dir` holds none of its own: the same stage and point with the same
/// resolved config from the same upstream, run by an earlier engine (a
/// `RESULTS_VERSION` raised since renamed it, and it has not run again),
/// the latest such by its manifest's version. Found by the manifests the
/// audit reductions record; none when `dir` holds the run's own.
pub fn earlier_engine_id(
    dir: &Path,
    study: &crate::config::study::Study,
    run: &crate::config::study::RunSpec,
) -> Result<Option<String>, String> {
    if path(dir, &run.id, "audit").exists() || !dir.is_dir() {
        return Ok(None);
    }
    let results = |v: &str| -> u32 {
        v.rsplit_once("+r")
            .and_then(|(_, n)| n.parse().ok())
            .unwrap_or(0)
    };
    let mut best: Option<(u32, String)> = None;
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().ends_with(".audit.cbor.gz"))
        .collect();
    names.sort();
    for p in names {
        let m = read_gz::<Head>(&p)?.manifest;
        if same_run(dir, study, &m, run)?
            && best.as_ref().is_none_or(|(v, _)| results(&m.version) > *v)
        {
            best = Some((results(&m.version), m.id));
        }
    }
    Ok(best.map(|(_, id)| id))
}

/// The part of a reduction the stand-in search reads.
#[derive(Deserialize)]
struct Head {
    manifest: Manifest,
}

/// Whether manifest `m` (another id) records run `run` of `study`: its
/// stage, point and resolved config, and an upstream that is the
/// run's own or, by its reduction in `dir`, the same run of it.
fn same_run(
    dir: &Path,
    study: &crate::config::study::Study,
    m: &Manifest,
    run: &crate::config::study::RunSpec,
) -> Result<bool, String> {
    // the study's name only labels a run (two studies share a relaxation
    // and the sizes they have in common)
    if m.id == run.id || m.stage != run.stage || m.point != run.point {
        return Ok(false);
    }
    // the config without its top-level name and description, which label
    // it (as the run id leaves them out)
    let unlabelled = |yaml: &str| -> String {
        yaml.lines()
            .filter(|l| !l.starts_with("name:") && !l.starts_with("description:"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let code = unlabelled(&crate::config::quantity::with_style(
        crate::config::quantity::Style::Code,
        || run.experiment.to_yaml(),
    ));
    match (&m.upstream, &run.upstream) {
        (None, None) => Ok(unlabelled(&m.config_code) == code),
        (Some(old), Some(new)) => {
            // the config names its upstream (`run:<id>`)
            let config = unlabelled(
                &m.config_code
                    .replace(&format!("run:{old}"), &format!("run:{new}")),
            );
            if config != code {
                return Ok(false);
            }
            if old == new {
                return Ok(true);
            }
            let (p, up) = (path(dir, old, "audit"), study.run(new));
            match up {
                Some(up) if p.exists() => same_run(dir, study, &read_gz::<Head>(&p)?.manifest, up),
                _ => Ok(false),
            }
        }
        _ => Ok(false),
    }
}

/// The file of run `id`'s reduction of kind `kind` (`audit`, `figures`)
/// in `dir`.
pub fn path(dir: &Path, id: &str, kind: &str) -> PathBuf {
    dir.join(format!("{id}.{kind}.cbor.gz"))
}

/// Write `value` as gzipped CBOR to `path` (atomic; the same value gives
/// the same bytes: no time stamp in the gzip header).
pub fn write_gz<T: Serialize>(path: &Path, value: &T) -> Result<(), String> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    let json = to_cbor(value)?;
    let mut enc = flate2::GzBuilder::new()
        .mtime(0)
        .write(Vec::new(), flate2::Compression::best());
    enc.write_all(&json).map_err(|e| e.to_string())?;
    let bytes = enc.finish().map_err(|e| e.to_string())?;
    crate::io::atomic::write_bytes(path, &bytes)
}

/// Read gzipped CBOR written by [`write_gz`]. The gzip trailer's CRC-32
/// and length are verified: a flipped bit or a file cut short is an error
/// that says how to go on, never a reduction read wrongly.
pub fn read_gz<T: DeserializeOwned>(path: &Path) -> Result<T, String> {
    let f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut b = Vec::new();
    flate2::read::GzDecoder::new(f)
        .read_to_end(&mut b)
        .map_err(|e| {
            format!(
                "{}: corrupted or cut short ({e}); not read. Restore it (git checkout, for a committed one) or rebuild it from the run cache with dustsph audit",
                path.display()
            )
        })?;
    ciborium::from_reader(&b[..]).map_err(|e| format!("{}: {e}", path.display()))
}

/// The version of a reduction file, read without its body's layout.
pub fn version_of(path: &Path) -> Result<u32, String> {
    #[derive(Deserialize)]
    struct V {
        version: u32,
    }
    Ok(read_gz::<V>(path)?.version)
}

/// One f64 through serde: finite as a number, else `"NaN"`, `"inf"`,
/// `"-inf"`.
pub struct Num(pub f64);

impl Serialize for Num {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.0;
        if v.is_finite() {
            s.serialize_f64(v)
        } else if v.is_nan() {
            s.serialize_str("NaN")
        } else if v > 0.0 {
            s.serialize_str("inf")
        } else {
            s.serialize_str("-inf")
        }
    }
}

impl<'de> Deserialize<'de> for Num {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = Num;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or \"NaN\", \"inf\", \"-inf\"")
            }
            fn visit_f64<E>(self, v: f64) -> Result<Num, E> {
                Ok(Num(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Num, E> {
                Ok(Num(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Num, E> {
                Ok(Num(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Num, E> {
                match v {
                    "NaN" => Ok(Num(f64::NAN)),
                    "inf" => Ok(Num(f64::INFINITY)),
                    "-inf" => Ok(Num(f64::NEG_INFINITY)),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(v), &self)),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// `#[serde(with)]` for an f64 ([`Num`]).
pub mod num {
    use super::Num;
    use serde::{Deserialize, Serialize};
    /// Serialize.
    pub fn serialize<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        Num(*v).serialize(s)
    }
    /// Deserialize.
    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Num::deserialize(d)?.0)
    }
}

/// `#[serde(with)]` for a `Vec<f64>` ([`Num`] each).
pub mod nums {
    use super::Num;
    use serde::Deserialize;
    /// Serialize.
    pub fn serialize<S: serde::Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|&x| Num(x)))
    }
    /// Deserialize.
    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Ok(Vec::<Num>::deserialize(d)?
            .into_iter()
            .map(|n| n.0)
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_samples_survive_the_encoding_bit_for_bit() {
        let g = settling::Grain {
            r: f32::NAN,
            slip_z: f32::INFINITY,
            support: -0.0,
            garaud: f32::MIN_POSITIVE,
            resolved: true,
        };
        let back = through_encoding(&g).unwrap();
        assert_eq!(back.r.to_bits(), g.r.to_bits());
        assert_eq!(back.slip_z, f32::INFINITY);
        assert_eq!(back.support.to_bits(), (-0.0f32).to_bits());
        assert_eq!(back.garaud, f32::MIN_POSITIVE);
        let m = verification::StarMassSamples {
            x: vec![f64::NAN, 1.0 / 3.0, f64::NEG_INFINITY],
            y: vec![1e-300, -2.5e300, 0.1 + 0.2],
        };
        let b = through_encoding(&m).unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&b.x), bits(&m.x));
        assert_eq!(bits(&b.y), bits(&m.y));
    }

    #[test]
    fn an_earlier_engine_s_reduction_stands_in_only_for_the_same_config() {
        // a RESULTS_VERSION raised renames a run; until it runs again its
        // committed reduction under the old id is read, and only for the
        // same stage, point and resolved config
        use crate::config::study::Study;
        #[derive(Serialize)]
        struct Head {
            version: u32,
            manifest: Manifest,
        }
        let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/paper/lowres.yaml");
        let study = Study::load(&file, Some("smoke")).unwrap();
        let run = study.runs.iter().find(|r| r.stage == "dust").unwrap();
        let other = study.runs.iter().rfind(|r| r.stage == "dust").unwrap();
        assert_ne!(run.id, other.id);
        let dir = std::env::temp_dir().join(format!("dustsph_earlier_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let write = |id: &str, version: &str, r: &crate::config::study::RunSpec| {
            let mut m = crate::pipeline::cache::new_manifest(&study.name, r);
            m.id = id.into();
            m.version = version.into();
            if let Some(u) = &r.upstream {
                m.upstream = Some("0000000000relax5".into());
                m.config_code = m.config_code.replace(u.as_str(), "0000000000relax5");
            }
            write_gz(
                &path(&dir, id, "audit"),
                &Head {
                    version: REDUCTION_VERSION,
                    manifest: m,
                },
            )
            .unwrap();
        };
        assert_eq!(earlier_engine_id(&dir, &study, run).unwrap(), None);
        // the dust run's upstream, the relaxation, as the earlier engine
        // named it (its config names it too)
        let relax = study.runs.iter().find(|r| r.stage == "relax").unwrap();
        write("0000000000relax5", "0.1.0+r5", relax);
        write("00000000000000r5", "0.1.0+r5", run);
        write("00000000000000r4", "0.1.0+r4", run);
        write("00000000000000zz", "0.1.0+r7", other);
        assert_eq!(
            earlier_engine_id(&dir, &study, run).unwrap().as_deref(),
            Some("00000000000000r5")
        );
        assert_eq!(
            earlier_engine_id(&dir, &study, relax).unwrap().as_deref(),
            Some("0000000000relax5")
        );
        // an upstream whose earlier run was of another config: none
        let mut moved = relax.clone();
        moved.experiment.seed += 1;
        write("0000000000relax5", "0.1.0+r5", &moved);
        assert_eq!(earlier_engine_id(&dir, &study, run).unwrap(), None);
        write("0000000000relax5", "0.1.0+r5", relax);
        // its own reduction present: no stand-in
        write(&run.id, "0.1.0+r8", run);
        assert_eq!(earlier_engine_id(&dir, &study, run).unwrap(), None);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
