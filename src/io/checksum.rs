//! SHA-256 checksums of the files a run writes, kept in a sidecar beside
//! each (`<file>.sha256`, the hex digest and the file's name, as
//! `sha256sum` writes it, so `sha256sum -c` checks it too), and verified
//! when the file is read back.
//!
//! A bit flipped on disk or a file cut short by a full disk or a lost
//! machine then reads as corrupted, with the digest expected and found,
//! instead of resuming or reducing silently from the wrong state.

use super::atomic;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// SHA-256 of a file, hex.
pub fn sha256_file(path: &Path) -> Result<String, String> {
    use std::io::Read;
    let mut f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f
            .read(&mut buf)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// The sidecar of `path`: `<path>.sha256`.
pub fn sidecar(path: &Path) -> PathBuf {
    let mut name = path
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(".sha256");
    path.with_file_name(name)
}

/// The sidecar's text for a file named `name` with digest `sha`.
fn sidecar_text(sha: &str, name: &str) -> String {
    format!("{sha}  {name}\n")
}

/// Write `path`'s sidecar (atomically) for the digest `sha`.
pub fn write_sidecar(path: &Path, sha: &str) -> Result<(), String> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    atomic::write_bytes(&sidecar(path), sidecar_text(sha, &name).as_bytes())
}

/// Compute `path`'s digest and write its sidecar.
pub fn seal(path: &Path) -> Result<String, String> {
    let sha = sha256_file(path)?;
    write_sidecar(path, &sha)?;
    Ok(sha)
}

/// What [`verify`] found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Verified {
    /// The file's digest is its sidecar's.
    Intact,
    /// The file has no sidecar (written before checksums were kept).
    Unsealed,
}

/// The digest a sidecar records, if it has one.
pub fn recorded(path: &Path) -> Result<Option<String>, String> {
    let sc = sidecar(path);
    match std::fs::read_to_string(&sc) {
        Ok(t) => {
            let sha = t.split_whitespace().next().unwrap_or_default().to_string();
            if sha.len() == 64 && sha.bytes().all(|b| b.is_ascii_hexdigit()) {
                Ok(Some(sha))
            } else {
                Err(format!("{}: not a SHA-256 digest", sc.display()))
            }
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("{}: {e}", sc.display())),
    }
}

/// Check `path` against its sidecar: an error names the digest expected
/// and the one found (or why the file cannot be read).
pub fn verify(path: &Path) -> Result<Verified, String> {
    match recorded(path)? {
        None => {
            if path.exists() {
                Ok(Verified::Unsealed)
            } else {
                Err(format!("{}: missing", path.display()))
            }
        }
        Some(want) => verify_against(path, &want).map(|_| Verified::Intact),
    }
}

/// Check `path` against the digest `want` (a manifest's record).
pub fn verify_against(path: &Path, want: &str) -> Result<(), String> {
    let got = sha256_file(path)?;
    if got == want {
        Ok(())
    } else {
        let len = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
        Err(format!(
            "{}: corrupted: its SHA-256 is {got}, the one recorded when it was written {want} ({len} bytes now)",
            path.display()
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flipped_bit_and_a_cut_are_both_seen() {
        let d = std::env::temp_dir().join(format!("dustsph_checksum_{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("a.bin");
        std::fs::write(&f, vec![7u8; 4096]).unwrap();
        assert!(matches!(verify(&f), Ok(Verified::Unsealed)));
        seal(&f).unwrap();
        assert_eq!(verify(&f), Ok(Verified::Intact));
        let mut b = std::fs::read(&f).unwrap();
        b[1000] ^= 1;
        std::fs::write(&f, &b).unwrap();
        assert!(verify(&f).unwrap_err().contains("corrupted"));
        b[1000] ^= 1;
        std::fs::write(&f, &b[..2048]).unwrap();
        assert!(verify(&f).unwrap_err().contains("2048 bytes now"));
        std::fs::remove_dir_all(&d).unwrap();
    }
}
