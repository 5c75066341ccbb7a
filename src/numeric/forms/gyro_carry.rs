//! The gyro error-state system's free response in numbers (issue 18):
//! Φ(d)·x carried over d seconds ([`carry`]), and as powers of d computed
//! once per segment ([`carry_powers`], [`carried`]) for the thousands of
//! samples of the maxima's search.

use nalgebra::Vector3;

use crate::model::propagation::{ErrorStateSystem, Gain};

/// ψ, ΔV, ΔS (rad, m/s, m), the gyros' part, in the system's order.
pub type GyroState = [Vector3<f64>; 3];

pub(crate) fn apply(gain: Gain, y: &Vector3<f64>, a: &Vector3<f64>) -> Vector3<f64> {
    match gain {
        Gain::Identity => *y,
        Gain::CrossAcceleration => y.cross(a),
    }
}

/// Φ(d)·x for the gyro system, in numbers.
pub(crate) fn carry(x: &GyroState, d: f64, a: &Vector3<f64>) -> GyroState {
    let out = ErrorStateSystem::GYROSCOPES.free_response(
        x.to_vec(),
        |p, q| *p += q,
        |gain, y, k| apply(gain, y, a) * (d / f64::from(k)),
    );
    [out[0], out[1], out[2]]
}

/// Φ(d)·x = Σ_p d^p·c_p for the gyro system: the c_p = F^p·x/p! (p < 3,
/// by power then state), from the system's description once, so that a
/// sample of the maxima's search (thousands per run) walks no system.
pub(crate) fn carry_powers(x: &GyroState, a: &Vector3<f64>) -> [GyroState; 3] {
    let by_state = ErrorStateSystem::GYROSCOPES.weighted_response(
        x,
        |gain, y| apply(gain, y, a),
        |y, p| {
            let factorial = [1.0, 1.0, 2.0][p as usize];
            let mut c: GyroState = [Vector3::zeros(); 3];
            c[p as usize] = y / factorial;
            c
        },
        add,
    );
    std::array::from_fn(|p| [by_state[0][p], by_state[1][p], by_state[2][p]])
}

/// Σ_p d^p·c_p ([`carry_powers`]).
pub(crate) fn carried(c: &[GyroState; 3], d: f64) -> GyroState {
    std::array::from_fn(|s| c[0][s] + c[1][s] * d + c[2][s] * (d * d))
}

pub(crate) fn add(p: &GyroState, q: &GyroState) -> GyroState {
    [p[0] + q[0], p[1] + q[1], p[2] + q[2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The precomputed powers give the system's own free response: the
    /// same sums in another order, so to a few ulps (1e-14 of the scale).
    #[test]
    fn the_carried_powers_are_the_free_response() {
        let a = Vector3::new(0.3, 9.81, -0.2);
        let x: GyroState = [
            Vector3::new(1e-3, -2e-3, 5e-4),
            Vector3::new(0.5, -0.25, 2.0),
            Vector3::new(30.0, 7.0, -12.0),
        ];
        let powers = carry_powers(&x, &a);
        for d in [0.0, 0.37, 12.5, 320.0] {
            let (walked, fast) = (carry(&x, d, &a), carried(&powers, d));
            for s in 0..3 {
                let scale = walked[s].norm().max(1.0);
                assert!(
                    (walked[s] - fast[s]).norm() <= 1e-14 * scale,
                    "d = {d}, state {s}: {} vs {}",
                    walked[s],
                    fast[s]
                );
            }
        }
    }
}
