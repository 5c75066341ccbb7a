//! The numeric proof for rotation schedules: the piecewise quadrature
//! against continuous rotation, against brute force and against the
//! sample-by-sample simulation; the ±180° scheme's cancellation; the
//! shipped schemes are in `schedule_schemes.rs`.

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use rotmod::algebra::symbol::Axis;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::{Schedule, Stage};
use rotmod::model::sources::Source;
use rotmod::numeric::proof::orientation::Turntable;
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::quadrature::gauss_legendre;
use rotmod::numeric::proof::schedule_orientation::ScheduleOrientation;
use rotmod::numeric::proof::schedule_quadrature::integrate;
use rotmod::numeric::proof::schedule_quadrature::integrate_schedule;
use rotmod::numeric::proof::sources::block_error_numeric;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::{Number, Real};

use crate::simulate::simulated_schedule_end;

fn stage(axis: Axis, angle: f64, duration: f64, before: f64, after: f64) -> Stage {
    Stage {
        axis,
        angle,
        duration,
        dwell_before: before,
        dwell_after: after,
    }
}

/// The tactical-grade errors of `scenarios/tactical-grade.toml`, in `R`.
fn tactical<R: Number>(angle_error: f64) -> Parameters<R> {
    let mut p = Parameters::<R>::zero(0.0);
    let r = R::from_f64;
    p.set_axes(Source::Bias, [r(9.8e-3), r(4.9e-3), r(-7.4e-3)]);
    p.set_axes(Source::ScaleFactor, [r(3.0e-4), r(-2.0e-4), r(1.5e-4)]);
    p.set_matrix(
        Source::NonOrthogonality,
        [
            [r(0.0), r(1.0e-4), r(-2.0e-4)],
            [r(1.5e-4), r(0.0), r(0.5e-4)],
            [r(-1.0e-4), r(2.0e-4), r(0.0)],
        ],
    );
    p.angle_error = r(angle_error);
    p.acceleration = [r(0.05), r(9.81), r(-0.03)];
    p
}

/// max |a − b| over the components, relative to max |b|.
fn relative<R: Number>(a: &[R; 3], b: &[R; 3]) -> f64 {
    let scale = b.iter().map(|x| x.abs().to_f64()).fold(0.0, f64::max);
    let diff = (0..3)
        .map(|i| (a[i] - b[i]).abs().to_f64())
        .fold(0.0, f64::max);
    diff / scale
}

const MODELS: [Model; 2] = [Model::Paper, Model::Complete];
const ANGLES: [AngleTreatment; 2] = [AngleTreatment::Exact, AngleTreatment::FirstOrder];

fn max_abs(m: Matrix3<D>) -> f64 {
    m.iter().map(|x| x.abs().to_f64()).fold(0.0, f64::max)
}

#[test]
fn one_turn_about_y_is_the_turntable() {
    // y 360° in 10 s: C and C̃ of Turntable at ω = 2π/10, both treatments,
    // Δφ = 1 mrad, in double-double: the same convention for C̃, exact and
    // first order. 1e-29 is 1e3 roundings of unit entries.
    let s = Schedule::new(vec![stage(Axis::Y, 360.0, 10.0, 0.0, 0.0)]).unwrap();
    let rate = D::tau() / D::from(10.0);
    for angle in ANGLES {
        let o = ScheduleOrientation::new(&s, D::from(1e-3), angle).unwrap();
        let table = Turntable {
            rate,
            angle_error: D::from(1e-3),
            angle,
        };
        for t in [0.0, 1.3, 9.99, 10.0, 37.25, 12345.6] {
            let t = D::from(t);
            let (c, back) = o.at(t).unwrap();
            let (k, _, local) = o.locate(t).unwrap();
            assert!(k as f64 * 10.0 <= t.to_f64());
            let (tc, tback) = table.at_phase(rate * local);
            assert!(max_abs(c - tc) < 1e-29, "{angle:?} {t:?}");
            assert!(max_abs(back - tback) < 1e-29, "{angle:?} {t:?}");
        }
    }
}

#[test]
fn the_orientation_is_continuous_across_segments_and_cycles() {
    // C at the end of each segment is C at the start of the next (and of the
    // next cycle): 1e-14 is a few f64 roundings of unit entries.
    let s = Schedule::new(vec![
        stage(Axis::X, 90.0, 3.0, 1.0, 0.0),
        stage(Axis::Z, -37.0, 2.0, 0.0, 2.0),
        stage(Axis::Y, 450.0, 5.0, 0.5, 0.5),
    ])
    .unwrap();
    let o = ScheduleOrientation::<f64>::new(&s, 0.0, AngleTreatment::Exact).unwrap();
    assert_eq!(o.order(), None);
    let segs = o.segments();
    for k in 0..3u64 {
        let p = o.cycle_start(k);
        for (i, seg) in segs.iter().enumerate() {
            let (end, _) = seg.at(seg.length);
            let next = match segs.get(i + 1) {
                Some(n) => n.initial * p,
                None => o.cycle_start(k + 1),
            };
            assert!((end * p - next).norm() < 1e-14, "cycle {k} segment {i}");
        }
    }
    // And C(t) is a rotation at any t: CᵀC = I, det C = 1, to 1e-12 (R_cᵏ
    // carries ~k roundings, k ≈ 700 cycles at the last t).
    for t in [0.0, 0.7, 4.0, 13.9, 1e4 + 0.3] {
        let (c, back) = o.at(t).unwrap();
        assert!((c.transpose() * c - Matrix3::identity()).norm() < 1e-12);
        assert!((c.determinant() - 1.0).abs() < 1e-12);
        assert!((back - c.transpose()).norm() < 1e-15, "Δφ = 0: C̃ = Cᵀ");
    }
}

#[test]
fn one_turn_about_y_per_period_is_continuous_rotation() {
    // y 360° in 10 s, no dwells, against quadrature.rs's continuous rotation
    // at ω = 2π/10 (in double-double, so that both see the same ω), every
    // model and treatment, Δφ = 0 and 1 mrad, at whole and partial periods.
    // Tolerance 1e-25 relative to the largest component: both sum 24-node
    // rules of the same integrand in another order, with ~1e-32 roundings
    // over up to 1e4 periods of lever arms.
    let s = Schedule::new(vec![stage(Axis::Y, 360.0, 10.0, 0.0, 0.0)]).unwrap();
    let mut worst = 0.0f64;
    for dphi in [0.0, 1e-3] {
        let mut p = tactical::<D>(dphi);
        p.rate = D::tau() / D::from(10.0);
        for model in MODELS {
            for angle in ANGLES {
                for t in [0.3, 2.5, 10.0, 70.0, 1003.7, 1e5, 12345.678] {
                    let t = D::from(t);
                    let (sv, ss) = integrate_schedule(&p, &s, model, angle, t).unwrap();
                    let (cv, cs) = integrate(&p, model, angle, t).unwrap();
                    let e = relative(&sv, &cv).max(relative(&ss, &cs));
                    assert!(e < 1e-25, "{model:?} {angle:?} Δφ {dphi} T {t:?}: {e:.2e}");
                    worst = worst.max(e);
                }
            }
        }
    }
    eprintln!("schedule vs continuous rotation: worst relative difference {worst:.2e}");
}

/// The ±180° four-stage scheme of PSINS's test_RSINS_1_axis.m.
fn four_stage() -> Schedule {
    let turn = |angle| stage(Axis::Y, angle, 30.0, 30.0, 30.0);
    Schedule::new(vec![turn(180.0), turn(-180.0), turn(-180.0), turn(180.0)]).unwrap()
}

#[test]
fn the_four_stage_scheme_cancels_a_horizontal_bias_in_velocity() {
    // A bias b = 0.01 m/s² on x, then on z, alone: ΔV(N·T_c) = 0 in
    // double-double (tolerance 1e-28 m/s against a static error of
    // b·T_c = 3.6 m/s per cycle: 1e4 roundings). What remains is in ΔS,
    // across the bias: by hand, ΔS(T_c) = −b∫t·(cos θ, sin θ) dt gives
    // 21600·b/π on z for a bias on x and −21600·b/π on x for a bias on z
    // (6.9e1 m, against the static b·T_c²/2 = 648 m), and N times that
    // after N cycles since ΔV(T_c) = 0. Checked at 1e-28 relative.
    let s = four_stage();
    let b = 0.01;
    let residual = D::from(21600.0) * D::from(b) / D::pi();
    for (axis, expected) in [
        (0, [D::from(0.0), D::from(0.0), residual]),
        (2, [-residual, D::from(0.0), D::from(0.0)]),
    ] {
        let mut p = Parameters::<D>::zero(0.0);
        p.set_axis(Source::Bias, axis, D::from(b));
        for cycles in [1.0, 10.0] {
            let t = D::from(360.0 * cycles);
            for model in MODELS {
                let (dv, ds) = integrate_schedule(&p, &s, model, AngleTreatment::Exact, t).unwrap();
                let largest = dv.iter().map(|x| x.abs().to_f64()).fold(0.0, f64::max);
                assert!(
                    largest < 1e-28,
                    "bias on {axis}, {cycles} cycles: ΔV = {dv:?}"
                );
                let want = expected.map(|e| e * D::from(cycles));
                let e = (0..3)
                    .map(|i| (ds[i] - want[i]).abs().to_f64())
                    .fold(0.0, f64::max);
                assert!(e < 1e-28 * residual.to_f64() * cycles, "ΔS = {ds:?}");
                if cycles == 1.0 && model == Model::Paper {
                    eprintln!(
                        "four-stage ±180°, bias {b} on axis {axis}, one cycle: ΔV = [{:.1e}, {:.1e}, {:.1e}] m/s, ΔS = [{:.6}, {:.6}, {:.6}] m",
                        dv[0].to_f64(),
                        dv[1].to_f64(),
                        dv[2].to_f64(),
                        ds[0].to_f64(),
                        ds[1].to_f64(),
                        ds[2].to_f64()
                    );
                }
            }
        }
    }
}

/// ΔV, ΔS by brute force: every cycle, every segment, `nodes` nodes per
/// piece of at most 90° (or per dwell), each node's ΔA_P from the
/// orientation and block_error_numeric directly. No moments, no grouping.
fn brute_force<R: Number>(
    p: &Parameters<R>,
    s: &Schedule,
    model: Model,
    angle: AngleTreatment,
    duration: R,
    nodes: usize,
) -> ([R; 3], [R; 3]) {
    let o = ScheduleOrientation::new(s, p.angle_error, angle).unwrap();
    let rule = gauss_legendre::<R>(nodes);
    let half = R::from_f64(0.5);
    let a = Vector3::from(p.acceleration);
    let (mut v, mut x) = (Vector3::<R>::zeros(), Vector3::<R>::zeros());
    let mut k = 0u64;
    'cycles: loop {
        let offset = R::from_f64(k as f64) * o.cycle();
        let start: Matrix3<R> = o.cycle_start(k);
        for seg in o.segments() {
            let from = offset + seg.start;
            if from >= duration {
                break 'cycles;
            }
            let left = duration - from;
            let run = if left < seg.length { left } else { seg.length };
            let turned = seg.angle_at(run).to_f64().abs().to_degrees();
            let pieces = (turned / 90.0).ceil().max(1.0) as usize;
            let piece = run / R::from_f64(pieces as f64);
            for j in 0..pieces {
                for &(node, w) in &rule {
                    let local = R::from_f64(j as f64) * piece + (node + R::one()) * half * piece;
                    let (c0, back0) = seg.at(local);
                    let (c, back) = (c0 * start, start.transpose() * back0);
                    let force = c * a;
                    let error = back * block_error_numeric(p, &force);
                    let da = match model {
                        Model::Paper => error,
                        Model::Complete => error + back * force - a,
                    };
                    let weight = w * half * piece;
                    v += da * weight;
                    x += da * (weight * (duration - from - local));
                }
            }
        }
        k += 1;
    }
    ([v[0], v[1], v[2]], [x[0], x[1], x[2]])
}

#[test]
fn many_cycles_of_a_rotation_that_is_not_the_identity() {
    // One quarter turn about z per cycle (R_c ≠ I, order 4), 203 cycles and
    // a part, in double-double: the super-cycle sum against cycle-by-cycle
    // brute force (32 nodes per 90°), 1e-26 relative (roundings over 203
    // cycles' lever arms). Then angles with no known order (37° about z,
    // 50° about x): the cycle-by-cycle sum, 1e-25 relative.
    let s = Schedule::new(vec![stage(Axis::Z, 90.0, 10.0, 2.0, 3.0)]).unwrap();
    let p = tactical::<D>(0.0);
    let t = D::from(203.0 * 15.0 + 11.0);
    for model in MODELS {
        let (fv, fs) = integrate_schedule(&p, &s, model, AngleTreatment::Exact, t).unwrap();
        let (bv, bs) = brute_force(&p, &s, model, AngleTreatment::Exact, t, 32);
        let e = relative(&fv, &bv).max(relative(&fs, &bs));
        eprintln!("quarter turn about z, 203 cycles, {model:?}: {e:.2e}");
        assert!(e < 1e-26, "{model:?}: {e:.2e}");
    }
    let odd = Schedule::new(vec![
        stage(Axis::Z, 37.0, 4.0, 1.0, 0.0),
        stage(Axis::X, 50.0, 3.0, 0.0, 2.0),
    ])
    .unwrap();
    let t = 300.0 * 10.0 + 5.5;
    let p = tactical::<D>(0.0);
    let (fv, fs) =
        integrate_schedule(&p, &odd, Model::Complete, AngleTreatment::Exact, D::from(t)).unwrap();
    let (bv, bs) = brute_force(
        &p,
        &odd,
        Model::Complete,
        AngleTreatment::Exact,
        D::from(t),
        32,
    );
    let e = relative(&fv, &bv).max(relative(&fs, &bs));
    eprintln!("37° z + 50° x, 300 cycles: {e:.2e}");
    assert!(e < 1e-25, "{e:.2e}");
    // The same in f64 against the double-double brute force: 1e-13, a few
    // hundred roundings (a brute force in f64 is the weaker of the two: its
    // naive sum of ~4e4 node terms drifts by ~1e-11).
    let (gv, gs) = integrate_schedule(
        &tactical::<f64>(0.0),
        &odd,
        Model::Complete,
        AngleTreatment::Exact,
        t,
    )
    .unwrap();
    let (bv, bs) = (bv.map(|x| x.to_f64()), bs.map(|x| x.to_f64()));
    let e = relative(&gv, &bv).max(relative(&gs, &bs));
    eprintln!("the same in f64: {e:.2e}");
    assert!(e < 1e-13, "{e:.2e}");
}

#[test]
fn the_simulation_converges_at_second_order() {
    // Turns about x, y and z with dwells, the run ending 2.25 s into a turn;
    // every boundary on the sample grid at 20 and 40 Hz. The error of the
    // trapezoidal simulation against the quadrature (f64, exact to ~1e-15)
    // must fall by 4 when the rate doubles: accepted in [3.6, 4.4].
    let s = Schedule::new(vec![
        stage(Axis::X, 90.0, 4.0, 1.0, 0.5),
        stage(Axis::Y, -135.0, 3.0, 0.0, 1.0),
        stage(Axis::Z, 200.0, 5.0, 0.5, 0.0),
    ])
    .unwrap();
    let p = tactical::<f64>(0.0);
    let t = 2.0 * s.cycle() + 1.0 + 2.25;
    for model in MODELS {
        let (qv, qs) = integrate_schedule(&p, &s, model, AngleTreatment::Exact, t).unwrap();
        let error = |rate: f64| {
            let (v, x) = simulated_schedule_end(&p, &s, model, t, rate).unwrap();
            let ev = (0..3).map(|i| (v[i] - qv[i]).abs()).fold(0.0, f64::max);
            let es = (0..3).map(|i| (x[i] - qs[i]).abs()).fold(0.0, f64::max);
            (ev, es)
        };
        let ((v20, s20), (v40, s40)) = (error(20.0), error(40.0));
        let (rv, rs) = (v20 / v40, s20 / s40);
        eprintln!(
            "{model:?}: ΔV error {v20:.2e} → {v40:.2e} (×{rv:.3}), ΔS error {s20:.2e} → {s40:.2e} (×{rs:.3})"
        );
        assert!((3.6..=4.4).contains(&rv), "{model:?} ΔV ratio {rv}");
        assert!((3.6..=4.4).contains(&rs), "{model:?} ΔS ratio {rs}");
    }
}

/// A random stage: any axis; an angle that is a multiple of 90° or not;
/// sometimes a pure dwell.
fn random_stage() -> impl Strategy<Value = Stage> {
    (
        0usize..3,
        prop_oneof![(-4i32..=4).prop_map(|q| 90.0 * q as f64), -500.0f64..500.0],
        0.5f64..20.0,
        prop_oneof![Just(0.0), 0.0f64..10.0],
        prop_oneof![Just(0.0), 0.0f64..10.0],
        any::<bool>(),
    )
        .prop_map(|(axis, angle, duration, before, after, dwell_only)| Stage {
            axis: Axis::ALL[axis],
            angle: if dwell_only { 0.0 } else { angle },
            duration: if dwell_only { 0.0 } else { duration },
            dwell_before: if dwell_only { before + 1.0 } else { before },
            dwell_after: after,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn the_fast_quadrature_is_brute_force(
        stages in prop::collection::vec(random_stage(), 1..=4),
        cycles in 0u32..4,
        fraction in 0.0f64..1.0,
        dphi in prop_oneof![Just(0.0), -2e-3f64..2e-3],
        complete in any::<bool>(),
        first_order in any::<bool>(),
    ) {
        // f64, 24 nodes per 360° against 32 per 90°. Tolerance 1e-12 of the
        // integrand's scale (|K0| + |K|·|A| + |Δφ|·|A|)·T, ·T² for ΔS: a
        // few hundred f64 roundings of terms of that size.
        let s = Schedule::new(stages).unwrap();
        let mut p = tactical::<f64>(0.0);
        if s.about_y_only() {
            p.angle_error = dphi;
        }
        let model = if complete { Model::Complete } else { Model::Paper };
        let angle = if first_order { AngleTreatment::FirstOrder } else { AngleTreatment::Exact };
        let t = s.cycle() * (cycles as f64 + fraction);
        let (fv, fs) = integrate_schedule(&p, &s, model, angle, t).unwrap();
        let (bv, bs) = brute_force(&p, &s, model, angle, t, 32);
        let scale = (0.0098 + 3e-4 * 9.82 + 2e-3 * 9.82) * t;
        for i in 0..3 {
            prop_assert!((fv[i] - bv[i]).abs() <= 1e-12 * scale.max(1e-300), "ΔV {fv:?} {bv:?}");
            prop_assert!((fs[i] - bs[i]).abs() <= 1e-12 * (scale * t).max(1e-300), "ΔS {fs:?} {bs:?}");
        }
    }
}
