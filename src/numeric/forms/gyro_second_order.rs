//! What the first-order gyro channel drops in ΔV(T), ΔS(T) (issue 18):
//! the computed attitude is exp([ψ×])·Cᵀ, which resolves the specific
//! force A_P into ½·ψ×(ψ×A_P) more than (I + [ψ×])·Cᵀ does. Its part of
//! ΔV(T) and ΔS(T), from ψ's closed forms, so that `evaluate` can say where
//! it is not small against a first-order value: a component the term
//! ψ × A_P leaves untouched (ΔV_y under A_P = (0, g, 0)) can be dominated
//! by it while |ψ| is far below [`ATTITUDE_BOUND`](crate::numeric::warnings::ATTITUDE_BOUND)
//! (0.0175 rad on dual-axis-16 with the gyros on the platform: first order
//! −5.52 m/s, the nonlinear run −9.10, this term −3.58).
//!
//! It is the whole of ψ's second order where ψ turns about a fixed axis,
//! as with the gyros on the platform (ψ = G0·t: simulate's nonlinear run
//! differs from first order by −3.585 m/s in ΔV_y there, this term
//! −3.586). On the block, the computed attitude's own rotation vector
//! gains ½∫ψ×ψ̇ at second order (Ė = E·[(CᵀΔω)×], ψ̇ = (I + ½[ψ×])CᵀΔω),
//! whose ψ × A_P term is of the same size and may cancel it (rins-tactical:
//! this term +0.078 m/s in ΔV_x, the nonlinear gap 2.9e-4 m/s): `evaluate`
//! reads this estimate for the platform mount alone.
//!
//! The term f(ψ) = ½(ψ(ψ·A) − A|ψ|²) is quadratic in ψ, and over the run
//! ψ(nP + r) = ψ_c(r) + n·ψ_P (the law of the maxima's search, P one
//! period), so f(ψ_c + nψ_P) = f(ψ_c) + n·B(ψ_c, ψ_P) + n²·f(ψ_P) with B
//! the bilinear part: the sums over the n whole periods are in closed form
//! (Σn, Σn², Σn³), and one period's integrals of f(ψ_c) and B(ψ_c, ψ_P)
//! (and of r times them, for ΔS = ∫(T − t)·f dt) come from Gauss–Legendre
//! quadrature on each piece, four intervals per turn of its fastest
//! harmonic. The other terms of second order, ψ × ΔA (ψ and the
//! accelerometer errors), are of order |ψ|·|ΔA| and not in it.

use nalgebra::Vector3;

use crate::numeric::forms::gyro::BoundGyro;
use crate::numeric::forms::run_maximum::Periodic;

/// Gauss–Legendre on [−1, 1], 5 points: exact for polynomials of degree 9.
const NODES: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683,
    0.0,
    0.538_469_310_105_683,
    0.906_179_845_938_664,
];
const WEIGHTS: [f64; 5] = [
    0.236_926_885_056_189,
    0.478_628_670_499_366,
    0.568_888_888_888_889,
    0.478_628_670_499_366,
    0.236_926_885_056_189,
];

/// Quadrature intervals per turn of a piece's fastest harmonic (f doubles
/// the frequency: a half turn of it per interval).
const INTERVALS_PER_TURN: f64 = 4.0;

/// ½(ψ(ψ·A) − A|ψ|²) = ½ψ×(ψ×A).
fn square(psi: &Vector3<f64>, a: &Vector3<f64>) -> Vector3<f64> {
    (psi * psi.dot(a) - a * psi.norm_squared()) * 0.5
}

/// The bilinear part: square(u + w) − square(u) − square(w).
fn cross_term(u: &Vector3<f64>, w: &Vector3<f64>, a: &Vector3<f64>) -> Vector3<f64> {
    (u * w.dot(a) + w * u.dot(a) - a * (2.0 * u.dot(w))) * 0.5
}

/// ∫ f(ψ_c), ∫ B(ψ_c, w), ∫ r·f(ψ_c), ∫ r·B(ψ_c, w) over [0, `upto`] of
/// the first period, r the time within it.
fn moments(p: &Periodic, w: &Vector3<f64>, a: &Vector3<f64>, upto: f64) -> [Vector3<f64>; 4] {
    let mut out = [Vector3::zeros(); 4];
    for (j, piece) in p.pieces.iter().enumerate() {
        let length = piece.length.min(upto - piece.start);
        if length <= 0.0 {
            continue;
        }
        let turns = piece.frequency * length / std::f64::consts::TAU;
        // At least one interval; bounded by the search's own sample limit.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let intervals = (INTERVALS_PER_TURN * turns).ceil().clamp(1.0, 1e6) as usize;
        #[allow(clippy::cast_precision_loss)] // intervals < 2^53
        let h = length / intervals as f64;
        for k in 0..intervals {
            #[allow(clippy::cast_precision_loss)]
            let middle = h * (k as f64 + 0.5);
            for (x, weight) in NODES.iter().zip(WEIGHTS) {
                let tau = middle + x * h / 2.0;
                let g = (p.errors)(j, tau);
                let psi = Vector3::new(g[0], g[1], g[2]);
                let (f, b) = (square(&psi, a), cross_term(&psi, w, a));
                let (dt, r) = (weight * h / 2.0, piece.start + tau);
                out[0] += f * dt;
                out[1] += b * dt;
                out[2] += f * (r * dt);
                out[3] += b * (r * dt);
            }
        }
    }
    out
}

/// The part of ΔV(T), ΔS(T) (m/s, m, x y z) of the attitude's terms of
/// second order in ψ, ½ψ×(ψ×A_P), that the first-order forms drop, over
/// [0, `duration`].
pub fn second_order_attitude(gyro: &BoundGyro, duration: f64) -> ([f64; 3], [f64; 3]) {
    let p = gyro.attitude_periodic(duration);
    let a = gyro.acceleration();
    let (period, full) = match p.period {
        Some(period) => {
            let period = period.leading();
            (period, (duration / period).floor().max(0.0))
        }
        None => (duration, 0.0),
    };
    let rest = (duration - full * period).max(0.0);
    let w = Vector3::new(p.drift.0[0], p.drift.0[1], p.drift.0[2]);
    let fw = square(&w, &a);
    let whole = if full > 0.0 {
        moments(&p, &w, &a, period)
    } else {
        [Vector3::zeros(); 4]
    };
    let [k0, k1, m0, m1] = moments(&p, &w, &a, rest);
    let [j0, j1, l0, l1] = whole;
    let n = full;
    // Σ_{k<n} k, k², k³.
    let (s1, s2) = (n * (n - 1.0) / 2.0, (n - 1.0) * n * (2.0 * n - 1.0) / 6.0);
    let s3 = s1 * s1;
    let t = duration;
    let velocity = j0 * n + j1 * s1 + fw * (s2 * period) + k0 + k1 * n + fw * (n * n * rest);
    let position = (j0 * n + j1 * s1 + fw * (s2 * period)) * t
        - (j0 * s1 + j1 * s2 + fw * (s3 * period)) * period
        - (l0 * n + l1 * s1 + fw * (s2 * period * period / 2.0))
        + (k0 + k1 * n + fw * (n * n * rest)) * (t - n * period)
        - (m0 + m1 * n + fw * (n * n * rest * rest / 2.0));
    (velocity.into(), position.into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::{Axis, Var};
    use crate::model::gyro::Mount;
    use crate::model::schedule::Platform;
    use crate::model::schedule::schemes::shipped_scheme;
    use crate::model::symbols::acceleration;
    use crate::numeric::forms::gyro::GyroForms;

    /// The closed sums over whole periods against a dense Simpson rule of
    /// ½ψ×(ψ×A) and (T − t)·½ψ×(ψ×A) over [0, T] from ψ(t) itself, on
    /// continuous rotation, a static platform and two schedules, with a
    /// partial last period: within 1e-7 of the scale (Simpson's error at
    /// 200 points per turn of the fastest harmonic, 1e-9; the closed form
    /// is exact but for its quadrature of one period).
    #[test]
    fn the_period_sums_are_the_integral_over_the_run() {
        let value = |v: &Var| {
            Some(match v {
                v if *v == acceleration(Axis::X) => 0.4,
                v if *v == acceleration(Axis::Y) => 9.81,
                v if *v == acceleration(Axis::Z) => -0.3,
                Var::Pi => std::f64::consts::PI,
                other => 1e-4 * (1.0 + (format!("{other:?}").len() % 5) as f64),
            })
        };
        let mut platforms = vec![Platform::Continuous(0.63), Platform::Continuous(0.0)];
        for name in ["indexing-4", "dual-axis-16"] {
            platforms.push(shipped_scheme(name).expect("shipped").platform);
        }
        for platform in &platforms {
            for mount in [Mount::Block, Mount::Platform] {
                let forms = GyroForms::new(platform, mount).expect("derives");
                let bound = forms.bind(&value).expect("every value");
                let a = bound.acceleration();
                let duration = 1234.5;
                let (v, s) = second_order_attitude(&bound, duration);
                let steps = 400_000;
                let h = duration / f64::from(steps);
                let (mut dv, mut ds) = (Vector3::zeros(), Vector3::zeros());
                for k in 0..=steps {
                    let t = h * f64::from(k);
                    let weight = match k {
                        0 => 1.0,
                        k if k == steps => 1.0,
                        k if k % 2 == 1 => 4.0,
                        _ => 2.0,
                    } * h
                        / 3.0;
                    let f = square(&bound.eval(t)[0], &a);
                    dv += f * weight;
                    ds += f * ((duration - t) * weight);
                }
                let scale = |x: &Vector3<f64>| x.amax().max(1e-300);
                for i in 0..3 {
                    assert!(
                        (v[i] - dv[i]).abs() <= 1e-7 * scale(&dv),
                        "{platform:?} {mount:?} dV_{i}: {} vs {}",
                        v[i],
                        dv[i]
                    );
                    assert!(
                        (s[i] - ds[i]).abs() <= 1e-7 * scale(&ds),
                        "{platform:?} {mount:?} dS_{i}: {} vs {}",
                        s[i],
                        ds[i]
                    );
                }
            }
        }
    }
}
