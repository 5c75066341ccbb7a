//! Exact cos and sin of rational multiples of π: the atoms `cos(k*pi/M)`
//! of [`Angle::PiOver`], kept in a
//! canonical basis so that equal numbers are structurally equal.
//!
//! For an even M, cos(jπ/M) and sin(jπ/M) lie in the real subfield of the
//! cyclotomic field Q(ζ), ζ = e^{iπ/M} a primitive 2M-th root of unity, of
//! dimension φ(2M)/2 over Q. The atoms cos(kπ/M), 0 ≤ k ≤ M/2, span it, but
//! they are not independent unless M is a power of two: cos(π/3) = 1/2,
//! cos(π/5) − cos(2π/5) = 1/2. So each field has a basis, chosen greedily:
//! k = 0 (the number 1), then each k = 1, 2, … whose cos(kπ/M) is
//! independent of those before, decided exactly in the power basis of Q(ζ)
//! (polynomials in ζ of degree < φ(2M), reduced by the cyclotomic
//! polynomial Φ_2M). Every cos(jπ/M) and sin(jπ/M) is then one fixed
//! rational combination of the basis atoms, computed once per M.
//!
//! The basis depends on M, so expressions of one field compare structurally;
//! two fields meet in [`Expr::in_pi_field`](crate::algebra::expr::Expr::in_pi_field),
//! which rewrites both in their least common field.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! // cos(π/6)² = 3/4, cos(π/3) = 1/2, sin(π/6) = 1/2: exact, no √3.
//! let e: Expr = "cos(pi/6)^2 + cos(2*pi/6) + sin(pi/6)".parse().unwrap();
//! assert_eq!(e, "7/4".parse().unwrap());
//! ```

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use num_bigint::BigInt;
use num_traits::{One, Zero};

use crate::algebra::rational::Rational;
use crate::algebra::symbol::Angle;
use crate::algebra::trig::{Func, Trig};

/// The largest M of an atom `cos(k*pi/M)`: 360, a stage angle in steps of
/// half a degree. Its basis takes about a second to build (once); a larger
/// field is refused by the constructors, not approximated.
pub const MAX_PI_DENOMINATOR: u32 = 360;

/// One field: the expansion of cos(jπ/M), 0 ≤ j ≤ M/2, in the basis.
#[derive(Debug)]
struct Field {
    /// `expansion[j]`: (coefficient, k) with k a basis index (0 for 1).
    expansion: Vec<Vec<(Rational, u64)>>,
}

/// An echelon row: its pivot column, its vector, and the combination of
/// basis cosines (k, coefficient) it stands for.
type EchelonRow = (usize, Vec<Rational>, Vec<(u64, Rational)>);

/// Φ_n, coefficients from x⁰ up (monic, integer).
fn cyclotomic_polynomial(n: usize, memo: &mut HashMap<usize, Vec<i64>>) -> Vec<i64> {
    if let Some(p) = memo.get(&n) {
        return p.clone();
    }
    // x^n − 1 divided by Φ_d for every proper divisor d of n.
    let mut p = vec![0i64; n + 1];
    p[0] = -1;
    p[n] = 1;
    for d in (1..n).filter(|d| n.is_multiple_of(*d)) {
        let q = cyclotomic_polynomial(d, memo);
        p = divide_monic(&p, &q);
    }
    memo.insert(n, p.clone());
    p
}

/// The exact quotient of `p` by the monic `q` (integer coefficients).
fn divide_monic(p: &[i64], q: &[i64]) -> Vec<i64> {
    let (dp, dq) = (p.len() - 1, q.len() - 1);
    let mut r = p.to_vec();
    let mut out = vec![0i64; dp - dq + 1];
    for i in (0..=dp - dq).rev() {
        let c = r[i + dq];
        out[i] = c;
        for (j, &qj) in q.iter().enumerate() {
            r[i + j] = r[i + j]
                .checked_sub(
                    c.checked_mul(qj)
                        .expect("a cyclotomic coefficient past i64"),
                )
                .expect("a cyclotomic coefficient past i64");
        }
    }
    debug_assert!(r.iter().all(|&x| x == 0), "Φ_d divides x^n − 1");
    out
}

impl Field {
    fn new(m: u32) -> Field {
        assert!(
            m >= 2 && m.is_multiple_of(2),
            "a field of cos(k*pi/M) needs an even M"
        );
        let n = 2 * m as usize;
        let phi = cyclotomic_polynomial(n, &mut HashMap::new());
        let degree = phi.len() - 1;
        // ζ^e in the power basis, for e = 0 … n−1.
        let mut powers = Vec::with_capacity(n);
        let mut r = vec![0i64; degree];
        r[0] = 1;
        for _ in 0..n {
            powers.push(r.clone());
            let top = r[degree - 1];
            r.rotate_right(1);
            r[0] = 0;
            for (j, x) in r.iter_mut().enumerate() {
                *x = x
                    .checked_sub(top.checked_mul(phi[j]).expect("a power of ζ past i64"))
                    .expect("a power of ζ past i64");
            }
        }
        // 2·cos(jπ/M) = ζ^j + ζ^{−j}.
        let vector = |j: usize| -> Vec<Rational> {
            (0..degree)
                .map(|i| {
                    Rational::from_integer(BigInt::from(powers[j][i] + powers[(n - j) % n][i]))
                })
                .collect()
        };
        // Echelon rows: (pivot column, vector, its combination of basis k's).
        let mut rows: Vec<EchelonRow> = Vec::new();
        let mut expansion = Vec::with_capacity(m as usize / 2 + 1);
        for j in 0..=m as usize / 2 {
            let mut v = vector(j);
            let mut comb: Vec<(u64, Rational)> = Vec::new();
            for (pivot, row, row_comb) in &rows {
                if v[*pivot].is_zero() {
                    continue;
                }
                let f = &v[*pivot] / &row[*pivot];
                for (x, y) in v.iter_mut().zip(row) {
                    if !y.is_zero() {
                        *x -= &f * y;
                    }
                }
                for (k, c) in row_comb {
                    add(&mut comb, *k, &(&f * c));
                }
            }
            // v_j − Σ f·row = residual; each row is Σ comb·v_k.
            match v.iter().position(|x| !x.is_zero()) {
                None => expansion.push(sorted(comb)),
                Some(pivot) => {
                    let mut own: Vec<(u64, Rational)> =
                        comb.iter().map(|(k, c)| (*k, -c)).collect();
                    add(&mut own, j as u64, &Rational::one());
                    rows.push((pivot, v, own));
                    expansion.push(vec![(Rational::one(), j as u64)]);
                }
            }
        }
        Field { expansion }
    }
}

/// Adds c·v_k to a sparse combination.
fn add(comb: &mut Vec<(u64, Rational)>, k: u64, c: &Rational) {
    match comb.iter().position(|(x, _)| *x == k) {
        Some(i) => {
            comb[i].1 += c;
            if comb[i].1.is_zero() {
                comb.remove(i);
            }
        }
        None if !c.is_zero() => comb.push((k, c.clone())),
        None => {}
    }
}

/// The combination of 2·cos(jπ/M) in the 2·cos(kπ/M) is that of the
/// cosines (both sides doubled; k = 0 is 2·cos 0 = 2·1), sorted by k.
fn sorted(mut comb: Vec<(u64, Rational)>) -> Vec<(Rational, u64)> {
    comb.sort_by_key(|(k, _)| *k);
    comb.into_iter().map(|(k, c)| (c, k)).collect()
}

fn field(m: u32) -> Arc<Field> {
    static FIELDS: OnceLock<Mutex<HashMap<u32, Arc<Field>>>> = OnceLock::new();
    let fields = FIELDS.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(f) = fields.lock().expect("the field cache").get(&m) {
        return Arc::clone(f);
    }
    // Built outside the lock: two threads may both build it, never block.
    let f = Arc::new(Field::new(m));
    let mut map = fields.lock().expect("the field cache");
    Arc::clone(map.entry(m).or_insert(f))
}

/// `func(multiple·π/m)` in the basis of field m: (coefficient, atom) with
/// `None` for the number 1. `m` is even and at most [`MAX_PI_DENOMINATOR`].
pub(crate) fn reduce(m: u32, func: Func, multiple: i128) -> Vec<(Rational, Option<Trig>)> {
    let two_m = 2 * i128::from(m);
    let half = i128::from(m / 2);
    // sin x = cos(π/2 − x).
    let j = match func {
        Func::Cos => multiple,
        Func::Sin => half - multiple,
    };
    let mut j = j.rem_euclid(two_m);
    if j > i128::from(m) {
        j = two_m - j;
    }
    let mut sign = Rational::one();
    if j > half {
        j = i128::from(m) - j;
        sign = -sign;
    }
    let index = usize::try_from(j).expect("0 ≤ j ≤ M/2");
    field(m).expansion[index]
        .iter()
        .map(|(c, k)| {
            let atom = (*k != 0).then_some(Trig {
                func: Func::Cos,
                multiple: *k,
            });
            (&sign * c, atom)
        })
        .collect()
}

/// `func(multiple·angle)` as (coefficient, atom) pairs, `None` for 1: one
/// normalised atom, or for [`Angle::PiOver`] its field's basis expansion.
pub(crate) fn atom_parts(
    angle: Angle,
    func: Func,
    multiple: i128,
) -> Vec<(Rational, Option<Trig>)> {
    match angle {
        Angle::PiOver(m) => reduce(m, func, multiple),
        _ => match Trig::normalise(func, multiple) {
            None => Vec::new(),
            Some((sign, atom)) => vec![(Rational::from_integer(BigInt::from(sign)), atom)],
        },
    }
}

/// The parts of a product-to-sum of one angle's atoms, each in the basis
/// when the angle is a [`Angle::PiOver`] (the others are already normal).
pub(crate) fn in_basis(
    angle: Angle,
    parts: Vec<(Rational, Option<Trig>)>,
) -> Vec<(Rational, Option<Trig>)> {
    if !matches!(angle, Angle::PiOver(_)) {
        return parts;
    }
    parts
        .into_iter()
        .flat_map(|(c, t)| match t {
            None => vec![(c, None)],
            Some(t) => atom_parts(angle, t.func, i128::from(t.multiple))
                .into_iter()
                .map(|(k, u)| (&c * k, u))
                .collect(),
        })
        .collect()
}

/// The basis indices k ≥ 1 of field m: its atoms are cos(kπ/m).
pub fn pi_field_basis(m: u32) -> Vec<u64> {
    let f = field(m);
    let mut out: Vec<u64> = f
        .expansion
        .iter()
        .enumerate()
        .filter(|(j, e)| *j > 0 && e.len() == 1 && e[0].1 == *j as u64 && e[0].0.is_one())
        .map(|(j, _)| j as u64)
        .collect();
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn euler_phi(n: u32) -> u32 {
        (1..=n).filter(|k| num_integer::gcd(*k, n) == 1).count() as u32
    }

    #[test]
    fn cyclotomic_polynomials_are_the_known_ones() {
        let mut memo = HashMap::new();
        assert_eq!(cyclotomic_polynomial(1, &mut memo), vec![-1, 1]);
        assert_eq!(cyclotomic_polynomial(4, &mut memo), vec![1, 0, 1]);
        assert_eq!(cyclotomic_polynomial(12, &mut memo), vec![1, 0, -1, 0, 1]);
        // Φ_105 is the first with a coefficient −2.
        assert!(cyclotomic_polynomial(105, &mut memo).contains(&-2));
    }

    #[test]
    fn each_basis_has_the_dimension_of_the_real_field() {
        for m in [2u32, 4, 6, 8, 10, 12, 18, 24, 30, 36, 60, 90] {
            let dim = pi_field_basis(m).len() as u32 + 1;
            assert_eq!(dim, euler_phi(2 * m) / 2, "M = {m}");
        }
    }

    #[test]
    fn every_reduction_has_the_value_of_its_atom() {
        // Tolerance 1e-13: sums of at most M/2 basis cosines of size ≤ 1
        // with small rational coefficients, each rounded to 1 ulp.
        for m in [6u32, 10, 12, 18, 30] {
            for k in -40i128..40 {
                for func in [Func::Cos, Func::Sin] {
                    let x = k as f64 * std::f64::consts::PI / f64::from(m);
                    let want = match func {
                        Func::Cos => x.cos(),
                        Func::Sin => x.sin(),
                    };
                    let got: f64 = reduce(m, func, k)
                        .iter()
                        .map(|(c, t)| {
                            let c = num_traits::ToPrimitive::to_f64(c).unwrap();
                            c * t.map_or(1.0, |t| {
                                (t.multiple as f64 * std::f64::consts::PI / f64::from(m)).cos()
                            })
                        })
                        .sum();
                    assert!(
                        (got - want).abs() < 1e-13,
                        "M {m} {func:?} {k}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn dependent_cosines_reduce_to_rationals_and_basis_atoms() {
        // cos(π/3) = 1/2 in the field of M = 6; cos(2π/10) = cos(π/10·2)
        // is cos(π/5) = 1/2 + cos(2π/5), one of the two in the basis.
        assert_eq!(
            reduce(6, Func::Cos, 2),
            vec![(Rational::new(1.into(), 2.into()), None)]
        );
        let r = reduce(10, Func::Cos, 2);
        let s = reduce(10, Func::Cos, 4);
        assert!(r.len() == 1 || s.len() == 1, "one of them is a basis atom");
        assert!(
            r.len() + s.len() == 3,
            "the other is 1/2 ± the first: {r:?} {s:?}"
        );
    }
}
