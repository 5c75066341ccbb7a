//! The laws the Monte-Carlo tests compare against, computed here rather
//! than read from a table: ln Γ (Lanczos), the regularized lower incomplete
//! gamma P(a, x) (series below a + 1, continued fraction above, as in
//! Numerical Recipes §6.2), hence the normal and chi-square distribution
//! functions and their quantiles by bisection; and the law of the maximum
//! of |W| of a Brownian motion.
//!
//! Accuracy: Lanczos (g = 7, 9 terms) gives ln Γ to about 1e-15 relative;
//! P is summed until a term or a factor changes it by less than 1e-15; at
//! a = 1000 the prefactor e^{−x}x^a/Γ(a) loses about 1e4 ulps, so P is good
//! to ~1e-12, and a bisection of 200 steps pins a quantile to the rounding
//! of its own value. The tests at the bottom check the functions against
//! identities (Γ(n) = (n − 1)!, Γ(1/2) = √π, P(1, x) = 1 − e^{−x}) and
//! against Wilson–Hilferty.

/// ln Γ(x), x > 0 (Lanczos, g = 7, n = 9; reflection below 1/2 is not needed).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    let x = x - 1.0;
    let t = x + G + 0.5;
    let sum = C[0] + (1..9).map(|i| C[i] / (x + i as f64)).sum::<f64>();
    0.5 * std::f64::consts::TAU.ln() + (x + 0.5) * t.ln() - t + sum.ln()
}

/// The regularized lower incomplete gamma P(a, x), a > 0, x ≥ 0.
pub fn gamma_p(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let prefactor = (-x + a * x.ln() - ln_gamma(a)).exp();
    if x < a + 1.0 {
        // Σ xⁿ/((a)(a+1)…(a+n)), times e^{−x}x^a/Γ(a).
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..100_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (sum * prefactor).min(1.0)
    } else {
        // Q(a, x) by its continued fraction, modified Lentz.
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let (mut c, mut d) = (1.0 / tiny, 1.0 / b);
        let mut h = d;
        for i in 1..100_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (1.0 - prefactor * h).max(0.0)
    }
}

/// Φ(z), the standard normal distribution function.
pub fn normal_cdf(z: f64) -> f64 {
    let p = gamma_p(0.5, z * z / 2.0);
    if z >= 0.0 {
        0.5 + p / 2.0
    } else {
        0.5 - p / 2.0
    }
}

/// The chi-square distribution function with `k` degrees of freedom.
pub fn chi_square_cdf(x: f64, k: f64) -> f64 {
    gamma_p(k / 2.0, x / 2.0)
}

/// The root of an increasing `f` − `p` on [low, high], by bisection.
fn invert(f: impl Fn(f64) -> f64, p: f64, mut low: f64, mut high: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (low + high);
        if f(mid) < p {
            low = mid;
        } else {
            high = mid;
        }
    }
    0.5 * (low + high)
}

/// The quantile p of the standard normal law.
pub fn normal_quantile(p: f64) -> f64 {
    invert(normal_cdf, p, -40.0, 40.0)
}

/// The quantile p of the chi-square law with `k` degrees of freedom.
pub fn chi_square_quantile(p: f64, k: f64) -> f64 {
    invert(
        |x| chi_square_cdf(x, k),
        p,
        0.0,
        k + 50.0 * (2.0 * k).sqrt() + 100.0,
    )
}

/// Wilson–Hilferty: k(1 − 2/(9k) + z_p√(2/(9k)))³.
pub fn wilson_hilferty(p: f64, k: f64) -> f64 {
    let v = 2.0 / (9.0 * k);
    k * (1.0 - v + normal_quantile(p) * v.sqrt()).powi(3)
}

/// P(max over [0, 1] of |W| ≥ c) for a standard Brownian motion W
/// (Feller): 1 − (4/π) Σ_{k≥0} (−1)^k/(2k+1) · e^{−(2k+1)²π²/(8c²)}; the
/// terms fall faster than geometrically, summed to 1e-17.
pub fn brownian_abs_max_tail(c: f64) -> f64 {
    use std::f64::consts::PI;
    let mut sum = 0.0;
    for k in 0..1000 {
        let m = (2 * k + 1) as f64;
        let term = (-m * m * PI * PI / (8.0 * c * c)).exp() / m;
        sum += if k % 2 == 0 { term } else { -term };
        if term < 1e-17 {
            break;
        }
    }
    1.0 - 4.0 / PI * sum
}

#[test]
fn the_special_functions_meet_their_identities() {
    // ln Γ(n) = ln (n − 1)!: 1e-13 absolute (Lanczos' ~1e-15 relative on
    // values up to ln 29! ≈ 70).
    let mut factorial = 1.0f64;
    for n in 1..30 {
        assert!((ln_gamma(n as f64) - factorial.ln()).abs() < 1e-13, "{n}");
        factorial *= n as f64;
    }
    assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-14);
    // P(1, x) = 1 − e^{−x}, both branches: 1e-14.
    for x in [0.1f64, 1.0, 1.9, 2.1, 5.0, 30.0] {
        assert!((gamma_p(1.0, x) - (1.0 - (-x).exp())).abs() < 1e-14, "{x}");
    }
    // Φ(0) = 1/2, Φ(−z) = 1 − Φ(z), and the 97.5% point ~1.95996.
    assert_eq!(normal_cdf(0.0), 0.5);
    assert!((normal_cdf(-1.3) + normal_cdf(1.3) - 1.0).abs() < 1e-15);
    assert!((normal_quantile(0.975) - 1.959_964).abs() < 1e-6);
    // The chi-square law with 2 degrees of freedom is exponential: its
    // quantile p is −2 ln(1 − p), exactly; 1e-12 relative.
    for p in [0.0005f64, 0.5, 0.9995] {
        let exact = -2.0 * (1.0 - p).ln();
        assert!(
            (chi_square_quantile(p, 2.0) / exact - 1.0).abs() < 1e-12,
            "{p}"
        );
    }
    // Wilson–Hilferty against the quantiles from P: at k = 1999 and the
    // 99.9% bounds they agree to 1e-4 relative (its error is O(1/k)).
    for p in [0.0005, 0.9995] {
        let (exact, wh) = (chi_square_quantile(p, 1999.0), wilson_hilferty(p, 1999.0));
        assert!((wh / exact - 1.0).abs() < 1e-4, "{p}: {exact} vs {wh}");
    }
    // max |W| over [0, 1]: the tail is 1 at 0, falls to 0, and is about
    // twice the one-sided reflection law 2·2(1 − Φ(c)) far out (the two
    // sides are nearly exclusive): 1e-3 relative at c = 4.
    assert!((brownian_abs_max_tail(1e-3) - 1.0).abs() < 1e-15);
    let one_sided = 2.0 * (1.0 - normal_cdf(4.0));
    assert!((brownian_abs_max_tail(4.0) / (2.0 * one_sided) - 1.0).abs() < 1e-3);
}
