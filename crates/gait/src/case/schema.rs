//! The case file's schema, written once: one serde-derived struct per table. Reading a file is
//! `toml` + `serde_path_to_error` (so an error carries its key, `robot.mass[2]`) + the value
//! readers of `super::value`; the allowed keys in "unknown key" messages are read off the
//! derived structs themselves (`keys`).

use std::fmt;
use std::str::FromStr;

use model::Convention;
use serde::de::{self, DeserializeOwned, Deserializer, Visitor};
use serde::{Deserialize, Serialize};
use serde_path_to_error::Segment;

use super::value;
use crate::error::CaseError;

/// How the five rows of the linearized model (4) are combined into the one equation (14).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Projection {
    /// w = (1, 1, 1, 1, 1): "summing all the lines of the system (4)", as printed. The torque
    /// left in the sum is 1ᵀ D_true U, which is U1 only when D_true is the printed D.
    #[default]
    Rows,
    /// w = D_true⁻ᵀ e1: the row combination in which the only torque left is U1 (the
    /// angular-momentum balance about the stance ankle), so Assumption (5) U1 = 0 removes it.
    Ankle,
}

impl Projection {
    /// Both projections, `rows` first.
    pub const ALL: [Projection; 2] = [Projection::Rows, Projection::Ankle];

    /// The lowercase name used in case files and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Projection::Rows => "rows",
            Projection::Ankle => "ankle",
        }
    }
}

impl fmt::Display for Projection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for Projection {
    type Err = CaseError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Projection::ALL
            .into_iter()
            .find(|p| p.as_str() == s)
            .ok_or_else(|| {
                CaseError::invalid("gait.projection", "\"rows\" or \"ankle\"", format!("{s:?}"))
            })
    }
}

/// The `[gait]` table: the step and the assumptions (6)–(9).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitParams {
    /// T, the period in sin²(πt/T) of (9); the forcing frequency of (14) is Ω = 2π/T.
    #[serde(deserialize_with = "value::number")]
    pub period: f64,
    /// α of (8): θ4,d = θ1,d + α.
    #[serde(deserialize_with = "value::number")]
    pub alpha: f64,
    /// θ1,d(t0), the first boundary condition of (14).
    #[serde(deserialize_with = "value::number")]
    pub theta10: f64,
    /// θ1,d(tf), the second boundary condition of (14).
    #[serde(deserialize_with = "value::number")]
    pub theta1f: f64,
    /// Start of the step.
    #[serde(deserialize_with = "value::number")]
    pub t0: f64,
    /// End of the step.
    #[serde(deserialize_with = "value::number")]
    pub tf: f64,
    /// s in θ5,d = θ1,d + s·sin²(πt/T); s = −1 is (9) as printed.
    #[serde(deserialize_with = "value::number")]
    pub swing_sign: f64,
    /// How (4) is projected onto (14).
    #[serde(deserialize_with = "value::projection")]
    pub projection: Projection,
}

impl Default for GaitParams {
    /// T = 1, α = 0.3, θ10 = 1.4, θ1f = 1.75, [t0, tf] = [0, 1], s = −1, rows.
    fn default() -> Self {
        GaitParams {
            period: 1.0,
            alpha: 0.3,
            theta10: 1.4,
            theta1f: 1.75,
            t0: 0.0,
            tf: 1.0,
            swing_sign: -1.0,
            projection: Projection::Rows,
        }
    }
}

/// The `[control]` table: the gains of (16) and the initial tracking offset.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControlParams {
    /// Diagonal of Kp in (16)–(17) (a scalar in the case file sets all five).
    #[serde(deserialize_with = "value::scalar_or_five")]
    pub kp: [f64; 5],
    /// Diagonal of Kv in (16)–(17).
    #[serde(deserialize_with = "value::scalar_or_five")]
    pub kv: [f64; 5],
    /// θ(t0) − θd(t0); the initial velocity is θ̇d(t0).
    #[serde(deserialize_with = "value::five")]
    pub initial_offset: [f64; 5],
}

impl Default for ControlParams {
    /// Kp = 100, Kv = 20 (critically damped: s² + 20 s + 100 = (s + 10)²), no offset.
    fn default() -> Self {
        ControlParams {
            kp: [100.0; 5],
            kv: [20.0; 5],
            initial_offset: [0.0; 5],
        }
    }
}

/// The `[solver]` table: tolerances of the closed-loop integration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SolverParams {
    /// Relative tolerance.
    #[serde(deserialize_with = "value::number")]
    pub rtol: f64,
    /// Absolute tolerance.
    #[serde(deserialize_with = "value::number")]
    pub atol: f64,
}

impl Default for SolverParams {
    /// rtol = atol = 1e-10.
    fn default() -> Self {
        SolverParams {
            rtol: 1e-10,
            atol: 1e-10,
        }
    }
}

/// The `[robot]` table as written. Every key is an `Option`: a key that is absent takes its
/// value from the robot file named by `file`, or else from Table 1.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub(super) struct RobotTable {
    /// A robot file, relative to the case file's directory.
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_path"
    )]
    pub file: Option<String>,
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_convention"
    )]
    pub convention: Option<Convention>,
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_five"
    )]
    pub mass: Option<[f64; 5]>,
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_five"
    )]
    pub length: Option<[f64; 5]>,
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_five"
    )]
    pub com: Option<[f64; 5]>,
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_five"
    )]
    pub inertia: Option<[f64; 5]>,
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "value::some_number"
    )]
    pub gravity: Option<f64>,
}

/// A whole case file. Serialized, it is the case-file text (`Case::to_toml_string`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub(super) struct CaseFile {
    #[serde(deserialize_with = "value::table")]
    pub robot: RobotTable,
    #[serde(deserialize_with = "value::table")]
    pub gait: GaitParams,
    #[serde(deserialize_with = "value::table")]
    pub control: ControlParams,
    #[serde(deserialize_with = "value::table")]
    pub solver: SolverParams,
}

/// Reads a case file's text into its tables; every error names its key.
pub(super) fn parse(text: &str) -> Result<CaseFile, CaseError> {
    let de = toml::Deserializer::parse(text).map_err(|e| syntax(&e))?;
    serde_path_to_error::deserialize(de).map_err(from_serde)
}

fn syntax(e: &toml::de::Error) -> CaseError {
    CaseError::Syntax {
        message: e.to_string().trim().to_owned(),
    }
}

/// Turns a deserialization error into the [`CaseError`] that names its key: a value error of
/// [`super::value`] becomes [`CaseError::Invalid`]; an error at a key its table does not have
/// (serde's `deny_unknown_fields`) becomes [`CaseError::UnknownTable`] or
/// [`CaseError::UnknownKey`]; anything else comes from the TOML layer itself (a number that
/// overflows) and is reported as TOML, with line and column.
fn from_serde(e: serde_path_to_error::Error<toml::de::Error>) -> CaseError {
    let key = e.path().to_string();
    if let Some((expected, got)) = e
        .inner()
        .message()
        .strip_prefix("expected ")
        .and_then(|m| m.split_once(", got "))
    {
        return CaseError::invalid(key, expected, got);
    }
    let names: Vec<&str> = e
        .path()
        .iter()
        .map(|s| match s {
            Segment::Map { key } => key.as_str(),
            _ => "",
        })
        .collect();
    match names[..] {
        [table] if !keys::<CaseFile>().contains(&table) => CaseError::UnknownTable {
            table: table.to_owned(),
        },
        [table, name] => match table_keys(table) {
            Some(allowed) if !allowed.contains(&name) => CaseError::UnknownKey {
                table: table.to_owned(),
                key,
                allowed,
            },
            _ => syntax(e.inner()),
        },
        _ => syntax(e.inner()),
    }
}

/// The keys of one table.
fn table_keys(table: &str) -> Option<&'static [&'static str]> {
    Some(match table {
        "robot" => keys::<RobotTable>(),
        "gait" => keys::<GaitParams>(),
        "control" => keys::<ControlParams>(),
        "solver" => keys::<SolverParams>(),
        _ => return None,
    })
}

/// The field names of a serde-derived struct, in declaration order, as its derived
/// `Deserialize` passes them to `deserialize_struct`. Asking the derive keeps the schema in one
/// place; the `serde-aux` crate has the same trick (`serde_introspect`) but would bring a
/// dependency tree for ten lines.
pub(super) fn keys<T: DeserializeOwned>() -> &'static [&'static str] {
    let mut fields: &'static [&'static str] = &[];
    let _ = T::deserialize(Probe(&mut fields));
    fields
}

/// A deserializer that records the field list it is asked for and then fails.
struct Probe<'a>(&'a mut &'static [&'static str]);

impl<'de> Deserializer<'de> for Probe<'_> {
    type Error = de::value::Error;

    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
        Err(de::Error::custom("not a struct"))
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Self::Error> {
        *self.0 = fields;
        Err(de::Error::custom("probed"))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
        ignored_any
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_read_off_the_derived_structs() {
        assert_eq!(keys::<CaseFile>(), ["robot", "gait", "control", "solver"]);
        assert_eq!(
            keys::<RobotTable>(),
            [
                "file",
                "convention",
                "mass",
                "length",
                "com",
                "inertia",
                "gravity"
            ]
        );
        assert_eq!(keys::<SolverParams>(), ["rtol", "atol"]);
        // The unknown-table message lists the tables in this order.
        let e = CaseError::UnknownTable { table: "x".into() }.to_string();
        assert!(e.contains(&keys::<CaseFile>().join(", ")), "{e}");
    }

    #[test]
    fn a_serialized_case_file_has_every_key_of_every_table() {
        fn sorted(keys: impl IntoIterator<Item = impl Into<String>>) -> Vec<String> {
            let mut v: Vec<String> = keys.into_iter().map(Into::into).collect();
            v.sort();
            v
        }
        let case = super::super::Case::default();
        let table: toml::Table = case.to_toml_string().parse().unwrap();
        assert_eq!(
            sorted(table.keys().cloned()),
            sorted(keys::<CaseFile>().iter().copied())
        );
        for (name, value) in &table {
            let written = value.as_table().unwrap().keys().cloned();
            // A written case is resolved: `robot.file` is replaced by the values it gave.
            let schema = (table_keys(name).unwrap().iter().copied())
                .filter(|k| !(name == "robot" && *k == "file"));
            assert_eq!(sorted(written), sorted(schema), "[{name}]");
        }
    }
}
