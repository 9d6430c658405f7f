//! Experiment files: the experiment, its loading and the error type.
//!
//! The schema is split by section: [`setup`], [`physics`], [`integrator`],
//! [`outputs`]; values with units go through [`quantity`], the checks of
//! each value through `validate`, and studies (stages, matrix, profiles)
//! through [`study`]. Every type is re-exported here
//! (`dustsph::config::SetupConfig`, ...).
//!
//! Every struct denies unknown keys. Parse errors carry serde-saphyr's
//! location and snippet; validation errors name the file, the key, the value
//! and what is allowed. `dustsph config --example` prints a commented
//! default.

pub use crate::drag_step::{DragScheme, Subcycles};
pub use crate::simulation::HFrom;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};

pub mod integrator;
pub mod outputs;
pub mod physics;
pub mod quantity;
pub mod setup;
pub mod study;
mod validate;

pub use integrator::{IntegratorConfig, TimestepsConfig};
pub use outputs::OutputsConfig;
pub use physics::{
    DragConfig, DragLawConfig, EosConfig, PhysicsConfig, SigmaReading, StarConfig,
    UniformFieldConfig,
};
pub use setup::{
    AddDustConfig, GrainConfig, SetupConfig, GRAIN_DENSITY_MAX_G_CM3, GRAIN_SIZE_MAX_CM,
    GRAIN_SIZE_MIN_CM, GRAIN_SIZE_RANGE,
};

/// A configuration error: where, which key, which value, what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub enum ConfigError {
    /// The file could not be read.
    Io {
        /// File.
        file: PathBuf,
        /// OS message.
        message: String,
    },
    /// YAML syntax, an unknown key, a missing key or a wrong type.
    Parse {
        /// File.
        file: PathBuf,
        /// serde-saphyr's message, with location.
        message: String,
    },
    /// A value outside its allowed range.
    Invalid {
        /// File.
        file: PathBuf,
        /// Dotted key path, e.g. `physics.eta`.
        key: String,
        /// The value found.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConfigError::Io { file, message } => {
                write!(f, "{}: cannot read: {message}", file.display())
            }
            ConfigError::Parse { file, message } => write!(f, "{}: {message}", file.display()),
            ConfigError::Invalid {
                file,
                key,
                value,
                allowed,
            } => {
                write!(
                    f,
                    "{}: key `{key}` has value {value}; allowed: {allowed}",
                    file.display()
                )
            }
        }
    }
}

impl std::error::Error for ConfigError {}

impl ConfigError {
    /// An `Invalid` error's file with the line and column of its key, when
    /// the text holds it: the dotted key's segments are looked for in
    /// order, each at or after the line of the one before.
    pub fn located(self, text: &str) -> Self {
        self.map_invalid(|file, key, value, allowed| {
            let file = match locate_key(text, &key) {
                Some((l, c)) => PathBuf::from(format!("{}:{l}:{c}", file.display())),
                None => file,
            };
            (file, key, value, allowed)
        })
    }

    /// An `Invalid` error with its parts mapped (file, key, value,
    /// allowed); other errors unchanged.
    pub fn map_invalid(
        self,
        f: impl FnOnce(PathBuf, String, String, String) -> (PathBuf, String, String, String),
    ) -> Self {
        match self {
            ConfigError::Invalid {
                file,
                key,
                value,
                allowed,
            } => {
                let (file, key, value, allowed) = f(file, key, value, allowed);
                ConfigError::Invalid {
                    file,
                    key,
                    value,
                    allowed,
                }
            }
            e => e,
        }
    }

    /// Say the unit of an `Invalid` error's value and bounds.
    fn in_units(self, unit: &str) -> Self {
        self.map_invalid(|f, k, v, a| (f, k, format!("{v} {unit}"), format!("{a} {unit}")))
    }
}

/// Line and column (1-based) of a dotted key in YAML text, if found.
pub fn locate_key(text: &str, key: &str) -> Option<(usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut from = 0usize;
    let mut at = None;
    for seg in key.split('.') {
        let seg = seg.split('[').next().unwrap_or(seg);
        if seg.is_empty() || seg.starts_with('-') {
            continue;
        }
        let pat = format!("{seg}:");
        let mut found = None;
        for (i, l) in lines.iter().enumerate().skip(from) {
            let code = l.split('#').next().unwrap_or("");
            let mut start = 0;
            while let Some(c) = code[start..].find(&pat) {
                let c = start + c;
                let before = code[..c].chars().last();
                if before.is_none_or(|b| b == ' ' || b == '{' || b == ',') {
                    found = Some((i, c));
                    break;
                }
                start = c + 1;
            }
            if found.is_some() {
                break;
            }
        }
        match found {
            Some((i, c)) => {
                from = i;
                at = Some((i + 1, c + 1));
            }
            None => return at.filter(|_| false),
        }
    }
    at
}

/// Keys renamed when values took their units (`size_cm: 0.1` became
/// `size: 1 mm`): an old key's error names the new one.
pub const RENAMED_KEYS: [(&str, &str, &str); 5] = [
    ("size_cm", "size", "1 mm"),
    ("density_g_cm3", "density", "1 g/cm3"),
    ("radius_au", "radius", "50 AU"),
    ("surface_density_g_cm2", "surface_density", "1.2 g/cm2"),
    ("cross_section_cm2", "cross_section", "2e-15 cm2"),
];

/// serde-saphyr's message, with a hint for a renamed key, and the line
/// and key of a value whose error serde reports at its enclosing map (the
/// fields of an internally tagged enum, e.g. `setup: { kind: disk, .. }`).
pub fn parse_message(e: &impl fmt::Display, text: &str) -> String {
    let mut m = e.to_string();
    if let Some(rest) = m.strip_prefix("error: ") {
        m = rest.to_string();
    }
    if let Some(v) = m
        .split('`')
        .nth(1)
        .filter(|_| m.contains("unit") && m.contains("line "))
    {
        let reported = m
            .split("line ")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .and_then(|n| n.parse::<usize>().ok());
        let lines: Vec<&str> = text.lines().collect();
        let order: Vec<usize> = reported
            .filter(|r| (1..=lines.len()).contains(r))
            .map(|r| r - 1)
            .into_iter()
            .chain(0..lines.len())
            .collect();
        for i in order {
            let code = lines[i].split('#').next().unwrap_or("");
            let Some(c) = code.find(v) else { continue };
            // a value: right after `key:`, or an element of `key: [..]`
            let before = code[..c].trim_end();
            let key_end = if before.ends_with(':') {
                Some(before.len() - 1)
            } else if before.ends_with('[') || before.ends_with(',') {
                before.rfind(": [").or_else(|| before.rfind(":["))
            } else {
                None
            };
            let Some(k_end) = key_end else { continue };
            let key = code[..k_end]
                .rsplit([',', '{', '[', ' '])
                .next()
                .unwrap_or("")
                .trim();
            if key.is_empty() {
                continue;
            }
            if let Some(r) = m.strip_prefix("line ") {
                if let Some((_, rest)) = r.split_once(": ") {
                    m = rest.to_string();
                }
            }
            m = format!("line {} column {}: key `{key}`: {m}", i + 1, c + 1);
            break;
        }
    }
    for (old, new, example) in RENAMED_KEYS {
        if m.contains(&format!("unknown field `{old}`")) {
            return format!(
                "{m}\n  `{old}` was renamed `{new}`: a value with its unit, e.g. `{new}: {example}`"
            );
        }
    }
    m
}

fn d_seed() -> u64 {
    1
}

/// One experiment: a setup, its physics, how long to run, what to write.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Short name, used for output files.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Seed of every random number drawn by the setup.
    #[serde(default = "d_seed")]
    pub seed: u64,
    /// Initial conditions.
    pub setup: SetupConfig,
    /// Physics.
    pub physics: PhysicsConfig,
    /// Integration.
    pub integrator: IntegratorConfig,
    /// Dust added on top of the gas at the start (the paper's protocol).
    #[serde(default)]
    pub add_dust: Option<AddDustConfig>,
    /// Snapshots besides the initial and final ones, counted from the
    /// start (default none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<OutputsConfig>,
}

impl Experiment {
    /// Read, parse and validate an experiment file.
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Io {
            file: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Self::from_yaml(&text, path)
    }

    /// Parse and validate YAML text; `path` names it in errors.
    pub fn from_yaml(text: &str, path: &Path) -> Result<Self, ConfigError> {
        let e: Experiment = serde_saphyr::from_str(text).map_err(|e| ConfigError::Parse {
            file: path.to_path_buf(),
            message: parse_message(&e, text),
        })?;
        e.validate(path).map_err(|e| e.located(text))?;
        Ok(e)
    }

    /// The fully resolved config (defaults filled in) as YAML.
    pub fn to_yaml(&self) -> String {
        serde_saphyr::to_string(self).unwrap_or_else(|e| format!("# could not serialise: {e}"))
    }
}

/// `dustsph config --example disk`: the paper's low-resolution study, commented.
pub const EXAMPLE_DISK: &str = include_str!("../../experiments/paper/lowres.yaml");
/// `dustsph config --example experiment`: a single experiment (the settling column).
pub const EXAMPLE_EXPERIMENT: &str = include_str!("../../experiments/verification/settling.yaml");

/// `dustsph check`: each run's resolved config in physical units, and every
/// dimensioned value of it in code units.
pub fn check_report(study: &study::Study) -> String {
    use quantity::{with_style, Style};
    let mut s = format!(
        "# {}: {} run(s){}\n",
        study.file.display(),
        study.runs.len(),
        study
            .profile
            .as_ref()
            .map_or(String::new(), |p| format!(", profile {p}"))
    );
    for r in &study.runs {
        s.push_str(&format!(
            "---\n# run {} ({}){}\n",
            r.id,
            r.label(),
            r.upstream
                .as_ref()
                .map_or(String::new(), |u| format!(", from run {u}"))
        ));
        s.push_str(&r.experiment.to_yaml());
        let phys = serde_json::to_value(&r.experiment).unwrap_or_default();
        let code =
            with_style(Style::Code, || serde_json::to_value(&r.experiment)).unwrap_or_default();
        let mut lines = Vec::new();
        diff_values("", &phys, &code, &mut lines);
        s.push_str(
            "# the same values in code units (Msun, 100 AU, G = 1; time unit 1000/(2 pi) yr):\n",
        );
        for (k, p, c) in lines {
            s.push_str(&format!("#   {k}: {p} = {c}\n"));
        }
    }
    s
}

fn diff_values(
    path: &str,
    a: &serde_json::Value,
    b: &serde_json::Value,
    out: &mut Vec<(String, String, String)>,
) {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                if let Some(w) = y.get(k) {
                    let p = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    diff_values(&p, v, w, out);
                }
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, (v, w)) in x.iter().zip(y).enumerate() {
                diff_values(&format!("{path}[{i}]"), v, w, out);
            }
        }
        (Value::String(x), Value::String(y)) if x != y => {
            out.push((path.to_string(), x.clone(), y.clone()))
        }
        _ => {}
    }
}
