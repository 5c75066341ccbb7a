//! The law the Monte-Carlo tests of the maximum compare against, computed
//! here rather than read from a table: the tail of max |W| over [0, 1] for
//! a Brownian motion W (Feller's series). The normal and chi-square laws
//! are the library's (`rotmod::numeric::stats::chi_square::normal_cdf`, `rotmod::numeric::stats::chi_square::chi_square_quantile`),
//! whose identities are checked in its unit tests.

use rotmod::numeric::stats::chi_square::normal_cdf;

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
fn the_brownian_maximum_law_meets_its_limits() {
    // max |W| over [0, 1]: the tail is 1 at 0, falls to 0, and is about
    // twice the one-sided reflection law 2·2(1 − Φ(c)) far out (the two
    // sides are nearly exclusive): 1e-3 relative at c = 4.
    assert!((brownian_abs_max_tail(1e-3) - 1.0).abs() < 1e-15);
    let one_sided = 2.0 * (1.0 - normal_cdf(4.0).unwrap());
    assert!((brownian_abs_max_tail(4.0) / (2.0 * one_sided) - 1.0).abs() < 1e-3);
}
