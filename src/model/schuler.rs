//! The Schuler loop's exact forms (issue 19, `rotmod derive --navigation`):
//! without the Earth rate, with the vertical held and the loop closed, each
//! horizontal channel of the navigation's error-state system is a driven
//! oscillator, δS̈ + ω_s²·δS = f(t), δS(0) = δṠ(0) = 0, x and z apart (the
//! loop's δg = −ω_s²·(δS_x, 0, δS_z) couples neither to the other, and ψ
//! has no loop term without Ω). f is the open loop's δV̇: ΔA_P + ψ × A_P,
//! a sum of t^n·cos(mωt), t^n·sin(mωt).
//!
//! **The solution, by undetermined coefficients.** For each harmonic m the
//! particular solution is C(t)·cos νt + S(t)·sin νt (ν = mω, C and S
//! polynomials), where
//! (ω_s² − ν²)·C + 2ν·S′ + C″ = f_c and (ω_s² − ν²)·S − 2ν·C′ + S″ = f_s.
//! The derivatives lower the degree, so C = −Q_m·(f_c − 2νS′ − C″),
//! S = −Q_m·(f_s + 2νC′ − S″) is found by iterating from 0 to its fixed
//! point, exactly (m = 0: C = (f_0 − C″)/ω_s²). The free response
//! −δS_p(0)·cos ω_sT − δṠ_p(0)·sin(ω_sT)/ω_s brings the start to zero.
//! The convolution ∫ sin(ω_s(T−τ))/ω_s·f(τ)dτ gives the same function but
//! its product-to-sum splits every resonance into 1/(mω ± ω_s) pairs whose
//! recombination is a second canonical form to keep (docs/design.md).
//!
//! **The resonance factors** Q_m = 1/(m²ω² − ω_s²) are symbols (`Q_1`,
//! `Q_2`, …, dimension s²), as `L_x` is for the noise: the algebra has no
//! polynomial denominator. A form is written in one spelling: every term
//! holding Q_m has ω to the power 0 or 1 ([`resonance_reduced`], the
//! partial fractions in ω, unique), so equality stays structural. Q_m is
//! singular at ω = ω_s/m; the forms there are finite (the singularity is
//! removable: the forced and free parts cancel), but a form evaluated near
//! it loses digits, where the numeric closed form
//! (`numeric::navigation`) takes no division by mω − ω_s at all.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! use rotmod::model::schuler::driven_oscillator;
//! use rotmod::model::signal::Signal;
//! // A rotating bias b·cos ωt: δS = b·Q_1·(cos ω_sT − cos ωT).
//! let f = Signal::cos(1) * Signal::constant("D0x".parse().unwrap());
//! let (_, position) = driven_oscillator(&f).unwrap();
//! let by_hand: Expr = "D0x*Q_1*(cos(w_s*T) - cos(w*T))".parse().unwrap();
//! assert_eq!(position, by_hand);
//! ```

use thiserror::Error;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Dimension, Index, SymbolKind, Var};
use crate::algebra::trig::Func;
use crate::model::signal::Signal;

/// The largest harmonic m of ωt whose resonance factor Q_m is declared:
/// the drives are at most quadratic in C (m ≤ 2); two more for headroom.
pub const MAX_HARMONIC: u64 = 4;

const fn resonance_kind(order: u16, text: &'static str, latex: &'static str) -> SymbolKind {
    SymbolKind {
        order,
        text,
        latex,
        dimension: Dimension::new(0, 2),
        angle: false,
    }
}

/// Q_m = 1/(m²ω² − ω_s²), m = 1 … [`MAX_HARMONIC`], after every other
/// kind in the canonical order.
const RESONANCE_KINDS: [SymbolKind; MAX_HARMONIC as usize] = [
    resonance_kind(20, "Q_1", "Q_{1}"),
    resonance_kind(21, "Q_2", "Q_{2}"),
    resonance_kind(22, "Q_3", "Q_{3}"),
    resonance_kind(23, "Q_4", "Q_{4}"),
];

/// The resonance kinds, for the vocabulary.
pub fn resonance_kinds() -> impl Iterator<Item = &'static SymbolKind> {
    const K: &[SymbolKind; MAX_HARMONIC as usize] = &RESONANCE_KINDS;
    K.iter()
}

/// The symbol Q_m, `None` for m = 0 or past [`MAX_HARMONIC`].
pub fn resonance(m: u64) -> Option<Var> {
    let i = usize::try_from(m.checked_sub(1)?).ok()?;
    let kind = resonance_kinds().nth(i)?;
    kind.at(Index::None).map(Var::Symbol)
}

/// The harmonic m of a resonance symbol Q_m.
pub fn resonance_of(v: &Var) -> Option<u64> {
    let s = v.symbol()?;
    (1..=MAX_HARMONIC).find(|&m| {
        resonance(m).and_then(|q| q.symbol().map(|q| q.kind.order)) == Some(s.kind.order)
    })
}

/// The value of Q_m at ω = `rate`, ω_s = `schuler`: 1/(m²ω² − ω_s²),
/// infinite at resonance.
pub fn resonance_value(m: u64, rate: f64, schuler: f64) -> f64 {
    #[allow(clippy::cast_precision_loss)] // m ≤ MAX_HARMONIC
    let k = m as f64;
    1.0 / ((k * rate).powi(2) - schuler * schuler)
}

/// A forcing the forms cannot carry.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum SchulerError {
    /// A harmonic past [`MAX_HARMONIC`] has no resonance symbol.
    #[error(
        "a forcing at harmonic {harmonic} of w*t; the resonance factors Q_1 to Q_{max} are declared"
    )]
    Harmonic {
        /// The harmonic m.
        harmonic: u64,
        /// [`MAX_HARMONIC`].
        max: u64,
    },
}

/// `e` in the canonical spelling of the resonance factors: with
/// m²ω²Q = 1 + ω_s²Q, ω^a·Q^j = ω^(a−2)·(Q^(j−1) + ω_s²Q^j)/m² for a ≥ 2 and
/// ω^a·Q^j = (m²ω^(a+2)Q^j − ω^a·Q^(j−1))/ω_s² for a < 0, until every term
/// holding a Q has ω to the power 0 or 1. Each step moves a towards {0, 1}
/// or lowers j, so it ends. A term holding two different Q is left as it
/// is (the forms, linear in the forcing, have none).
pub fn resonance_reduced(e: &Expr) -> Expr {
    let mut current = e.clone();
    loop {
        let mut changed = false;
        let next = current.map_terms(|m, c| {
            let term = Expr::term(c.clone(), m.clone());
            let held: Vec<(Var, u64)> = m
                .powers()
                .filter(|(_, p)| *p > 0)
                .filter_map(|(v, _)| resonance_of(v).map(|k| (v.clone(), k)))
                .collect();
            let [(q, k)] = &held[..] else {
                return term;
            };
            let a = m.power(&Var::Rate);
            if a == 0 || a == 1 {
                return term;
            }
            changed = true;
            let j = m.power(q);
            let s = m.power(&Var::SchulerRate);
            let with = |rate: i32, schuler: i32, q_power: i32| {
                Expr::term(
                    c.clone(),
                    m.clone()
                        .with_power(Var::Rate, rate)
                        .with_power(Var::SchulerRate, schuler)
                        .with_power(q.clone(), q_power),
                )
            };
            let k2 = Expr::int(i64::try_from(k * k).expect("k ≤ MAX_HARMONIC"));
            if a >= 2 {
                let sum = with(a - 2, s, j - 1) + with(a - 2, s + 2, j);
                sum.checked_div(&k2).expect("k² is a non-zero constant")
            } else {
                k2 * with(a + 2, s - 2, j) - with(a, s - 2, j - 1)
            }
        });
        if !changed {
            return next;
        }
        current = next;
    }
}

/// A polynomial in t, its coefficients by power.
type Polynomial = Vec<Expr>;

fn derivative(p: &Polynomial) -> Polynomial {
    (1..p.len())
        .map(|k| &p[k] * Expr::int(i64::try_from(k).expect("a power of t")))
        .collect()
}

fn combine(terms: &[(Expr, &Polynomial)]) -> Polynomial {
    let len = terms.iter().map(|(_, p)| p.len()).max().unwrap_or(0);
    (0..len)
        .map(|k| {
            terms
                .iter()
                .filter_map(|(c, p)| p.get(k).map(|x| c * x))
                .sum()
        })
        .collect()
}

fn trimmed(mut p: Polynomial) -> Polynomial {
    while p.last().is_some_and(Expr::is_empty) {
        p.pop();
    }
    p
}

/// The forcing's harmonics: for each m, the polynomials of cos(mωt) and
/// sin(mωt) (for m = 0, the polynomial alone, in the first).
fn harmonics(f: &Signal) -> std::collections::BTreeMap<u64, [Polynomial; 2]> {
    let mut out: std::collections::BTreeMap<u64, [Polynomial; 2]> = Default::default();
    for (k, h, c) in f.terms() {
        let (m, slot) = match h {
            None => (0, 0),
            Some(t) => (t.multiple, usize::from(t.func == Func::Sin)),
        };
        let p = &mut out.entry(m).or_default()[slot];
        let k = usize::try_from(k).expect("a power of t");
        if p.len() <= k {
            p.resize(k + 1, Expr::zero());
        }
        p[k] += c.clone();
    }
    out
}

fn signal(p: &Polynomial, h: Signal) -> Signal {
    let mut out = Signal::default();
    for (k, c) in p.iter().enumerate() {
        let power = Signal::time_power(u32::try_from(k).expect("a power of t"));
        out += &(Signal::constant(c.clone()) * power * &h);
    }
    out
}

/// The particular solution of harmonic m, as a signal in t (its
/// coefficients hold Q_m and ω_s).
fn particular(m: u64, [fc, fs]: &[Polynomial; 2]) -> Result<Signal, SchulerError> {
    let inverse_square = Expr::var(Var::SchulerRate)
        .pow(2)
        .inverse()
        .expect("w_s^2 is a monomial");
    if m == 0 {
        let mut c: Polynomial = Vec::new();
        loop {
            let next = trimmed(combine(&[
                (inverse_square.clone(), fc),
                (-&inverse_square, &derivative(&derivative(&c))),
            ]));
            if next == c {
                return Ok(signal(&c, Signal::constant(Expr::one())));
            }
            c = next;
        }
    }
    let q = resonance(m).ok_or(SchulerError::Harmonic {
        harmonic: m,
        max: MAX_HARMONIC,
    })?;
    let minus_q = -Expr::var(q);
    let two_nu = Expr::int(2 * i64::try_from(m).expect("m ≤ MAX_HARMONIC")) * Expr::var(Var::Rate);
    let (mut c, mut s): (Polynomial, Polynomial) = (Vec::new(), Vec::new());
    loop {
        let next_c = trimmed(combine(&[
            (minus_q.clone(), fc),
            (&minus_q * -&two_nu, &derivative(&s)),
            (-&minus_q, &derivative(&derivative(&c))),
        ]));
        let next_s = trimmed(combine(&[
            (minus_q.clone(), fs),
            (&minus_q * &two_nu, &derivative(&c)),
            (-&minus_q, &derivative(&derivative(&s))),
        ]));
        if next_c == c && next_s == s {
            let m = i64::try_from(m).expect("m ≤ MAX_HARMONIC");
            return Ok(signal(&c, Signal::cos(m)) + signal(&s, Signal::sin(m)));
        }
        (c, s) = (next_c, next_s);
    }
}

/// δV(T) and δS(T) of the oscillator δS̈ + ω_s²δS = `f`(t) from rest, in
/// the canonical spelling of the resonance factors: atoms of ωT and ω_sT.
///
/// An error for a harmonic past [`MAX_HARMONIC`].
pub fn driven_oscillator(f: &Signal) -> Result<(Expr, Expr), SchulerError> {
    let mut forced = Signal::default();
    for (m, parts) in harmonics(f) {
        forced += &particular(m, &parts)?;
    }
    let rate = forced.derivative();
    let (start, start_rate) = (forced.at_zero(), rate.at_zero());
    let w_s = Expr::var(Var::SchulerRate);
    let cos = Expr::trig(Func::Cos, 1, crate::algebra::symbol::Angle::SchulerTime);
    let sin = Expr::trig(Func::Sin, 1, crate::algebra::symbol::Angle::SchulerTime);
    let inverse = w_s.inverse().expect("w_s is a monomial");
    let position = forced.at_time() - &start * &cos - &start_rate * &inverse * &sin;
    let velocity = rate.at_time() + &start * &w_s * &sin - &start_rate * &cos;
    Ok((resonance_reduced(&velocity), resonance_reduced(&position)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(s: &str) -> Expr {
        s.parse().unwrap()
    }

    /// The value at T = 0: cos of any multiple of ωT, ω_sT is 1, sin 0.
    fn at_time_zero(x: &Expr) -> Expr {
        use crate::algebra::symbol::Angle;
        x.map_terms(|m, c| {
            let has_sin = m.trig().any(|(_, t)| t.func == Func::Sin);
            if has_sin || m.power(&Var::Time) > 0 {
                return Expr::zero();
            }
            assert_eq!(m.power(&Var::Time), 0, "no negative power of T");
            let rest = m
                .clone()
                .with_trig(Angle::RateTime, None)
                .with_trig(Angle::SchulerTime, None);
            Expr::term(c.clone(), rest)
        })
    }

    /// δS̈ + ω_s²δS − f at T, δṠ − δV, δS(0), δV(0), reduced: all zero
    /// for a solution from rest.
    fn residuals(f: &Signal, velocity: &Expr, position: &Expr) -> [Expr; 4] {
        let ode = position.derivative_time().derivative_time()
            + Expr::var(Var::SchulerRate).pow(2) * position
            - f.at_time();
        [
            ode,
            position.derivative_time() - velocity,
            at_time_zero(position),
            at_time_zero(velocity),
        ]
        .map(|r| resonance_reduced(&r))
    }

    #[test]
    fn the_forms_solve_the_oscillator_from_rest() {
        let forcings = [
            Signal::constant(e("D0x")),
            Signal::cos(1) * Signal::constant(e("D0x")),
            Signal::sin(2) * Signal::constant(e("a_y*D1x")),
            Signal::time_power(2) * Signal::sin(1) * Signal::constant(e("G0x/w")),
            Signal::time_power(3) + Signal::time_power(1) * Signal::cos(2),
        ];
        for f in &forcings {
            let (v, s) = driven_oscillator(f).unwrap();
            assert_eq!(
                residuals(f, &v, &s),
                [0, 1, 2, 3].map(|_| Expr::zero()),
                "{f}"
            );
        }
    }

    #[test]
    fn a_static_bias_is_the_schuler_swing() {
        let (v, s) = driven_oscillator(&Signal::constant(e("D0x"))).unwrap();
        assert_eq!(v, e("D0x*sin(w_s*T)/w_s"));
        assert_eq!(s, e("D0x*(1 - cos(w_s*T))/w_s^2"));
    }

    #[test]
    fn the_check_rejects_a_wrong_sign_and_a_dropped_free_response() {
        let f = Signal::cos(1) * Signal::constant(e("D0x"));
        let (v, s) = driven_oscillator(&f).unwrap();
        // The rotating bias of navigation-notes.md, by hand.
        assert_eq!(s, e("D0x*Q_1*(cos(w_s*T) - cos(w*T))"));
        // Without its free response the form does not start from rest.
        let forced = e("-D0x*Q_1*cos(w*T)");
        let dropped = residuals(&f, &v, &forced);
        assert_eq!(dropped[0], Expr::zero());
        assert_ne!(dropped[2], Expr::zero());
        // With +ω_s² taken as −ω_s² (the unstable oscillator) the ODE fails.
        let ode = s.derivative_time().derivative_time()
            - Expr::var(Var::SchulerRate).pow(2) * &s
            - f.at_time();
        assert_ne!(resonance_reduced(&ode), Expr::zero());
    }

    #[test]
    fn the_reduction_is_the_partial_fractions() {
        for (raw, reduced) in [
            ("w^2*Q_1 - w_s^2*Q_1", "1"),
            ("4*w^2*Q_2", "1 + w_s^2*Q_2"),
            ("Q_1/w", "w*Q_1/w_s^2 - 1/(w*w_s^2)"),
            ("w^3*Q_1^2", "w*Q_1 + w*w_s^2*Q_1^2"),
        ] {
            assert_eq!(resonance_reduced(&e(raw)), e(reduced), "{raw}");
        }
    }

    #[test]
    fn a_harmonic_past_the_declared_is_an_error() {
        let f = Signal::cos(5);
        assert_eq!(
            driven_oscillator(&f).unwrap_err().to_string(),
            "a forcing at harmonic 5 of w*t; the resonance factors Q_1 to Q_4 are declared"
        );
    }
}
