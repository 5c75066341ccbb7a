//! The prepared forms of a schedule (segment shapes bound to numbers, the
//! series where |wτ| < 1) against the per-segment forms of the derivation
//! evaluated one by one with `Stable`, as `eval` did before shapes.

use rotmod::Scenario;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::symbol::Var;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::derivation::{ScheduleDerivation, derive_schedule};
use rotmod::numeric::forms::evaluate::{Stable, eval_direct};
use rotmod::numeric::forms::schedule::ScheduleForms;

fn scheme(name: &str, angle_error: Option<f64>) -> Scenario {
    let path = format!(
        "{}/scenarios/schemes/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut text = std::fs::read_to_string(&path).expect("a shipped scheme");
    if let Some(dphi) = angle_error {
        text = text.replace("angle_error = 0.0", &format!("angle_error = {dphi:e}"));
    }
    Scenario::parse(&text, &path).expect("a valid scheme")
}

/// ΔV, ΔS at local time τ of segment `j` (super-cycle 0), from the
/// segment's own exact forms: start values plus `Stable` of its signals.
fn per_segment(d: &ScheduleDerivation, s: &Scenario, j: usize, tau: f64) -> ([f64; 3], [f64; 3]) {
    let seg = &d.segments[j];
    let (velocity, position) = d.segment_errors(j);
    let pi = |v: &Var| match v {
        Var::Pi => Some(std::f64::consts::PI),
        other => s.value(other),
    };
    let rate = seg
        .rate
        .as_ref()
        .map_or(0.0, |w: &Expr| eval_direct(w, &pi).expect("a number"));
    let local = |v: &Var| match v {
        Var::Time => Some(tau),
        Var::Rate => Some(rate),
        other => pi(other),
    };
    let start = |e: &Expr| eval_direct(e, &pi).expect("every value");
    let v = std::array::from_fn(|i| {
        start(&seg.velocity_start[i])
            + Stable::new(&velocity[i].at_time())
                .eval(&local)
                .expect("every value")
    });
    let p = std::array::from_fn(|i| {
        start(&seg.position_start[i])
            + start(&seg.velocity_start[i]) * tau
            + Stable::new(&position[i].at_time())
                .eval(&local)
                .expect("every value")
    });
    (v, p)
}

#[test]
fn the_prepared_forms_are_the_per_segment_forms() {
    // Both are f64 sums of the same exact forms (closed, or the series to
    // the same order where |wτ| < 1), in another order: the terms are at
    // most ~10 times the values they sum to, so they differ by ~1e-15 of
    // the value scale. 1e-12 of the largest |value| of the component over
    // the cycle leaves room for that and catches a wrong term, sign or
    // permutation (those show at 1e-3 and above).
    let cases = [
        ("reversing", None),
        ("indexing-4", None),
        ("four-stage-180", None),
        ("four-stage-180", Some(1e-3)),
        ("dual-axis-16", None),
    ];
    for (name, dphi) in cases {
        let s = scheme(name, dphi);
        let schedule = s.schedule().expect("a schedule");
        for model in [Model::Complete, Model::Paper] {
            for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
                let d = derive_schedule(schedule, model, angle, s.angle_error).expect("exact");
                assert!(d.shapes.len() <= 4, "{name}: {} shapes", d.shapes.len());
                let forms = ScheduleForms::new(&d);
                let value = |v: &Var| s.value(v);
                let bound = forms.bind(&value).expect("every value");
                let mut points = Vec::new();
                for (j, seg) in d.segments.iter().enumerate() {
                    let length: f64 = num_traits::ToPrimitive::to_f64(&seg.length).unwrap();
                    let start: f64 = num_traits::ToPrimitive::to_f64(&seg.start).unwrap();
                    // Both branches: the series below wτ = 1, the closed form above.
                    for f in [1e-9, 1e-3, 0.1, 0.3, 0.31, 0.33, 0.5, 0.9, 0.999] {
                        let tau = f * length;
                        points.push((start + tau, per_segment(&d, &s, j, tau)));
                    }
                }
                let mut scale = [0.0f64; 6];
                for (_, (v, p)) in &points {
                    for i in 0..3 {
                        scale[i] = scale[i].max(v[i].abs());
                        scale[3 + i] = scale[3 + i].max(p[i].abs());
                    }
                }
                for (t, (v, p)) in &points {
                    let (bv, bp) = bound.eval(*t).expect("t >= 0");
                    let (uv, up) = forms.eval(&value, *t).expect("t >= 0");
                    for i in 0..3 {
                        for (x, y, k) in [(bv, v, i), (uv, v, i), (bp, p, 3 + i), (up, p, 3 + i)] {
                            let (x, y) = (x[k % 3], y[k % 3]);
                            assert!(
                                (x - y).abs() <= 1e-12 * scale[k],
                                "{name} {model:?} {angle:?} dphi {dphi:?} t {t}: component {k}: {x} vs {y}"
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn continuous_rotation_bound_is_its_stable_closed_forms() {
    // As above: the same exact forms summed in another order, 1e-12 of the
    // largest |value| of the component over the points; ω = 0 is the
    // series' exact limit on both sides, 1e-9 rad/s the series branch at
    // every t, 0.63 rad/s both branches.
    let s = scheme("continuous", None);
    for rate in [0.0, 1e-9, 0.63] {
        for model in [Model::Complete, Model::Paper] {
            for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
                let platform = rotmod::Platform::Continuous(rate);
                let forms = rotmod::numeric::forms::schedule::PlatformForms::new(
                    &platform, model, angle, 1e-3,
                )
                .expect("continuous rotation");
                let value = |v: &Var| match v {
                    symbol!("dphi") => Some(1e-3),
                    other => s.value(other),
                };
                let bound = forms.with_values(&value).expect("every value");
                let closed =
                    rotmod::numeric::forms::evaluate::ClosedForms::<f64>::new(&rotmod::derive(
                        rotmod::Variant::new(model, angle, rotmod::model::frames::Periods::Any),
                    ));
                let times = [0.0, 1e-6, 0.5, 1.0, 1.58, 1.6, 10.0, 333.3, 3600.0];
                let reference: Vec<_> = times
                    .iter()
                    .map(|&t| {
                        closed
                            .eval(&|v: &Var| match v {
                                Var::Time => Some(t),
                                Var::Rate => Some(rate),
                                other => value(other),
                            })
                            .expect("every value")
                    })
                    .collect();
                let mut scale = [0.0f64; 6];
                for (v, p) in &reference {
                    for i in 0..3 {
                        scale[i] = scale[i].max(v[i].abs());
                        scale[3 + i] = scale[3 + i].max(p[i].abs());
                    }
                }
                for (&t, (v, p)) in times.iter().zip(&reference) {
                    let (bv, bp) = bound(t).expect("every value");
                    for i in 0..3 {
                        assert!(
                            (bv[i] - v[i]).abs() <= 1e-12 * scale[i],
                            "{rate} {t} dV {i}"
                        );
                        assert!(
                            (bp[i] - p[i]).abs() <= 1e-12 * scale[3 + i],
                            "{rate} {t} dS {i}"
                        );
                    }
                }
            }
        }
    }
}
