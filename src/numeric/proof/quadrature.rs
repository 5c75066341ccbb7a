//! The Gauss–Legendre rule of the numeric proof, in any
//! [`Number`] (`f64` or
//! [`DoubleDouble`](crate::numeric::real::dd::DoubleDouble)). The quadrature
//! itself, piecewise over the segments of continuous rotation or of a
//! schedule, is [`integrate`](crate::numeric::proof::schedule_quadrature::integrate).
//!
//! ```
//! use rotmod::numeric::proof::quadrature::{NODES, gauss_legendre};
//! let rule = gauss_legendre::<f64>(NODES);
//! let total: f64 = rule.iter().map(|&(_, w)| w).sum();
//! assert!((total - 2.0).abs() < 1e-14); // the weights integrate 1 over [-1, 1]
//! ```

use crate::numeric::real::scalar::Number;

/// Gauss–Legendre nodes and weights on [−1, 1], by Newton's method on the
/// Legendre recurrence in `R` (to the type's full precision).
pub fn gauss_legendre<R: Number>(n: usize) -> Vec<(R, R)> {
    let one = R::one();
    let two = R::from_f64(2.0);
    (0..n)
        .map(|k| {
            let guess = (std::f64::consts::PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut x = R::from_f64(guess);
            let mut derivative = one;
            let mut previous = f64::INFINITY;
            for _ in 0..100 {
                let (mut p0, mut p1) = (one, x);
                for j in 2..=n {
                    let j = R::from_f64(j as f64);
                    let p2 = ((two * j - one) * x * p1 - (j - one) * p0) / j;
                    p0 = p1;
                    p1 = p2;
                }
                let nn = R::from_f64(n as f64);
                derivative = nn * (x * p1 - p0) / (x * x - one);
                let step = p1 / derivative;
                x -= step;
                let size = step.abs().to_f64();
                // Newton converges quadratically from this guess: a step no
                // smaller than the one before is rounding noise, and the root
                // is as good as the type allows (double-double never reaches
                // the 1e-34 test: without this, every root took 100 steps).
                if size < 1e-34 * x.abs().to_f64().max(1e-300) || (size >= previous && size < 1e-12)
                {
                    break;
                }
                previous = size;
            }
            (x, two / ((one - x * x) * derivative * derivative))
        })
        .collect()
}

/// Nodes per period. The Gauss–Legendre error bound for cos 2ωt over a
/// period, (2π)^(2n+1)(n!)^4 2^(2n) / ((2n+1)((2n)!)^3), is 3e-19 for
/// n = 16 and 5e-37 for n = 24: 24 keeps the rule below double-double's
/// rounding.
pub const NODES: usize = 24;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::real::dd::DoubleDouble as D;
    use crate::numeric::real::scalar::Real;

    #[test]
    fn the_double_double_rule_is_exact_to_its_degree() {
        // 24 nodes integrate polynomials of degree 47 exactly: Σw = 2,
        // Σw·x⁴⁶ = 2/47, nodes symmetric; 1e-30 is a few hundred roundings.
        let rule = gauss_legendre::<D>(NODES);
        let sum = |f: &dyn Fn(D) -> D| {
            rule.iter()
                .fold(D::from(0.0), |acc, &(x, w)| acc + w * f(x))
        };
        assert!((sum(&|_| D::from(1.0)) - D::from(2.0)).abs().to_f64() < 1e-30);
        let moment = sum(&|x| x.powi(46)) - D::from(2.0) / D::from(47.0);
        assert!(moment.abs().to_f64() < 1e-30, "{moment:?}");
        for k in 0..NODES {
            let (a, b) = (rule[k].0, rule[NODES - 1 - k].0);
            assert!((a + b).abs().to_f64() < 1e-30, "{a:?} {b:?}");
        }
    }
}
