//! Random expressions, signals and rotation stages: proptest strategies,
//! and a quickcheck `Arbitrary` expression for the laws that only need a
//! type.

use proptest::prelude::*;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::rational::rational;
use rotmod::algebra::symbol::{Angle, Axis, Var};
use rotmod::algebra::trig::Func;
use rotmod::model::signal::Signal;

fn atom(func: bool, m: i64, angle: Angle) -> Expr {
    Expr::trig(if func { Func::Cos } else { Func::Sin }, m, angle)
}

/// One random term: a small rational times powers of a few variables,
/// a power of ω in −2..=2 and optional cos/sin atoms of ωT and Δφ.
pub fn term() -> impl Strategy<Value = Expr> {
    (
        -6i64..=6,
        1i64..=4,
        prop::collection::vec(0u32..=2, 3),
        -2i32..=2,
        prop::option::of((any::<bool>(), 1i64..=3)),
        prop::option::of((any::<bool>(), 1i64..=2)),
    )
        .prop_map(|(n, d, powers, w, wt, dphi)| {
            let vars = [
                rotmod::model::sources::Source::Bias.at(Axis::X),
                rotmod::model::sources::Source::ScaleFactor.at(Axis::Z),
                Var::Time,
            ];
            let mut e = Expr::constant(rational(n, d));
            for (v, p) in vars.into_iter().zip(powers) {
                e *= Expr::var(v).pow(p);
            }
            let omega = Expr::var(Var::Rate);
            e *= if w < 0 {
                omega.inverse().unwrap().pow(w.unsigned_abs())
            } else {
                omega.pow(w as u32)
            };
            if let Some((f, m)) = wt {
                e *= atom(f, m, Angle::RateTime);
            }
            if let Some((f, m)) = dphi {
                e *= atom(f, m, rotmod::model::symbols::angle_error_argument());
            }
            e
        })
}

/// An expression for quickcheck's type-driven laws ([`term`]'s distribution:
/// up to five terms of small rationals, powers of D0x, D1z, T and ω, and
/// atoms of ωT and Δφ). It shrinks by dropping terms. `Debug` shows the
/// expression as text, so a failing law prints what it failed on.
#[derive(Clone)]
pub struct AnyExpr(pub Expr);

impl std::fmt::Debug for AnyExpr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "`{}`", self.0)
    }
}

impl quickcheck::Arbitrary for AnyExpr {
    fn arbitrary(g: &mut quickcheck::Gen) -> AnyExpr {
        let mut pick = |values: std::ops::RangeInclusive<i64>| {
            let values: Vec<i64> = values.collect();
            *g.choose(&values).expect("a range that is not empty")
        };
        let terms = pick(0..=4);
        let mut sum = Expr::zero();
        for _ in 0..terms {
            let mut e = Expr::constant(rational(pick(-6..=6), pick(1..=4)));
            for v in [
                rotmod::model::sources::Source::Bias.at(Axis::X),
                rotmod::model::sources::Source::ScaleFactor.at(Axis::Z),
                Var::Time,
            ] {
                e *= Expr::var(v).pow(pick(0..=2) as u32);
            }
            let w = pick(-2..=2);
            let omega = Expr::var(Var::Rate);
            e *= if w < 0 {
                omega.inverse().unwrap().pow(w.unsigned_abs() as u32)
            } else {
                omega.pow(w as u32)
            };
            // 0: no atom; 1..=3 cos(mωT); 4..=6 sin of (m - 3)ωT.
            match pick(0..=6) {
                0 => {}
                m @ 1..=3 => e *= atom(true, m, Angle::RateTime),
                m => e *= atom(false, m - 3, Angle::RateTime),
            }
            match pick(0..=4) {
                0 => {}
                m @ 1..=2 => e *= atom(true, m, rotmod::model::symbols::angle_error_argument()),
                m => e *= atom(false, m - 2, rotmod::model::symbols::angle_error_argument()),
            }
            sum += e;
        }
        AnyExpr(sum)
    }

    fn shrink(&self) -> Box<dyn Iterator<Item = AnyExpr>> {
        let terms: Vec<Expr> = self
            .0
            .terms()
            .map(|(m, c)| Expr::term(c.clone(), m.clone()))
            .collect();
        Box::new((0..terms.len()).map(move |skip| {
            AnyExpr(
                terms
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != skip)
                    .map(|(_, t)| t.clone())
                    .sum(),
            )
        }))
    }
}

/// A random expression of up to five terms.
pub fn expr() -> impl Strategy<Value = Expr> {
    prop::collection::vec(term(), 0..5).prop_map(|ts| ts.into_iter().sum())
}

/// A random signal: coefficients without T, t powers up to 2, harmonics up to 3.
pub fn signal() -> impl Strategy<Value = Signal> {
    prop::collection::vec((-5i64..=5, 0u32..=2, 0i64..=3, any::<bool>()), 0..5).prop_map(|ts| {
        ts.into_iter()
            .map(|(c, k, m, f)| {
                let h = if m == 0 {
                    Signal::constant(Expr::one())
                } else if f {
                    Signal::cos(m)
                } else {
                    Signal::sin(m)
                };
                Signal::constant(
                    Expr::int(c) * Expr::var(rotmod::model::sources::Source::Bias.at(Axis::Z)),
                ) * Signal::time_power(k)
                    * h
            })
            .fold(Signal::default(), |a, b| a + b)
    })
}

/// A stage of any angle (not only quarter turns) about any axis, with
/// durations and dwells in half seconds (0.5 to 19.5 s turns, 0 to 9.5 s
/// dwells): the random schedules of the strapdown and navigation proofs.
pub fn any_stage() -> impl Strategy<Value = rotmod::model::schedule::Stage> {
    stage_turning_by(-540.0f64..540.0)
}

/// A stage about any axis turning by an `angle` drawn from its strategy,
/// with [`any_stage`]'s durations and dwells.
pub fn stage_turning_by(
    angle: impl Strategy<Value = f64>,
) -> impl Strategy<Value = rotmod::model::schedule::Stage> {
    (
        prop_oneof![Just(Axis::X), Just(Axis::Y), Just(Axis::Z)],
        angle,
        1u32..40,
        0u32..20,
        0u32..20,
    )
        .prop_map(
            |(axis, angle, duration, before, after)| rotmod::model::schedule::Stage {
                axis,
                angle,
                duration: f64::from(duration) * 0.5,
                dwell_before: f64::from(before) * 0.5,
                dwell_after: f64::from(after) * 0.5,
            },
        )
}
