//! The closed forms' values at T with their rounding bounded, and resolved
//! in double-double where double precision is not enough.
//!
//! A closed form is a sum of terms; where they cancel, its value in `f64`
//! keeps fewer digits than `f64` has. With Δφ = 0 the complete model equals
//! the paper's exactly, yet its A_P terms (each about |A_P|·T², summing to
//! 0) left dS_x 301 000 km off at A_P = 10 m/s², T = 1e12 s, and
//! dV_x = 0 at A_P = 1e100 (hostile try of issue 17). Each value here comes
//! with a bound of its rounding error ([`Stable::eval_with_rounding`]):
//! past [`RESOLVED_TO`] of its quantity's scale, the forms are evaluated
//! again in double-double, whose bound is 2^-47 times smaller.
//!
//! [`Stable::eval_with_rounding`]: crate::numeric::forms::evaluate::Stable::eval_with_rounding

use crate::algebra::symbol::Var;
use crate::model::derivation::Derivation;
use std::f64::consts::TAU;

use crate::numeric::forms::evaluate::ClosedForms;
use crate::numeric::forms::maximum::{MIN_SAMPLES, SAMPLES_PER_PERIOD, maximum_abs_each};
use crate::numeric::forms::run_maximum::RunMaximum;
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Real;

/// Past this share of its quantity's scale (the largest |component| of ΔV,
/// or of ΔS), a value's rounding bound sends the forms to double-double:
/// below it, the value keeps the 12 digits the JSON output is read to.
pub const RESOLVED_TO: f64 = 1e-12;

/// Past this share of its quantity's scale, a value's rounding bound is
/// said: the closed forms are held to 1e-9 of the scale against the
/// independent references of this project, so a value less sure than that
/// is not what they are.
pub const WARN_FROM: f64 = 1e-9;

/// Past this share, the value is refused: with fewer than three digits
/// left it would mislead more than it tells.
pub const REFUSE_FROM: f64 = 1e-3;

/// The least scale a bound is read against, in m/s for ΔV and m for ΔS:
/// where every component is 0 (accelerometers without error, the natural
/// way to look at one gyro parameter alone), a rounding of 1e-26 is not a
/// lost digit of anything (it refused such runs: hostile try of issue 18).
/// 1e-12 m/s and 1e-12 m are far below what any inertial sensor resolves.
pub const SCALE_FLOOR: f64 = 1e-12;

/// A value at T whose rounding bound passes [`WARN_FROM`] of its scale.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "{quantity}_{axis} at T = {value:e} may be off by up to {bound:.1e} (the rounding of its terms in {precision}): they cancel, as A_P's do in the complete model at large |A_P| or T"
)]
pub struct Rounding {
    /// `dV` or `dS`.
    pub quantity: &'static str,
    /// `x`, `y` or `z`.
    pub axis: char,
    /// The value.
    pub value: f64,
    /// The bound of its rounding error, in its unit.
    pub bound: f64,
    /// `double-double` or `double precision`.
    pub precision: &'static str,
}

/// ΔV(T) (x y z) then ΔS(T), each with the bound of its rounding error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resolved {
    /// The values.
    pub values: [f64; 6],
    /// The bounds of their rounding errors, in their units.
    pub bounds: [f64; 6],
    /// Whether the values are from the double-double evaluation.
    pub double_double: bool,
    /// Each bound of the `f64` evaluation relative to its quantity's scale
    /// ([`Resolved::relative_bound`]): what a search in double precision
    /// could trust at this point.
    pub single_relative: [f64; 6],
}

impl Resolved {
    /// The bound of component `c` (0..6) relative to the scale of its
    /// quantity in `values` (ΔV for c < 3, ΔS otherwise): its largest
    /// |component|, and at least [`SCALE_FLOOR`]; 0 for an exact 0.
    pub fn relative_bound(&self, c: usize, values: &[f64; 6]) -> f64 {
        let first = if c < 3 { 0 } else { 3 };
        let scale = values[first..first + 3]
            .iter()
            .fold(SCALE_FLOOR, |m: f64, v| m.max(v.abs()));
        if self.bounds[c] == 0.0 {
            0.0
        } else {
            self.bounds[c] / scale
        }
    }
}

impl Resolved {
    /// The values whose bounds pass [`WARN_FROM`] of their scale in
    /// `totals` (what is reported: these values with the gyros' part), to
    /// be said; `Err` with the first past [`REFUSE_FROM`].
    pub fn check(&self, totals: &[f64; 6]) -> Result<Vec<Rounding>, Rounding> {
        let mut said = Vec::new();
        for c in 0..6 {
            let relative = self.relative_bound(c, totals);
            if relative <= WARN_FROM {
                continue;
            }
            let rounding = Rounding {
                quantity: if c < 3 { "dV" } else { "dS" },
                axis: ['x', 'y', 'z'][c % 3],
                value: self.values[c],
                bound: self.bounds[c],
                precision: if self.double_double {
                    "double-double"
                } else {
                    "double precision"
                },
            };
            if relative > REFUSE_FROM {
                return Err(rounding);
            }
            said.push(rounding);
        }
        Ok(said)
    }
}

/// The six values at the point `value` gives (T among its values), with
/// their rounding bounds: in `f64`, or in double-double from `derivation`
/// (whose forms `forms` are) where a bound passes [`RESOLVED_TO`]. `None`
/// when a variable has no value.
pub fn resolve(
    forms: &ClosedForms<f64>,
    derivation: &Derivation,
    value: &dyn Fn(&Var) -> Option<f64>,
) -> Option<Resolved> {
    let mut single = Resolved {
        values: [0.0; 6],
        bounds: [0.0; 6],
        double_double: false,
        single_relative: [0.0; 6],
    };
    for (c, form) in forms.forms().enumerate() {
        (single.values[c], single.bounds[c]) = form.eval_with_rounding(value)?;
    }
    single.single_relative = std::array::from_fn(|c| single.relative_bound(c, &single.values));
    // An overflow is left to the caller's finiteness check, which names
    // its cause (double-double would only turn inf into NaN).
    if single.values.iter().any(|v| !v.is_finite())
        || (0..6).all(|c| single.relative_bound(c, &single.values) <= RESOLVED_TO)
    {
        return Some(single);
    }
    let wide = ClosedForms::<DoubleDouble>::new(derivation);
    let wide_value = |v: &Var| value(v).map(DoubleDouble::from_f64);
    let mut double = Resolved {
        double_double: true,
        ..single
    };
    for (c, form) in wide.forms().enumerate() {
        let (v, b) = form.eval_with_rounding(&wide_value)?;
        double.values[c] = v.to_f64();
        // Rounded to f64 for the output: half an ulp more.
        double.bounds[c] = b.to_f64() + double.values[c].abs() * f64::UNIT_ROUNDOFF;
    }
    Some(double)
}

/// The most samples of a search of the maxima in double-double, where the
/// search in double precision could not see them: about a second of work
/// (hostile try of issue 17's A_P = 5e13 m/s² run needs 4096).
pub const WIDE_SCAN_LIMIT: f64 = 1e5;

/// Maxima over [0, T] that neither search could give: the one in double
/// precision could not see them (its terms cancel past [`REFUSE_FROM`] of
/// their scale, so it compared rounding, not values: a hostile try of issue
/// 17 got max |dS_x| = 817 m at 628 s, below |dS_x(T)| = 8874 m, where the
/// paper's model, equal there, gives 8985 m at 6912 s), and the one in
/// double-double would take more than [`WIDE_SCAN_LIMIT`] samples.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "the search in double precision cannot see them (the terms cancel to within {relative:.1e} of their scale at t = {time} s), and the one in double-double would take {samples:.1e} samples, past its limit of {WIDE_SCAN_LIMIT:.0e}"
)]
pub struct UnresolvedMaximum {
    /// The time the search in double precision found.
    pub time: f64,
    /// The `f64` rounding bound there, relative to its quantity's scale.
    pub relative: f64,
    /// The samples a search in double-double would take.
    pub samples: f64,
}

/// A maximum found by the search in double precision where its terms
/// cancel past [`WARN_FROM`] of their scale (but within [`REFUSE_FROM`]):
/// its value is resolved at the time found, but the search compared values
/// each off by up to `bound`, so a larger one elsewhere may be up to twice
/// that above it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "max |{quantity}_{axis}| over [0, T] = {value:e} at t = {time} s may be up to {:.1e} below the true maximum: the search ran in double precision, where the terms cancel to within {bound:.1e}", 2.0 * bound
)]
pub struct MaximumRounding {
    /// `dV` or `dS`.
    pub quantity: &'static str,
    /// `x`, `y` or `z`.
    pub axis: char,
    /// The maximum given.
    pub value: f64,
    /// Its time.
    pub time: f64,
    /// The `f64` rounding bound of the values the search compared, in
    /// the quantity's unit.
    pub bound: f64,
}

/// Each of the six maxima (ΔV then ΔS) given the value at its time by
/// [`resolve`], where that went to double-double: the search ran in f64,
/// whose values there lost digits. Its time is kept (at a smooth maximum an
/// error in t moves the value at second order only) while the `f64` bound
/// there stays within [`WARN_FROM`] of the scale, and said
/// ([`MaximumRounding`]) within [`REFUSE_FROM`]. Past it, the search could
/// not tell the maximum from rounding: the maxima are searched again over
/// [0, `duration`] in double-double (the platform turning at `rate`), or
/// refused past [`WIDE_SCAN_LIMIT`] samples. A value unresolved in
/// double-double too is refused at T already, whose terms are the largest.
/// `added(t)` is a part of the six errors evaluated apart (the gyros',
/// which the search maximised with them; zero without).
#[allow(clippy::too_many_arguments)]
pub fn resolve_maxima<F, V>(
    maxima: &mut [RunMaximum; 6],
    forms: &ClosedForms<f64>,
    derivation: &Derivation,
    at: &F,
    added: &dyn Fn(f64) -> [f64; 6],
    duration: f64,
    rate: f64,
) -> Result<Vec<MaximumRounding>, UnresolvedMaximum>
where
    F: Fn(f64) -> V,
    V: Fn(&Var) -> Option<f64>,
{
    let mut said = Vec::new();
    let mut blind = None;
    for (c, m) in maxima.iter_mut().enumerate() {
        if let Some(r) = resolve(forms, derivation, &at(m.time))
            && r.double_double
        {
            let relative = r.single_relative[c];
            if relative > REFUSE_FROM {
                blind = Some((m.time, relative));
                break;
            }
            m.value = (r.values[c] + added(m.time)[c]).abs();
            if relative > WARN_FROM {
                let first = if c < 3 { 0 } else { 3 };
                let scale = (first..first + 3).fold(SCALE_FLOOR, |s, k| s.max(r.values[k].abs()));
                said.push(MaximumRounding {
                    quantity: if c < 3 { "dV" } else { "dS" },
                    axis: ['x', 'y', 'z'][c % 3],
                    value: m.value,
                    time: m.time,
                    bound: relative * scale,
                });
            }
        }
    }
    let Some((time, relative)) = blind else {
        return Ok(said);
    };
    let periods = if rate > 0.0 {
        duration * rate / TAU
    } else {
        0.0
    };
    let samples = (periods * SAMPLES_PER_PERIOD).max(MIN_SAMPLES);
    if samples > WIDE_SCAN_LIMIT {
        return Err(UnresolvedMaximum {
            time,
            relative,
            samples,
        });
    }
    let wide = ClosedForms::<DoubleDouble>::new(derivation);
    let values = |t: f64| -> [f64; 6] {
        let value = at(t);
        let wide_value = |v: &Var| value(v).map(DoubleDouble::from_f64);
        let extra = added(t);
        let mut out = [f64::NAN; 6];
        for (c, form) in wide.forms().enumerate() {
            if let Some((v, _)) = form.eval_with_rounding(&wide_value) {
                out[c] = v.to_f64() + extra[c];
            }
        }
        out
    };
    let found = maximum_abs_each(&values, &|c, t| values(t)[c], 0.0, duration, rate);
    for (m, f) in maxima.iter_mut().zip(found) {
        (m.value, m.time) = (f.value, f.time);
    }
    Ok(Vec::new())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::derivation::derive;
    use crate::model::frames::{Model, Variant};
    use crate::model::scenario::Scenario;

    /// The complete model at Δφ = 0 is the paper's exactly: a bias alone
    /// (slow-rotation.toml's, its noise left out) gives the same numbers
    /// whatever A_P, which then only cancels.
    fn bias_run(a_x: f64, t: f64, model: Model) -> Resolved {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/slow-rotation.toml");
        let mut scenario = Scenario::load(std::path::Path::new(path)).unwrap();
        scenario.acceleration.x = a_x;
        scenario.duration = t;
        let variant = Variant {
            model,
            ..Variant::default()
        };
        let derivation = derive(variant);
        let forms = ClosedForms::new(&derivation);
        let value = |v: &Var| match v {
            Var::Time => Some(t),
            other => scenario.value(other),
        };
        resolve(&forms, &derivation, &value).unwrap()
    }

    #[test]
    fn a_cancelling_acceleration_is_resolved_in_double_double() {
        // Before: the f64 values alone, dS_x 3e8 m off of 1.3e12 at T = 1e12 s.
        let paper = bias_run(10.0, 1e12, Model::Paper);
        let complete = bias_run(10.0, 1e12, Model::Complete);
        assert!(!paper.double_double, "the paper's forms have no A_P term");
        assert!(complete.double_double);
        for c in 0..6 {
            // Tolerance: the paper's own bound plus the complete model's,
            // both from their sums of magnitudes.
            let gap = (complete.values[c] - paper.values[c]).abs();
            assert!(
                gap <= paper.bounds[c] + complete.bounds[c],
                "component {c}: {} vs {}, bounds {} {}",
                complete.values[c],
                paper.values[c],
                paper.bounds[c],
                complete.bounds[c]
            );
            assert!(
                complete.relative_bound(c, &complete.values) < RESOLVED_TO,
                "{complete:?}"
            );
        }
    }

    #[test]
    fn an_unresolvable_cancellation_keeps_its_bound() {
        // 1e100 m/s² cancels past double-double too: the bound says so.
        let r = bias_run(1e100, 3600.0, Model::Complete);
        assert!(r.double_double);
        assert!(r.relative_bound(0, &r.values) > 1.0, "{r:?}");
        let refused = r.check(&r.values).unwrap_err();
        assert_eq!((refused.quantity, refused.axis), ("dV", 'x'));
        // And one it must let through: tactical-grade's 0.05 m/s² resolves.
        let small = bias_run(0.05, 3600.0, Model::Complete);
        assert_eq!(small.check(&small.values), Ok(Vec::new()));
    }
}
