//! proptest strategies for random expressions and signals.

use proptest::prelude::*;
use rotmod::{Angle, Axis, Expr, Func, Signal, Var, rational};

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
            let vars = [Var::Bias(Axis::X), Var::Scale(Axis::Z), Var::Time];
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
                e *= atom(f, m, Angle::AngleError);
            }
            e
        })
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
                Signal::constant(Expr::int(c) * Expr::var(Var::Bias(Axis::Z)))
                    * Signal::time_power(k)
                    * h
            })
            .fold(Signal::default(), |a, b| a + b)
    })
}
