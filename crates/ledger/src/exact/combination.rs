//! The rational combination of given expressions that equals a target exactly and keeps as
//! many of a given set of coefficients (the printed ones) as it can.
//!
//! Columns a_k and the target t are expressions in the normal form; a solution is rational
//! x with Σ x_k a_k = t, which is a linear system over Q on the normal form's terms. Columns
//! that are rational multiples of one another (M13 and M31, or θ1·∂G1/∂θ1 and π·∂G1/∂θ1 at
//! θeq) act only through one combined coefficient, so they are first merged into *classes*
//! (one direction each). When the classes are linearly independent the combined coefficient
//! of every class is unique, and changing exactly one printed coefficient in each class whose
//! printed combined coefficient is wrong is a solution with the fewest changed coefficients
//! possible. When the classes are dependent, the printed combined coefficients are kept
//! greedily (classes with a printed coefficient first, in column order, then the others from
//! the last), each kept when the system stays solvable: a maximal set of kept coefficients,
//! not necessarily a maximum one (that is a sparse-recovery problem).
//!
//! Within a class that must change, the coefficient changed is the first column (in the
//! caller's order) with a non-zero printed coefficient, else the first column: an existing
//! term is corrected before a new one is added.
//!
//! Written here rather than taken from a crate: the linear-algebra crates with exact
//! rationals (la-stack, for example) solve dense, square, fixed-size systems; this one is
//! sparse (a few terms per column among hundreds), rectangular, usually underdetermined,
//! and asks for the solution closest to given coefficients.

use std::collections::btree_map::Entry;
use std::collections::{BTreeMap, HashMap};

use num_traits::{One, Zero};
use symbolic::{Expr, Rational, Term};

/// A sparse vector over the normal form's terms.
type Vector = BTreeMap<Term, Rational>;

/// A sparse combination of classes.
type Combination = BTreeMap<usize, Rational>;

fn vector(e: &Expr) -> Vector {
    e.terms().map(|(t, c)| (t.clone(), c.clone())).collect()
}

/// v += f · w, dropping entries that cancel.
fn axpy<K: Ord + Clone>(v: &mut BTreeMap<K, Rational>, f: &Rational, w: &BTreeMap<K, Rational>) {
    for (k, c) in w {
        let x = f * c;
        match v.entry(k.clone()) {
            Entry::Vacant(e) => {
                if !x.is_zero() {
                    e.insert(x);
                }
            }
            Entry::Occupied(mut o) => {
                *o.get_mut() += x;
                if o.get().is_zero() {
                    o.remove();
                }
            }
        }
    }
}

/// A basis of the span of some classes, by elimination: each member is reduced by every
/// earlier member, so it is zero at their pivots; its pivot is its first remaining term.
#[derive(Default)]
struct Basis {
    members: Vec<(Term, Vector, Combination)>,
}

impl Basis {
    /// Reduces `v` at every pivot in order, keeping `v = Σ comb_c u_c (+ what v started as)`.
    fn reduce(&self, v: &mut Vector, comb: &mut Combination) {
        for (pivot, member, member_comb) in &self.members {
            if let Some(c) = v.get(pivot) {
                let f = -(c / &member[pivot]);
                axpy(v, &f, member);
                axpy(comb, &f, member_comb);
            }
        }
    }

    /// Adds class `c` with unit vector `u`; false if `u` is in the span already.
    fn insert(&mut self, c: usize, u: &Vector) -> bool {
        let mut v = u.clone();
        let mut comb = Combination::from([(c, Rational::one())]);
        self.reduce(&mut v, &mut comb);
        let Some(pivot) = v.keys().next().cloned() else {
            return false;
        };
        self.members.push((pivot, v, comb));
        true
    }

    /// Combined coefficients s with Σ s_c u_c = `target`, if `target` is in the span (the
    /// basic solution: classes that were not inserted get none).
    fn solve(&self, target: &Vector) -> Option<Combination> {
        let mut v = target.clone();
        let mut comb = Combination::new();
        self.reduce(&mut v, &mut comb);
        v.is_empty()
            .then(|| comb.into_iter().map(|(c, x)| (c, -x)).collect())
    }

    fn of(classes: impl IntoIterator<Item = (usize, Vector)>) -> (Basis, bool) {
        let mut b = Basis::default();
        let mut independent = true;
        for (c, u) in classes {
            independent &= b.insert(c, &u);
        }
        (b, independent)
    }
}

/// One class: the unit direction u (leading coefficient 1) and its members (column k with
/// a_k = λ_k u).
struct Class {
    unit: Vector,
    members: Vec<(usize, Rational)>,
    /// Σ printed_k λ_k.
    printed: Rational,
}

/// The unit vectors of the classes not skipped, with their indices.
fn units(classes: &[Class], skip: impl Fn(usize) -> bool) -> Vec<(usize, Vector)> {
    classes
        .iter()
        .enumerate()
        .filter(|(c, _)| !skip(*c))
        .map(|(c, class)| (c, class.unit.clone()))
        .collect()
}

/// Rational coefficients x with Σ x_k `columns`\[k\] = `target` exactly, changing as few of
/// `printed` as the module's rule finds (see the module docs; the column order is the order
/// of preference for the coefficient to change). `None` if `target` is not a rational
/// combination of the columns. `columns` and `printed` have the same length.
pub fn closest(columns: &[Expr], printed: &[Rational], target: &Expr) -> Option<Vec<Rational>> {
    let mut classes: Vec<Class> = Vec::new();
    let mut by_unit: HashMap<Expr, usize> = HashMap::new();
    for (k, (a, p)) in columns.iter().zip(printed).enumerate() {
        let Some((_, lead)) = a.terms().next() else {
            continue; // a zero column: its coefficient changes nothing and is kept
        };
        let lambda = lead.clone();
        let unit = a.scale(&lambda.recip());
        let c = *by_unit.entry(unit).or_insert_with_key(|u| {
            classes.push(Class {
                unit: vector(u),
                members: Vec::new(),
                printed: Rational::zero(),
            });
            classes.len() - 1
        });
        classes[c].printed += p * &lambda;
        classes[c].members.push((k, lambda));
    }
    let target = vector(target);
    let (all, independent) = Basis::of(units(&classes, |_| false));
    let sums: Combination = if independent {
        all.solve(&target)?
    } else {
        all.solve(&target)?;
        greedy(&classes, &target)
    };
    let mut x = printed.to_vec();
    for (c, class) in classes.iter().enumerate() {
        let s = sums.get(&c).cloned().unwrap_or_else(Rational::zero);
        if s == class.printed {
            continue;
        }
        let delta = s - &class.printed;
        let (k, lambda) = class
            .members
            .iter()
            .find(|(k, _)| !printed[*k].is_zero())
            .unwrap_or(&class.members[0]);
        x[*k] = &printed[*k] + delta / lambda;
    }
    Some(x)
}

/// The combined coefficients when the classes are dependent: the printed ones kept greedily
/// (see the module docs), the others from the basic solution over the classes not kept.
fn greedy(classes: &[Class], target: &Vector) -> Combination {
    let (with, without): (Vec<usize>, Vec<usize>) =
        (0..classes.len()).partition(|&c| !classes[c].printed.is_zero());
    let order = with.into_iter().chain(without.into_iter().rev());
    let mut kept = vec![false; classes.len()];
    let rest = |kept: &[bool]| -> Option<Combination> {
        let mut rhs = target.clone();
        for (_, class) in classes.iter().enumerate().filter(|(c, _)| kept[*c]) {
            axpy(&mut rhs, &-class.printed.clone(), &class.unit);
        }
        Basis::of(units(classes, |c| kept[c])).0.solve(&rhs)
    };
    for c in order {
        kept[c] = true;
        if rest(&kept).is_none() {
            kept[c] = false;
        }
    }
    // Solvable: the loop only keeps what leaves the system solvable, and the target is in
    // the span of all classes (checked by the caller) when nothing is kept.
    let mut sums = rest(&kept).unwrap_or_default();
    for (c, class) in classes.iter().enumerate().filter(|(c, _)| kept[*c]) {
        sums.insert(c, class.printed.clone());
    }
    sums
}

#[cfg(test)]
mod tests {
    use super::*;
    use symbolic::{parse, rat, ratio};

    fn exprs(texts: &[&str]) -> Vec<Expr> {
        texts.iter().map(|t| parse(t).unwrap()).collect()
    }

    fn rats(v: &[i64]) -> Vec<Rational> {
        v.iter().map(|&n| rat(n)).collect()
    }

    #[test]
    fn independent_columns_change_only_the_wrong_coefficient() {
        // 2a + b + c wanted, a + b + c printed: only a's coefficient changes.
        let cols = exprs(&["a", "b", "c", "a*b"]);
        let x = closest(&cols, &rats(&[1, 1, 1, 0]), &parse("2*a + b + c").unwrap());
        assert_eq!(x, Some(rats(&[2, 1, 1, 0])));
        // A missing term is added, a wrong one removed.
        let x = closest(
            &cols,
            &rats(&[1, 1, 1, 0]),
            &parse("a + b - 3*a*b").unwrap(),
        );
        assert_eq!(x, Some(rats(&[1, 1, 0, -3])));
        // Columns with several terms, rational coefficients.
        let cols = exprs(&["a + b", "a - b", "c"]);
        let x = closest(&cols, &rats(&[0, 0, 1]), &parse("a + c").unwrap());
        assert_eq!(x, Some(vec![ratio(1, 2), ratio(1, 2), rat(1)]));
    }

    #[test]
    fn no_combination_is_none() {
        let cols = exprs(&["a", "b"]);
        assert_eq!(closest(&cols, &rats(&[1, 1]), &parse("c").unwrap()), None);
        assert_eq!(closest(&cols, &rats(&[1, 1]), &parse("a^2").unwrap()), None);
        // A zero column contributes nothing; its printed coefficient is kept.
        let cols = exprs(&["0", "a"]);
        let x = closest(&cols, &rats(&[5, 1]), &parse("2*a").unwrap());
        assert_eq!(x, Some(rats(&[5, 2])));
    }

    #[test]
    fn duplicate_columns_change_the_printed_one_or_else_the_first() {
        // a appears twice (as M13 and M31 do): a new term goes to the first duplicate.
        let cols = exprs(&["a", "b", "a"]);
        let x = closest(&cols, &rats(&[0, 1, 0]), &parse("3*a + b").unwrap());
        assert_eq!(x, Some(rats(&[3, 1, 0])));
        // ... unless the second is printed: it is the one corrected.
        let x = closest(&cols, &rats(&[0, 1, 1]), &parse("3*a + b").unwrap());
        assert_eq!(x, Some(rats(&[0, 1, 3])));
        // Proportional columns share a class: 2a printed with coefficient 1 needs 2 for 4a.
        let cols = exprs(&["a", "2*a"]);
        let x = closest(&cols, &rats(&[0, 1]), &parse("4*a").unwrap());
        assert_eq!(x, Some(rats(&[0, 2])));
        // A printed sum that is right as a whole is kept even if its parts are odd.
        let x = closest(&cols, &rats(&[2, 1]), &parse("4*a").unwrap());
        assert_eq!(x, Some(rats(&[2, 1])));
    }

    #[test]
    fn dependent_columns_keep_the_printed_coefficients_greedily() {
        // a + b is a combination of a and b: a + b + c is reached by changing b alone
        // (0 → 1), not by the two changes a → 0, (a + b) → 1.
        let cols = exprs(&["a", "b", "a + b", "c"]);
        let target = parse("a + b + c").unwrap();
        let x = closest(&cols, &rats(&[1, 0, 0, 1]), &target).unwrap();
        assert_eq!(x, rats(&[1, 1, 0, 1]));
        // Whatever the choice, the solution is exact.
        let sum = cols
            .iter()
            .zip(&x)
            .fold(Expr::zero(), |acc, (a, c)| &acc + &a.scale(c));
        assert_eq!(sum, target);
        // The printed combination (a + b) is kept when it is right.
        let x = closest(&cols, &rats(&[0, 0, 1, 0]), &parse("a + b + 2*c").unwrap());
        assert_eq!(x, Some(rats(&[0, 0, 1, 2])));
        // Still none when the target is outside the span.
        assert_eq!(
            closest(&cols, &rats(&[1, 0, 0, 1]), &parse("d").unwrap()),
            None
        );
    }
}
