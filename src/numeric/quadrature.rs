//! The numerical proof, independent of the symbolic engine: ΔA_P(t)
//! computed from the model as nalgebra matrices of numbers, and integrated
//! by Gauss–Legendre quadrature period by period.
//!
//! ΔV(T) = ∫₀ᵀ ΔA_P dt and ΔS(T) = ∫₀ᵀ (T − t)·ΔA_P(t) dt (the Cauchy form of
//! the double integral from 0). Each whole period [pP, (p+1)P], P = 2π/ω,
//! gets the same 24 nodes: since ΔA_P depends on t only through ωt, its
//! values at the nodes are computed once, at the phases ωτ_k of one period,
//! so ωt is reduced exactly and no large trigonometric argument ever
//! appears; the remainder of a run that is not a whole number of periods
//! gets 24 nodes of its own. Sums are carried in the working type (`f64`
//! or [`DoubleDouble`](crate::numeric::dd::DoubleDouble)).
//!
//! ```
//! use rotmod::{Parameters, integrate};
//! use rotmod::{AngleTreatment, Model};
//! let mut p = Parameters::<f64>::zero(0.63);
//! p.bias[0] = 0.023;
//! let whole = 10.0 * std::f64::consts::TAU / 0.63;
//! let (dv, _) = integrate(&p, Model::Paper, AngleTreatment::Exact, whole);
//! assert!(dv[0].abs() < 1e-14); // a bias in the plane leaves no velocity error over whole periods
//! ```

use nalgebra::Vector3;
use num_traits::{One, Zero};

use crate::algebra::symbol::Var;
use crate::model::frames::{AngleTreatment, Model};
use crate::numeric::evaluate::Real;
use crate::numeric::orientation::Turntable;
use crate::numeric::sources::block_error_numeric;

/// A number type the quadrature can run in.
pub trait Number:
    Real
    + nalgebra::Scalar
    + Zero
    + One
    + nalgebra::ClosedAddAssign
    + nalgebra::ClosedSubAssign
    + nalgebra::ClosedMulAssign
{
    /// 2π.
    fn tau() -> Self;

    /// cos and sin together (one argument reduction and one series in
    /// double-double, where they are the cost of a quadrature node).
    fn cos_sin(self) -> (Self, Self) {
        (self.cos(), self.sin())
    }

    /// e^x, to the type's relative rounding.
    fn exp(self) -> Self;
}

impl Number for f64 {
    fn tau() -> f64 {
        std::f64::consts::TAU
    }

    fn exp(self) -> f64 {
        f64::exp(self)
    }
}

impl Number for crate::numeric::dd::DoubleDouble {
    fn tau() -> Self {
        crate::numeric::dd::DoubleDouble::tau()
    }

    fn cos_sin(self) -> (Self, Self) {
        crate::numeric::dd::DoubleDouble::cos_sin(self)
    }

    fn exp(self) -> Self {
        crate::numeric::dd::DoubleDouble::exp(self)
    }
}

/// The model's numbers: errors (4), angle error, rate, acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters<R> {
    /// Δ0x, Δ0y, Δ0z, m/s².
    pub bias: [R; 3],
    /// Δ1x, Δ1y, Δ1z, dimensionless.
    pub scale: [R; 3],
    /// α_ij at (i, j), rad; the diagonal is ignored.
    pub nonorthogonality: [[R; 3]; 3],
    /// Δφ, rad.
    pub angle_error: R,
    /// ω, rad/s.
    pub rate: R,
    /// A_P, the measured acceleration in the instrument frame, m/s².
    pub acceleration: [R; 3],
}

impl<R: Number> Parameters<R> {
    /// All errors zero, at the given rate.
    pub fn zero(rate: f64) -> Parameters<R> {
        let z = R::zero();
        Parameters {
            bias: [z; 3],
            scale: [z; 3],
            nonorthogonality: [[z; 3]; 3],
            angle_error: z,
            rate: R::from_f64(rate),
            acceleration: [z; 3],
        }
    }

    /// The value of a model variable, for the closed forms (T excluded).
    pub fn value(&self, v: &Var) -> Option<R> {
        Some(match v {
            Var::Bias(a) => self.bias[a.index()],
            Var::Scale(a) => self.scale[a.index()],
            Var::NonOrthogonality(i, j) => self.nonorthogonality[i.index()][j.index()],
            Var::AngleError => self.angle_error,
            Var::Acceleration(a) => self.acceleration[a.index()],
            Var::Rate => self.rate,
            Var::Pi => R::tau() * R::from_f64(0.5),
            Var::Time | Var::Noise(..) | Var::Unknown(_) => return None,
        })
    }
}

/// ΔA_P at platform phase θ = ωt (mod 2π), from the matrices (12)-(17):
/// the orientation of [`Turntable`] and the sources of
/// [`block_error_numeric`].
pub fn acceleration_error<R: Number>(
    p: &Parameters<R>,
    model: Model,
    angle: AngleTreatment,
    phase: R,
) -> Vector3<R> {
    let table = Turntable {
        rate: p.rate,
        angle_error: p.angle_error,
        angle,
    };
    let (to_block, back) = table.at_phase(phase);
    let a = Vector3::from(p.acceleration);
    let force = to_block * a;
    let error = back * block_error_numeric(p, &force);
    match model {
        Model::Paper => error,
        Model::Complete => error + back * force - a,
    }
}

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

/// ΔV(T), ΔS(T) by quadrature. `duration` in seconds; for ω = 0 the run is
/// one segment.
pub fn integrate<R: Number>(
    p: &Parameters<R>,
    model: Model,
    angle: AngleTreatment,
    duration: R,
) -> ([R; 3], [R; 3]) {
    let rule = gauss_legendre::<R>(NODES);
    let half = R::from_f64(0.5);
    let zero = Vector3::<R>::zeros();
    let (mut velocity, mut position) = (zero, zero);
    // One segment [start, start + length] whose phases are ω(t − start).
    let mut segment = |start: R, length: R, repeat: Option<R>| {
        let nodes: Vec<(R, R, Vector3<R>)> = rule
            .iter()
            .map(|&(x, w)| {
                let tau = (x + R::one()) * half * length;
                (
                    tau,
                    w * half * length,
                    acceleration_error(p, model, angle, p.rate * tau),
                )
            })
            .collect();
        match repeat {
            None => {
                for (tau, w, a) in &nodes {
                    velocity += a * *w;
                    position += a * (*w * (duration - start - *tau));
                }
            }
            // `count` whole periods from t = 0, same phases in each: the
            // node's value a_k is common, so sum its weights over the periods
            // first (Σ_p w_k and Σ_p w_k·(T − pP − τ_k)), then scale a_k once.
            // The lever sum in closed form, Σ_{p<n}(T − pP − τ) =
            // n(T − τ) − P·n(n−1)/2, costs the same for any n (a loop over
            // the periods took 84 s at 1e6 of them); n(n−1) is exact in
            // double-double below 2^53 periods, and the two terms, about
            // n²P and n²P/2, cancel by one bit only.
            Some(count) => {
                let pairs = count * (count - R::one()) * half;
                for (tau, w, a) in &nodes {
                    let lever = count * (duration - *tau) - length * pairs;
                    velocity += a * (*w * count);
                    position += a * (*w * lever);
                }
            }
        }
    };
    if p.rate.to_f64() == 0.0 {
        segment(R::zero(), duration, None);
    } else {
        // The period of ΔA_P in t, for either sense of rotation.
        let period = R::tau() / p.rate.abs();
        let whole = (duration / period).to_f64().floor().max(0.0);
        let done = R::from_f64(whole) * period;
        segment(R::zero(), period, Some(R::from_f64(whole)));
        let rest = duration - done;
        if rest.to_f64() > 0.0 {
            segment(done, rest, None);
        }
    }
    let arr = |v: Vector3<R>| [v[0], v[1], v[2]];
    (arr(velocity), arr(position))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::dd::DoubleDouble as D;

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
