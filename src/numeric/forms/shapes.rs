//! A segment shape's closed forms prepared for fast, stable evaluation.
//!
//! A shape's ΔV or ΔS component is Σ c(w)·τ^k·h(mwτ), h one of 1, cos, sin,
//! with c a Laurent polynomial in w over the error parameters and A′. Bound
//! to a segment (the parameters' values, A′ = C_s·A and the segment's rate
//! w), it becomes a few numbers a_{k,h}, and each evaluation is a handful of
//! multiplications and one cos or sin per harmonic, shared by the six
//! components.
//!
//! Where |wτ| < 1 the closed form cancels (its terms carry w⁻¹, w⁻²); there
//! the exact Taylor series in w is used instead, as by
//! [`Stable`](crate::numeric::forms::evaluate::Stable), to the same order
//! [`SERIES_ORDER`]. It is computed exactly, in rationals, once per shape:
//! each coefficient is grouped by its monomial P in the parameters and A′
//! and its dimension D = k − (power of w), so that P·w^e·τ^k·h(mwτ) =
//! P·τ^D·x^e·h(mx) with x = wτ, and the series of x^e·h(mx) is that of a
//! function of x alone. The negative powers of x cancel exactly (a form
//! without a limit at w = 0 keeps its closed form, as in `Stable`). Bound,
//! the series is a polynomial in τ with coefficients b_n = Σ P·s·w^(n−D).

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use num_traits::{One, ToPrimitive};

use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::Var;
use crate::algebra::trig::Func;
use crate::model::schedule::shapes::SegmentShape;
use crate::model::signal::Signal;
use crate::model::symbols::{MEASURED_ACCELERATION, acceleration, is_kind};
use crate::numeric::forms::evaluate::{Compiled, SERIES_ORDER};
use crate::numeric::real::small_rational::{Exact, Small};

/// The series of one component: per group (P, D), the exact coefficients
/// s_n of x^n (n ≥ 0), as f64.
#[derive(Clone, Debug)]
struct SeriesGroup {
    monomial: Compiled<f64>,
    dimension: i32,
    coefficients: Vec<(i32, f64)>,
}

/// One component of a shape, unbound.
#[derive(Clone, Debug)]
struct ComponentForm {
    /// Per basis: the power of τ, the harmonic (an index into the shape's
    /// harmonics), the coefficient.
    closed: Vec<(i32, Option<usize>, Compiled<f64>)>,
    /// `None` when a negative power of w does not cancel.
    series: Option<Vec<SeriesGroup>>,
}

/// A shape's six components (ΔV x y z, ΔS x y z), unbound.
#[derive(Clone, Debug)]
pub struct ShapeForms {
    harmonics: Vec<(Func, f64)>,
    components: Vec<ComponentForm>,
}

/// One series group, exactly: P, D and the non-zero s_n by n.
pub(crate) type ExactGroup = (Expr, i32, Vec<(i32, Rational)>);

/// The series groups of `s`, or `None` for a pole at w = 0: summed in
/// i128 rationals, or in big ones where a number does not fit (the same
/// exact numbers either way).
fn series_groups(s: &Signal) -> Option<Vec<ExactGroup>> {
    match series_groups_in::<Small>(s) {
        Ok(groups) => groups,
        Err(Overflow) => series_groups_in::<Rational>(s).unwrap_or(None),
    }
}

/// A number did not fit the exact type.
pub(crate) struct Overflow;

/// [`series_groups`] in the exact type `R`.
pub(crate) fn series_groups_in<R: Exact>(s: &Signal) -> Result<Option<Vec<ExactGroup>>, Overflow> {
    let mut groups: BTreeMap<(Monomial, i32), BTreeMap<i32, R>> = BTreeMap::new();
    let mut cache: BTreeMap<(u64, u32), R> = BTreeMap::new();
    for (k, h, c) in s.terms() {
        let Ok(k) = i32::try_from(k) else {
            return Ok(None);
        };
        for (m, coefficient) in c.terms() {
            let e = m.power(&Var::Rate);
            let p = m.clone().with_power(Var::Rate, 0);
            let Some(dimension) = k.checked_sub(e) else {
                return Ok(None);
            };
            let coefficient = R::from_rational(coefficient).ok_or(Overflow)?;
            let slot = groups.entry((p, dimension)).or_default();
            let mut add = |n: i32, r: R| -> Result<(), Overflow> {
                let x = slot.entry(n).or_insert_with(R::zero);
                *x = x.plus(&r).ok_or(Overflow)?;
                Ok(())
            };
            let Some(t) = h else {
                if e <= SERIES_ORDER {
                    add(e, coefficient)?;
                }
                continue;
            };
            // cos(mx) = Σ (−1)^j (mx)^(2j)/(2j)!, sin(mx) = Σ (−1)^j (mx)^(2j+1)/(2j+1)!.
            let first: u32 = match t.func {
                Func::Cos => 0,
                Func::Sin => 1,
            };
            let mut i = first;
            while e + i as i32 <= SERIES_ORDER {
                let r = match cache.get(&(t.multiple, i)) {
                    Some(r) => r.clone(),
                    None => {
                        let r = R::taylor(t.multiple, i).ok_or(Overflow)?;
                        cache.insert((t.multiple, i), r.clone());
                        r
                    }
                };
                let r = if (i - first).is_multiple_of(4) {
                    r
                } else {
                    r.negated().ok_or(Overflow)?
                };
                add(e + i as i32, coefficient.times(&r).ok_or(Overflow)?)?;
                i += 2;
            }
        }
    }
    let mut out = Vec::new();
    for ((p, dimension), coefficients) in groups {
        let coefficients: Vec<(i32, Rational)> = coefficients
            .into_iter()
            .filter(|(_, r)| !r.is_zero())
            .map(|(n, r)| (n, r.into_rational()))
            .collect();
        if coefficients
            .iter()
            .any(|(n, _)| *n < 0 || dimension + n < 0)
        {
            return Ok(None);
        }
        if !coefficients.is_empty() {
            out.push((Expr::term(Rational::one(), p), dimension, coefficients));
        }
    }
    Ok(Some(out))
}

impl ShapeForms {
    /// Prepares `shape`: its closed forms by basis, its series exactly.
    pub fn new(shape: &SegmentShape) -> ShapeForms {
        ShapeForms::from_signals(&shape.velocity, &shape.position)
    }

    /// Prepares ΔV and ΔS given as signals in t (w the rate): a shape's, or
    /// continuous rotation's general-T forms.
    pub fn from_signals(velocity: &Vector3<Signal>, position: &Vector3<Signal>) -> ShapeForms {
        let mut harmonics: Vec<(Func, f64)> = Vec::new();
        let signals = velocity.iter().chain(position.iter());
        let components = signals
            .map(|s| {
                let closed = s
                    .terms()
                    .map(|(k, h, c)| {
                        let h = h.map(|t| {
                            // Exact: the parser keeps multiples at most 2^53.
                            #[allow(clippy::cast_precision_loss)]
                            let key = (t.func, t.multiple as f64);
                            match harmonics.iter().position(|x| *x == key) {
                                Some(i) => i,
                                None => {
                                    harmonics.push(key);
                                    harmonics.len() - 1
                                }
                            }
                        });
                        let k = i32::try_from(k).expect("a power of t past i32");
                        (k, h, Compiled::new(c))
                    })
                    .collect();
                let series = series_groups(s).map(|groups| {
                    groups
                        .into_iter()
                        .map(|(p, dimension, coefficients)| SeriesGroup {
                            monomial: Compiled::new(&p),
                            dimension,
                            coefficients: coefficients
                                .into_iter()
                                .map(|(n, r)| (n, r.to_f64().unwrap_or(f64::NAN)))
                                .collect(),
                        })
                        .collect()
                });
                ComponentForm { closed, series }
            })
            .collect();
        ShapeForms {
            harmonics,
            components,
        }
    }

    /// The shape bound to a segment: rate `w`, start orientation `c` (any
    /// rotation: entries 0 and ±1 for quarter turns), the other values from
    /// `value` (π among them). `None` when one is missing.
    ///
    /// The segment's ΔV_seg = C_sᵀ·E(τ; A′ = C_s·A_P): the shape's forms
    /// are bound at A′, and component i of the result sums C_s[j][i] times
    /// the shape's component j, zero entries skipped (so a signed
    /// permutation only moves and negates, exactly).
    pub fn bind(
        &self,
        c: &Matrix3<f64>,
        w: f64,
        value: &dyn Fn(&Var) -> Option<f64>,
    ) -> Option<BoundShape> {
        let mut primed = [0.0; 3];
        for (j, p) in primed.iter_mut().enumerate() {
            let mut sum: Option<f64> = None;
            for l in 0..3 {
                if c[(j, l)] != 0.0 {
                    let x = c[(j, l)] * value(&acceleration(crate::algebra::symbol::Axis::ALL[l]))?;
                    sum = Some(sum.map_or(x, |s| s + x));
                }
            }
            *p = sum.unwrap_or(0.0);
        }
        let local = |v: &Var| match v {
            Var::Rate => Some(w),
            Var::Symbol(s) if is_kind(v, &MEASURED_ACCELERATION) => Some(primed[s.axis().index()]),
            other => value(other),
        };
        // The shape's own components at A′.
        let mut own_closed: Vec<Vec<(i32, Option<usize>, f64)>> = Vec::with_capacity(6);
        let mut own_series: Vec<Option<Vec<f64>>> = Vec::with_capacity(6);
        // The same series in x = wτ: b_k τ^k = (b_k / w^k) x^k, with
        // b_k / w^k = p·s·w^(−dimension) free of w^n. Used when the τ
        // coefficients overflow (w^n past 1.8e308: a 1e20° turn in 1e4 s
        // has w = 1.7e13 and w^24 = inf, and inf·0 at τ = 0 was NaN).
        let mut own_scaled: Vec<Option<Vec<f64>>> = Vec::with_capacity(6);
        for form in &self.components {
            own_closed.push(
                form.closed
                    .iter()
                    .map(|(k, h, a)| Some((*k, *h, a.eval(&local)?)))
                    .collect::<Option<_>>()?,
            );
            let (tau_series, x_series) = match &form.series {
                None => (None, None),
                Some(groups) => {
                    let mut b: Vec<f64> = Vec::new();
                    let mut scaled: Vec<f64> = Vec::new();
                    for g in groups {
                        let p = g.monomial.eval(&local)?;
                        for &(n, s) in &g.coefficients {
                            let power = usize::try_from(g.dimension + n).ok()?;
                            if b.len() <= power {
                                b.resize(power + 1, 0.0);
                                scaled.resize(power + 1, 0.0);
                            }
                            b[power] += p * s * w.powi(n);
                            scaled[power] += p * s * w.powi(-g.dimension);
                        }
                    }
                    (Some(b), Some(scaled))
                }
            };
            own_series.push(tau_series);
            own_scaled.push(x_series);
        }
        // The τ form where its coefficients are numbers (every shipped
        // scenario: its results unchanged), the x form where they overflow.
        let in_rate_time = w != 0.0
            && own_series
                .iter()
                .flatten()
                .flatten()
                .any(|b| !b.is_finite());
        if in_rate_time {
            own_series = own_scaled;
        }
        let mut closed: [Vec<(i32, Option<usize>, f64)>; 6] = Default::default();
        let mut series: [Option<Vec<f64>>; 6] = Default::default();
        for block in 0..2 {
            for i in 0..3 {
                let out = 3 * block + i;
                let mut b: Option<Vec<f64>> = Some(Vec::new());
                for j in (0..3).filter(|&j| c[(j, i)] != 0.0) {
                    let f = c[(j, i)];
                    let own = 3 * block + j;
                    closed[out].extend(own_closed[own].iter().map(|&(k, h, a)| (k, h, f * a)));
                    b = match (b, &own_series[own]) {
                        (Some(mut b), Some(s)) => {
                            if b.len() < s.len() {
                                b.resize(s.len(), 0.0);
                            }
                            for (x, y) in b.iter_mut().zip(s) {
                                *x += f * y;
                            }
                            Some(b)
                        }
                        _ => None,
                    };
                }
                // A dwell (w = 0) keeps only its w⁰ terms: Horner need not
                // run through the zeros above them.
                if let Some(b) = b.as_mut() {
                    while b.last() == Some(&0.0) {
                        b.pop();
                    }
                }
                series[out] = b;
            }
        }
        Some(BoundShape {
            harmonics: self.harmonics.clone(),
            rate: w,
            closed,
            series,
            in_rate_time,
        })
    }
}

/// The harmonics whose cos or sin an evaluation keeps on the stack
/// (products of (17) reach 2wτ: four); any further ones are computed per
/// term.
const MAX_HARMONICS: usize = 16;

/// A shape bound to one segment: ΔV_seg, ΔS_seg at any τ, from numbers.
#[derive(Clone, Debug)]
pub struct BoundShape {
    harmonics: Vec<(Func, f64)>,
    rate: f64,
    closed: [Vec<(i32, Option<usize>, f64)>; 6],
    series: [Option<Vec<f64>>; 6],
    /// The series are polynomials in x = wτ rather than in τ (see `bind`).
    in_rate_time: bool,
}

impl BoundShape {
    /// The fastest angular frequency among the harmonics cos, sin(m·w·τ),
    /// |m·w| in rad/s (0 for a dwell or a form without harmonics): what a
    /// search over τ must resolve.
    pub fn fastest_frequency(&self) -> f64 {
        self.harmonics
            .iter()
            .map(|&(_, m)| (m * self.rate).abs())
            .fold(0.0, f64::max)
    }

    /// ΔV_seg(τ) then ΔS_seg(τ), x y z: the series where |wτ| < 1 (and
    /// the form has a limit at w = 0), the closed form elsewhere.
    pub fn eval(&self, tau: f64) -> [f64; 6] {
        // cos and sin of each harmonic once, shared by the six components.
        let mut trig = Harmonics::default();
        std::array::from_fn(|c| self.component_with(c, tau, &mut trig))
    }

    /// Component `c` of [`eval`](Self::eval) alone, the same number bit
    /// for bit: a search's refinement follows one component (thousands of
    /// evaluations), and the other five would be most of its cost.
    pub fn component(&self, c: usize, tau: f64) -> f64 {
        self.component_with(c, tau, &mut Harmonics::default())
    }

    fn component_with(&self, c: usize, tau: f64, trig: &mut Harmonics) -> f64 {
        let x = self.rate * tau;
        match (&self.series[c], x.abs() < 1.0) {
            (Some(b), true) => {
                let variable = if self.in_rate_time { x } else { tau };
                b.iter().rev().fold(0.0, |acc, &b| acc * variable + b)
            }
            _ => {
                let mut sum = 0.0;
                for &(k, h, a) in &self.closed[c] {
                    sum += a * tau.powi(k) * h.map_or(1.0, |i| trig.get(&self.harmonics, i, x));
                }
                sum
            }
        }
    }
}

/// cos or sin(m·x) of a shape's harmonics, each computed once when first
/// needed, on the stack (a shape has a handful of harmonics; any past
/// [`MAX_HARMONICS`] are computed per term).
struct Harmonics([Option<f64>; MAX_HARMONICS]);

impl Default for Harmonics {
    fn default() -> Harmonics {
        Harmonics([None; MAX_HARMONICS])
    }
}

impl Harmonics {
    fn get(&mut self, harmonics: &[(Func, f64)], i: usize, x: f64) -> f64 {
        let value = || {
            let (f, m) = harmonics[i];
            match f {
                Func::Cos => (x * m).cos(),
                Func::Sin => (x * m).sin(),
            }
        };
        match self.0.get_mut(i) {
            Some(slot) => *slot.get_or_insert_with(value),
            None => value(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;
    use crate::model::frames::{AngleTreatment, Model};

    /// The series of every segment shape, summed in i128 and in big
    /// rationals: the same exact numbers (no overflow on the way).
    #[test]
    fn shape_series_are_the_same_in_small_and_big_rationals() {
        let mut groups = 0;
        for model in [Model::Paper, Model::Complete] {
            for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
                for axis in [None, Some(Axis::X), Some(Axis::Y), Some(Axis::Z)] {
                    let dphi = [false, axis == Some(Axis::Y)];
                    for with_angle_error in dphi {
                        let shape = SegmentShape::new(model, angle, with_angle_error, axis);
                        for s in shape.velocity.iter().chain(shape.position.iter()) {
                            let Ok(small) = series_groups_in::<Small>(s) else {
                                panic!("a shape's series overflows i128")
                            };
                            let Ok(big) = series_groups_in::<Rational>(s) else {
                                unreachable!("big rationals do not overflow")
                            };
                            groups += big.as_ref().map_or(0, Vec::len);
                            assert_eq!(small, big);
                        }
                    }
                }
            }
        }
        assert!(groups > 100, "{groups} groups compared");
    }
}
