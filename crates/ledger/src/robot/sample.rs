//! The parameter samples of a robot file: the file's own values, and perturbed copies in
//! which every parameter given as a plain number is scaled by (1 + 0.2 u), u ~ U(−1, 1), and
//! every parameter given by an expression (`l = "a + b"`) is recomputed from the others, as
//! the file defines it. Every number of the robot (lengths, masses, points, the slope) is then
//! re-evaluated from its expression, so a perturbed spec is the file read with other values.

use std::collections::HashMap;

use exmex::prelude::*;
use model::spec::{Angle, Quantity, RobotSpec};

use crate::rng::Rng;

/// A quantity's expression that did not evaluate (cannot happen for a spec the robot-file
/// reader accepted, whose expressions all evaluated once; kept as an error, not a panic).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("robot expression `{expr}`: {message}")]
pub struct SampleError {
    /// The expression.
    pub expr: String,
    /// What went wrong.
    pub message: String,
}

/// Whether a parameter is given as a plain number (then the sampler perturbs it).
pub fn is_plain_number(q: &Quantity) -> bool {
    q.expr.trim().parse::<f64>().is_ok()
}

fn eval(expr: &str, values: &HashMap<String, f64>) -> Result<f64, SampleError> {
    let err = |message: String| SampleError {
        expr: expr.to_string(),
        message,
    };
    if let Ok(v) = expr.trim().parse::<f64>() {
        return Ok(v);
    }
    if let Some(&v) = values.get(expr.trim()) {
        return Ok(v);
    }
    let flat = FlatEx::<f64>::parse(expr).map_err(|e| err(e.to_string()))?;
    let args = flat
        .var_names()
        .iter()
        .map(|n| {
            values
                .get(n)
                .copied()
                .ok_or_else(|| err(format!("unknown symbol `{n}`")))
        })
        .collect::<Result<Vec<f64>, SampleError>>()?;
    flat.eval(&args).map_err(|e| err(e.to_string()))
}

fn set(q: &mut Quantity, values: &HashMap<String, f64>) -> Result<(), SampleError> {
    q.value = eval(&q.expr, values)?;
    Ok(())
}

/// `spec` with its parameters' plain numbers replaced by `numbers` (by parameter index;
/// `None` keeps the file's), every derived parameter and every number of the robot
/// re-evaluated.
pub fn with_numbers(spec: &RobotSpec, numbers: &[Option<f64>]) -> Result<RobotSpec, SampleError> {
    let mut s = spec.clone();
    let mut values = HashMap::new();
    for (k, p) in s.parameters.iter_mut().enumerate() {
        match numbers.get(k).copied().flatten() {
            Some(v) if is_plain_number(&p.quantity) => p.quantity.value = v,
            _ => set(&mut p.quantity, &values)?,
        }
        values.insert(p.name.clone(), p.quantity.value);
    }
    set(&mut s.gravity, &values)?;
    for l in &mut s.links {
        for q in [
            &mut l.at,
            &mut l.length,
            &mut l.com,
            &mut l.com_across,
            &mut l.mass,
            &mut l.inertia,
        ] {
            set(q, &values)?;
        }
        if let Angle::Relative { offset, .. } = &mut l.angle {
            set(offset, &values)?;
        }
    }
    for m in &mut s.point_masses {
        for q in [&mut m.at, &mut m.across, &mut m.mass] {
            set(q, &values)?;
        }
    }
    for p in &mut s.points {
        for q in [&mut p.at, &mut p.across] {
            set(q, &values)?;
        }
    }
    if let Some(w) = &mut s.walking {
        set(&mut w.slope, &values)?;
    }
    Ok(s)
}

/// A perturbed copy of `spec` (see the module docs).
pub fn perturbed(spec: &RobotSpec, rng: &mut Rng) -> Result<RobotSpec, SampleError> {
    let numbers: Vec<Option<f64>> = spec
        .parameters
        .iter()
        .map(|p| {
            let u = rng.uniform(-1.0, 1.0);
            is_plain_number(&p.quantity).then_some(p.quantity.value * (1.0 + 0.2 * u))
        })
        .collect();
    with_numbers(spec, &numbers)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn compass() -> RobotSpec {
        model::robot_file::parse_str(include_str!("../../../../robots/compass-gait.toml"))
            .expect("shipped file")
    }

    /// Re-evaluating the file with its own numbers gives the file back, bit for bit (the same
    /// expressions through the same evaluator).
    #[test]
    fn the_files_own_numbers_give_the_file_back() {
        let spec = compass();
        assert_eq!(with_numbers(&spec, &[]).unwrap(), spec);
    }

    /// A perturbed sample scales the plain numbers within ±20 %, recomputes l = a + b, and
    /// carries the new values into every number that is written with them.
    #[test]
    #[allow(
        clippy::float_cmp,
        reason = "each number is the same value evaluated once and copied, or the same sum"
    )]
    fn perturbed_parameters_flow_into_the_robot() {
        let spec = compass();
        let mut rng = Rng::new(11);
        for _ in 0..20 {
            let p = perturbed(&spec, &mut rng).unwrap();
            let v = |s: &RobotSpec, n: &str| {
                s.parameters
                    .iter()
                    .find(|x| x.name == n)
                    .unwrap()
                    .quantity
                    .value
            };
            for n in ["m", "mH", "a", "b", "g"] {
                let r = v(&p, n) / v(&spec, n);
                assert!((0.8..=1.2).contains(&r), "{n}: {r}");
            }
            // a + b in floating point, as exmex computes it.
            assert_eq!(v(&p, "l"), v(&p, "a") + v(&p, "b"));
            assert_eq!(p.links[0].length.value, v(&p, "l"));
            assert_eq!(p.links[1].com.value, v(&p, "b"));
            assert_eq!(p.point_masses[0].mass.value, v(&p, "mH"));
            assert_eq!(p.gravity.value, v(&p, "g"));
        }
    }
}
