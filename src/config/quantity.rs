//! Physical values with their units in the YAML: `t_end: 8000 yr`,
//! `size: 1 mm`, `r_in: 0.5 AU`, `density: 1 g/cm3`.
//!
//! A dimensioned key holds a string `<number> <unit>`. The number is
//! converted to code units (Msun, 100 AU, G = 1; see [`crate::units`]) at
//! parse time, so the engine only ever sees code units. `code` is a unit of
//! every dimension (`t_end: 100.5 code`). A bare number, an unknown unit or
//! a unit of another dimension is an error that lists the units allowed.
//! A vector is a list of three quantities: `v_dust: [0.1 km/s, 0 km/s,
//! 0 km/s]`.
//!
//! Fields use `#[serde(with = "quantity::<dimension>_<display unit>")]`:
//! the dimension decides what is accepted, the display unit how the value
//! is written back for a reader (`dustsph check`). Written back in the
//! [`Style::Code`] style (the run id's hash) a value is `<code value> code`,
//! with the shortest decimal that round-trips the f64, so `1 mm` and
//! `0.1 cm` give one id.

use crate::units;
use serde::{Deserialize, Deserializer, Serializer};
use std::cell::Cell;

/// A physical dimension and the units it accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// Time.
    Time,
    /// Length.
    Length,
    /// Mass.
    Mass,
    /// Volume density.
    Density,
    /// Surface density.
    SurfaceDensity,
    /// Velocity.
    Velocity,
    /// Area (a collision cross-section).
    Area,
    /// Acceleration (a uniform field).
    Acceleration,
    /// Drag coefficient K per unit volume: density over time (the force
    /// per unit volume is K times the velocity difference).
    DragCoefficient,
}

impl Dimension {
    /// Name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Dimension::Time => "time",
            Dimension::Length => "length",
            Dimension::Mass => "mass",
            Dimension::Density => "density",
            Dimension::SurfaceDensity => "surface density",
            Dimension::Velocity => "velocity",
            Dimension::Area => "area",
            Dimension::Acceleration => "acceleration",
            Dimension::DragCoefficient => "drag coefficient (density / time)",
        }
    }

    /// The name with its article, for messages: `a time`, `an acceleration`.
    pub fn a_name(self) -> String {
        let n = self.name();
        let article = if n.starts_with(['a', 'e', 'i', 'o', 'u']) {
            "an"
        } else {
            "a"
        };
        format!("{article} {n}")
    }

    /// The units accepted, with the code value of one of each.
    pub fn units(self) -> Vec<(&'static str, f64)> {
        let l = units::LENGTH_CM;
        let m = units::MASS_G;
        let t = units::time_s();
        let v = units::velocity_cm_s();
        match self {
            Dimension::Time => vec![
                ("s", 1.0 / t),
                ("yr", units::YEAR_S / t),
                ("kyr", 1e3 * units::YEAR_S / t),
                ("Myr", 1e6 * units::YEAR_S / t),
                ("code", 1.0),
            ],
            Dimension::Length => vec![
                ("um", 1e-4 / l),
                ("mm", 0.1 / l),
                ("cm", 1.0 / l),
                ("m", 100.0 / l),
                ("km", 1e5 / l),
                ("AU", units::AU_CM / l),
                ("code", 1.0),
            ],
            Dimension::Mass => vec![
                ("g", 1.0 / m),
                ("kg", 1e3 / m),
                ("Msun", units::MSUN_G / m),
                ("code", 1.0),
            ],
            Dimension::Density => vec![
                ("g/cm3", l * l * l / m),
                ("kg/m3", 1e-3 * l * l * l / m),
                ("code", 1.0),
            ],
            Dimension::SurfaceDensity => vec![
                ("g/cm2", l * l / m),
                ("kg/m2", 0.1 * l * l / m),
                ("code", 1.0),
            ],
            Dimension::Velocity => vec![
                ("cm/s", 1.0 / v),
                ("m/s", 100.0 / v),
                ("km/s", 1e5 / v),
                ("AU/yr", units::AU_CM / units::YEAR_S / v),
                ("code", 1.0),
            ],
            Dimension::Area => vec![("cm2", 1.0 / (l * l)), ("m2", 1e4 / (l * l)), ("code", 1.0)],
            Dimension::Acceleration => vec![
                ("cm/s2", t * t / l),
                ("m/s2", 100.0 * t * t / l),
                ("code", 1.0),
            ],
            Dimension::DragCoefficient => vec![
                ("g/cm3/s", t * l * l * l / m),
                ("kg/m3/s", 1e-3 * t * l * l * l / m),
                ("code", 1.0),
            ],
        }
    }

    /// The code value of one `unit`, if this dimension accepts it.
    pub fn unit(self, unit: &str) -> Option<f64> {
        self.units()
            .into_iter()
            .find(|(u, _)| *u == unit)
            .map(|(_, f)| f)
    }

    /// `yr, kyr, ...`, for messages.
    pub fn allowed(self) -> String {
        self.units()
            .iter()
            .map(|(u, _)| *u)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The dimension that accepts `unit`, if any (for "wrong dimension"
    /// messages).
    pub fn of_unit(unit: &str) -> Option<Dimension> {
        use Dimension::*;
        // every unit but `code` belongs to one dimension
        [
            Time,
            Length,
            Mass,
            Density,
            SurfaceDensity,
            Velocity,
            Area,
            Acceleration,
            DragCoefficient,
        ]
        .into_iter()
        .find(|d| unit != "code" && d.unit(unit).is_some())
    }
}

/// Parse `<number> <unit>` into code units.
pub fn parse(text: &str, dim: Dimension) -> Result<f64, String> {
    let s = text.trim();
    let split = s
        .find(|c: char| c.is_whitespace())
        .or_else(|| {
            // `1mm`: the unit starts at the first letter that is not an
            // exponent marker followed by a digit or sign
            let b = s.as_bytes();
            (0..b.len()).find(|&i| {
                let c = b[i] as char;
                c.is_ascii_alphabetic()
                    && !((c == 'e' || c == 'E')
                        && i > 0
                        && b[i - 1].is_ascii_digit()
                        && b.get(i + 1)
                            .is_some_and(|n| n.is_ascii_digit() || *n == b'-' || *n == b'+'))
            })
        })
        .unwrap_or(s.len());
    let (num, unit) = (s[..split].trim(), s[split..].trim());
    let value: f64 = num.parse().map_err(|_| {
        format!(
            "`{text}` is not `<number> <unit>` ({}, e.g. `{}`); units allowed: {}",
            dim.a_name(),
            example(dim),
            dim.allowed()
        )
    })?;
    if !value.is_finite() {
        return Err(format!("`{text}`: the number must be finite"));
    }
    if unit.is_empty() {
        return Err(format!(
            "`{text}` has no unit: {} needs one, e.g. `{}` (code units are written `{value} code`); units allowed: {}",
            dim.a_name(),
            example(dim),
            dim.allowed()
        ));
    }
    match dim.unit(unit) {
        Some(f) => Ok(value * f),
        None => Err(match Dimension::of_unit(unit) {
            Some(other) => format!(
                "`{text}`: `{unit}` is a unit of {}, but this key is {}; units allowed: {}",
                other.name(),
                dim.a_name(),
                dim.allowed()
            ),
            None => format!(
                "`{text}`: unknown unit `{unit}` for {}; units allowed: {}",
                dim.a_name(),
                dim.allowed()
            ),
        }),
    }
}

fn example(dim: Dimension) -> &'static str {
    match dim {
        Dimension::Time => "8000 yr",
        Dimension::Length => "0.5 AU",
        Dimension::Mass => "0.01 Msun",
        Dimension::Density => "1 g/cm3",
        Dimension::SurfaceDensity => "1.2 g/cm2",
        Dimension::Velocity => "1 km/s",
        Dimension::Area => "2e-15 cm2",
        Dimension::Acceleration => "1e-3 cm/s2",
        Dimension::DragCoefficient => "1 code",
    }
}

/// How quantities are written back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// In the field's display unit, to 12 significant digits (for readers).
    Physical,
    /// `<code value> code`, exact (the run id's hash, checkpoints).
    Code,
}

thread_local! {
    static STYLE: Cell<Style> = const { Cell::new(Style::Physical) };
}

/// Run `f` with quantities written in `style` on this thread.
pub fn with_style<R>(style: Style, f: impl FnOnce() -> R) -> R {
    let old = STYLE.with(|s| s.replace(style));
    let r = f();
    STYLE.with(|s| s.set(old));
    r
}

/// Format a code value in `unit` (a unit of `dim`) in the current style.
pub fn format(code: f64, dim: Dimension, unit: &str) -> String {
    match STYLE.with(|s| s.get()) {
        Style::Code => format!("{code:?} code"),
        Style::Physical => {
            let f = dim.unit(unit).expect("display unit of its dimension");
            let v: f64 = format!("{:.11e}", code / f).parse().expect("float");
            format!("{v} {unit}")
        }
    }
}

fn de<'de, D: Deserializer<'de>>(d: D, dim: Dimension) -> Result<f64, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Raw {
        Text(String),
        Number(f64),
    }
    match Raw::deserialize(d)? {
        Raw::Text(s) => parse(&s, dim).map_err(serde::de::Error::custom),
        Raw::Number(x) => Err(serde::de::Error::custom(format!(
            "`{x}` has no unit: {} needs one, e.g. `{}` (code units are written `{x} code`); units allowed: {}",
            dim.a_name(),
            example(dim),
            dim.allowed()
        ))),
    }
}

macro_rules! quantity_field {
    ($(#[$doc:meta])* $name:ident, $dim:expr, $unit:expr) => {
        $(#[$doc])*
        pub mod $name {
            use super::*;
            /// Write in the current style.
            pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(&format(*v, $dim, $unit))
            }
            /// Read `<number> <unit>` into code units.
            pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
                de(d, $dim)
            }
            /// Optional fields.
            pub mod option {
                use super::super::*;
                /// Write in the current style.
                pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
                    match v {
                        Some(x) => s.serialize_some(&format(*x, $dim, $unit)),
                        None => s.serialize_none(),
                    }
                }
                /// Read `<number> <unit>` into code units; `null` (as
                /// written back for none) is none.
                pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
                    #[derive(serde::Deserialize)]
                    struct Value(#[serde(deserialize_with = "super::deserialize")] f64);
                    Option::<Value>::deserialize(d).map(|v| v.map(|v| v.0))
                }
            }
        }
    };
}

quantity_field!(
    /// A time, written in years.
    time_yr, Dimension::Time, "yr");
quantity_field!(
    /// A length, written in AU.
    length_au, Dimension::Length, "AU");
quantity_field!(
    /// A length, written in cm (grain sizes).
    length_cm, Dimension::Length, "cm");
quantity_field!(
    /// A mass, written in Msun.
    mass_msun, Dimension::Mass, "Msun");
quantity_field!(
    /// A volume density, written in g/cm3.
    density_g_cm3, Dimension::Density, "g/cm3");
quantity_field!(
    /// A surface density, written in g/cm2.
    surface_density_g_cm2, Dimension::SurfaceDensity, "g/cm2");
quantity_field!(
    /// A velocity, written in km/s.
    velocity_km_s, Dimension::Velocity, "km/s");
quantity_field!(
    /// An area, written in cm2.
    area_cm2, Dimension::Area, "cm2");
quantity_field!(
    /// A volume density, written in code units (the test problems').
    density_code, Dimension::Density, "code");
quantity_field!(
    /// A velocity, written in code units (the test problems').
    velocity_code, Dimension::Velocity, "code");
quantity_field!(
    /// An acceleration, written in code units (the test problems').
    acceleration_code, Dimension::Acceleration, "code");
quantity_field!(
    /// A drag coefficient K (density / time), written in code units (the
    /// test problems').
    drag_coefficient_code, Dimension::DragCoefficient, "code");

fn ser3<S: Serializer>(v: &[f64; 3], s: S, dim: Dimension, unit: &str) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut q = s.serialize_seq(Some(3))?;
    for x in v {
        q.serialize_element(&format(*x, dim, unit))?;
    }
    q.end()
}

fn three<E: serde::de::Error>(v: Vec<f64>, dim: Dimension) -> Result<[f64; 3], E> {
    match v.as_slice() {
        [x, y, z] => Ok([*x, *y, *z]),
        _ => Err(E::custom(format!(
            "a vector needs 3 components, e.g. `[{e}, {e}, {e}]`, not {n}",
            e = example(dim),
            n = v.len()
        ))),
    }
}

/// A velocity vector, `[0.1 km/s, 0 km/s, 0 km/s]`, written in code units.
pub mod velocity3_code {
    use super::*;
    /// Write in the current style.
    pub fn serialize<S: Serializer>(v: &[f64; 3], s: S) -> Result<S::Ok, S::Error> {
        ser3(v, s, Dimension::Velocity, "code")
    }
    /// Read three `<number> <unit>` into code units.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
        #[derive(Deserialize)]
        struct V(#[serde(with = "super::velocity_code")] f64);
        let v: Vec<V> = Vec::deserialize(d)?;
        three(v.into_iter().map(|x| x.0).collect(), Dimension::Velocity)
    }
}

/// An acceleration vector, `[0 cm/s2, 0 cm/s2, -1e-3 code]`, written in
/// code units.
pub mod acceleration3_code {
    use super::*;
    /// Write in the current style.
    pub fn serialize<S: Serializer>(v: &[f64; 3], s: S) -> Result<S::Ok, S::Error> {
        ser3(v, s, Dimension::Acceleration, "code")
    }
    /// Read three `<number> <unit>` into code units.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
        #[derive(Deserialize)]
        struct A(#[serde(with = "super::acceleration_code")] f64);
        let v: Vec<A> = Vec::deserialize(d)?;
        three(
            v.into_iter().map(|x| x.0).collect(),
            Dimension::Acceleration,
        )
    }
}

/// A list of times (output schedules).
pub mod time_list {
    use super::*;
    /// Write in the current style.
    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut q = s.serialize_seq(Some(v.len()))?;
        for x in v {
            q.serialize_element(&format(*x, Dimension::Time, "yr"))?;
        }
        q.end()
    }
    /// Read a list of `<number> <unit>`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        #[derive(Deserialize)]
        struct T(#[serde(with = "super::time_yr")] f64);
        let v: Vec<T> = Vec::deserialize(d)?;
        Ok(v.into_iter().map(|t| t.0).collect())
    }
}

/// A list of lengths (the grain-size matrix).
pub mod length_list {
    use super::*;
    /// Write in the current style.
    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut q = s.serialize_seq(Some(v.len()))?;
        for x in v {
            q.serialize_element(&format(*x, Dimension::Length, "cm"))?;
        }
        q.end()
    }
    /// Read a list of `<number> <unit>`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        #[derive(Deserialize)]
        struct L(#[serde(with = "super::length_cm")] f64);
        let v: Vec<L> = Vec::deserialize(d)?;
        Ok(v.into_iter().map(|t| t.0).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_units_into_code_units() {
        let yr = parse("8000 yr", Dimension::Time).unwrap();
        assert!((yr - 16.0 * std::f64::consts::PI).abs() < 1e-3, "{yr}");
        assert_eq!(parse("0.5 AU", Dimension::Length).unwrap(), 0.005);
        let mm = parse("1 mm", Dimension::Length).unwrap();
        assert_eq!(mm, parse("0.1cm", Dimension::Length).unwrap());
        assert_eq!(parse("1.5e-3 code", Dimension::Time).unwrap(), 1.5e-3);
        assert_eq!(parse("2e3code", Dimension::Time).unwrap(), 2e3);
    }

    #[test]
    fn rejects_bare_unknown_and_wrong_dimension() {
        assert!(parse("3", Dimension::Time).unwrap_err().contains("no unit"));
        assert!(parse("3 parsec", Dimension::Length)
            .unwrap_err()
            .contains("unknown unit"));
        let e = parse("3 AU", Dimension::Time).unwrap_err();
        assert!(e.contains("unit of length") && e.contains("yr"), "{e}");
    }

    #[test]
    fn physical_style_rounds_code_style_is_exact() {
        let x = parse("0.4 AU", Dimension::Length).unwrap();
        assert_eq!(format(x, Dimension::Length, "AU"), "0.4 AU");
        let c = with_style(Style::Code, || format(x, Dimension::Length, "AU"));
        assert_eq!(parse(&c, Dimension::Length).unwrap(), x);
    }
}
