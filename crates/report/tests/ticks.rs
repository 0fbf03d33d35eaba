//! Tick positions and tick labels of the shared figure style.

use proptest::prelude::*;
use report::style::{TickLabels, format_value, nice_ticks, power_of_ten, widen_range};

fn labels(lo: f64, hi: f64) -> Vec<String> {
    TickLabels::labels(&nice_ticks(lo, hi, 6))
}

fn assert_distinct(l: &[String]) {
    for (i, a) in l.iter().enumerate() {
        for b in &l[i + 1..] {
            assert_ne!(a, b, "two ticks share a label in {l:?}");
        }
    }
}

#[test]
fn nano_range_is_not_a_column_of_zeros() {
    let l = labels(0.0, 1e-9);
    assert!(l.len() >= 3, "{l:?}");
    assert_distinct(&l);
    assert_eq!(l.iter().filter(|s| s.as_str() == "0").count(), 1, "{l:?}");
    assert!(l.iter().all(|s| s == "0" || s.contains("×10⁻")), "{l:?}");
}

#[test]
fn tiny_width_at_large_offset_keeps_all_digits() {
    // [1, 1 + 1e-9]: the labels need ten decimals to differ.
    let l = labels(1.0, 1.0 + 1e-9);
    assert!(l.len() >= 3, "{l:?}");
    assert_distinct(&l);
    assert!(l[0].starts_with("1.000000000"), "{l:?}");
}

#[test]
fn negative_values_use_the_minus_sign() {
    let l = labels(-3.0, -1.0);
    assert_distinct(&l);
    assert!(l.iter().all(|s| s.starts_with('−')), "{l:?}");
    assert!(!l.iter().any(|s| s.contains('-')), "{l:?}");
}

#[test]
fn zero_width_range_is_widened() {
    assert_eq!(widen_range(0.0, 0.0), (-1.0, 1.0));
    let (lo, hi) = widen_range(2.0, 2.0);
    assert!(lo < 2.0 && hi > 2.0);
    let l = labels(2.0, 2.0);
    assert!(l.len() >= 2);
    assert_distinct(&l);
    let l = labels(f64::NAN, 1.0);
    assert!(l.len() >= 2);
}

#[test]
fn unit_range_has_one_decimal_and_plain_zero() {
    let l = labels(0.0, 1.0);
    assert_eq!(l, ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
}

#[test]
fn large_values_use_one_exponent() {
    let l = labels(0.0, 2e6);
    assert_distinct(&l);
    assert!(l.iter().skip(1).all(|s| s.ends_with("×10⁶")), "{l:?}");
}

#[test]
fn powers_of_ten_use_superscripts() {
    assert_eq!(power_of_ten(-9), "10⁻⁹");
    assert_eq!(power_of_ten(0), "10⁰");
    assert_eq!(power_of_ten(12), "10¹²");
}

#[test]
fn annotation_values() {
    assert_eq!(format_value(0.0), "0");
    assert_eq!(format_value(0.02), "0.0200");
    assert_eq!(format_value(-62.0), "−62.0");
    assert_eq!(format_value(1.234e-9), "1.23×10⁻⁹");
    assert_eq!(format_value(4.0e5), "4.00×10⁵");
}

proptest! {
    /// Any finite range of non-negligible width gets 2..=13 ascending ticks inside it, with
    /// pairwise different labels.
    #[test]
    fn ticks_inside_and_labels_distinct(lo in -1e6f64..1e6, width_exp in -9.0f64..6.0) {
        let width = 10f64.powf(width_exp) * (1.0 + lo.abs());
        let hi = lo + width;
        let t = nice_ticks(lo, hi, 6);
        prop_assert!(t.values.len() >= 2 && t.values.len() <= 13, "{:?}", t.values);
        // The slack of nice_ticks is 1e-9 of a step; allow that plus rounding of k·step.
        let slack = t.step * 1e-6;
        for w in t.values.windows(2) {
            prop_assert!(w[1] > w[0]);
        }
        prop_assert!(t.values[0] >= lo - slack && *t.values.last().unwrap() <= hi + slack);
        let l = TickLabels::labels(&t);
        for (i, a) in l.iter().enumerate() {
            for b in &l[i + 1..] {
                prop_assert_ne!(a, b);
            }
        }
    }
}
