//! Signals: Table 1 as integration rules, and the laws of ∫ and d/dt.

use proptest::prelude::*;
use rotmod::algebra::expr::Expr;
use rotmod::model::signal::Signal;

use crate::strategies::signal;

#[test]
fn table_1_columns() {
    // The integrals of (1)-(3) from 0, at any T.
    let cases = [
        (Signal::constant(Expr::one()), "T", "1/2*T^2"),
        (
            Signal::sin(1),
            "w^-1 - w^-1*cos(w*T)",
            "T*w^-1 - w^-2*sin(w*T)",
        ),
        (Signal::cos(1), "w^-1*sin(w*T)", "w^-2 - w^-2*cos(w*T)"),
    ];
    for (a, v, s) in cases {
        assert_eq!(a.integral().at_time().to_string(), v);
        assert_eq!(a.integral().integral().at_time().to_string(), s);
    }
}

#[test]
fn integration_by_parts() {
    let s = (Signal::time_power(2) * Signal::cos(2)).integral();
    assert_eq!(
        s.to_string(),
        "1/2*t*w^-2*cos(2*w*t) + 1/2*t^2*w^-1*sin(2*w*t) - 1/4*w^-3*sin(2*w*t)"
    );
}

proptest! {
    #[test]
    fn derivative_undoes_integral(s in signal()) {
        prop_assert_eq!(s.integral().derivative(), s.clone());
        prop_assert_eq!(s.integral().at_zero(), Expr::zero());
    }

    #[test]
    fn integral_undoes_derivative_up_to_the_start_value(s in signal()) {
        let back = s.derivative().integral();
        prop_assert_eq!(back, &s - &Signal::constant(s.at_zero()));
    }

    #[test]
    fn evaluation_is_a_ring_map(a in signal(), b in signal()) {
        prop_assert_eq!((&a * &b).at_time(), a.at_time() * b.at_time());
        prop_assert_eq!(a.derivative().at_time(), a.at_time().derivative_time());
    }
}
