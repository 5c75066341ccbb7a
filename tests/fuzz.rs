//! Fuzzing the parser and the checker: over arbitrary strings and arbitrary
//! expression trees (in the claim syntax, with hostile numbers), neither
//! panics nor hangs, and every input either parses or is an error with a
//! position inside it.

use std::time::{Duration, Instant};

use proptest::prelude::*;
use rotmod::algebra::expr::Expr;
use rotmod::paper::check::{CheckFailure, check_text};

/// Far above what one case takes, far below a hang: the old parser took
/// minutes on `dphi^100000000`. Wall time, debug build, loaded machine.
const AT_ONCE: Duration = Duration::from_secs(10);

/// Numbers as written: small, 64-bit, past 64 bits, decimals.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        (0u32..20).prop_map(|n| n.to_string()),
        any::<u64>().prop_map(|n| n.to_string()),
        "[0-9]{1,40}",
        "[0-9]{1,3}\\.[0-9]{0,4}",
    ]
}

fn leaf() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "D0x", "D0z", "D1y", "alpha_xz", "a_x", "a_z", "dphi", "w", "T", "?k", "w*T",
        ])
        .prop_map(String::from),
        number(),
    ]
}

/// An expression tree, printed in the claim syntax: sums, products,
/// quotients, powers with any exponent, cos/sin with any multiples.
fn tree() -> impl Strategy<Value = String> {
    leaf().prop_recursive(5, 40, 3, |inner| {
        prop_oneof![
            (
                inner.clone(),
                prop::sample::select(vec!["+", "-", "*", "/"]),
                inner.clone()
            )
                .prop_map(|(a, op, b)| format!("({a}){op}({b})")),
            (
                inner.clone(),
                prop::sample::select(vec!["+", "-", "*", "/"]),
                inner.clone()
            )
                .prop_map(|(a, op, b)| format!("{a} {op} {b}")),
            (
                inner.clone(),
                prop_oneof![(-3i64..=12).prop_map(|n| n.to_string()), number()]
            )
                .prop_map(|(a, n)| format!("({a})^{n}")),
            (
                prop::sample::select(vec!["cos", "sin"]),
                prop_oneof![-3i64..=3, any::<i64>()],
                -2i64..=2
            )
                .prop_map(|(f, m, n)| format!("{f}({m}*w*T + {n}*dphi)")),
            (prop::sample::select(vec!["cos", "sin"]), inner.clone())
                .prop_map(|(f, a)| format!("{f}({a})")),
            inner.prop_map(|a| format!("-({a})")),
        ]
    })
}

/// Text near the syntax: its characters, a no-break space, some non-ASCII.
fn near_syntax() -> impl Strategy<Value = String> {
    "[-+*/^().?_ 0-9a-zDTw\u{a0}Δα×−]{0,40}"
}

/// The property: parses, and prints back to itself; or fails at a column
/// within the input (1 to one past its last character).
fn parses_or_points(s: &str) -> Result<(), TestCaseError> {
    let started = Instant::now();
    let parsed = s.parse::<Expr>();
    prop_assert!(
        started.elapsed() < AT_ONCE,
        "{s:?} took {:?}",
        started.elapsed()
    );
    match parsed {
        Ok(e) => {
            let back: Expr = e.to_string().parse().map_err(|err| {
                TestCaseError::fail(format!("{s:?} → `{e}` does not parse back: {err}"))
            })?;
            prop_assert_eq!(back, e);
        }
        Err(err) => {
            prop_assert_eq!(&err.input, s);
            prop_assert!(
                (1..=s.chars().count() + 1).contains(&err.column),
                "{:?}: column {} out of range: {}",
                s,
                err.column,
                err
            );
        }
    }
    Ok(())
}

/// The checker on one claim line: a result, no panic, positions in range.
fn checks(line: &str) -> Result<(), TestCaseError> {
    let started = Instant::now();
    let doc = format!("```claim\n{line}\n```\n");
    let result = check_text(&doc, "f.md");
    prop_assert!(
        started.elapsed() < AT_ONCE,
        "{line:?} took {:?}",
        started.elapsed()
    );
    if let Ok(results) = result {
        for r in results {
            let text = doc.lines().nth(r.line - 1).unwrap_or_default();
            if let Some(c) = r.column {
                prop_assert!((1..=text.chars().count() + 1).contains(&c), "{}", r);
            }
            if let Some(CheckFailure::Claim(rotmod::paper::claim::error::ClaimError::Formula(_))) =
                &r.failure
            {
                prop_assert!(
                    r.column.is_some(),
                    "a parse failure without a column: {}",
                    r
                );
            }
            let _ = r.to_string();
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn the_parser_on_arbitrary_strings(s in any::<String>()) {
        parses_or_points(&s)?;
    }

    #[test]
    fn the_parser_on_text_near_the_syntax(s in near_syntax()) {
        parses_or_points(&s)?;
    }

    #[test]
    fn the_parser_on_expression_trees(s in tree()) {
        parses_or_points(&s)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn the_checker_on_arbitrary_lines(s in any::<String>()) {
        checks(&s)?;
    }

    #[test]
    fn the_checker_on_integrals_of_trees(f in tree(), g in tree(), twice in any::<bool>()) {
        let int = if twice { "int2" } else { "int" };
        checks(&format!("{int}({f}) = {g}"))?;
        checks(&format!("{int}({f}) @ {g}"))?;
        // Formulas of the target's dimension, so that the verdict runs.
        checks(&format!("{int}({f}) = 0"))?;
        checks(&format!("{int}({f}) = ({f})*T{}", if twice { "^2/2" } else { "" }))?;
    }

    #[test]
    fn the_checker_on_model_targets(g in tree(), target in prop::sample::select(vec![
        "dV.b[x] @ whole, first-order", "dS.M[xz] @ any", "static.dV[y]'", "D[xz]", "K1[xx]",
    ])) {
        checks(&format!("{target} = {g}"))?;
        checks(&format!("{target} = 0"))?;
    }
}
