//! Double-double arithmetic: a real as an unevaluated sum `hi + lo` of two
//! `f64`s, about 106 bits (32 decimal digits), after Dekker and Knuth
//! (two-sum, and two-product by fused multiply-add). Used as the extended
//! precision of the numerical proof; its `cos`/`sin` reduce the argument by
//! π/2 in double-double and sum the Taylor series to 1e-32.
//!
//! ```
//! use rotmod::numeric::real::dd::DoubleDouble as D;
//! use rotmod::numeric::real::scalar::Real;
//! let third = D::from(1.0) / D::from(3.0);
//! assert!(((third * D::from(3.0)) - D::from(1.0)).abs().to_f64() < 1e-31);
//! // sin(1e5·2π + 0.5) = sin(0.5) to ~1e-26 (argument ~6e5 carries 1e-32 relative).
//! let x = D::tau() * D::from(1e5) + D::from(0.5);
//! assert!((x.sin() - D::from(0.5).sin()).abs().to_f64() < 1e-25);
//! ```

use std::ops::{Add, Div, Mul, Neg, Sub};

use num_traits::ToPrimitive;

use crate::algebra::rational::Rational;
use crate::numeric::real::scalar::{Number, Real};

/// `hi + lo` with |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd, Default)]
pub struct DoubleDouble {
    /// The leading part.
    pub hi: f64,
    /// The trailing part, |lo| ≤ ulp(hi)/2.
    pub lo: f64,
}

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let v = s - a;
    (s, (a - (s - v)) + (b - v))
}

fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl DoubleDouble {
    /// `hi + lo` from its two parts, taken as given (not renormalized).
    pub const fn new(hi: f64, lo: f64) -> DoubleDouble {
        DoubleDouble { hi, lo }
    }

    /// π to double-double precision.
    pub fn pi() -> DoubleDouble {
        DoubleDouble::new(std::f64::consts::PI, 1.224_646_799_147_353_2e-16)
    }

    /// 2π.
    pub fn tau() -> DoubleDouble {
        DoubleDouble::new(std::f64::consts::TAU, 2.449_293_598_294_706_4e-16)
    }

    fn half_pi() -> DoubleDouble {
        DoubleDouble::new(std::f64::consts::FRAC_PI_2, 6.123_233_995_736_766e-17)
    }

    /// Nearest integer (of the leading part; exact for |x| < 2^52).
    fn round(self) -> DoubleDouble {
        let hi = self.hi.round();
        if hi == self.hi {
            let lo = self.lo.round();
            let (h, l) = quick_two_sum(hi, lo);
            DoubleDouble::new(h, l)
        } else if (hi - self.hi).abs() == 0.5 && self.lo != 0.0 {
            // a tie in hi is decided by the sign of lo
            let hi = if self.lo > 0.0 {
                self.hi.ceil()
            } else {
                self.hi.floor()
            };
            DoubleDouble::new(hi, 0.0)
        } else {
            DoubleDouble::new(hi, 0.0)
        }
    }

    /// cos and sin together, argument reduced by multiples of π/2.
    ///
    /// Accuracy, absolute, against a 320-bit oracle (tests/double_double.rs):
    /// about |x|·2⁻¹⁰⁴ for |x| < 2²⁰ (the reduction by the double-double
    /// π/2), and 2⁻¹⁰⁰ or better for every finite |x| ≥ 2²⁰, up to
    /// f64::MAX: there the reduction is exact, by a 1200-bit π/2 in big
    /// integers (its error, |k|·2⁻¹²⁰⁰ ≤ 2⁻¹⁷⁶, is below double-double's).
    /// The answer is that of the double-double `x` given: an angle that
    /// was rounded before (ω·T in f64) carries its own rounding.
    /// NaN for an infinite or NaN `x`, never for a finite one.
    pub fn cos_sin(self) -> (DoubleDouble, DoubleDouble) {
        if !self.hi.is_finite() {
            let nan = DoubleDouble::from(f64::NAN);
            return (nan, nan);
        }
        let (quadrant, r) = if self.hi.abs() < EXACT_REDUCTION_FROM {
            let k = (self / DoubleDouble::half_pi()).round();
            // k < 2^20 is an integer in k.hi alone.
            (
                k.hi.rem_euclid(4.0) as i64,
                self - k * DoubleDouble::half_pi(),
            )
        } else {
            exact_quarter_turns(self)
        };
        let (c, s) = taylor(r);
        match quadrant {
            0 => (c, s),
            1 => (-s, c),
            2 => (-c, -s),
            _ => (s, -c),
        }
    }

    /// `x` reduced modulo 2π into (−π, π], in double-double: the f64 phase
    /// of a long run (ωT = 6e16 rad has an f64 ulp of 8 rad) read exactly
    /// from the product of two doubles.
    pub fn reduced_turn(self) -> DoubleDouble {
        if !self.hi.is_finite() || self.hi.abs() < EXACT_REDUCTION_FROM {
            let k = (self / DoubleDouble::tau()).round();
            return self - k * DoubleDouble::tau();
        }
        // x = k·π/2 + r exactly: x mod 2π is r plus (k mod 4) quarter turns,
        // brought into (−π, π].
        let (quadrant, r) = exact_quarter_turns(self);
        let quarters = match quadrant {
            0 => 0.0,
            1 => 1.0,
            2 if r.hi > 0.0 => -2.0,
            2 => 2.0,
            _ => -1.0,
        };
        r + DoubleDouble::half_pi() * DoubleDouble::from(quarters)
    }

    /// The leading part, the f64 nearest the value.
    pub fn leading(self) -> f64 {
        self.hi
    }

    /// e^x: the argument scaled by 2⁻ˢ to |r| ≤ 1/2, 28 Taylor terms
    /// (2⁻²⁸/28! < 1e-37), squared s times (s ≤ 11 in range: each squaring
    /// doubles the relative rounding, 2ˢ·1e-32 ≤ 3e-29);
    /// 0 below −745 and ∞ above 709.8, where f64's own exp gives them.
    pub fn exp(self) -> DoubleDouble {
        if self.hi < -745.2 {
            return DoubleDouble::default();
        }
        if self.hi > 709.8 {
            return DoubleDouble::from(f64::INFINITY);
        }
        let magnitude = self.hi.abs();
        let s = if magnitude > 0.0 {
            (magnitude.log2().ceil() as i32 + 1).max(0)
        } else {
            0
        };
        let r = self * DoubleDouble::from(0.5f64.powi(s));
        let (mut sum, mut term) = (DoubleDouble::from(1.0), DoubleDouble::from(1.0));
        for k in 1..=28 {
            term = term * r / DoubleDouble::from(k as f64);
            sum += term;
        }
        for _ in 0..s {
            sum = sum * sum;
        }
        sum
    }

    /// Square root by one Newton step from the `f64` root; 0 when `hi` ≤ 0.
    pub fn sqrt(self) -> DoubleDouble {
        if self.hi <= 0.0 {
            return DoubleDouble::default();
        }
        let x = DoubleDouble::from(self.hi.sqrt());
        // One Newton step doubles the digits: x + (a − x²)/(2x).
        x + (self - x * x) / (x * DoubleDouble::from(2.0))
    }
}

/// From this |x| on, [`DoubleDouble::cos_sin`] reduces exactly: below, the
/// double-double π/2 leaves |x|·2⁻¹⁰⁴ (1e-25 at 2²⁰), and the fast path
/// keeps the simulation's short angles cheap.
const EXACT_REDUCTION_FROM: f64 = 1048576.0;

/// Bits of [`HALF_PI_SCALED`]: with x < 2^1024, k = x/(π/2) < 2^1024, and
/// k·2⁻¹²⁰⁰ < 2⁻¹⁷⁶ is far below double-double's 2⁻¹⁰⁶.
const HALF_PI_BITS: u32 = 1200;

/// ⌊π/2·2¹²⁰⁰⌋ in hexadecimal (from mpmath at 1400 bits; the test against
/// astro-float's π checks it).
const HALF_PI_SCALED: &str = concat!(
    "1921fb54442d18469898cc51701b839a252049c1114cf98e804177d4c7627364",
    "4a29410f31c6809bbdf2a33679a748636605614dbe4be286e9fc26adadaa3848",
    "bc90b6aecc4bcfd8de89885d34c6fdad617feb96de80d6fdbdc70d7f6b5133f4",
    "b5d3e4822f8963fcc9250cca3d9c8b67b8400f97142c77e0b31b4906c38aba73",
    "4d22c7f51fa499ebf06caba47b9475b2c38c5e6ac410a",
);

/// x = k·(π/2) + r, |r| ≤ π/4, for a finite x: (k mod 4, r), in big
/// integers on the scale 2⁻¹²⁰⁰, where every part of x is an integer
/// (an f64's least bit is 2⁻¹⁰⁷⁴).
fn exact_quarter_turns(x: DoubleDouble) -> (i64, DoubleDouble) {
    use num_bigint::BigInt;
    use num_integer::Integer;
    // Parsed once: a long simulation past 2^20 rad reduces every sample.
    static HALF_PI: std::sync::OnceLock<BigInt> = std::sync::OnceLock::new();
    let half_pi = HALF_PI.get_or_init(|| {
        BigInt::parse_bytes(HALF_PI_SCALED.as_bytes(), 16).expect("a hex constant")
    });
    let scaled = |part: f64| -> BigInt {
        if part == 0.0 {
            return BigInt::default();
        }
        let bits = part.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let fraction = bits & ((1u64 << 52) - 1);
        let (mantissa, exponent) = if biased == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1u64 << 52), biased - 1075)
        };
        let magnitude = BigInt::from(mantissa) << ((exponent + HALF_PI_BITS as i64) as usize);
        if part < 0.0 { -magnitude } else { magnitude }
    };
    let big_x = scaled(x.hi) + scaled(x.lo);
    // k = ⌊(2x + π/2) / π⌋, the nearest integer to x/(π/2).
    let two = BigInt::from(2);
    let k = (&big_x * &two + half_pi).div_floor(&(half_pi * &two));
    let remainder = big_x - &k * half_pi;
    let quadrant = k.mod_floor(&BigInt::from(4));
    let quadrant = i64::try_from(quadrant).expect("k mod 4 is in 0..4");
    (quadrant, scaled_to_dd(&remainder))
}

/// `n`·2⁻¹²⁰⁰ in double-double (n of up to about 1200 bits): its leading
/// 120 bits, split in two doubles, then scaled.
fn scaled_to_dd(n: &num_bigint::BigInt) -> DoubleDouble {
    use num_traits::FromPrimitive;
    let length = n.bits() as i64;
    let dropped = (length - 120).max(0);
    let top = n >> (dropped as usize);
    let hi = top.to_f64().expect("120 bits fit a double");
    let rest = &top - num_bigint::BigInt::from_f64(hi).expect("an integer-valued double");
    let lo = rest.to_f64().expect("a remainder fits a double");
    let (hi, lo) = quick_two_sum(hi, lo);
    // 2^e in two steps: 2^-1200 alone is below the least double.
    let exponent = (dropped - HALF_PI_BITS as i64) as i32;
    let half = exponent / 2;
    let scale = |v: f64| v * 2f64.powi(half) * 2f64.powi(exponent - half);
    DoubleDouble::new(scale(hi), scale(lo))
}

/// cos r, sin r by their Taylor series, |r| ≤ π/4: 27 terms reach 1e-33.
fn taylor(r: DoubleDouble) -> (DoubleDouble, DoubleDouble) {
    let r2 = r * r;
    let (mut c, mut s) = (DoubleDouble::from(1.0), r);
    let (mut tc, mut ts) = (DoubleDouble::from(1.0), r);
    for n in 1..28 {
        let n = n as f64;
        tc = -tc * r2 / DoubleDouble::from((2.0 * n - 1.0) * (2.0 * n));
        ts = -ts * r2 / DoubleDouble::from((2.0 * n) * (2.0 * n + 1.0));
        c += tc;
        s += ts;
    }
    (c, s)
}

impl From<f64> for DoubleDouble {
    fn from(x: f64) -> DoubleDouble {
        DoubleDouble::new(x, 0.0)
    }
}

impl Add for DoubleDouble {
    type Output = DoubleDouble;
    fn add(self, b: DoubleDouble) -> DoubleDouble {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        DoubleDouble::new(hi, lo)
    }
}

impl Neg for DoubleDouble {
    type Output = DoubleDouble;
    fn neg(self) -> DoubleDouble {
        DoubleDouble::new(-self.hi, -self.lo)
    }
}

impl Sub for DoubleDouble {
    type Output = DoubleDouble;
    fn sub(self, b: DoubleDouble) -> DoubleDouble {
        self + -b
    }
}

impl Mul for DoubleDouble {
    type Output = DoubleDouble;
    fn mul(self, b: DoubleDouble) -> DoubleDouble {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        DoubleDouble::new(hi, lo)
    }
}

impl Div for DoubleDouble {
    type Output = DoubleDouble;
    fn div(self, b: DoubleDouble) -> DoubleDouble {
        // Long division: three quotient digits.
        let q1 = self.hi / b.hi;
        let r = self - b * DoubleDouble::from(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * DoubleDouble::from(q2);
        let q3 = r.hi / b.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        DoubleDouble::new(hi, lo) + DoubleDouble::from(q3)
    }
}

impl std::ops::AddAssign for DoubleDouble {
    fn add_assign(&mut self, b: DoubleDouble) {
        *self = *self + b;
    }
}

impl std::ops::SubAssign for DoubleDouble {
    fn sub_assign(&mut self, b: DoubleDouble) {
        *self = *self - b;
    }
}

impl std::ops::MulAssign for DoubleDouble {
    fn mul_assign(&mut self, b: DoubleDouble) {
        *self = *self * b;
    }
}

impl num_traits::Zero for DoubleDouble {
    fn zero() -> DoubleDouble {
        DoubleDouble::default()
    }
    fn is_zero(&self) -> bool {
        self.hi == 0.0 && self.lo == 0.0
    }
}

impl num_traits::One for DoubleDouble {
    fn one() -> DoubleDouble {
        DoubleDouble::from(1.0)
    }
}

impl Real for DoubleDouble {
    /// 2^-100: the pair's operations are accurate to about 2^-104 of the
    /// result, not correctly rounded; a factor 16 covers the ones (division,
    /// cos and sin) that lose a few bits more.
    const UNIT_ROUNDOFF: f64 = 7.888609052210118e-31;
    fn pi() -> DoubleDouble {
        DoubleDouble::pi()
    }

    fn from_f64(x: f64) -> DoubleDouble {
        DoubleDouble::from(x)
    }

    fn from_rational(r: &Rational) -> DoubleDouble {
        let hi = r.to_f64().expect("a coefficient fits in f64");
        let rest = r - Rational::from_float(hi).expect("a finite f64 is a rational");
        DoubleDouble::new(hi, 0.0) + DoubleDouble::from(rest.to_f64().unwrap_or(0.0))
    }

    fn cos(self) -> DoubleDouble {
        self.cos_sin().0
    }

    fn sin(self) -> DoubleDouble {
        self.cos_sin().1
    }

    fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

impl Number for DoubleDouble {
    fn tau() -> Self {
        DoubleDouble::tau()
    }

    fn cos_sin(self) -> (Self, Self) {
        DoubleDouble::cos_sin(self)
    }

    fn exp(self) -> Self {
        DoubleDouble::exp(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(x: f64) -> DoubleDouble {
        DoubleDouble::from(x)
    }

    #[test]
    fn trig_identities_hold_to_1e_31() {
        // Tolerance 1e-30: double-double keeps ~32 digits; a few roundings.
        for x in [
            0.1,
            std::f64::consts::FRAC_PI_4,
            1.0,
            2.5,
            3.1,
            6.0,
            -4.2,
            100.0,
        ] {
            let (c, s) = d(x).cos_sin();
            assert!((c * c + s * s - d(1.0)).abs().to_f64() < 1e-30, "{x}");
            assert!((c.hi - x.cos()).abs() < 1e-15, "{x}");
            assert!((s.hi - x.sin()).abs() < 1e-15, "{x}");
        }
    }

    #[test]
    fn large_arguments_keep_their_accuracy() {
        // sin(2πn + r) = sin r: the reduction by π/2 in double-double loses
        // about log10(n·2π) digits of 32. Tolerance 1e-24 at n = 1e5.
        let r = d(0.3);
        for n in [1.0, 1e3, 1e5] {
            let x = DoubleDouble::tau() * d(n) + r;
            assert!((x.sin() - r.sin()).abs().to_f64() < 1e-24, "{n}");
            assert!((x.cos() - r.cos()).abs().to_f64() < 1e-24, "{n}");
        }
        // and f64 alone cannot: 1e5 periods in f64 leave ~1e-11.
        let x = std::f64::consts::TAU * 1e5 + 0.3;
        assert!((x.sin() - 0.3f64.sin()).abs() > 1e-13);
    }

    #[test]
    fn rationals_convert_to_32_digits() {
        let third = DoubleDouble::from_rational(&crate::algebra::rational::rational(1, 3));
        assert!((third * d(3.0) - d(1.0)).abs().to_f64() < 1e-31);
        let root = d(2.0).sqrt();
        assert!((root * root - d(2.0)).abs().to_f64() < 1e-31);
    }

    /// e¹ to 1e-31 (mpmath: 2.718281828459045 + 1.4456468917292502e-16; two
    /// squarings of 1e-32), e^a·e^{−a} = 1 to 1e-28 (9 squarings at
    /// |a| = 300: 2⁹·1.2e-32 each side; past ~600 the low part of e^{−a} is
    /// subnormal and this is no longer double-double), and the ends: 0 below −745.2,
    /// ∞ above 709.8.
    #[test]
    fn exp_is_correct_to_double_double() {
        let e = DoubleDouble::new(std::f64::consts::E, 1.445_646_891_729_250_2e-16);
        let off = (d(1.0).exp() - e).abs().to_f64();
        assert!(off < 1e-31, "{off:e}");
        for a in [1e-20, 0.3, 3.7, -42.0, 300.0] {
            let one = d(a).exp() * d(-a).exp();
            let off = (one - d(1.0)).abs().to_f64();
            assert!(off < 1e-28, "{a}: {off:e}");
        }
        assert_eq!(d(-1e-20).exp().lo, -1e-20);
        assert_eq!(d(-800.0).exp().to_f64(), 0.0);
        assert!(d(710.0).exp().to_f64().is_infinite());
        assert_eq!(d(0.0).exp().to_f64(), 1.0);
    }
}
