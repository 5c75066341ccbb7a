//! `f64` as a [`Real`] and a [`Number`]: the hardware's operations, except
//! the phase of a long run, which is reduced modulo 2π in double-double.

use num_traits::ToPrimitive;

use crate::algebra::rational::Rational;
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::{Number, Real};

/// The |ωT| past which f64 evaluation reduces the phase in double-double
/// ([`Real::phase`]): 2^20 rad.
pub const PHASE_EXACT_FROM: f64 = 1_048_576.0;

impl Real for f64 {
    /// 2^-53, rounding to nearest.
    const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;
    fn from_f64(x: f64) -> f64 {
        x
    }
    fn from_rational(r: &Rational) -> f64 {
        r.to_f64().expect("a rational coefficient fits in f64")
    }
    fn cos(self) -> f64 {
        f64::cos(self)
    }
    fn sin(self) -> f64 {
        f64::sin(self)
    }
    fn pi() -> f64 {
        std::f64::consts::PI
    }
    /// Past |kwt| = 2^20 rad, where the f64 product's rounding passes
    /// 1e-10 rad, the product of the doubles is formed and reduced mod 2π
    /// in double-double (error about |kwt|·1e-32 rad); below, the plain
    /// product, so results there are unchanged bit for bit.
    fn phase(w: f64, t: f64, k: f64) -> f64 {
        let x = w * t * k;
        if x.abs() <= PHASE_EXACT_FROM {
            return x;
        }
        let dd = DoubleDouble::from;
        (dd(w) * dd(t) * dd(k)).reduced_turn().leading()
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn powi(self, n: i32) -> f64 {
        f64::powi(self, n)
    }
}

impl Number for f64 {
    fn tau() -> f64 {
        std::f64::consts::TAU
    }

    fn exp(self) -> f64 {
        f64::exp(self)
    }
}

#[cfg(test)]
mod tests {
    use crate::numeric::real::scalar::Real;

    #[test]
    fn the_phase_of_a_long_run_is_that_of_the_exact_product() {
        // mpmath at 60 digits: (0.63 · 1e17) mod 2π and (3 · 0.63 · 1e21)
        // mod 2π of the doubles as given. The f64 product has an ulp of
        // 8 rad at 6.3e16; double-double's 2π leaves about |x|·2^-104
        // (its 106 bits, the product's rounding): |x|·1e-31 bounds it.
        let cases = [
            (0.63, 1e17, 1.0, 1.408_179_134_495_840_3),
            (0.63, 1e21, 3.0, -2.763_970_600_331_411_3),
        ];
        for (w, t, k, want) in cases {
            let got = <f64 as Real>::phase(w, t, k);
            let tolerance = (w * t * k).abs() * 1e-31;
            assert!(
                (got - want).abs() < tolerance,
                "{w}·{t}·{k}: {got} vs {want}"
            );
            // The plain product is far off: the check can fail.
            assert!(
                ((w * t * k).rem_euclid(std::f64::consts::TAU)
                    - want.rem_euclid(std::f64::consts::TAU))
                .abs()
                    > 1e-3
            );
        }
        // Below 2^20 rad, the plain product, bit for bit.
        assert_eq!(<f64 as Real>::phase(0.63, 5400.0, 2.0), 0.63 * 5400.0 * 2.0);
    }
}
