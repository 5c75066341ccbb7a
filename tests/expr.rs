//! The symbolic core: ring laws, canonical form, syntax, dimensions.

use proptest::prelude::*;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::latex::Latex;
use rotmod::algebra::symbol::Var;
use rotmod::numeric::forms::evaluate::eval_direct;

use quickcheck::quickcheck;

use crate::strategies::{AnyExpr, expr};

fn p(s: &str) -> Expr {
    s.parse().unwrap_or_else(|e| panic!("{e}"))
}

/// Display of the parsed input, or the parse error.
fn show(s: &str) -> String {
    s.parse::<Expr>()
        .map_or_else(|e| e.to_string(), |e| e.to_string())
}

#[test]
fn canonical_strings() {
    let cases = [
        ("(D1x + D1z)*T/2", "1/2*D1x*T + 1/2*D1z*T"),
        ("cos(w*T)^2 + sin(w*T)^2", "1"),
        ("cos(w*T)*cos(w*T)", "1/2 + 1/2*cos(2*w*T)"),
        ("sin(w*T)*cos(w*T)", "1/2*sin(2*w*T)"),
        ("sin(-w*T) + sin(w*T)", "0"),
        ("cos(-2*w*T)", "cos(2*w*T)"),
        ("cos(0*dphi) + sin(0*dphi)", "1"),
        ("T*w/w", "T"),
        ("0.5*T^2 - T^2/2", "0"),
        ("(a_x - a_y)^2", "-2*a_x*a_y + a_x^2 + a_y^2"),
        ("D0z/w - dphi*D0x/w", "-D0x*dphi*w^-1 + D0z*w^-1"),
        ("?kappa*T/w", "T*w^-1*?kappa"),
        ("cos(dphi)*sin(dphi)", "1/2*sin(2*dphi)"),
        ("cos(w*T + dphi)", "cos(w*T)*cos(dphi) - sin(w*T)*sin(dphi)"),
        (
            "sin(2*w*T - dphi) - sin(2*w*T)*cos(dphi)",
            "-cos(2*w*T)*sin(dphi)",
        ),
    ];
    for (input, canonical) in cases {
        assert_eq!(show(input), canonical, "{input}");
    }
}

#[test]
fn parse_errors() {
    insta::assert_snapshot!(show("D1q*T"), @"cannot parse `D1q*T` at column 1: unknown symbol `D1q` (write an unknown as `?D1q`)");
    insta::assert_snapshot!(show("T/(T + w)"), @"cannot parse `T/(T + w)` at column 3: can only divide by a single term without cos/sin, not `T + w`");
    insta::assert_snapshot!(show("cos(T)"), @"cannot parse `cos(T)` at column 5: cos/sin take an integer combination of `w*T` and `dphi`, or a rational multiple k*pi/M of pi with an even M at most 360, not `T`");
    insta::assert_snapshot!(show("cos(w*T/2)"), @"cannot parse `cos(w*T/2)` at column 5: cos/sin take an integer combination of `w*T` and `dphi`, or a rational multiple k*pi/M of pi with an even M at most 360, not `1/2*T*w`");
    insta::assert_snapshot!(show("(T + 1"), @"cannot parse `(T + 1` at column 7: expected `)`");
    insta::assert_snapshot!(show("T T"), @"cannot parse `T T` at column 3: unexpected trailing input");
    insta::assert_snapshot!(show("(T+w)^-1"), @"cannot parse `(T+w)^-1` at column 9: cannot raise `T + w` to a negative power");
}

#[test]
fn dimensions() {
    let d = |s: &str| match p(s).dimension() {
        Ok(Some(d)) => d.to_string(),
        Ok(None) => "zero".to_string(),
        Err(e) => e.to_string(),
    };
    assert_eq!(d("D0x*T/w"), "m");
    assert_eq!(d("D1x*a_x*T + D0z/w"), "m s^-1");
    assert_eq!(d("cos(w*T)*alpha_xz"), "1");
    assert_eq!(d("0"), "zero");
    insta::assert_snapshot!(d("D0x*T + D0x*T^2"), @"dimension mismatch: term `D0x*T` is m s^-1 but term `D0x*T^2` is m");
}

#[test]
fn latex_in_the_papers_notation() {
    let cases = [
        (
            "1/4*(D1x + D1z)*T^2",
            r"\frac{1}{4}\left(\Delta_{1x} + \Delta_{1z}\right)T^{2}",
        ),
        (
            "-(D0x + D0z*dphi)*T/w",
            r"-\left(\Delta_{0x} + \Delta_{0z} \Delta\varphi\right)\frac{T}{\omega}",
        ),
        ("D0z/w", r"\frac{\Delta_{0z}}{\omega}"),
        ("1/2*D1y*T^2", r"\frac{\Delta_{1y} T^{2}}{2}"),
        (
            "alpha_xz*sin(dphi)*cos(2*w*T)/w^2",
            r"\frac{\alpha_{xz}}{\omega^{2}}\cos(2\omega T)\sin\Delta\varphi",
        ),
        ("3", "3"),
        ("-1/3", r"-\frac{1}{3}"),
    ];
    for (input, latex) in cases {
        assert_eq!(p(input).collected().latex(), latex, "{input}");
    }
}

fn at(e: &Expr, point: &[f64; 5]) -> f64 {
    eval_direct(e, &|v: &Var| {
        Some(match v {
            symbol!("D0#", _) => point[0],
            symbol!("D1#", _) => point[1],
            Var::Time => point[2],
            Var::Rate => point[3],
            symbol!("dphi") => point[4],
            _ => return None,
        })
    })
    .unwrap()
}

quickcheck! {
    /// The commutative ring laws, structurally: the canonical form makes
    /// equal values equal structures, so `==` is the law itself.
    fn ring_laws(a: AnyExpr, b: AnyExpr, c: AnyExpr) -> bool {
        let (a, b, c) = (&a.0, &b.0, &c.0);
        a + b == b + a
            && a * b == b * a
            && (a + b) + c == a + (b + c)
            && (a * b) * c == a * (b * c)
            && a * (b + c) == a * b + a * c
            && a - a == Expr::zero()
            && a * &Expr::one() == a.clone()
            && a + &Expr::zero() == a.clone()
    }
}

proptest! {
    #[test]
    fn display_parses_back(a in expr()) {
        prop_assert_eq!(p(&a.to_string()), a.clone());
        prop_assert_eq!(p(&a.collected().to_string()), a);
    }

    /// Equal values ⇔ equal structures: when two expressions differ
    /// structurally their values differ at a generic point, and when they are
    /// equal their difference is structurally zero. Tolerance 1e-9 relative
    /// to the sum of |terms|: f64 evaluation of a few dozen terms of size ≤ 1e3.
    #[test]
    fn canonical_form(a in expr(), b in expr()) {
        let point = [0.7317, 1.3791, 2.2137, 0.8861, 0.3119];
        let diff = &a - &b;
        let size: f64 = diff.terms().map(|(m, c)| at(&Expr::term(c.clone(), m.clone()), &point).abs()).sum();
        let value = at(&diff, &point).abs();
        if a == b {
            prop_assert!(diff.is_empty());
        } else {
            prop_assert!(value > 1e-9 * size, "{} vs {}: {}", a, b, value);
        }
    }

    #[test]
    fn derivative_of_a_product(a in expr(), b in expr()) {
        let d = |e: &Expr| e.derivative_time();
        prop_assert_eq!(d(&(&a * &b)), d(&a) * &b + &a * d(&b));
    }
}

#[test]
fn atoms_of_rational_multiples_of_pi_are_exact_and_canonical() {
    // Exact values the field's basis must give: no sqrt, no float.
    assert_eq!(p("cos(pi/4)*cos(pi/4)"), p("1/2"));
    assert_eq!(p("sin(pi/4)"), p("cos(pi/4)"));
    assert_eq!(p("cos(pi/3)"), p("1/2"));
    assert_eq!(p("cos(2*pi/3)"), p("-1/2"));
    assert_eq!(p("sin(pi/6)^2 + cos(pi/6)^2"), Expr::one());
    assert_eq!(p("4*cos(pi/6)^2"), p("3"));
    // cos 36° − cos 72° = 1/2: a relation between two atoms of M = 10.
    assert_eq!(p("cos(pi/5) - cos(2*pi/5)"), p("1/2"));
    // Multiples of 90° are numbers; multiples past 2π wrap.
    assert_eq!(p("cos(pi/2) + sin(3*pi/2)"), p("-1"));
    assert_eq!(p("cos(17*pi/4)"), p("cos(pi/4)"));
    // Two fields meet in their common one: cos(π/4) in M = 8 is cos(2π/8).
    assert_eq!(p("cos(pi/4) - cos(2*pi/8)"), Expr::zero());
    assert_eq!(p("cos(pi/4)*cos(pi/6)*2"), p("cos(pi/12)+cos(5*pi/12)"));
    // It prints and reads back as itself, and evaluates to the float.
    for text in [
        "cos(pi/4)",
        "3/2*cos(pi/12) - cos(5*pi/12)",
        "cos(pi/8)*D0x",
    ] {
        let e = p(text);
        assert_eq!(p(&e.to_string()), e, "{text}");
    }
    let v = eval_direct(&p("cos(pi/12)"), &|v: &Var| {
        (*v == Var::Pi).then_some(std::f64::consts::PI)
    });
    // One rounding of cos(π/12): 1 ulp.
    assert!((v.unwrap() - (std::f64::consts::PI / 12.0).cos()).abs() < 2e-16);
    assert_eq!(p("cos(pi/4)").latex(), "\\cos\\tfrac{\\pi}{4}");
}

#[test]
fn a_pi_field_past_the_limit_is_refused() {
    // M = 1000 > MAX_PI_DENOMINATOR = 360: an error, not a float.
    assert!(show("cos(pi/1000)").contains("k*pi/M of pi with an even M at most 360"));
    // Two fields whose common M is past the limit.
    assert!(show("cos(pi/200)*cos(pi/300)").contains("no common M at most 360"));
}

#[test]
fn products_of_fine_fields_count_their_reductions() {
    // (cos(π/180) + cos(π/90))^60: each product of two atoms of the field
    // of M = 180 expands into up to 2·48 basis terms; counted, the power
    // is refused at once instead of taking seconds (a hostile try).
    let err = show("(cos(pi/180)+cos(pi/90))^60");
    assert!(
        err.contains("term-by-term products, past the limit"),
        "{err}"
    );
    // A small field stays free: (cos(pi/4) + 1)^20 is exact.
    assert_eq!(p("(cos(pi/4)+1)^2"), p("3/2 + 2*cos(pi/4)"));
    assert!(show("(cos(pi/4)+1)^20").contains("cos(pi/4)"));
}
