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

pub use crate::simulation::drag_step::{DragScheme, Subcycles};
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
    AddDustConfig, DustSpeciesConfig, GrainConfig, SetupConfig, SpeciesConfig,
    GRAIN_DENSITY_MAX_G_CM3, GRAIN_SIZE_MAX_CM, GRAIN_SIZE_MIN_CM, GRAIN_SIZE_RANGE,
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

/// serde-saphyr's error as the project's: a bare-number key given a string
/// (`eta: 1.2 code`) is an [`ConfigError::Invalid`] naming the file with the
/// line and column, the key path, the value and what the key takes; any
/// other error is a [`ConfigError::Parse`] with [`parse_message`].
pub fn parse_error(e: &serde_saphyr::Error, text: &str, path: &Path) -> ConfigError {
    type_error(e, text, path).unwrap_or_else(|| ConfigError::Parse {
        file: path.to_path_buf(),
        message: parse_message(e, text),
    })
}

/// What a key of serde-saphyr's type name takes, for a message.
fn bare_type_allowed(type_name: &str) -> Option<&'static str> {
    match type_name {
        "floating point" | "f64" | "f32" => {
            Some("a dimensionless number, without a unit (e.g. `0.3` or `1.0e-4`)")
        }
        "u8" | "u16" | "u32" | "u64" | "usize" | "i8" | "i16" | "i32" | "i64" | "isize"
        | "integer" => Some("a whole number, without a unit (e.g. `64`)"),
        "bool" | "boolean" | "a boolean" => Some("`true` or `false`"),
        _ => None,
    }
}

/// A scalar of a bare-number type given text it cannot read, as an
/// `Invalid` error; None for every other error.
fn type_error(e: &serde_saphyr::Error, text: &str, path: &Path) -> Option<ConfigError> {
    let m = e.to_string();
    let first = m.lines().next()?;
    let reported = e
        .location()
        .map(|l| (l.line() as usize, l.column() as usize));
    let lines: Vec<&str> = text.lines().collect();
    // a field of an internally tagged enum, buffered: `invalid type:
    // string "1e-3 code", expected f64`, at the enclosing map
    let (allowed, value, at) = if let Some(r) = first.split("invalid type: string \"").nth(1) {
        let (value, type_name) = r.split_once("\", expected ")?;
        let allowed = bare_type_allowed(type_name.trim())?;
        let at = find_value(&lines, value, reported.map(|r| r.0))?;
        (allowed, value.to_string(), at)
    } else {
        // a plain field: `invalid floating point` at the value itself
        let type_name = first
            .rsplit(": invalid ")
            .next()
            .filter(|_| first.contains(": invalid "))?;
        let allowed = bare_type_allowed(type_name.trim())?;
        let (l, c) = reported.filter(|(l, c)| *l >= 1 && *c >= 1)?;
        let at = (l - 1, c - 1);
        (allowed, scalar_at(lines.get(at.0)?, at.1)?, at)
    };
    let key = key_path_at(&lines, at.0, at.1)?;
    Some(ConfigError::Invalid {
        file: PathBuf::from(format!("{}:{}:{}", path.display(), at.0 + 1, at.1 + 1)),
        key,
        value: format!("`{value}`"),
        allowed: allowed.into(),
    })
}

/// The plain scalar that starts at byte `c` of `line`: up to a comment, or
/// inside a flow collection up to its next `,`, `}` or `]`.
fn scalar_at(line: &str, c: usize) -> Option<String> {
    let code = line.split(" #").next().unwrap_or(line);
    let rest = code.get(c..)?;
    let in_flow = code[..c].contains(['{', '[']);
    let end = if in_flow {
        rest.find([',', '}', ']']).unwrap_or(rest.len())
    } else {
        rest.len()
    };
    let v = rest[..end].trim();
    (!v.is_empty()).then(|| v.to_string())
}

/// Line and byte column (0-based) of `value` where it is the whole value
/// of a key (right after `key:`, or an element of `key: [..]`; a number
/// may be written otherwise, `1.0` for serde's `1`), looked for first on
/// the line serde reported (1-based), then from the top.
fn find_value(lines: &[&str], value: &str, reported: Option<usize>) -> Option<(usize, usize)> {
    let same = |s: &str| {
        s == value || matches!((s.parse::<f64>(), value.parse::<f64>()), (Ok(a), Ok(b)) if a == b)
    };
    let order = reported
        .filter(|r| (1..=lines.len()).contains(r))
        .map(|r| r - 1)
        .into_iter()
        .chain(0..lines.len());
    for i in order {
        let code = lines[i].split('#').next().unwrap_or("");
        for (c, ch) in code.char_indices() {
            if ch.is_whitespace() {
                continue;
            }
            let before = code[..c].trim_end();
            let is_value = (before.ends_with(':') && before.len() < code[..c].len())
                || ((before.ends_with('[') || before.ends_with(','))
                    && (before.contains(": [") || before.contains(":[")));
            if is_value
                && scalar_at(code, c).is_some_and(|s| same(&s))
                && key_path_at(lines, i, c).is_some()
            {
                return Some((i, c));
            }
        }
    }
    None
}

/// The dotted key path (`stages.relax.physics.eos.c0`,
/// `setup.v_dust[0]`) of the value at byte `c` of line `i` (0-based): the
/// keys of the block mappings that enclose the line, by indentation, then
/// those of the flow collections open before the value on the line.
pub fn key_path_at(lines: &[&str], i: usize, c: usize) -> Option<String> {
    let line = lines.get(i)?;
    let head = line.get(..c)?;
    // the flow part, left to right: each open collection's segment, and the
    // last key (or the sequence index) at each depth
    let mut open: Vec<String> = Vec::new();
    let mut last: Vec<Option<String>> = vec![None];
    let mut seq: Vec<Option<usize>> = vec![None];
    let mut word = String::new();
    let mut chars = head.chars().peekable();
    while let Some(ch) = chars.next() {
        match ch {
            ':' if chars.peek().is_none_or(|n| n.is_whitespace()) => {
                let k = word.trim().trim_start_matches("- ").trim().to_string();
                *last.last_mut()? = Some(k);
                word.clear();
            }
            '{' | '[' => {
                let seg = match (seq.last()?, last.last()?) {
                    (Some(k), _) => format!("[{k}]"),
                    (None, Some(key)) => key.clone(),
                    (None, None) => return None,
                };
                open.push(seg);
                last.push(None);
                seq.push((ch == '[').then_some(0));
                word.clear();
            }
            '}' | ']' => {
                open.pop();
                last.pop();
                seq.pop();
                word.clear();
                if last.is_empty() {
                    return None;
                }
            }
            ',' => {
                if let Some(Some(k)) = seq.last_mut() {
                    *k += 1;
                }
                *last.last_mut()? = None;
                word.clear();
            }
            _ => word.push(ch),
        }
    }
    let leaf = match (seq.last()?, last.last()?) {
        (Some(k), _) => format!("[{k}]"),
        (None, Some(key)) => key.clone(),
        (None, None) => return None,
    };
    // the block part: each line above with less indentation and a `key:`
    let indent = |l: &str| l.len() - l.trim_start().len();
    let mut parents: Vec<String> = Vec::new();
    let mut depth = indent(line);
    for l in lines[..i].iter().rev() {
        let code = l.split('#').next().unwrap_or("");
        if code.trim().is_empty() || indent(code) >= depth {
            continue;
        }
        let t = code.trim_start().trim_start_matches("- ");
        let key = t.split_once(':').map(|(k, _)| k.trim())?;
        parents.push(key.to_string());
        depth = indent(code);
        if depth == 0 {
            break;
        }
    }
    let mut path: Vec<String> = parents.into_iter().rev().collect();
    path.extend(open);
    path.push(leaf);
    let mut s = String::new();
    for seg in path {
        if !s.is_empty() && !seg.starts_with('[') {
            s.push('.');
        }
        s.push_str(&seg);
    }
    Some(s)
}

/// serde-saphyr's message, with a hint for a renamed key, and the line
/// and key path of a value with a unit error (also where serde reports it
/// at its enclosing map: the fields of an internally tagged enum, e.g.
/// `setup: { kind: disk, .. }`).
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
        let v = v.to_string();
        if let Some((i, c)) = find_value(&lines, &v, reported) {
            let key = key_path_at(&lines, i, c).unwrap_or_default();
            if let Some(r) = m.strip_prefix("line ") {
                if let Some((_, rest)) = r.split_once(": ") {
                    m = rest.to_string();
                }
            }
            m = format!("line {} column {}: key `{key}`: {m}", i + 1, c + 1);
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
        let e: Experiment =
            serde_saphyr::from_str(text).map_err(|e| parse_error(&e, text, path))?;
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
