//! Rotation schedules in closed form (model/schedule/derivation.rs,
//! numeric/forms/schedule.rs): the mathematical checks of issue 11.

use nalgebra::Vector3;
use rotmod::Variant;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::symbol::{Axis, Var};
use rotmod::derive;
use rotmod::model::frames::{AngleTreatment, Model, Periods};
use rotmod::model::schedule::derivation::derive_schedule;
use rotmod::model::schedule::{Schedule, Stage};
use rotmod::numeric::forms::evaluate::ClosedForms;
use rotmod::numeric::forms::schedule::ScheduleForms;

pub(crate) fn stage(axis: Axis, angle: f64, duration: f64, before: f64, after: f64) -> Stage {
    Stage {
        axis,
        angle,
        duration,
        dwell_before: before,
        dwell_after: after,
    }
}

const VARIANTS: [(Model, AngleTreatment); 4] = [
    (Model::Paper, AngleTreatment::Exact),
    (Model::Paper, AngleTreatment::FirstOrder),
    (Model::Complete, AngleTreatment::Exact),
    (Model::Complete, AngleTreatment::FirstOrder),
];

/// Values of every error parameter, for numeric comparisons.
fn value(v: &Var) -> Option<f64> {
    Some(match v {
        symbol!("D0#", a) => [0.023, -0.004, 0.013][a.index()],
        symbol!("D1#", a) => [1e-3, -2e-3, 5e-4][a.index()],
        symbol!("alpha_##", i, j) => 1e-4 * (1 + 3 * i.index() + j.index()) as f64,
        symbol!("dphi") => 1e-3,
        symbol!("a_#", a) => [0.4, 9.81, -0.7][a.index()],
        Var::Pi => std::f64::consts::PI,
        _ => return None,
    })
}

#[test]
fn one_turn_of_360_degrees_is_continuous_rotation() {
    // 360° about y in 10 s, no dwells: ω = 2π/10 = π/5.
    let schedule = Schedule::new(vec![stage(Axis::Y, 360.0, 10.0, 0.0, 0.0)]).unwrap();
    let rate = Expr::constant(rotmod::algebra::rational::rational(1, 5)) * Expr::var(Var::Pi);
    for (model, angle) in VARIANTS {
        let exact = derive_schedule(&schedule, model, angle, 1e-3).unwrap();
        assert_eq!(exact.cycles_to_identity, 1);
        // Exactly, after one cycle: the whole-period forms at T = 10, ω = π/5.
        let continuous = derive(Variant::new(model, angle, Periods::Whole));
        let at_cycle = |e: &Expr| {
            e.substitute(&Var::Time, &Expr::int(10))
                .and_then(|e| e.substitute(&Var::Rate, &rate))
                .unwrap()
        };
        let (v, s) = &exact.cycle_end;
        assert_eq!(
            *v,
            continuous.velocity_at_end().map(|e| at_cycle(&e)),
            "{model:?} {angle:?}"
        );
        assert_eq!(
            *s,
            continuous.position_at_end().map(|e| at_cycle(&e)),
            "{model:?} {angle:?}"
        );
        // Numerically, at any T: mid-turn, after many cycles.
        let forms = ScheduleForms::new(&exact);
        let any = ClosedForms::<f64>::new(&derive(Variant::new(model, angle, Periods::Any)));
        for t in [0.0, 0.3, 4.9, 10.0, 17.25, 1234.5, 5400.0] {
            let (sv, ss) = forms.eval(&value, t).unwrap();
            let (cv, cs) = any
                .eval(&|v: &Var| match v {
                    Var::Time => Some(t),
                    Var::Rate => Some(std::f64::consts::PI / 5.0),
                    other => value(other),
                })
                .unwrap();
            for i in 0..3 {
                // Two evaluations of equal closed forms in f64, ~1e3 terms
                // of cancellation at 540 cycles: 1e-9 relative of the scale.
                let scale_v = cv.iter().map(|x: &f64| x.abs()).fold(1e-6, f64::max);
                let scale_s = cs.iter().map(|x: &f64| x.abs()).fold(1e-6, f64::max);
                assert!(
                    (sv[i] - cv[i]).abs() < 1e-9 * scale_v,
                    "dV {i} at {t}: {} vs {}",
                    sv[i],
                    cv[i]
                );
                assert!(
                    (ss[i] - cs[i]).abs() < 1e-9 * scale_s,
                    "dS {i} at {t}: {} vs {}",
                    ss[i],
                    cs[i]
                );
            }
        }
    }
}

fn four_stage() -> Vec<Stage> {
    [180.0, -180.0, -180.0, 180.0]
        .map(|a| stage(Axis::Y, a, 30.0, 30.0, 30.0))
        .to_vec()
}

#[test]
fn the_growth_law_holds() {
    // N cycles written out as one long cycle against the law from one cycle.
    let one = Schedule::new(four_stage()).unwrap();
    let three = Schedule::new([four_stage(), four_stage(), four_stage()].concat()).unwrap();
    for (model, angle) in VARIANTS {
        let a = derive_schedule(&one, model, angle, 1e-3).unwrap();
        let b = derive_schedule(&three, model, angle, 1e-3).unwrap();
        let (v1, s1) = &a.cycle_end;
        let n = Expr::int(3);
        let tc = Expr::constant(a.cycle.clone());
        let law_v = v1.map(|e| &e * &n);
        let law_s = s1.map(|e| &e * &n) + v1.map(|e| e * &tc * Expr::int(3));
        assert_eq!(b.cycle_end.0, law_v);
        assert_eq!(b.cycle_end.1, law_s, "ΔS(3T) = 3ΔS(T) + T·3·2/2·ΔV(T)");
    }
}

#[test]
fn position_is_the_integral_of_velocity_on_every_segment() {
    let schedule = Schedule::new(vec![
        stage(Axis::X, 90.0, 7.0, 2.0, 1.5),
        stage(Axis::Z, -270.0, 11.0, 0.0, 3.0),
        stage(Axis::Y, 180.0, 5.0, 1.0, 0.0),
    ])
    .unwrap();
    let d = derive_schedule(&schedule, Model::Complete, AngleTreatment::Exact, 0.0).unwrap();
    // And segments that start from orientations with cos(pi/4) entries.
    let odd = Schedule::new(vec![
        stage(Axis::Y, 45.0, 7.0, 2.0, 1.5),
        stage(Axis::Z, 180.0, 11.0, 0.0, 3.0),
    ])
    .unwrap();
    let e = derive_schedule(&odd, Model::Complete, AngleTreatment::Exact, 0.0).unwrap();
    for d in [&d, &e] {
        for (j, s) in d.segments.iter().enumerate() {
            let (velocity, position) = d.segment_errors(j);
            for i in 0..3 {
                assert_eq!(
                    position[i].derivative(),
                    velocity[i],
                    "segment at {}",
                    s.start
                );
            }
        }
    }
    // Continuity at every boundary, numerically (the forms are exact; 1e-12
    // relative is the rounding of two evaluations).
    let forms = ScheduleForms::new(&d);
    for s in d.segments.iter().skip(1) {
        let t: f64 = num_traits::ToPrimitive::to_f64(&s.start).unwrap();
        let (v0, s0) = forms.eval(&value, t * (1.0 - 1e-13)).unwrap();
        let (v1, s1) = forms.eval(&value, t * (1.0 + 1e-13)).unwrap();
        for i in 0..3 {
            assert!(
                (v0[i] - v1[i]).abs() < 1e-9 * v0[i].abs().max(1e-3),
                "V jumps at {t}"
            );
            assert!(
                (s0[i] - s1[i]).abs() < 1e-9 * s0[i].abs().max(1e-3),
                "S jumps at {t}"
            );
        }
    }
    // dS/dT = V, numerically, across the cycle.
    for t in [1.0, 5.0, 9.4, 20.0, 31.0] {
        let h = 1e-4;
        let (v, _) = forms.eval(&value, t).unwrap();
        let (_, sp) = forms.eval(&value, t + h).unwrap();
        let (_, sm) = forms.eval(&value, t - h).unwrap();
        for i in 0..3 {
            let slope = (sp[i] - sm[i]) / (2.0 * h);
            assert!(
                (slope - v[i]).abs() < 1e-6 * v[i].abs().max(1e-3),
                "dS/dT at {t}"
            );
        }
    }
}

#[test]
fn the_four_stage_scheme_cancels_a_horizontal_bias_in_velocity() {
    let schedule = Schedule::new(four_stage()).unwrap();
    let d = derive_schedule(&schedule, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    let bias_only = |e: &Expr, var: Var| e.filter(|m| m.power(&var) == 1);
    for axis in [Axis::X, Axis::Z] {
        let v: Vector3<Expr> = d
            .cycle_end
            .0
            .map(|e| bias_only(&e, rotmod::model::sources::Source::Bias.at(axis)));
        assert!(v.iter().all(Expr::is_empty), "{axis:?}: {v:?}");
    }
    // A bias along the turning axis is not modulated.
    assert_eq!(
        d.cycle_end.0[1]
            .filter(|m| m.power(&rotmod::model::sources::Source::Bias.at(Axis::Y)) == 1)
            .to_string(),
        "360*D0y",
        "the cycle is 4 × 90 s"
    );
}

#[test]
fn schedules_the_exact_forms_cannot_take_are_refused() {
    // 0.1° steps need the field of cos(kπ/1800), past the limit of 360.
    let fine = Schedule::new(vec![
        stage(Axis::Y, 45.0, 10.0, 0.0, 0.0),
        stage(Axis::Y, 0.1, 10.0, 0.0, 0.0),
    ])
    .unwrap();
    let err = derive_schedule(&fine, Model::Paper, AngleTreatment::Exact, 0.0).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("platform.stage[1].angle = 0.1: the exact forms need"),
        "{err}"
    );
    assert!(err.to_string().contains("M = 1800"), "{err}");
    // 3° steps about y return after 120 cycles, 360 segments of a field of
    // dimension 16: past the budget of 4096, refused before the work.
    let long = Schedule::new(vec![stage(Axis::Y, 3.0, 0.5, 1.0, 1.0)]).unwrap();
    let err = derive_schedule(&long, Model::Paper, AngleTreatment::Exact, 0.0).unwrap_err();
    assert!(
        err.to_string()
            .contains("returns to C = I after 120 cycles, 360 segments, whose exact numbers have 16 basis atoms"),
        "{err}"
    );
    // While ±3° reversing returns every cycle: exact, in the same field.
    let back = Schedule::new(vec![
        stage(Axis::Y, 3.0, 0.5, 1.0, 1.0),
        stage(Axis::Y, -3.0, 0.5, 1.0, 1.0),
    ])
    .unwrap();
    let d = derive_schedule(&back, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    assert_eq!(d.cycles_to_identity, 1);
    // A quarter turn about x then 45° about y: a net rotation by an angle
    // whose cosine, (cos 45° − 1)/2, is not that of a rational multiple of
    // π, so C never returns to I.
    let endless = Schedule::new(vec![
        stage(Axis::X, 90.0, 10.0, 0.0, 0.0),
        stage(Axis::Y, 45.0, 10.0, 0.0, 0.0),
    ])
    .unwrap();
    let err = derive_schedule(&endless, Model::Paper, AngleTreatment::Exact, 0.0).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("platform.stage: the cycle's net rotation does not return to C = I"),
        "{err}"
    );
    let tilted = Schedule::new(vec![stage(Axis::X, 90.0, 10.0, 0.0, 0.0)]).unwrap();
    let err = derive_schedule(&tilted, Model::Paper, AngleTreatment::Exact, 1e-3).unwrap_err();
    assert!(err.to_string().contains("stage 0 turns about x"), "{err}");
}

#[test]
fn eight_position_indexing_returns_after_eight_cycles_exactly() {
    // 45° per cycle about y: C returns to I after 8 cycles, and the cycle's
    // net rotation holds cos(π/4) exactly (the atom of the field M = 4).
    let schedule = Schedule::new(vec![stage(Axis::Y, 45.0, 7.5, 20.0, 10.0)]).unwrap();
    let d = derive_schedule(&schedule, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    assert_eq!(d.cycles_to_identity, 8);
    let c: Expr = "cos(pi/4)".parse().unwrap();
    assert_eq!(d.net_rotation[(0, 0)], c);
    assert_eq!(d.net_rotation[(0, 2)], c);
    assert_eq!(d.net_rotation[(2, 0)], -c);
    // Written out as eight stages, it is the same super-cycle, exactly.
    let eight = Schedule::new(vec![stage(Axis::Y, 45.0, 7.5, 20.0, 10.0); 8]).unwrap();
    let e = derive_schedule(&eight, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    assert_eq!(e.cycles_to_identity, 1);
    assert_eq!(d.super_cycle_end, e.cycle_end);
    // Eight 45° steps about y cancel a horizontal bias's ΔV over the
    // super-cycle exactly (the eight positions and turns sum to zero by
    // symmetry); the vertical one stays, 8 × 37.5 s = 300 s of it.
    let (v, _) = &e.cycle_end;
    for i in [0, 2] {
        for b in [Axis::X, Axis::Z] {
            assert!(
                v[i].coefficient(&rotmod::model::sources::Source::Bias.at(b), 1)
                    .is_empty(),
                "{i} {b:?}: {}",
                v[i]
            );
        }
    }
    assert_eq!(
        v[1].coefficient(&rotmod::model::sources::Source::Bias.at(Axis::Y), 1),
        Expr::int(300)
    );
}

#[test]
fn a_cycle_that_does_not_return_to_identity_repeats_into_a_super_cycle() {
    // 90° about z per cycle: C returns to I after 4 cycles.
    let schedule = Schedule::new(vec![stage(Axis::Z, 90.0, 10.0, 5.0, 0.0)]).unwrap();
    let d = derive_schedule(&schedule, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    assert_eq!(d.cycles_to_identity, 4);
    assert_eq!(d.segments.len(), 8);
    // The super-cycle written out by hand gives the same end.
    let four = Schedule::new(vec![stage(Axis::Z, 90.0, 10.0, 5.0, 0.0); 4]).unwrap();
    let e = derive_schedule(&four, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    assert_eq!(e.cycles_to_identity, 1);
    assert_eq!(d.super_cycle_end, e.cycle_end);
}

#[test]
fn the_per_cycle_matrices_of_every_shipped_scheme() {
    for scheme in rotmod::model::schedule::schemes::shipped_schemes()
        .into_iter()
        .chain(rotmod::model::schedule::schemes::example_schemes())
    {
        let rotmod::Platform::Schedule(s) = &scheme.platform else {
            continue;
        };
        let d = derive_schedule(s, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
        let text = rotmod::output::reports::schedule::schedule_text(
            &d,
            &scheme.name,
            rotmod::output::format::render::Grouping::Source,
        );
        snapshot!(format!("cycle-{}", scheme.name), text);
    }
}

#[test]
fn cycle_claims_are_checked_and_a_false_one_fails() {
    let text = "```claim\ncycle(four-stage-180).dV.b[x] = 0\ncycle(four-stage-180).dV.b[x] = D0x\ncycle(nosuch).dV.b[x] = 0\ncycle(four-stage-180).dA[x] = 0\n```\n";
    let results = rotmod::paper::check::check_text(text, "t.md").unwrap();
    let failed: Vec<String> = results
        .iter()
        .filter(|r| r.failure.is_some())
        .map(|r| r.to_string())
        .collect();
    assert_eq!(results.len(), 4);
    assert_eq!(failed.len(), 3, "{failed:#?}");
    assert!(
        failed[0].contains("derived - claimed = -D0x"),
        "{}",
        failed[0]
    );
    assert!(
        failed[1].contains("no shipped scheme of this name"),
        "{}",
        failed[1]
    );
    assert!(failed[2].contains("unknown target"), "{}", failed[2]);
}

#[test]
fn bound_values_give_the_same_numbers() {
    let schedule = Schedule::new(four_stage()).unwrap();
    let d = derive_schedule(&schedule, Model::Complete, AngleTreatment::Exact, 1e-3).unwrap();
    let forms = ScheduleForms::new(&d);
    let bound = forms.bind(&value).unwrap();
    for t in [0.0, 17.0, 359.9, 360.0, 1000.5, 5400.0] {
        assert_eq!(forms.eval(&value, t), bound.eval(t), "at {t}");
    }
    assert!(
        forms.bind(&|_: &Var| None).is_none(),
        "a missing value is None"
    );
}

#[test]
fn claims_with_exact_angle_atoms_are_checked_and_a_close_false_one_fails() {
    // The right b[x] of one 45° cycle, in two spellings; then the same with
    // cos(π/8) for cos(π/4) (0.924 for 0.707: a different number of
    // another field), and with sin(π/4)/pi dropped to cos(π/4)^2 = 1/2.
    let right =
        "30*(D0x + D0x*cos(pi/4) + D0x*cos(pi/4)/pi - D0z*cos(pi/4) - D0z/pi + D0z*cos(pi/4)/pi)";
    let lines = [
        format!("cycle(indexing-8).dV.b[x] = {right}"),
        format!(
            "cycle(indexing-8).dV.b[x] = {}",
            right.replace("cos(pi/4)", "sin(pi/4)")
        ),
        format!(
            "cycle(indexing-8).dV.b[x] = {}",
            right.replacen("cos(pi/4)", "cos(pi/8)", 1)
        ),
        format!(
            "cycle(indexing-8).dV.b[x] = {}",
            right.replacen("D0x*cos(pi/4)/pi", "D0x*cos(pi/4)^2/pi", 1)
        ),
    ];
    let text = format!("```claim\n{}\n```\n", lines.join("\n"));
    let results = rotmod::paper::check::check_text(&text, "t.md").unwrap();
    let failed: Vec<bool> = results.iter().map(|r| r.failure.is_some()).collect();
    assert_eq!(failed, [false, false, true, true], "{results:#?}");
    // The difference is reported exactly, in the common field of M = 8.
    let third = results[2].to_string();
    assert!(
        third.contains("cos(pi/8)") || third.contains("cos(3*pi/8)"),
        "{third}"
    );
}

#[test]
fn a_huge_angle_is_taken_exactly_modulo_a_turn() {
    // 1e20° (exact in f64 and in decimal) ends where 280° ends: only k mod
    // 2M enters cos and sin; found refused as "angle = inf" by a hostile try.
    let huge = Schedule::new(vec![stage(Axis::Y, 1e20, 10.0, 0.0, 0.0)]).unwrap();
    let small = Schedule::new(vec![stage(Axis::Y, 280.0, 10.0, 0.0, 0.0)]).unwrap();
    let d = derive_schedule(&huge, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    let e = derive_schedule(&small, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    assert_eq!(d.net_rotation, e.net_rotation);
    assert_eq!(d.cycles_to_identity, e.cycles_to_identity);
    // The rates differ (1e20° in 10 s), so the errors do.
    assert_ne!(d.cycle_end, e.cycle_end);
    // An angle whose decimal needs a field past 2^64 is named as written.
    let tiny = Schedule::new(vec![stage(Axis::Y, 1e-300, 10.0, 0.0, 0.0)]).unwrap();
    let err = derive_schedule(&tiny, Model::Paper, AngleTreatment::Exact, 0.0).unwrap_err();
    let text = err.to_string();
    assert!(
        text.starts_with("platform.stage[0].angle = 1e-300: "),
        "{text}"
    );
    assert!(text.contains("(here M past 2^64)"), "{text}");
    assert!(text.contains("360/7"), "{text}");
}

#[test]
fn a_long_schedule_run_lands_in_the_right_place_of_its_cycle() {
    // 1e17 − 80 s (a double) of 4-position indexing (P = 300 s): r = 20 s
    // exactly, in the first dwell, where f64's t − n·P gave 16 s (an ulp
    // of 1e17 is 16 s). With a bias on x alone ΔV_x cancels over each
    // cycle, so ΔV_x(t) = ΔV_x(20) = 20·Δ0x exactly in the model; the two
    // evaluations differ only by rounding (1e-12 relative).
    let scheme = rotmod::model::schedule::schemes::shipped_scheme("indexing-4").unwrap();
    let rotmod::Platform::Schedule(s) = &scheme.platform else {
        panic!("a schedule")
    };
    let d = derive_schedule(s, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    let forms = ScheduleForms::new(&d);
    assert_eq!(forms.period(), 300.0);
    let only_x = |v: &Var| match v {
        symbol!("D0#", Axis::X) => Some(0.01),
        symbol!("a_#", a) => Some([0.0, 9.81, 0.0][a.index()]),
        Var::Pi => Some(std::f64::consts::PI),
        _ => Some(0.0),
    };
    let (v_long, _) = forms.eval(&only_x, 1e17 - 80.0).unwrap();
    let (v_short, _) = forms.eval(&only_x, 20.0).unwrap();
    let (v_96, _) = forms.eval(&only_x, 16.0).unwrap();
    assert!(
        (v_96[0] - v_short[0]).abs() > 1e-3 * v_short[0].abs(),
        "the check can fail"
    );
    assert!(
        (v_long[0] - v_short[0]).abs() <= 1e-12 * v_short[0].abs(),
        "{} vs {}",
        v_long[0],
        v_short[0]
    );
}
