//! Every tolerance in reference/tolerances.yaml has a source and a reason,
//! and is used by a test; every tolerance a test asks for exists.
use crate::common::{root, tolerances};

#[test]
fn every_tolerance_is_documented_and_used() {
    let tols = tolerances();
    let mut used = String::new();
    // the audit's thresholds are used by src/audit (and judged by the smoke
    // audit test)
    for f in std::fs::read_dir(root().join("tests/suite"))
        .unwrap()
        .chain(std::fs::read_dir(root().join("src/audit")).unwrap())
    {
        let path = f.unwrap().path();
        if path.is_file() {
            used += &std::fs::read_to_string(path).unwrap();
        }
    }
    for (name, t) in &tols {
        assert!(
            t.value.is_finite() && t.value > 0.0,
            "{name}: value {}",
            t.value
        );
        assert!(
            t.source.len() > 10 && t.reason.len() > 10,
            "{name}: source and reason must be written out"
        );
        assert!(
            used.contains(&format!("\"{name}\"")),
            "{name} is not used by any test"
        );
    }
    let mut rest = used.as_str();
    while let Some(k) = rest.find("tol(\"") {
        let after = &rest[k + 5..];
        let end = after.find('"').unwrap();
        assert!(
            tols.contains_key(&after[..end]),
            "test asks for undefined tolerance {}",
            &after[..end]
        );
        rest = &after[end..];
    }
}
