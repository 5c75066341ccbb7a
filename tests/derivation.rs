//! The derivation: checks that hold by mathematics, and snapshots of every
//! variant's matrices for a reader to compare with (20)-(26).

use nalgebra::Vector3;
use rotmod::Grouping;
use rotmod::{
    AngleTreatment, Derivation, Expr, Model, Periods, Signal, Var, Variant, derive, static_errors,
};
use rotmod::{ClosedForms, eval_direct};

fn variants() -> Vec<Variant> {
    let mut out = Vec::new();
    for model in [Model::Paper, Model::Complete] {
        for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
            for periods in [Periods::Whole, Periods::Any] {
                out.push(Variant::new(model, angle, periods));
            }
        }
    }
    out
}

/// The paper's model (17), exact in Δφ, whole periods: the variant these
/// snapshots and checks were written for (the library's default model is
/// the complete one, as on the command line).
fn paper_variant() -> Variant {
    Variant::new(Model::Paper, AngleTreatment::Exact, Periods::Whole)
}

#[test]
fn the_default_variant_is_the_command_lines() {
    // `rotmod derive` and `rotmod eval` default to --model complete,
    // --dphi exact and (derive) --periods whole.
    assert_eq!(
        Variant::default(),
        Variant::new(Model::Complete, AngleTreatment::Exact, Periods::Whole)
    );
}

fn label(v: Variant) -> String {
    format!("{:?}-{:?}-{:?}", v.model, v.angle, v.periods).to_lowercase()
}

fn p(s: &str) -> Expr {
    s.parse().unwrap()
}

/// Sets Δφ = 0 everywhere, atoms included.
fn without_angle_error(e: &Expr) -> Expr {
    e.first_order_in_angle_error()
        .substitute(&Var::AngleError, &Expr::zero())
        .unwrap()
}

/// Sets every α_ij = 0.
fn without_nonorthogonality(e: &Expr) -> Expr {
    e.filter(|m| {
        m.powers()
            .all(|(v, _)| !matches!(v, Var::NonOrthogonality(..)))
    })
}

#[test]
fn snapshots_of_every_variant() {
    for v in variants() {
        let d = derive(v);
        let title = format!(
            "{:?} model, {:?} dphi, {:?} periods",
            v.model, v.angle, v.periods
        );
        snapshot!(
            format!("derive-{}", label(v)),
            rotmod::derivation_text(&d, &title, Grouping::Paper)
        );
        snapshot!(
            format!("derive-{}-latex", label(v)),
            rotmod::derivation_latex(&d, &title, Grouping::Paper)
        );
    }
    let first_order = derive(Variant {
        angle: AngleTreatment::FirstOrder,
        ..paper_variant()
    });
    snapshot!(
        "derive-by-source",
        rotmod::derivation_text(&first_order, "by source", Grouping::Source)
    );
    snapshot!(
        "derive-by-order",
        rotmod::derivation_text(&first_order, "by order", Grouping::Order)
    );
    snapshot!(
        "derive-static",
        rotmod::derivation_text(&static_errors(), "static INS", Grouping::Source)
    );
}

#[test]
fn derivative_and_dimension_checks_pass_for_every_variant() {
    for v in variants() {
        let d = derive(v);
        d.check_derivatives()
            .unwrap_or_else(|e| panic!("{v:?}: {e}"));
        d.check_dimensions()
            .unwrap_or_else(|e| panic!("{v:?}: {e}"));
    }
    static_errors().check_derivatives().unwrap();
    static_errors().check_dimensions().unwrap();
}

#[test]
fn derivative_check_rejects_a_wrong_position() {
    let mut d = derive(paper_variant());
    d.position[0] = &d.position[0] + &Signal::constant(p("D0x/w^2"));
    insta::assert_snapshot!(d.check_derivatives().unwrap_err(), @"dS x does not start from zero: at t = 0 it is `D0x*w^-2`");
    let mut d = derive(paper_variant());
    d.position[1] = &d.position[1] + &(Signal::time_power(1) * Signal::constant(p("D0y")));
    insta::assert_snapshot!(d.check_derivatives().unwrap_err(), @"d/dt of dS y differs from dV by `D0y`");
}

#[test]
fn dimension_check_rejects_a_wrong_velocity() {
    let mut d = derive(paper_variant());
    d.velocity[1] = &d.velocity[1] + &(Signal::time_power(2) * Signal::constant(p("D0y")));
    insta::assert_snapshot!(d.check_dimensions().unwrap_err(), @"dV y should be in m s^-1: dimension mismatch: term `D0y*T` is m s^-1 but term `D0y*T^2` is m; value `D0y*T + D0y*T^2 + D1y*a_y*T`");
}

#[test]
fn velocity_bias_vanishes_over_whole_periods_in_the_ideal_case() {
    for v in variants()
        .into_iter()
        .filter(|v| v.periods == Periods::Whole)
    {
        let bias = derive(v)
            .velocity_matrices()
            .bias
            .map(|e| without_angle_error(&without_nonorthogonality(&e)));
        assert_eq!(
            bias,
            Vector3::new(Expr::zero(), p("D0y*T"), Expr::zero()),
            "{v:?}"
        );
    }
    // Not a vacuous check: over a T that is not a whole number of periods
    // the harmonic bias terms do not cancel.
    let any = derive(Variant {
        periods: Periods::Any,
        ..paper_variant()
    });
    assert_ne!(any.velocity_matrices().bias[0], Expr::zero());
}

#[test]
fn the_rotation_axis_is_not_modulated() {
    for v in variants() {
        let d = derive(v);
        let (vel, pos) = (d.velocity_matrices(), d.position_matrices());
        assert_eq!(vel.multiplicative[(1, 1)], p("D1y*T"), "{v:?}");
        assert_eq!(vel.bias[1], p("D0y*T"), "{v:?}");
        assert_eq!(pos.multiplicative[(1, 1)], p("D1y*T^2/2"), "{v:?}");
        assert_eq!(pos.bias[1], p("D0y*T^2/2"), "{v:?}");
    }
}

#[test]
fn static_ins_gives_equations_7_and_8() {
    let d = static_errors();
    let row = |i: &str, j: [&str; 2], power: &str| {
        p(&format!(
            "(D1{i}*a_{i} + alpha_{i}{a}*a_{a} + alpha_{i}{b}*a_{b} + D0{i})*{power}",
            a = j[0],
            b = j[1]
        ))
    };
    let velocity = Vector3::new(
        row("x", ["y", "z"], "T"),
        row("y", ["x", "z"], "T"),
        row("z", ["x", "y"], "T"),
    );
    let position = Vector3::new(
        row("x", ["y", "z"], "T^2/2"),
        row("y", ["x", "z"], "T^2/2"),
        row("z", ["x", "y"], "T^2/2"),
    );
    assert_eq!(d.velocity_at_end(), velocity);
    assert_eq!(d.position_at_end(), position);
}

#[test]
fn exact_model_to_first_order_is_the_first_order_model() {
    for v in variants()
        .into_iter()
        .filter(|v| v.angle == AngleTreatment::Exact)
    {
        let exact = derive(v);
        let first = derive(Variant {
            angle: AngleTreatment::FirstOrder,
            ..v
        });
        let expand = |x: Vector3<Expr>| x.map(|e| e.first_order_in_angle_error());
        assert_eq!(
            expand(exact.velocity_at_end()),
            first.velocity_at_end(),
            "{v:?}"
        );
        assert_eq!(
            expand(exact.position_at_end()),
            first.position_at_end(),
            "{v:?}"
        );
        // The first-order model is not exact.
        assert_ne!(exact.position_at_end(), first.position_at_end());
    }
}

#[test]
fn slow_rotation_tends_to_the_static_ins() {
    let statics = static_errors();
    for v in variants().into_iter().filter(|v| v.periods == Periods::Any) {
        let d = derive(v);
        let limit = |x: Vector3<Expr>| {
            x.map(|e| without_angle_error(&e.rate_to_zero().expect("no pole at ω = 0")))
        };
        assert_eq!(
            limit(d.velocity_at_end()),
            statics.velocity_at_end(),
            "{v:?}"
        );
        assert_eq!(
            limit(d.position_at_end()),
            statics.position_at_end(),
            "{v:?}"
        );
    }
}

#[test]
fn paper_and_complete_models_differ_only_by_misresolution() {
    // Complete − paper = ∫ (C̃C − I)·A_P: zero when Δφ = 0, not zero otherwise.
    let v = Variant {
        periods: Periods::Any,
        ..paper_variant()
    };
    let paper = derive(v);
    let complete = derive(Variant {
        model: Model::Complete,
        ..v
    });
    let diff = complete.position_at_end() - paper.position_at_end();
    assert_eq!(
        diff.map(|e| without_angle_error(&e)),
        Vector3::from_element(Expr::zero())
    );
    assert_eq!(
        diff[0],
        p("(cos(dphi) - 1)*a_x*T^2/2 - sin(dphi)*a_z*T^2/2"),
    );
}

/// Values of a generic parameter set.
fn generic(v: &Var) -> Option<f64> {
    use rotmod::Axis::*;
    Some(match v {
        Var::Bias(X) => 0.023,
        Var::Bias(Y) => -0.004,
        Var::Bias(Z) => 0.013,
        Var::Scale(X) => 2e-4,
        Var::Scale(Y) => -1e-4,
        Var::Scale(Z) => 3e-4,
        Var::NonOrthogonality(i, j) => 1e-4 * (1.0 + i.index() as f64 + 2.0 * j.index() as f64),
        Var::AngleError => 1e-3,
        Var::Acceleration(X) => 0.3,
        Var::Acceleration(Y) => 9.81,
        Var::Acceleration(Z) => -0.2,
        Var::Rate => 0.63,
        Var::Time => 100.0 * std::f64::consts::TAU / 0.63,
        Var::Pi => std::f64::consts::PI,
        Var::Noise(..) | Var::Unknown(_) => return None,
        Var::GyroBias(_) | Var::GyroScale(_) | Var::GyroNonOrthogonality(..) => return None,
    })
}

#[test]
fn general_t_at_whole_periods_matches_the_whole_period_forms_numerically() {
    // Independent of the symbolic reduction cos(mωT) = 1: f64 trig at
    // ωT = 200π. Tolerance 1e-12 relative: the argument carries an error of
    // ~1e-16·628 rad, and the largest term dominates the sum.
    for v in variants()
        .into_iter()
        .filter(|v| v.periods == Periods::Whole)
    {
        let whole: Derivation = derive(v);
        let forms = ClosedForms::new(&whole);
        let (dv, ds) = forms.eval(&generic).unwrap();
        for i in 0..3 {
            let wv = eval_direct(&whole.velocity_at_end()[i], &generic).unwrap();
            let ws = eval_direct(&whole.position_at_end()[i], &generic).unwrap();
            approx::assert_relative_eq!(dv[i], wv, max_relative = 1e-12, epsilon = 1e-15);
            approx::assert_relative_eq!(ds[i], ws, max_relative = 1e-12, epsilon = 1e-12);
        }
    }
}

#[test]
fn series_and_closed_form_agree_where_both_are_accurate() {
    // At ωT = 0.9 the closed form loses at most a digit (ω appears to the
    // power −2 at most) and the series of order 24 truncates at
    // 0.9^25/25! ≈ 1e-26: they must agree to 1e-13 relative.
    let d = derive(Variant {
        periods: Periods::Any,
        ..paper_variant()
    });
    let value = |v: &Var| match v {
        Var::Rate => Some(0.9 / 5400.0),
        Var::Time => Some(5400.0),
        other => generic(other),
    };
    for form in ClosedForms::<f64>::new(&d).forms() {
        let closed = eval_direct(form.closed(), &value).unwrap();
        let series = eval_direct(form.series().unwrap(), &value).unwrap();
        approx::assert_relative_eq!(closed, series, max_relative = 1e-13, epsilon = 1e-12);
    }
}

#[test]
fn stable_evaluation_at_tiny_rates_matches_the_static_ins() {
    // At ω = 1e-12 rad/s and T = 5400 s, ωT = 5.4e-9: the rotating errors
    // differ from the static ones by O(ωT) relative, so they must agree to
    // 1e-7. The closed form evaluated directly does not: T/ω against 1/ω²
    // (~1e24) leaves rounding errors far above the result.
    let d = derive(Variant {
        periods: Periods::Any,
        ..paper_variant()
    });
    let forms = ClosedForms::new(&d);
    let value = |v: &Var| match v {
        Var::Rate => Some(1e-12),
        Var::Time => Some(5400.0),
        Var::AngleError => Some(0.0),
        other => generic(other),
    };
    let (dv, ds) = forms.eval(&value).unwrap();
    let (sv, ss) = ClosedForms::new(&static_errors()).eval(&value).unwrap();
    for i in 0..3 {
        approx::assert_relative_eq!(dv[i], sv[i], max_relative = 1e-7);
        approx::assert_relative_eq!(ds[i], ss[i], max_relative = 1e-7);
    }
    let naive = eval_direct(&d.position_at_end()[0], &value).unwrap();
    assert!(
        (naive - ss[0]).abs() > 1e-3 * ss[0].abs(),
        "{naive} vs {}",
        ss[0]
    );
}
