//! The case file (DESIGN.md "Case file"): robot, gait, controller and solver settings, and the
//! three keys that make up a [`Reading`] of the paper.
//!
//! Every key is optional; the defaults are Table 1 and the project's default gait. Unknown
//! tables and keys, wrong types and shapes, non-finite numbers and out-of-range values are
//! errors that name the key ("gait.period: expected a positive finite number, got -1").
//! A centre of mass outside its link is a [`Warning`].

use std::fmt;
use std::str::FromStr;

use model::{Convention, Params, Robot};
use serde::{Deserialize, Serialize};
use toml::Value;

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
        match s {
            "rows" => Ok(Projection::Rows),
            "ankle" => Ok(Projection::Ankle),
            other => Err(CaseError::invalid(
                "gait.projection",
                "\"rows\" or \"ankle\"",
                format!("{other:?}"),
            )),
        }
    }
}

/// The `[gait]` table: the step and the assumptions (6)–(9).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitParams {
    /// T, the period in sin²(πt/T) of (9); the forcing frequency of (14) is Ω = 2π/T.
    pub period: f64,
    /// α of (8): θ4,d = θ1,d + α.
    pub alpha: f64,
    /// θ1,d(t0), the first boundary condition of (14).
    pub theta10: f64,
    /// θ1,d(tf), the second boundary condition of (14).
    pub theta1f: f64,
    /// Start of the step.
    pub t0: f64,
    /// End of the step.
    pub tf: f64,
    /// s in θ5,d = θ1,d + s·sin²(πt/T); s = −1 is (9) as printed.
    pub swing_sign: f64,
    /// How (4) is projected onto (14).
    pub projection: Projection,
}

impl Default for GaitParams {
    /// DESIGN.md: T = 1, α = 0.3, θ10 = 1.4, θ1f = 1.75, [t0, tf] = [0, 1], s = −1, rows.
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
    pub kp: [f64; 5],
    /// Diagonal of Kv in (16)–(17).
    pub kv: [f64; 5],
    /// θ(t0) − θd(t0); the initial velocity is θ̇d(t0).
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
    pub rtol: f64,
    /// Absolute tolerance.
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

/// Something legal but suspicious in a case, e.g. a centre of mass outside its link.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct Warning {
    /// The key, e.g. `robot.com[2]`.
    pub key: String,
    /// What is suspicious.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}

impl From<model::ParamWarning> for Warning {
    fn from(w: model::ParamWarning) -> Self {
        Warning {
            key: w.key,
            message: w.message,
        }
    }
}

/// A complete case: the robot, its convention, the gait, the controller and the solver.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Case {
    /// `[robot]` physical parameters (Table 1 by default).
    pub robot: Params,
    /// `robot.convention`: how the swing links point.
    pub convention: Convention,
    /// `[gait]`.
    pub gait: GaitParams,
    /// `[control]`.
    pub control: ControlParams,
    /// `[solver]`.
    pub solver: SolverParams,
}

/// One reading of the paper: the three keys the ledger varies.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Reading {
    /// `robot.convention`.
    pub convention: Convention,
    /// `gait.swing_sign` (−1 or 1).
    pub swing_sign: f64,
    /// `gait.projection`.
    pub projection: Projection,
}

impl Default for Reading {
    fn default() -> Self {
        Reading::base()
    }
}

impl Reading {
    /// The paper's own reading: convention `printed`, s = −1, projection `rows`.
    pub fn base() -> Reading {
        Reading {
            convention: Convention::Printed,
            swing_sign: -1.0,
            projection: Projection::Rows,
        }
    }

    /// All eight readings: the base first, then those with one key changed, two, and three,
    /// each group in key order (convention, swing_sign, projection).
    pub fn all() -> [Reading; 8] {
        let b = Reading::base();
        let c = |r: Reading| Reading {
            convention: Convention::Hanging,
            ..r
        };
        let s = |r: Reading| Reading {
            swing_sign: 1.0,
            ..r
        };
        let p = |r: Reading| Reading {
            projection: Projection::Ankle,
            ..r
        };
        [b, c(b), s(b), p(b), c(s(b)), c(p(b)), s(p(b)), c(s(p(b)))]
    }

    /// How many of the three keys differ from [`Reading::base`].
    #[allow(clippy::float_cmp, reason = "swing_sign is exactly -1 or 1")]
    pub fn changes(&self) -> usize {
        let b = Reading::base();
        usize::from(self.convention != b.convention)
            + usize::from(self.swing_sign != b.swing_sign)
            + usize::from(self.projection != b.projection)
    }

    /// "" for the base, otherwise the keys differing from the base joined by commas in key
    /// order, e.g. "robot.convention=hanging,gait.swing_sign=1,gait.projection=ankle".
    #[allow(clippy::float_cmp, reason = "swing_sign is exactly -1 or 1")]
    pub fn label(&self) -> String {
        let b = Reading::base();
        let mut parts = Vec::new();
        if self.convention != b.convention {
            parts.push(format!("robot.convention={}", self.convention));
        }
        if self.swing_sign != b.swing_sign {
            parts.push(format!("gait.swing_sign={}", self.swing_sign));
        }
        if self.projection != b.projection {
            parts.push(format!("gait.projection={}", self.projection));
        }
        parts.join(",")
    }

    /// Parses a [`Reading::label`] (keys in any order; "" is the base).
    pub fn from_label(label: &str) -> Result<Reading, CaseError> {
        let bad = |reason: String| CaseError::BadReading {
            label: label.to_owned(),
            reason,
        };
        let mut r = Reading::base();
        for part in label.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, value) = part
                .split_once('=')
                .ok_or_else(|| bad(format!("{part:?} is not key=value")))?;
            match key.trim() {
                "robot.convention" => {
                    r.convention = value
                        .trim()
                        .parse()
                        .map_err(|e: model::ParseConventionError| bad(e.to_string()))?;
                }
                "gait.swing_sign" => {
                    r.swing_sign = match value.trim() {
                        "1" | "1.0" | "+1" => 1.0,
                        "-1" | "-1.0" => -1.0,
                        other => {
                            return Err(bad(format!(
                                "gait.swing_sign must be -1 or 1, got {other:?}"
                            )));
                        }
                    };
                }
                "gait.projection" => {
                    r.projection = value
                        .trim()
                        .parse()
                        .map_err(|e: CaseError| bad(e.to_string()))?;
                }
                other => return Err(bad(format!("unknown reading key {other:?}"))),
            }
        }
        Ok(r)
    }
}

impl fmt::Display for Reading {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.changes() == 0 {
            f.write_str("base")
        } else {
            f.write_str(&self.label())
        }
    }
}

const ROBOT_KEYS: &[&str] = &["convention", "mass", "length", "com", "inertia", "gravity"];
const GAIT_KEYS: &[&str] = &[
    "period",
    "alpha",
    "theta10",
    "theta1f",
    "t0",
    "tf",
    "swing_sign",
    "projection",
];
const CONTROL_KEYS: &[&str] = &["kp", "kv", "initial_offset"];
const SOLVER_KEYS: &[&str] = &["rtol", "atol"];

/// The scalar keys [`Case::set`] and [`Case::get`] accept. Array keys also take an index
/// `[0]`..`[4]` (0-based, as in the model: `robot.mass[2]` is the torso); without one they set
/// all five values.
pub const SCALAR_KEYS: &[&str] = &[
    "robot.mass",
    "robot.length",
    "robot.com",
    "robot.inertia",
    "robot.gravity",
    "gait.period",
    "gait.alpha",
    "gait.theta10",
    "gait.theta1f",
    "gait.t0",
    "gait.tf",
    "gait.swing_sign",
    "control.kp",
    "control.kv",
    "control.initial_offset",
    "solver.rtol",
    "solver.atol",
];

fn describe(v: &Value) -> String {
    match v {
        Value::String(s) => format!("the string {s:?}"),
        Value::Integer(i) => i.to_string(),
        Value::Float(f) => f.to_string(),
        Value::Boolean(b) => format!("the boolean {b}"),
        Value::Datetime(d) => format!("the date-time {d}"),
        Value::Array(a) => format!("an array of {} values", a.len()),
        Value::Table(_) => "a table".to_owned(),
    }
}

fn number(key: &str, v: &Value) -> Result<f64, CaseError> {
    match v {
        Value::Float(f) => Ok(*f),
        Value::Integer(i) => Ok(*i as f64),
        other => Err(CaseError::invalid(key, "a number", describe(other))),
    }
}

fn five(key: &str, v: &Value) -> Result<[f64; 5], CaseError> {
    match v {
        Value::Array(a) if a.len() == 5 => {
            let mut out = [0.0; 5];
            for (i, x) in a.iter().enumerate() {
                out[i] = number(&format!("{key}[{i}]"), x)?;
            }
            Ok(out)
        }
        Value::Array(a) => Err(CaseError::invalid(key, "5 values", a.len())),
        other => Err(CaseError::invalid(
            key,
            "an array of 5 numbers",
            describe(other),
        )),
    }
}

fn scalar_or_five(key: &str, v: &Value) -> Result<[f64; 5], CaseError> {
    match v {
        Value::Float(_) | Value::Integer(_) => Ok([number(key, v)?; 5]),
        Value::Array(_) => five(key, v),
        other => Err(CaseError::invalid(
            key,
            "a number or an array of 5 numbers",
            describe(other),
        )),
    }
}

fn string<'a>(key: &str, v: &'a Value, expected: &str) -> Result<&'a str, CaseError> {
    match v {
        Value::String(s) => Ok(s),
        other => Err(CaseError::invalid(key, expected, describe(other))),
    }
}

fn check_keys(
    table: &str,
    t: &toml::Table,
    allowed: &'static [&'static str],
) -> Result<(), CaseError> {
    for k in t.keys() {
        if !allowed.contains(&k.as_str()) {
            return Err(CaseError::UnknownKey {
                table: table.to_owned(),
                key: format!("{table}.{k}"),
                allowed,
            });
        }
    }
    Ok(())
}

fn table<'a>(name: &str, v: &'a Value) -> Result<&'a toml::Table, CaseError> {
    match v {
        Value::Table(t) => Ok(t),
        other => Err(CaseError::invalid(name, "a table", describe(other))),
    }
}

fn positive(key: &str, v: f64) -> Result<(), CaseError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(CaseError::invalid(key, "a positive finite number", v))
    }
}

fn finite(key: &str, v: f64) -> Result<(), CaseError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(CaseError::invalid(key, "a finite number", v))
    }
}

/// The case-file layout of a [`Case`] (convention inside `[robot]`), for serialization.
#[derive(Serialize)]
struct CaseFile<'a> {
    robot: RobotSection<'a>,
    gait: &'a GaitParams,
    control: &'a ControlParams,
    solver: &'a SolverParams,
}

#[derive(Serialize)]
struct RobotSection<'a> {
    convention: Convention,
    #[serde(flatten)]
    params: &'a Params,
}

impl Serialize for Case {
    /// Serializes in the case-file layout of DESIGN.md, so the TOML text round-trips through
    /// [`Case::from_toml_str`].
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        CaseFile {
            robot: RobotSection {
                convention: self.convention,
                params: &self.robot,
            },
            gait: &self.gait,
            control: &self.control,
            solver: &self.solver,
        }
        .serialize(s)
    }
}

impl Case {
    /// Reads a case file (DESIGN.md schema). Missing keys take their defaults; the result is
    /// validated ([`Case::validate`]) and returned with its warnings.
    pub fn from_toml_str(s: &str) -> Result<(Case, Vec<Warning>), CaseError> {
        let doc: toml::Table = s.parse().map_err(|e: toml::de::Error| CaseError::Syntax {
            message: e.to_string().trim().to_owned(),
        })?;
        let mut case = Case::default();
        for (name, value) in &doc {
            match name.as_str() {
                "robot" => case.read_robot(table(name, value)?)?,
                "gait" => case.read_gait(table(name, value)?)?,
                "control" => case.read_control(table(name, value)?)?,
                "solver" => case.read_solver(table(name, value)?)?,
                other => {
                    return Err(CaseError::UnknownTable {
                        table: other.to_owned(),
                    });
                }
            }
        }
        let warnings = case.validate()?;
        Ok((case, warnings))
    }

    /// The case in the case-file TOML layout (round-trips through [`Case::from_toml_str`]).
    pub fn to_toml_string(&self) -> String {
        // Serializing plain numbers, strings and arrays into TOML cannot fail.
        toml::to_string(self).unwrap_or_default()
    }

    fn read_robot(&mut self, t: &toml::Table) -> Result<(), CaseError> {
        check_keys("robot", t, ROBOT_KEYS)?;
        for (k, v) in t {
            let key = format!("robot.{k}");
            match k.as_str() {
                "convention" => {
                    let s = string(&key, v, "\"printed\" or \"hanging\"")?;
                    self.convention = s.parse().map_err(|_| {
                        CaseError::invalid(&key, "\"printed\" or \"hanging\"", format!("{s:?}"))
                    })?;
                }
                "mass" => self.robot.mass = five(&key, v)?,
                "length" => self.robot.length = five(&key, v)?,
                "com" => self.robot.com = five(&key, v)?,
                "inertia" => self.robot.inertia = five(&key, v)?,
                "gravity" => self.robot.gravity = number(&key, v)?,
                _ => unreachable!("keys were checked"),
            }
        }
        Ok(())
    }

    fn read_gait(&mut self, t: &toml::Table) -> Result<(), CaseError> {
        check_keys("gait", t, GAIT_KEYS)?;
        for (k, v) in t {
            let key = format!("gait.{k}");
            let g = &mut self.gait;
            match k.as_str() {
                "projection" => g.projection = string(&key, v, "\"rows\" or \"ankle\"")?.parse()?,
                "period" => g.period = number(&key, v)?,
                "alpha" => g.alpha = number(&key, v)?,
                "theta10" => g.theta10 = number(&key, v)?,
                "theta1f" => g.theta1f = number(&key, v)?,
                "t0" => g.t0 = number(&key, v)?,
                "tf" => g.tf = number(&key, v)?,
                "swing_sign" => g.swing_sign = number(&key, v)?,
                _ => unreachable!("keys were checked"),
            }
        }
        Ok(())
    }

    fn read_control(&mut self, t: &toml::Table) -> Result<(), CaseError> {
        check_keys("control", t, CONTROL_KEYS)?;
        for (k, v) in t {
            let key = format!("control.{k}");
            match k.as_str() {
                "kp" => self.control.kp = scalar_or_five(&key, v)?,
                "kv" => self.control.kv = scalar_or_five(&key, v)?,
                "initial_offset" => self.control.initial_offset = five(&key, v)?,
                _ => unreachable!("keys were checked"),
            }
        }
        Ok(())
    }

    fn read_solver(&mut self, t: &toml::Table) -> Result<(), CaseError> {
        check_keys("solver", t, SOLVER_KEYS)?;
        for (k, v) in t {
            let key = format!("solver.{k}");
            match k.as_str() {
                "rtol" => self.solver.rtol = number(&key, v)?,
                "atol" => self.solver.atol = number(&key, v)?,
                _ => unreachable!("keys were checked"),
            }
        }
        Ok(())
    }

    /// Checks every value; returns the warnings (from [`Params::validate`]) if the case is usable.
    ///
    /// Errors: robot parameters the model rejects; T ≤ 0; non-finite α, θ10, θ1f, t0, tf;
    /// tf ≤ t0; s ∉ {−1, 1}; Kp or Kv entries not positive and finite (positive definite
    /// diagonal gains, as (16) requires); a non-finite initial offset; rtol or atol outside (0, 1).
    #[allow(clippy::float_cmp, reason = "swing_sign must be exactly -1 or 1")]
    pub fn validate(&self) -> Result<Vec<Warning>, CaseError> {
        let warnings = self
            .robot
            .validate()?
            .into_iter()
            .map(Warning::from)
            .collect();
        let g = &self.gait;
        positive("gait.period", g.period)?;
        finite("gait.alpha", g.alpha)?;
        finite("gait.theta10", g.theta10)?;
        finite("gait.theta1f", g.theta1f)?;
        finite("gait.t0", g.t0)?;
        finite("gait.tf", g.tf)?;
        if g.tf <= g.t0 {
            return Err(CaseError::invalid(
                "gait.tf",
                format!("a number greater than gait.t0 = {}", g.t0),
                g.tf,
            ));
        }
        if g.swing_sign != 1.0 && g.swing_sign != -1.0 {
            return Err(CaseError::invalid(
                "gait.swing_sign",
                "-1 or 1",
                g.swing_sign,
            ));
        }
        for (name, values) in [("kp", &self.control.kp), ("kv", &self.control.kv)] {
            for (i, &v) in values.iter().enumerate() {
                positive(&format!("control.{name}[{i}]"), v)?;
            }
        }
        for (i, &v) in self.control.initial_offset.iter().enumerate() {
            finite(&format!("control.initial_offset[{i}]"), v)?;
        }
        for (key, v) in [
            ("solver.rtol", self.solver.rtol),
            ("solver.atol", self.solver.atol),
        ] {
            if !(v.is_finite() && v > 0.0 && v < 1.0) {
                return Err(CaseError::invalid(key, "a number in (0, 1)", v));
            }
        }
        Ok(warnings)
    }

    fn slot(&mut self, key: &str) -> Result<Slot<'_>, CaseError> {
        let unknown = || CaseError::UnknownScalar {
            key: key.to_owned(),
        };
        let (base, index) = match key.split_once('[') {
            Some((base, rest)) => {
                let idx = rest.strip_suffix(']').ok_or_else(unknown)?;
                let i: usize = idx.trim().parse().map_err(|_| unknown())?;
                if i >= 5 {
                    return Err(CaseError::invalid(key, "an index 0..=4", i));
                }
                (base, Some(i))
            }
            None => (key, None),
        };
        fn array(a: &mut [f64; 5], index: Option<usize>) -> Slot<'_> {
            match index {
                Some(i) => Slot::One(&mut a[i]),
                None => Slot::All(a),
            }
        }
        fn scalar(
            x: &mut f64,
            index: Option<usize>,
            err: CaseError,
        ) -> Result<Slot<'_>, CaseError> {
            if index.is_some() {
                Err(err)
            } else {
                Ok(Slot::One(x))
            }
        }
        match base {
            "robot.mass" => Ok(array(&mut self.robot.mass, index)),
            "robot.length" => Ok(array(&mut self.robot.length, index)),
            "robot.com" => Ok(array(&mut self.robot.com, index)),
            "robot.inertia" => Ok(array(&mut self.robot.inertia, index)),
            "control.kp" => Ok(array(&mut self.control.kp, index)),
            "control.kv" => Ok(array(&mut self.control.kv, index)),
            "control.initial_offset" => Ok(array(&mut self.control.initial_offset, index)),
            "robot.gravity" => scalar(&mut self.robot.gravity, index, unknown()),
            "gait.period" => scalar(&mut self.gait.period, index, unknown()),
            "gait.alpha" => scalar(&mut self.gait.alpha, index, unknown()),
            "gait.theta10" => scalar(&mut self.gait.theta10, index, unknown()),
            "gait.theta1f" => scalar(&mut self.gait.theta1f, index, unknown()),
            "gait.t0" => scalar(&mut self.gait.t0, index, unknown()),
            "gait.tf" => scalar(&mut self.gait.tf, index, unknown()),
            "gait.swing_sign" => scalar(&mut self.gait.swing_sign, index, unknown()),
            "solver.rtol" => scalar(&mut self.solver.rtol, index, unknown()),
            "solver.atol" => scalar(&mut self.solver.atol, index, unknown()),
            _ => Err(unknown()),
        }
    }

    /// Sets one scalar for a sweep, e.g. `gait.period`, `robot.mass[3]` (0-based),
    /// `control.kp` (all five) or `control.kp[2]` (see [`SCALAR_KEYS`]), and re-validates the
    /// whole case. On error the case is left unchanged.
    pub fn set(&mut self, key: &str, value: f64) -> Result<(), CaseError> {
        let mut next = self.clone();
        match next.slot(key)? {
            Slot::One(x) => *x = value,
            Slot::All(a) => *a = [value; 5],
        }
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Reads one scalar (same keys as [`Case::set`]; an array key without index gives its first
    /// value).
    pub fn get(&self, key: &str) -> Result<f64, CaseError> {
        let mut copy = self.clone();
        Ok(match copy.slot(key)? {
            Slot::One(x) => *x,
            Slot::All(a) => a[0],
        })
    }

    /// The reading this case is under (its convention, swing sign and projection).
    pub fn reading(&self) -> Reading {
        Reading {
            convention: self.convention,
            swing_sign: self.gait.swing_sign,
            projection: self.gait.projection,
        }
    }

    /// A copy of this case under another reading.
    pub fn with_reading(&self, r: &Reading) -> Case {
        let mut c = self.clone();
        c.convention = r.convention;
        c.gait.swing_sign = r.swing_sign;
        c.gait.projection = r.projection;
        c
    }

    /// The robot of this case.
    pub fn robot(&self) -> Result<Robot, CaseError> {
        Ok(Robot::new(self.robot.clone(), self.convention)?)
    }
}

enum Slot<'a> {
    One(&'a mut f64),
    All(&'a mut [f64; 5]),
}
