//! The `outputs:` section: the snapshots written besides the initial and
//! final ones, counted from the run's start.

use super::quantity;
use serde::{Deserialize, Serialize};

/// An output schedule, counted from the run's start: `{ every: 400 yr }`,
/// `{ at: [400 yr, 2000 yr] }` or both.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputsConfig {
    /// A snapshot every this long.
    #[serde(
        default,
        with = "quantity::time_yr::option",
        skip_serializing_if = "Option::is_none"
    )]
    pub every: Option<f64>,
    /// Snapshots at these times.
    #[serde(
        default,
        with = "quantity::time_list",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub at: Vec<f64>,
}

impl OutputsConfig {
    /// The first entry that falls after the end of a run `span_code` long
    /// (counted from its start), with its value: an `at[k]` later than the
    /// end, or an `every` longer than the run (it would write nothing).
    /// None when every entry is within the run (the end itself included:
    /// the final snapshot is written anyway).
    pub fn beyond(&self, span_code: f64) -> Option<(String, f64)> {
        let slack = 1e-9 * span_code.abs();
        let late = |t: f64| t > span_code + slack;
        if let Some((k, &t)) = self.at.iter().enumerate().find(|(_, &t)| late(t)) {
            return Some((format!("at[{k}]"), t));
        }
        self.every.filter(|&e| late(e)).map(|e| ("every".into(), e))
    }

    /// The output times after `t_start` and before `t_end` (absolute,
    /// sorted, without duplicates; the final snapshot is written anyway).
    pub fn times(&self, t_start: f64, t_end: f64) -> Vec<f64> {
        let span = t_end - t_start;
        let mut v: Vec<f64> = self.at.clone();
        if let Some(e) = self.every.filter(|e| *e > 0.0) {
            let n = (span / e * (1.0 + 1e-12)).floor() as u64;
            v.extend((1..=n).map(|k| k as f64 * e));
        }
        v.retain(|&t| t > 0.0 && t < span * (1.0 - 1e-12));
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * span);
        v.into_iter().map(|t| t_start + t).collect()
    }
}
