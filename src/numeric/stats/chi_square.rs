//! How far a Monte-Carlo's sample σ may be from the true σ by chance: for
//! N runs of a Gaussian value, (N − 1)s²/σ² is χ² with N − 1 degrees of
//! freedom, so s/σ lies in [√(χ²_{(1−c)/2}/(N−1)), √(χ²_{(1+c)/2}/(N−1))]
//! with probability c ([`sd_ratio_interval`]). ΔV(T) and ΔS(T) are
//! Gaussian: linear in Gaussian noise.
//!
//! The χ² quantile inverts the regularized incomplete gamma P(k/2, x/2)
//! (series below a + 1, continued fraction above, as in Numerical Recipes
//! §6.2; ln Γ by Lanczos, g = 7, about 1e-15 relative) by bisection; above
//! 10⁵ degrees of freedom Wilson–Hilferty, whose relative error
//! is O(1/k), below 1e-6 there.
//!
//! ```
//! // 400 runs: s/σ within [0.885, 1.118] with probability 99.9 %.
//! let (low, high) = rotmod::numeric::stats::chi_square::sd_ratio_interval(400, 0.999).unwrap();
//! assert!((low - 0.885).abs() < 1e-3 && (high - 1.118).abs() < 1e-3, "{low} {high}");
//! ```

/// An argument outside the domain of a distribution function.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum StatsError {
    /// Φ(NaN): `normal_cdf` answered 1/2.
    #[error("normal_cdf: z = NaN is not a number")]
    NotANumber,
    /// A probability outside (0, 1).
    #[error("chi_square_quantile: p = {0} must be in (0, 1)")]
    Probability(f64),
    /// Degrees of freedom that are not a finite number > 0.
    #[error("chi_square_quantile: dof = {0} must be a finite number > 0")]
    DegreesOfFreedom(f64),
}

/// Degrees of freedom up to which the quantile is P's inverse; above,
/// Wilson–Hilferty (the series would need more terms than it sums).
const EXACT_DOF: f64 = 1e5;

/// ln Γ(x), x > 0.
fn ln_gamma(x: f64) -> f64 {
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
fn gamma_p(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let prefactor = (-x + a * x.ln() - ln_gamma(a)).exp();
    if x < a + 1.0 {
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..1_000_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term < sum * 1e-16 {
                break;
            }
        }
        (sum * prefactor).min(1.0)
    } else {
        (1.0 - upper_gamma_fraction(a, x)).max(0.0)
    }
}

/// The regularized upper incomplete gamma Q(a, x) = 1 − P(a, x) by its
/// continued fraction (modified Lentz), for x ≥ a + 1, computed as itself:
/// no 1 − P, which cancels where Q is small.
fn upper_gamma_fraction(a: f64, x: f64) -> f64 {
    let prefactor = (-x + a * x.ln() - ln_gamma(a)).exp();
    {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let (mut c, mut d) = (1.0 / tiny, 1.0 / b);
        let mut h = d;
        for i in 1..1_000_000 {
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
        prefactor * h
    }
}

/// The root of an increasing `f` − `p` on [low, high], by bisection to the
/// rounding of the root.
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

/// Φ(z), the standard normal distribution function, from P(1/2, z²/2)
/// and, in the lower tail (z²/2 ≥ 3/2), from Q(1/2, z²/2)/2 = erfc(|z|/√2)/2
/// computed directly: 1/2 − P/2 cancels there (Φ(−8) came out 1.8 % off,
/// Φ(−9) as 0). statrs' `erfc` was tried and is off by 8.6e-11 at z = −1;
/// the tests check this one against mpmath and against statrs.
///
/// An error for z = NaN, which had answered 1/2; Φ(±∞) is 1 or 0.
///
/// ```
/// // Φ(−9) = 1.1285884059538e-19 (mpmath); 1e-13 relative (see the tests).
/// let tail = rotmod::numeric::stats::chi_square::normal_cdf(-9.0).unwrap();
/// assert!((tail / 1.128_588_405_953_840_6e-19 - 1.0).abs() < 1e-13);
/// ```
pub fn normal_cdf(z: f64) -> Result<f64, StatsError> {
    if z.is_nan() {
        return Err(StatsError::NotANumber);
    }
    Ok(phi(z))
}

/// Φ(z) for a z that is a number (±∞ give 0 and 1 exactly).
fn phi(z: f64) -> f64 {
    if z.is_infinite() {
        return if z > 0.0 { 1.0 } else { 0.0 };
    }
    let x = z * z / 2.0;
    if z < 0.0 && x >= 1.5 {
        return upper_gamma_fraction(0.5, x) / 2.0;
    }
    let half = gamma_p(0.5, x) / 2.0;
    if z >= 0.0 { 0.5 + half } else { 0.5 - half }
}

/// The quantile p of the standard normal law.
fn normal_quantile(p: f64) -> f64 {
    invert(phi, p, -40.0, 40.0)
}

/// The quantile p ∈ (0, 1) of the χ² law with `dof` > 0 degrees of freedom.
///
/// An error for p outside the open interval (0, 1), where the quantile is
/// 0 or ∞ or none (p = 2 gave 100 at dof = 0), and for `dof` not a finite
/// number > 0, where there is no χ² law.
///
/// ```
/// use rotmod::numeric::stats::chi_square::{StatsError, chi_square_quantile};
/// // χ² with 2 degrees of freedom is exponential: the median is 2 ln 2.
/// let median = chi_square_quantile(0.5, 2.0).unwrap();
/// assert!((median - 2.0 * 2f64.ln()).abs() < 1e-12);
/// assert_eq!(chi_square_quantile(2.0, 0.0), Err(StatsError::Probability(2.0)));
/// ```
pub fn chi_square_quantile(p: f64, dof: f64) -> Result<f64, StatsError> {
    if !(p > 0.0 && p < 1.0) {
        return Err(StatsError::Probability(p));
    }
    if !(dof > 0.0 && dof.is_finite()) {
        return Err(StatsError::DegreesOfFreedom(dof));
    }
    Ok(quantile(p, dof))
}

/// The χ² quantile for p ∈ (0, 1) and a finite `dof` > 0.
fn quantile(p: f64, dof: f64) -> f64 {
    if dof > EXACT_DOF {
        let v = 2.0 / (9.0 * dof);
        return dof * (1.0 - v + normal_quantile(p) * v.sqrt()).powi(3);
    }
    invert(
        |x| gamma_p(dof / 2.0, x / 2.0),
        p,
        0.0,
        dof + 50.0 * (2.0 * dof).sqrt() + 100.0,
    )
}

/// The central interval of s/σ, s the sample standard deviation (divisor
/// N − 1) of `runs` independent Gaussian values of standard deviation σ,
/// at probability `confidence`. `None` for fewer than 2 runs or a
/// confidence outside (0, 1).
pub fn sd_ratio_interval(runs: u64, confidence: f64) -> Option<(f64, f64)> {
    if runs < 2 || !(confidence > 0.0 && confidence < 1.0) {
        return None;
    }
    let k = (runs - 1) as f64;
    let tail = (1.0 - confidence) / 2.0;
    Some((
        (quantile(tail, k) / k).sqrt(),
        (quantile(1.0 - tail, k) / k).sqrt(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(phi(0.0), 0.5);
        assert!((phi(-1.3) + phi(1.3) - 1.0).abs() < 1e-15);
        assert!((normal_quantile(0.975) - 1.959_964).abs() < 1e-6);
        // The lower tail, where 1/2 − P(1/2, z²/2)/2 cancelled: mpmath's
        // Φ(z) at 30 digits. Tolerance 1e-14 + 4e-16·z² relative: ln Γ and
        // the fraction to ~1e-15, and e^{−z²/2} takes the absolute rounding
        // of its argument (about z²·1e-16) as a relative error.
        for (z, want) in [
            (-1.0, 0.158_655_253_931_457_05),
            (-3.0, 1.349_898_031_630_094_5e-3),
            (-8.0, 6.220_960_574_271_784e-16),
            (-9.0, 1.128_588_405_953_840_6e-19),
            (-10.0, 7.619_853_024_160_527e-24),
            (-20.0, 2.753_624_118_606_233_7e-89),
            (-37.0, 5.725_571_222_524_577e-300),
        ] {
            let got = phi(z);
            assert!(
                (got / want - 1.0).abs() < 1e-14 + 4e-16 * z * z,
                "Φ({z}) = {got:e}, want {want:e}"
            );
        }
        // Wilson–Hilferty against the quantiles from P: at k = 1999 and the
        // 99.9% bounds they agree to 1e-4 relative (its error is O(1/k)).
        for p in [0.0005, 0.9995] {
            let k: f64 = 1999.0;
            let v = 2.0 / (9.0 * k);
            let wh = k * (1.0 - v + normal_quantile(p) * v.sqrt()).powi(3);
            let exact = quantile(p, k);
            assert!((wh / exact - 1.0).abs() < 1e-4, "{p}: {exact} vs {wh}");
        }
    }

    #[test]
    fn quantiles_meet_exact_laws() {
        // χ² with 2 degrees of freedom is exponential: the quantile p is
        // −2 ln(1 − p) exactly; 1e-12 relative (P to ~1e-15, bisection to
        // the rounding).
        for p in [0.0005f64, 0.5, 0.9995] {
            let exact = -2.0 * (1.0 - p).ln();
            assert!((quantile(p, 2.0) / exact - 1.0).abs() < 1e-12);
        }
        // χ² with 1 degree of freedom is Z²: its 99.9 % point is
        // 3.290527² = 10.8276 (table value, 6 digits).
        assert!((quantile(0.999, 1.0) - 10.8276).abs() < 1e-4);
        // Exact and Wilson–Hilferty on either side of the switch agree to
        // 1e-6 relative (its O(1/k) error, k = 1e5).
        for p in [0.0005, 0.9995] {
            let exact = quantile(p, EXACT_DOF);
            let v = 2.0 / (9.0 * EXACT_DOF);
            let wh = EXACT_DOF * (1.0 - v + normal_quantile(p) * v.sqrt()).powi(3);
            assert!((wh / exact - 1.0).abs() < 1e-6, "{p}: {exact} vs {wh}");
        }
    }

    #[test]
    fn the_interval_narrows_as_one_over_root_2n() {
        // Half-width ≈ z·/√(2N), z = 3.2905 at 99.9 %: 1 % at N = 1e6.
        let (low, high) = sd_ratio_interval(1_000_001, 0.999).unwrap();
        let half = 3.290_527 / (2.0f64 * 1e6).sqrt();
        assert!((1.0 - low - half).abs() < 1e-5 && (high - 1.0 - half).abs() < 1e-5);
        assert_eq!(sd_ratio_interval(1, 0.999), None);
        assert_eq!(sd_ratio_interval(10, 1.0), None);
        assert_eq!(sd_ratio_interval(10, f64::NAN), None);
    }

    /// Out of the domain is an error, not a number: `chi_square_quantile(2,
    /// 0)` gave 100 and `normal_cdf(NaN)` 1/2.
    #[test]
    fn arguments_outside_the_domain_are_refused() {
        for p in [2.0, 0.0, 1.0, -0.5] {
            assert_eq!(chi_square_quantile(p, 3.0), Err(StatsError::Probability(p)));
        }
        assert!(matches!(
            chi_square_quantile(f64::NAN, 3.0),
            Err(StatsError::Probability(p)) if p.is_nan()
        ));
        assert_eq!(
            chi_square_quantile(2.0, 0.0),
            Err(StatsError::Probability(2.0))
        );
        for dof in [0.0, -1.0, f64::INFINITY] {
            assert_eq!(
                chi_square_quantile(0.5, dof),
                Err(StatsError::DegreesOfFreedom(dof))
            );
        }
        assert!(matches!(
            chi_square_quantile(0.5, f64::NAN),
            Err(StatsError::DegreesOfFreedom(d)) if d.is_nan()
        ));
        assert_eq!(normal_cdf(f64::NAN), Err(StatsError::NotANumber));
        assert_eq!(
            StatsError::Probability(2.0).to_string(),
            "chi_square_quantile: p = 2 must be in (0, 1)"
        );
        // The infinities are in the domain: Φ(−∞) = 0, Φ(∞) = 1.
        assert_eq!(normal_cdf(f64::NEG_INFINITY), Ok(0.0));
        assert_eq!(normal_cdf(f64::INFINITY), Ok(1.0));
    }
}
