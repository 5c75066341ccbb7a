//! The cross-check of closed forms against quadrature, entry by entry, in
//! double-double: each error parameter alone (a scale factor or an angle
//! with the acceleration along one axis, so that one column of the
//! multiplicative matrix is checked; a bias with no acceleration) and all
//! together, for every model and Δφ treatment.
//!
//! The discrepancy of an entry is |closed − quadrature| / max(|closed|, M/ω^q),
//! q = 1 for ΔV and 2 for ΔS, M the sum of the magnitudes of the error
//! terms (|K0| + (|K| + |Δφ|)·|A_P|): entries that cancel exactly (the
//! velocity bias over whole periods) are measured against the size of the
//! smallest entries that do not, M/ω^q.

use crate::algebra::symbol::{Axis, Var};
use crate::model::derivation::derive;
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::sources::Source;
use crate::numeric::forms::evaluate::ClosedForms;
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::schedule_orientation::ScheduleRunError;
use crate::numeric::proof::schedule_quadrature::integrate;
use crate::numeric::real::dd::DoubleDouble as D;
use crate::numeric::real::scalar::Real;

/// The rate of the cross-check, the paper's 0.63 rad/s.
pub const RATE: f64 = 0.63;
/// The angle error of every case, so that the treatments differ.
pub const ANGLE_ERROR: f64 = 1e-3;
/// Tolerance of the cross-check up to 1e3 periods. The worst discrepancy
/// achieved there is 8.3e-23 (tests/numeric.rs prints it): double-double
/// roundings, amplified by the cancellation of terms of size (ωT)² in the
/// smallest entries. 1e-20 leaves a margin of 100, and still catches a
/// closed form or a quadrature that lost double-double precision (an f64
/// evaluation is off by 1e-17 or more), which 1e-12 did not.
pub const TOLERANCE: f64 = 1e-20;

/// The tolerance at T = `periods`·2π/ω: [`TOLERANCE`] up to 1e3 periods,
/// then growing as periods², as the achieved discrepancy does (8.4e-27 at
/// 10 periods, 8.3e-23 at 1e3).
pub fn tolerance(periods: f64) -> f64 {
    TOLERANCE * (periods / 1e3).powi(2).max(1.0)
}

/// The largest tolerance that still checks: 1e-6 relative. Past it the
/// check no longer tells a right closed form from one wrong in its sixth
/// digit, and the tolerance soon means nothing (1e2 at 1e14 periods, where
/// an entry off by 111 % passed). The achieved discrepancy, double-double
/// rounding amplified by the cancelling terms of size (ωT)², grows as
/// 1.1e-24·periods² (1.1e-8 at 1e10 periods, measured): 1e-6 keeps the
/// margin of 100 that [`TOLERANCE`] has.
pub const MAX_RELATIVE_TOLERANCE: f64 = 1e-6;

/// The most periods the cross-check takes, where [`tolerance`] reaches
/// [`MAX_RELATIVE_TOLERANCE`]: 1e3·√(1e-6/1e-20) = 1e10.
pub const MAX_PERIODS: f64 = 1e10;

/// A named parameter set.
#[derive(Clone, Debug)]
pub struct Case {
    /// What is set, e.g. `D0x`, `D1y, A = a_x`, `all together`.
    pub name: String,
    /// The error parameters, rate and acceleration of the case.
    pub parameters: Parameters<D>,
}

fn d(x: f64) -> D {
    D::from(x)
}

/// Each parameter alone, then all together.
pub fn cases() -> Vec<Case> {
    let base = || {
        let mut p = Parameters::<D>::zero(RATE);
        p.angle_error = d(ANGLE_ERROR);
        p
    };
    let g = 9.81;
    let mut out = Vec::new();
    for (i, b) in [0.023, 0.004, 0.013].into_iter().enumerate() {
        let mut p = base();
        p.set_axis(Source::Bias, i, d(b));
        out.push(Case {
            name: format!("D0{}", Axis::ALL[i].letter()),
            parameters: p,
        });
    }
    for j in 0..3 {
        let axis = Axis::ALL[j].letter();
        for i in 0..3 {
            let mut p = base();
            p.acceleration[j] = d(g);
            p.set_axis(Source::ScaleFactor, i, d(3e-4 * (i as f64 + 1.0)));
            out.push(Case {
                name: format!("D1{}, A = a_{axis}", Axis::ALL[i].letter()),
                parameters: p,
            });
            for k in (0..3).filter(|k| *k != i) {
                let mut p = base();
                p.acceleration[j] = d(g);
                p.set(
                    Source::NonOrthogonality,
                    i,
                    k,
                    d(1e-4 * (1.0 + i as f64 + 2.0 * k as f64)),
                );
                out.push(Case {
                    name: format!(
                        "alpha_{}{}, A = a_{axis}",
                        Axis::ALL[i].letter(),
                        Axis::ALL[k].letter()
                    ),
                    parameters: p,
                });
            }
        }
    }
    let mut all = base();
    all.set_axes(Source::Bias, [d(0.023), d(-0.004), d(0.013)]);
    all.set_axes(Source::ScaleFactor, [d(3e-4), d(-2e-4), d(5e-4)]);
    for i in 0..3 {
        for k in (0..3).filter(|k| *k != i) {
            let sign = if (i + k) % 2 == 0 { 1.0 } else { -1.0 };
            all.set(
                Source::NonOrthogonality,
                i,
                k,
                d(sign * 1e-4 * (1.0 + i as f64 + 2.0 * k as f64)),
            );
        }
    }
    all.acceleration = [d(0.3), d(9.81), d(-0.2)];
    out.push(Case {
        name: "all together".into(),
        parameters: all,
    });
    out
}

/// One compared entry.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Name of the [`Case`].
    pub case: String,
    /// The error model compared.
    pub model: Model,
    /// The treatment of Δφ compared.
    pub angle: AngleTreatment,
    /// Number of platform periods: T = periods·2π/ω.
    pub periods: f64,
    /// "dV" or "dS".
    pub quantity: &'static str,
    /// The axis of the entry, `x`, `y` or `z`.
    pub axis: char,
    /// The closed form's value (m/s for ΔV, m for ΔS).
    pub closed: D,
    /// The quadrature's value, same units.
    pub quadrature: D,
    /// |closed − quadrature| / max(|closed|, M/ω^q), as in the module docs.
    pub discrepancy: f64,
}

fn magnitude(p: &Parameters<D>) -> f64 {
    let sum = |xs: &[D]| xs.iter().map(|x| x.to_f64().abs()).sum::<f64>();
    let non_orthogonality = p.matrix(Source::NonOrthogonality);
    let k: f64 =
        sum(&p.axes(Source::ScaleFactor)) + non_orthogonality.iter().map(|r| sum(r)).sum::<f64>();
    sum(&p.axes(Source::Bias)) + (k + p.angle_error.to_f64().abs()) * sum(&p.acceleration)
}

/// Compares every case, model and treatment at T = `periods`·2π/ω. An
/// error when T is not a finite number of seconds ≥ 0 (`periods` too large).
pub fn compare(cases: &[Case], periods: f64) -> Result<Vec<Comparison>, ScheduleRunError> {
    let mut out = Vec::new();
    for model in [Model::Paper, Model::Complete] {
        for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
            let forms: ClosedForms<D> =
                ClosedForms::new(&derive(Variant::new(model, angle, Periods::Any)));
            for case in cases {
                let p = &case.parameters;
                let duration = D::tau() * d(periods) / p.rate;
                let value = |v: &Var| match v {
                    Var::Time => Some(duration),
                    other => p.value(other),
                };
                let (cv, cs) = forms.eval(&value).expect("every value is given");
                let (qv, qs) = integrate(p, model, angle, duration)?;
                let m = magnitude(p);
                let w = p.rate.to_f64();
                for (quantity, closed, quad, scale) in
                    [("dV", cv, qv, m / w), ("dS", cs, qs, m / (w * w))]
                {
                    for i in 0..3 {
                        let diff = (closed[i] - quad[i]).abs().to_f64();
                        out.push(Comparison {
                            case: case.name.clone(),
                            model,
                            angle,
                            periods,
                            quantity,
                            axis: Axis::ALL[i].letter(),
                            closed: closed[i],
                            quadrature: quad[i],
                            discrepancy: diff / closed[i].to_f64().abs().max(scale),
                        });
                    }
                }
            }
        }
    }
    Ok(out)
}

/// The worst comparison.
pub fn worst(all: &[Comparison]) -> Option<&Comparison> {
    // A NaN discrepancy is the worst of all (it was left out, as −NaN is
    // the least in total order, and the run passed): it fails the check.
    all.iter().max_by(|a, b| {
        (a.discrepancy.is_nan().cmp(&b.discrepancy.is_nan()))
            .then(a.discrepancy.total_cmp(&b.discrepancy))
    })
}
