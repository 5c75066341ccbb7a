//! A segment's forcing u(τ) as five harmonics of its turn angle θ = wτ:
//! u = h₀ + h₁ᶜ cos θ + h₁ˢ sin θ + h₂ᶜ cos 2θ + h₂ˢ sin 2θ, exactly.
//!
//! On a segment from C_s turning about a, C(τ) = R_a(θ)·C_s and R_a is
//! affine in (cos θ, sin θ): R_a = P₀ + cos θ·P₁ + sin θ·P₂, read off the
//! model's own rotation (`model::schedule::shapes::rotation`). The drives
//! are at most quadratic in C:
//!
//! - δV: Cᵀ·ΔA_B(C·A_P) = C_sᵀ Σᵢⱼ cᵢcⱼ PᵢᵀKPⱼ·C_sA_P + C_sᵀ Σᵢ cᵢ PᵢᵀK₀;
//! - ψ: Cᵀ·Δω_O, Δω_O = G(C·Ω_P + ω_rel) + G₀, ω_rel = −vee(Ṙ·Rᵀ) (the
//!   same at every τ);
//!
//! with c = (1, cos θ, sin θ), and the products reduced by cos² θ =
//! (1 + cos 2θ)/2, sin² θ = (1 − cos 2θ)/2, cos θ sin θ = sin 2θ/2.

use nalgebra::{Matrix3, Vector3};

use crate::algebra::symbol::Axis;
use crate::model::schedule::shapes::rotation;
use crate::numeric::navigation::system::SensorErrors;
use crate::numeric::real::scalar::Number;

/// The forcing's coefficients of (1, cos θ, sin θ, cos 2θ, sin 2θ), each
/// a 9-vector over (ψ, δV, δS).
pub type Harmonics<R> = [nalgebra::SVector<R, 9>; 5];

/// P₀, P₁, P₂ of R_a = P₀ + cos θ·P₁ + sin θ·P₂; (I, 0, 0) for a dwell.
pub fn rotation_parts<R: Number>(axis: Option<Axis>) -> [Matrix3<R>; 3] {
    match axis {
        None => [Matrix3::identity(), Matrix3::zeros(), Matrix3::zeros()],
        Some(a) => {
            let (o, l) = (R::zero(), R::one());
            let p0 = rotation(a, o, o);
            [p0, rotation(a, l, o) - p0, rotation(a, o, l) - p0]
        }
    }
}

/// −vee(Ṙ·Rᵀ) at θ = 0 for a turn at `rate` rad/s: ω_rel in block
/// coordinates (dC/dt = −[ω_rel×]·C), the same at every τ of the turn.
pub fn relative_rate<R: Number>(parts: &[Matrix3<R>; 3], rate: R) -> Vector3<R> {
    let m = parts[2] * (parts[0] + parts[1]).transpose() * rate;
    let half = R::from_f64(0.5);
    -Vector3::new(
        (m[(2, 1)] - m[(1, 2)]) * half,
        (m[(0, 2)] - m[(2, 0)]) * half,
        (m[(1, 0)] - m[(0, 1)]) * half,
    )
}

/// Adds v·cᵢ·cⱼ (i, j in 0..3, c₀ = 1) to the harmonics of one drive.
fn add_product<R: Number>(h: &mut [Vector3<R>; 5], i: usize, j: usize, v: Vector3<R>) {
    let half = v * R::from_f64(0.5);
    match (i.min(j), i.max(j)) {
        (0, 0) => h[0] += v,
        (0, 1) => h[1] += v,
        (0, 2) => h[2] += v,
        (1, 1) => {
            h[0] += half;
            h[3] += half;
        }
        (2, 2) => {
            h[0] += half;
            h[3] -= half;
        }
        _ => h[4] += half,
    }
}

/// The harmonics of Cᵀ·(M·C·q + b) for C = R_a(θ)·C_s: a sensor's error of
/// the P-frame quantity q (A_P or Ω_P) with a constant block-frame part b.
fn resolved<R: Number>(
    parts: &[Matrix3<R>; 3],
    start: &Matrix3<R>,
    gain: &Matrix3<R>,
    quantity: &Vector3<R>,
    constant: &Vector3<R>,
) -> [Vector3<R>; 5] {
    let mut h = [Vector3::zeros(); 5];
    let q = start * quantity;
    let back = start.transpose();
    for (i, pi) in parts.iter().enumerate() {
        add_product(&mut h, i, 0, back * pi.transpose() * constant);
        for (j, pj) in parts.iter().enumerate() {
            add_product(&mut h, i, j, back * pi.transpose() * gain * pj * q);
        }
    }
    h
}

/// The drives of a segment from `start` = C_s about `axis` at `rate`
/// rad/s, as harmonics of θ = rate·τ: ψ's rows from the gyros, δV's from
/// the accelerometers, δS's zero.
pub fn segment_forcing<R: Number>(
    axis: Option<Axis>,
    rate: R,
    start: &Matrix3<R>,
    accelerometers: &SensorErrors<R>,
    gyros: &SensorErrors<R>,
    specific_force: &Vector3<R>,
    earth_rate: &Vector3<R>,
) -> Harmonics<R> {
    let parts = rotation_parts::<R>(axis);
    let table = relative_rate(&parts, rate);
    let velocity = resolved(
        &parts,
        start,
        &accelerometers.gain,
        specific_force,
        &accelerometers.bias,
    );
    let attitude = resolved(
        &parts,
        start,
        &gyros.gain,
        earth_rate,
        &(gyros.gain * table + gyros.bias),
    );
    std::array::from_fn(|k| {
        let mut u = nalgebra::SVector::<R, 9>::zeros();
        for i in 0..3 {
            u[i] = attitude[k][i];
            u[3 + i] = velocity[k][i];
        }
        u
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_harmonics_are_the_forcing_at_every_angle() {
        // The harmonics summed at θ against Cᵀ(K·C·A + K₀) and the gyros'
        // Cᵀ(G(C·Ω + ω_rel) + G₀) built directly, for a turn about z from
        // a tilted start; f64 products of order-one numbers: 1e-13.
        let start = rotation(Axis::X, 0.6, 0.8) * rotation(Axis::Y, 0.28, 0.96);
        let k = SensorErrors {
            gain: Matrix3::new(0.1, 0.2, -0.3, 0.4, -0.5, 0.6, 0.7, 0.8, 0.9),
            bias: Vector3::new(0.3, -0.2, 0.1),
        };
        let g = SensorErrors {
            gain: Matrix3::new(-0.2, 0.5, 0.1, 0.3, 0.4, -0.6, 0.2, 0.1, 0.7),
            bias: Vector3::new(-0.1, 0.4, 0.2),
        };
        let (a, omega, rate) = (
            Vector3::new(0.5, 9.0, -1.0),
            Vector3::new(0.3, 0.4, 0.0),
            0.7,
        );
        let h = segment_forcing(Some(Axis::Z), rate, &start, &k, &g, &a, &omega);
        for theta in [0.0, 0.4, 2.0, -3.0] {
            let (c, s) = (f64::cos(theta), f64::sin(theta));
            let sum = h[0]
                + h[1] * c
                + h[2] * s
                + h[3] * (2.0 * theta).cos()
                + h[4] * (2.0 * theta).sin();
            let turn = rotation(Axis::Z, c, s);
            let cm = turn * start;
            // ω_rel from a finite difference of C: −vee(Ċ·Cᵀ).
            let e = 1e-6;
            let ahead =
                rotation(Axis::Z, (theta + rate * e).cos(), (theta + rate * e).sin()) * start;
            let behind =
                rotation(Axis::Z, (theta - rate * e).cos(), (theta - rate * e).sin()) * start;
            let m = (ahead - behind) / (2.0 * e) * cm.transpose();
            let w = -Vector3::new(
                m[(2, 1)] - m[(1, 2)],
                m[(0, 2)] - m[(2, 0)],
                m[(1, 0)] - m[(0, 1)],
            ) * 0.5;
            let v = cm.transpose() * (k.gain * cm * a + k.bias);
            let psi = cm.transpose() * (g.gain * (cm * omega + w) + g.bias);
            for i in 0..3 {
                // The finite difference of ω_rel: 1e-9 (its e² error).
                assert!((sum[i] - psi[i]).abs() < 1e-9, "psi {i} at {theta}");
                assert!((sum[3 + i] - v[i]).abs() < 1e-13, "dv {i} at {theta}");
                assert_eq!(sum[6 + i], 0.0);
            }
        }
    }
}
