//! `DoubleDouble` (src/numeric/real/dd.rs) against an arbitrary-precision oracle,
//! astro-float at 320 bits (three times double-double's 106: the oracle's own
//! rounding, 2^-320, is invisible next to the tolerances below).
//!
//! Inputs are random (proptest) and adversarial: cancellation, ties, the
//! ends of `exp`, arguments of `cos_sin` next to multiples of π/2 and past
//! 2^53 π/2, where the quadrant is no longer in the leading part.
//!
//! Tolerances, with u = 2^-53 (double-double's unit is u² = 2^-106):
//! - `+`, `−`: ≤ 3u² of |a| + |b| for the accurate sum (Joldes, Muller,
//!   Popescu 2017); 2^-104 = 4u² is used.
//! - `×`: ≤ 5u² relative for this two-product form; 2^-102 = 16u².
//! - `÷` (three quotient digits) and `sqrt` (one Newton step from the f64
//!   root): a few u² each; 2^-100 = 64u² relative.
//! - `exp`: the argument is halved s times and the result squared s times,
//!   each squaring doubling the relative error: 2^s·2^-100 relative.
//! - `cos_sin` and the reduction mod 2π: the reduced argument carries the
//!   rounding of k·(π/2) and of the 106-bit π itself, about |x|·2^-104
//!   absolute; |x|·2^-100 + 2^-100 absolute is used.

use astro_float::{BigFloat, Consts, RoundingMode, Sign};
use proptest::prelude::*;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

const PRECISION: usize = 320;
const RM: RoundingMode = RoundingMode::ToEven;

/// hi + lo at 320 bits: exact whenever lo is within 2^-267 of hi, and
/// otherwise rounded at 2^-320, far below every tolerance. (astro-float's
/// `add_full_prec` returned 0 for a zero operand: not used.)
fn big(x: D) -> BigFloat {
    let hi = BigFloat::from_f64(x.hi, PRECISION);
    if x.lo == 0.0 {
        hi
    } else {
        hi.add(&BigFloat::from_f64(x.lo, PRECISION), PRECISION, RM)
    }
}

/// The oracle's value rounded to f64 (to 64 bits, then to 53: a double
/// rounding that only the last bit can see, far below every tolerance).
fn to_f64(x: &BigFloat) -> f64 {
    if x.is_zero() {
        return 0.0;
    }
    let (words, _, sign, exponent, _) = x.as_raw_parts().expect("a finite oracle value");
    let top = *words.last().expect("a mantissa has a word") as f64;
    // value = 0.m · 2^e, the top word holding the leading 64 bits of m.
    let half = (exponent - 64) / 2;
    let magnitude = top * 2f64.powi(half) * 2f64.powi(exponent - 64 - half);
    if sign == Sign::Neg {
        -magnitude
    } else {
        magnitude
    }
}

/// |oracle − got| in f64.
fn off(oracle: &BigFloat, got: D) -> f64 {
    to_f64(&oracle.sub(&big(got), PRECISION, RM)).abs()
}

/// A double-double with a random trailing part inside |lo| ≤ ulp(hi)/2.
fn dd(hi: f64, fraction: f64) -> D {
    D::from(hi) + D::from(hi * fraction * f64::EPSILON * 0.5)
}

fn dd_strategy(range: std::ops::Range<f64>) -> impl Strategy<Value = D> {
    (range, -1.0f64..1.0, 0usize..2).prop_map(|(magnitude, fraction, sign)| {
        let hi = if sign == 0 { magnitude } else { -magnitude };
        dd(hi, fraction)
    })
}

/// A value spread over many binades: mantissa in [1, 2), exponent in range.
fn wide(exponents: std::ops::Range<i32>) -> impl Strategy<Value = D> {
    (1.0f64..2.0, exponents, -1.0f64..1.0, any::<bool>()).prop_map(
        |(mantissa, exponent, fraction, negative)| {
            let hi = mantissa * 2f64.powi(exponent);
            dd(if negative { -hi } else { hi }, fraction)
        },
    )
}

fn check_sum(a: D, b: D) -> Result<(), TestCaseError> {
    let scale = a.hi.abs() + b.hi.abs();
    let sum = big(a).add(&big(b), PRECISION, RM);
    let difference = big(a).sub(&big(b), PRECISION, RM);
    let tolerance = scale * 2f64.powi(-104);
    prop_assert!(off(&sum, a + b) <= tolerance, "{a:?} + {b:?}");
    prop_assert!(off(&difference, a - b) <= tolerance, "{a:?} - {b:?}");
    Ok(())
}

fn check_product(a: D, b: D) -> Result<(), TestCaseError> {
    let product = big(a).mul(&big(b), PRECISION, RM);
    let tolerance = (a.hi * b.hi).abs() * 2f64.powi(-102);
    prop_assert!(off(&product, a * b) <= tolerance, "{a:?} * {b:?}");
    let quotient = big(a).div(&big(b), PRECISION, RM);
    let tolerance = (a.hi / b.hi).abs() * 2f64.powi(-100);
    prop_assert!(off(&quotient, a / b) <= tolerance, "{a:?} / {b:?}");
    Ok(())
}

fn check_sqrt(a: D) -> Result<(), TestCaseError> {
    let a = a.abs();
    let root = big(a).sqrt(PRECISION, RM);
    let tolerance = a.hi.sqrt() * 2f64.powi(-100);
    prop_assert!(off(&root, a.sqrt()) <= tolerance, "sqrt {a:?}");
    Ok(())
}

fn check_exp(a: D, consts: &mut Consts) -> Result<(), TestCaseError> {
    let oracle = big(a).exp(PRECISION, RM, consts);
    let got = a.exp();
    let squarings = (a.hi.abs().log2().ceil() as i32 + 1).max(0);
    let tolerance = to_f64(&oracle).abs() * 2f64.powi(squarings - 100);
    prop_assert!(off(&oracle, got) <= tolerance, "exp {a:?}: {got:?}");
    Ok(())
}

fn trig_tolerance(x: D) -> f64 {
    (x.hi.abs() + 1.0) * 2f64.powi(-100)
}

fn check_cos_sin(x: D, consts: &mut Consts) -> Result<(), TestCaseError> {
    let (c, s) = x.cos_sin();
    let cos = big(x).cos(PRECISION, RM, consts);
    let sin = big(x).sin(PRECISION, RM, consts);
    let tolerance = trig_tolerance(x);
    prop_assert!(
        off(&cos, c) <= tolerance,
        "cos {x:?}: {c:?} vs {}",
        to_f64(&cos)
    );
    prop_assert!(
        off(&sin, s) <= tolerance,
        "sin {x:?}: {s:?} vs {}",
        to_f64(&sin)
    );
    Ok(())
}

/// x − 2π·round(x/2π), the reduction `reduced_turn` computes.
fn check_turn(x: D, consts: &mut Consts) -> Result<(), TestCaseError> {
    let two_pi = consts
        .pi(PRECISION, RM)
        .mul(&BigFloat::from_f64(2.0, 64), PRECISION, RM);
    let turns = big(x)
        .div(&two_pi, PRECISION, RM)
        .add(&BigFloat::from_f64(0.5, 64), PRECISION, RM)
        .floor();
    let oracle = big(x).sub(&turns.mul(&two_pi, PRECISION, RM), PRECISION, RM);
    let got = x.reduced_turn();
    // The oracle lies in [−π, π); the reduction's own rounding may put a
    // value next to ±π on the other side: compare modulo 2π there.
    let difference = to_f64(&oracle) - got.to_f64();
    let wrapped = difference - std::f64::consts::TAU * (difference / std::f64::consts::TAU).round();
    let distance = if wrapped.abs() < difference.abs() && difference.abs() > 1.0 {
        wrapped.abs()
    } else {
        off(&oracle, got)
    };
    prop_assert!(distance <= trig_tolerance(x), "turn {x:?}: {got:?}");
    Ok(())
}

fn consts() -> Consts {
    Consts::new().expect("the oracle's constant cache")
}

#[test]
fn the_oracle_reads_back_what_it_is_given() {
    // The test's own converter, checked: 0.75, −3·2^-60, 1e300 round-trip.
    for x in [0.75, -3.0 * 2f64.powi(-60), 1e300, -1.0e-300] {
        assert_eq!(to_f64(&BigFloat::from_f64(x, PRECISION)), x);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn sums_match_the_oracle(a in wide(-60..60), b in wide(-60..60)) {
        check_sum(a, b)?;
    }

    #[test]
    fn products_and_quotients_match_the_oracle(a in wide(-300..300), b in wide(-300..300)) {
        check_product(a, b)?;
    }

    #[test]
    fn roots_match_the_oracle(a in wide(-600..600)) {
        check_sqrt(a)?;
    }

    #[test]
    fn exp_matches_the_oracle(a in dd_strategy(0.0..700.0).prop_filter("e^x of x < -600 has a subnormal trailing part", |a| a.hi > -600.0)) {
        check_exp(a, &mut consts())?;
    }

    #[test]
    fn cos_sin_match_the_oracle(x in wide(-30..75)) {
        check_cos_sin(x, &mut consts())?;
    }

    #[test]
    fn the_turn_reduction_matches_the_oracle(x in wide(-10..75)) {
        check_turn(x, &mut consts())?;
    }
}

#[test]
fn adversarial_sums_and_products() {
    let tiny = 2f64.powi(-80);
    let cases = [
        (D::from(1.0), D::from(-1.0)),
        (dd(1.0, 0.9), dd(-1.0, 0.9)),
        (dd(1.0, 0.9), dd(-1.0, -0.9)),
        (D::new(1.0, tiny), D::from(-1.0)),
        (D::from(1e16), D::from(1.0)),
        (D::from(1.0), D::from(1e-40)),
        (dd(3.0, 1.0), dd(1.0 / 3.0, -1.0)),
        (D::from(f64::MAX / 4.0), D::from(2.0)),
        (dd(-7.5e-100, 0.3), dd(4.0e150, -0.7)),
    ];
    for (a, b) in cases {
        check_sum(a, b).unwrap();
        check_product(a, b).unwrap();
        check_sqrt(a).unwrap();
    }
}

#[test]
fn adversarial_exponentials() {
    let mut consts = consts();
    for x in [
        0.0, 1e-300, -1e-20, 0.5, -0.5, 1.0, 2.0, -42.0, 300.0, -300.0, 600.0, 709.0, -600.0,
    ] {
        check_exp(D::from(x), &mut consts).unwrap();
    }
}

/// Arguments next to multiples of π/2 (where the reduced argument cancels)
/// and past 2^53·π/2 ≈ 1.4e16, where k = x/(π/2) has its ones digit in
/// the trailing part: sin(1e17) = −0.46453 (it was +0.46453).
#[test]
fn adversarial_arguments_of_cos_sin() {
    let mut consts = consts();
    let half_pi = std::f64::consts::FRAC_PI_2;
    let mut arguments = vec![
        1e17,
        -1e17,
        5.6e16,
        1.4e16,
        2f64.powi(53),
        2f64.powi(60),
        1e22,
        6.3e16,
        3.0e20,
    ];
    for k in [
        1.0,
        2.0,
        3.0,
        4.0,
        1e3 + 1.0,
        1e8 + 3.0,
        9.0e15,
        2f64.powi(53) + 1.0,
    ] {
        arguments.push(k * half_pi);
        arguments.push((k + 0.5) * half_pi);
    }
    for x in arguments {
        check_cos_sin(D::from(x), &mut consts).unwrap();
        check_turn(D::from(x), &mut consts).unwrap();
    }
    // The figure of the report: mpmath's sin(1e17) = −0.4645300.
    let s = D::from(1e17).sin().to_f64();
    assert!((s + 0.464_530_0).abs() < 1e-6, "sin(1e17) = {s}");
}

/// cos x and sin x of a double x by the oracle, reduced by its own 2π at
/// 2600 bits (x < 2^1024 needs 1024 bits of turns above the 320 kept), so
/// that the reference does not rest on astro-float's own reduction.
fn oracle_cos_sin_far(x: f64, consts: &mut Consts) -> (BigFloat, BigFloat) {
    const WIDE: usize = 2600;
    let two_pi = consts
        .pi(WIDE, RM)
        .mul(&BigFloat::from_f64(2.0, 64), WIDE, RM);
    let big_x = BigFloat::from_f64(x, WIDE);
    let turns = big_x
        .div(&two_pi, WIDE, RM)
        .add(&BigFloat::from_f64(0.5, 64), WIDE, RM)
        .floor();
    let reduced = big_x.sub(&turns.mul(&two_pi, WIDE, RM), WIDE, RM);
    (
        reduced.cos(PRECISION, RM, consts),
        reduced.sin(PRECISION, RM, consts),
    )
}

/// Past 2^20 the reduction is exact: 2^-98 absolute at every finite
/// argument (2^-100 is the stated envelope, 2^-98 leaves a factor 4 for the
/// Taylor sum's roundings). The figures of the report: the error was
/// 4.8e-19 at 1e14, 3e-16 at 1e17, 1.4e-11 at 1e22, about 1 from 1e33, and
/// NaN at 1e42, 1e48 and from 5e49.
#[test]
fn cos_sin_hold_their_accuracy_up_to_the_largest_double() {
    let mut consts = consts();
    let tolerance = 2f64.powi(-98);
    let mut arguments = vec![
        1e14, 1e17, -1e17, 1e22, 1e33, 1e42, 1e48, 5e49, 1e100, 1e300,
    ];
    arguments.extend([f64::MAX, -f64::MAX, 2f64.powi(20), 1.234_567e200]);
    for x in arguments {
        let (c, s) = D::from(x).cos_sin();
        let (cos, sin) = oracle_cos_sin_far(x, &mut consts);
        assert!(
            off(&cos, c) <= tolerance,
            "cos {x:e}: {c:?} vs {}",
            to_f64(&cos)
        );
        assert!(
            off(&sin, s) <= tolerance,
            "sin {x:e}: {s:?} vs {}",
            to_f64(&sin)
        );
        // and the turn reduction by the same exact path: cos of it is cos x.
        let (c, _) = D::from(x).reduced_turn().cos_sin();
        assert!(off(&cos, c) <= tolerance, "turn {x:e}: {c:?}");
        assert!(D::from(x).reduced_turn().abs().to_f64() <= std::f64::consts::PI + 1e-15);
    }
    // Never NaN for a finite argument: every decade to f64::MAX.
    for exponent in 0..=308 {
        let x = 1.7 * 10f64.powi(exponent);
        let (c, s) = D::from(x).cos_sin();
        let norm = (c * c + s * s - D::from(1.0)).abs().to_f64();
        assert!(norm < 1e-30, "{x:e}: {c:?} {s:?}");
    }
}
