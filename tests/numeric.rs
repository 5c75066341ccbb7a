//! The numerical proof: closed forms against double-double quadrature,
//! and laws of the model checked on the quadrature alone.

use proptest::prelude::*;
use quickcheck::quickcheck;
use rotmod::Variant;
use rotmod::algebra::symbol::Var;
use rotmod::derive;
use rotmod::model::frames::{AngleTreatment, Model, Periods};
use rotmod::model::sources::Source;
use rotmod::numeric::forms::evaluate::ClosedForms;
use rotmod::numeric::proof::crosscheck::{TOLERANCE, cases, compare, worst};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::schedule_quadrature::integrate;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

#[test]
fn closed_forms_match_quadrature_entry_by_entry() {
    // Every case, model and treatment, at whole and non-whole periods.
    // Tolerance rotmod::numeric::proof::crosscheck::TOLERANCE, 1e-20 relative (see rotmod::numeric for
    // the scale and why); the worst achieved is printed for the record.
    let all_cases = cases();
    let mut overall = 0.0f64;
    for periods in [1.0, 10.0, 1e3, 1e3 + 0.37, 2.5] {
        let all = compare(&all_cases, periods).unwrap();
        let w = worst(&all).unwrap();
        eprintln!(
            "{periods} periods: worst {:.2e} ({} {:?} {:?} {}{})",
            w.discrepancy, w.case, w.model, w.angle, w.quantity, w.axis
        );
        assert!(w.discrepancy <= TOLERANCE, "{w:?}");
        overall = overall.max(w.discrepancy);
    }
    // 1e5 periods for a subset (the quadrature loops over every period).
    let few: Vec<_> = all_cases
        .iter()
        .filter(|c| c.name == "all together" || c.name.starts_with("D0"))
        .cloned()
        .collect();
    let all = compare(&few, 1e5).unwrap();
    let w = worst(&all).unwrap();
    eprintln!(
        "1e5 periods: worst {:.2e} ({} {}{})",
        w.discrepancy, w.case, w.quantity, w.axis
    );
    assert!(w.discrepancy <= TOLERANCE, "{w:?}");
    assert!(
        overall < 1e-18,
        "double-double should reach 1e-18, got {overall:.2e}"
    );
}

#[test]
fn the_cross_check_rejects_the_wrong_closed_form() {
    // Closed forms of the paper's model against the quadrature of the
    // complete one: they differ by the misresolution, Δφ·a·T ~ 1e-2 m/s.
    let case = cases()
        .into_iter()
        .find(|c| c.name == "all together")
        .unwrap();
    let p = &case.parameters;
    let duration = D::tau() * D::from(10.0) / p.rate;
    let forms: ClosedForms<D> = ClosedForms::new(&derive(Variant::new(
        Model::Paper,
        AngleTreatment::Exact,
        Periods::Any,
    )));
    let value = |v: &Var| {
        if *v == Var::Time {
            Some(duration)
        } else {
            p.value(v)
        }
    };
    let (cv, _) = forms.eval(&value).unwrap();
    let (qv, _) = integrate(p, Model::Complete, AngleTreatment::Exact, duration).unwrap();
    let rel = ((cv[0] - qv[0]).abs() / cv[0].abs()).to_f64();
    assert!(rel > 1e-3, "{rel}");
}

fn all_together(angle_error: f64, rate: f64) -> Parameters<D> {
    let mut p = cases()
        .into_iter()
        .find(|c| c.name == "all together")
        .unwrap()
        .parameters;
    p.angle_error = D::from(angle_error);
    p.rate = D::from(rate);
    p
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// exact − first-order is second order in Δφ: |Δ|/Δφ² stays within a
    /// factor 1.5 of its value at Δφ = 1e-5 and is not zero. The leading
    /// term is Δφ²/2 times the first-order error; the next is O(Δφ³),
    /// below 1% of it for Δφ ≤ 1e-2.
    #[test]
    fn exact_minus_first_order_is_second_order(exponent in 2.0f64..8.0) {
        let dphi = 10f64.powf(-exponent);
        let ratio = |dphi: f64| {
            let p = all_together(dphi, 0.63);
            let t = D::from(5400.0);
            let value = |v: &Var| if *v == Var::Time { Some(t) } else { p.value(v) };
            let of = |angle| {
                let f: ClosedForms<D> = ClosedForms::new(&derive(Variant::new(Model::Paper, angle, Periods::Any)));
                f.eval(&value).unwrap().1[0]
            };
            ((of(AngleTreatment::Exact) - of(AngleTreatment::FirstOrder)).abs() / D::from(dphi * dphi)).to_f64()
        };
        let (r, r0) = (ratio(dphi), ratio(1e-5));
        prop_assert!(r0 > 0.0);
        prop_assert!(r > r0 / 1.5 && r < r0 * 1.5, "{} vs {}", r, r0);
    }

    /// From ω = 1e-9 to 10 rad/s the f64 closed forms (series below
    /// |ωT| = 1) match the double-double quadrature to 1e-9 relative to
    /// max(|value|, M·min(T, 1/ω)^q): f64 rounding of cos(mωT) at ωT up to
    /// 5.4e4 costs ~1e-11, and no cancellation is allowed to cost more.
    #[test]
    fn closed_forms_hold_from_slow_to_fast_rotation(exponent in -9.0f64..1.0) {
        let rate = 10f64.powf(exponent);
        let t = 5400.0;
        let p = all_together(1e-3, rate);
        let forms: ClosedForms<f64> = ClosedForms::new(&derive(Variant::new(Model::Paper, AngleTreatment::Exact, Periods::Any)));
        let value = |v: &Var| if *v == Var::Time { Some(t) } else { p.value(v).map(|x| x.to_f64()) };
        let (cv, cs) = forms.eval(&value).unwrap();
        let (qv, qs) = integrate(&p, Model::Paper, AngleTreatment::Exact, D::from(t)).unwrap();
        let m = 0.05 * 9.81;
        let horizon = t.min(1.0 / rate);
        for i in 0..3 {
            let dv = (cv[i] - qv[i].to_f64()).abs() / cv[i].abs().max(m * horizon);
            let ds = (cs[i] - qs[i].to_f64()).abs() / cs[i].abs().max(m * horizon * horizon);
            prop_assert!(dv < 1e-9 && ds < 1e-9, "ω = {}: {} {}", rate, dv, ds);
        }
    }
}

fn scaled(p: &Parameters<D>, k: f64) -> Parameters<D> {
    let k = D::from(k);
    let mut q = p.clone();
    for m in q.errors.values_mut() {
        *m = m.map(|r| r.map(|x| x * k));
    }
    q
}

fn sum(a: &Parameters<D>, b: &Parameters<D>) -> Parameters<D> {
    let mut q = a.clone();
    for source in Source::ALL {
        let (a, b) = (a.matrix(source), b.matrix(source));
        q.set_matrix(
            source,
            std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] + b[i][j])),
        );
    }
    q
}

quickcheck! {
    /// At first order in Δφ (and exactly), the error is linear in K and K0
    /// for fixed Δφ, ω, A_P: quadrature of a sum is the sum of quadratures,
    /// to 1e-25 relative (double-double roundings of a few hundred terms).
    fn linear_in_the_error_parameters(a: i8, b: i8) -> bool {
        let (a, b) = (f64::from(a) / 16.0, f64::from(b) / 16.0);
        let cs = cases();
        let (p1, p2) = (scaled(&cs[0].parameters, a), scaled(&cs[cs.len() - 1].parameters, b));
        let mut p2 = p2;
        p2.acceleration = p1.acceleration;
        let mut p1 = p1;
        p1.acceleration = cs[cs.len() - 1].parameters.acceleration;
        p2.acceleration = p1.acceleration;
        let t = D::from(1234.5);
        let (v1, s1) = integrate(&p1, Model::Paper, AngleTreatment::FirstOrder, t).unwrap();
        let (v2, s2) = integrate(&p2, Model::Paper, AngleTreatment::FirstOrder, t).unwrap();
        let (v, s) = integrate(&sum(&p1, &p2), Model::Paper, AngleTreatment::FirstOrder, t).unwrap();
        (0..3).all(|i| {
            let close = |x: D, y: D| ((x - y).abs().to_f64()) <= 1e-25 * (x.abs().to_f64() + 1e-3);
            close(v[i], v1[i] + v2[i]) && close(s[i], s1[i] + s2[i])
        })
    }
}

#[test]
fn swapping_x_and_z_with_the_sense_of_rotation_is_a_symmetry() {
    // S C(θ) S = C(−θ) for S the x↔z swap: the model with x and z swapped,
    // the rotation and the angle error reversed, gives the swapped errors.
    let p = all_together(1e-3, 0.63);
    let swap = |i: usize| [2, 1, 0][i];
    let mut q = p.clone();
    for i in 0..3 {
        q.acceleration[swap(i)] = p.acceleration[i];
    }
    for source in Source::ALL {
        let m = p.matrix(source);
        q.set_matrix(
            source,
            std::array::from_fn(|i| std::array::from_fn(|j| m[swap(i)][swap(j)])),
        );
    }
    q.rate = -p.rate;
    q.angle_error = -p.angle_error;
    for model in [Model::Paper, Model::Complete] {
        for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
            let t = D::from(777.7);
            let (v, s) = integrate(&p, model, angle, t).unwrap();
            let (vq, sq) = integrate(&q, model, angle, t).unwrap();
            for i in 0..3 {
                // 1e-26: double-double roundings only.
                assert!((v[i] - vq[swap(i)]).abs().to_f64() <= 1e-26 * (1.0 + v[i].abs().to_f64()));
                assert!((s[i] - sq[swap(i)]).abs().to_f64() <= 1e-26 * (1.0 + s[i].abs().to_f64()));
            }
            // Not vacuous: without reversing the rotation it is not a symmetry.
            let mut wrong = q.clone();
            wrong.rate = p.rate;
            let (vw, _) = integrate(&wrong, model, angle, t).unwrap();
            assert!((v[0] - vw[2]).abs().to_f64() > 1e-6);
        }
    }
}

#[test]
fn bounded_bias_terms_do_not_change_over_whole_periods() {
    // The velocity error of a bias in the plane is periodic: adding 7 whole
    // periods leaves it unchanged (1e-24 absolute, m/s), by quadrature and
    // by the closed forms; the position error does change (it grows as T/ω).
    let mut p = Parameters::<D>::zero(0.63);
    p.set_axes(Source::Bias, [D::from(0.023), D::from(0.0), D::from(0.013)]);
    p.angle_error = D::from(1e-3);
    let period = D::tau() / p.rate;
    let t = D::from(1000.3);
    let later = t + D::from(7.0) * period;
    let forms: ClosedForms<D> = ClosedForms::new(&derive(Variant::new(
        Model::Paper,
        AngleTreatment::Exact,
        Periods::Any,
    )));
    let at = |time: D| {
        forms
            .eval(&|v: &Var| {
                if *v == Var::Time {
                    Some(time)
                } else {
                    p.value(v)
                }
            })
            .unwrap()
    };
    let (q1, s1) = integrate(&p, Model::Paper, AngleTreatment::Exact, t).unwrap();
    let (q2, s2) = integrate(&p, Model::Paper, AngleTreatment::Exact, later).unwrap();
    let ((c1, _), (c2, _)) = (at(t), at(later));
    for i in [0, 2] {
        assert!((q1[i] - q2[i]).abs().to_f64() < 1e-24);
        assert!((c1[i] - c2[i]).abs().to_f64() < 1e-24);
        assert!((s1[i] - s2[i]).abs().to_f64() > 1e-3);
    }
}

/// A NaN discrepancy is the worst, whatever its sign (−NaN is the least in
/// total order, and was left out of "worst" while the run passed).
#[test]
fn a_nan_discrepancy_is_the_worst() {
    let mut all = compare(&cases()[..1], 1.0).unwrap();
    all[3].discrepancy = -f64::NAN;
    assert!(worst(&all).unwrap().discrepancy.is_nan());
    all[3].discrepancy = f64::NAN;
    assert!(worst(&all).unwrap().discrepancy.is_nan());
}

/// Past 1e10 periods the tolerance is past 1e-6 relative: refused, naming
/// --periods and the largest N that checks (1e14 periods passed with a
/// tolerance of 1e2 and an entry off by 111 %; 1e300 with "tolerance inf").
#[test]
fn periods_past_the_meaningful_tolerance_are_refused() {
    // 1e-9 relative: the f64 rounding of (1e10/1e3)² and of the product.
    let at_limit = rotmod::numeric::proof::crosscheck::tolerance(
        rotmod::numeric::proof::crosscheck::MAX_PERIODS,
    );
    assert!(
        (at_limit / rotmod::numeric::proof::crosscheck::MAX_RELATIVE_TOLERANCE - 1.0).abs() < 1e-9
    );
    for periods in ["1e14", "1e300", "10000000001"] {
        let (code, out, err) = crate::cli::rotmod(&["verify", "--numeric", "--periods", periods]);
        assert_eq!(code, 2, "{periods}: {out}{err}");
        assert!(
            err.contains(&format!("--periods {}", periods.parse::<f64>().unwrap()))
                && err.contains("the largest --periods that still checks is 1e10"),
            "{err}"
        );
    }
}
