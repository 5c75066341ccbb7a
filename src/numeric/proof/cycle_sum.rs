//! The proof's one sum over cycles, read from the error-state system
//! ([`ErrorStateSystem`]): the states at T from cycles that share a start
//! orientation, given the moments of their input over one cycle.
//!
//! A cycle starting at t_k with input u(τ) (τ its local time) leaves at T
//! the states x = Σ_j F^j·B·∫(L_k − τ)^j·u(τ) dτ / j!, L_k = T − t_k (the
//! free response e^{F(L_k − τ)} of each instant's input). Expanding
//! (L_k − τ)^j in the moments μ_i = ∫τ^i·u,
//!
//! Σ_k ∫(L_k − τ)^j·u = Σ_i C(j, i)·(−1)^i·Λ_{j−i}·μ_i,  Λ_p = Σ_k L_k^p,
//!
//! so cycles alike are summed in closed form from the power sums Λ_p of
//! their levers (`progression_powers`), and the powers of F from the
//! system ([`ErrorStateSystem::weighted_response`]): a new state or
//! coupling is a change to the system, not to this sum.

use nalgebra::Vector3;

use crate::model::propagation::{Drive, ErrorStateSystem, Gain};
use crate::numeric::real::scalar::Number;

/// Λ_p = Σ_{i<count} (first − i·step)^p for p < `powers`: the power sums
/// of the levers of `count` cycles `step` s apart, the first `first` s
/// before T. Closed form (Σ i^q by its recurrence), O(powers²).
pub(crate) fn progression_powers<R: Number>(first: R, step: R, count: R, powers: usize) -> Vec<R> {
    // Σ_{i<c} i^q from c^{q+1} = Σ_{m≤q} C(q+1, m)·Σ i^m (a telescoping sum).
    let mut index_sums: Vec<R> = Vec::with_capacity(powers);
    for q in 0..powers {
        let mut rest = count.powi(q as i32 + 1);
        let mut binomial = 1.0; // C(q+1, m)
        for (m, s) in index_sums.iter().enumerate() {
            rest -= R::from_f64(binomial) * *s;
            binomial = binomial * (q + 1 - m) as f64 / (m as f64 + 1.0);
        }
        index_sums.push(rest / R::from_f64(q as f64 + 1.0));
    }
    (0..powers)
        .map(|p| {
            let mut sum = R::zero();
            let mut binomial = 1.0; // C(p, q)
            for (q, s) in index_sums.iter().enumerate().take(p + 1) {
                let sign = if q % 2 == 0 { R::one() } else { -R::one() };
                sum += R::from_f64(binomial)
                    * first.powi((p - q) as i32)
                    * step.powi(q as i32)
                    * *s
                    * sign;
                binomial = binomial * (p - q) as f64 / (q as f64 + 1.0);
            }
            sum
        })
        .collect()
}

/// The states at T (in the order of `system.states`) from cycles whose
/// input moments are `moments(drive)` (μ_i, i below the number of states,
/// in the instrument frame; `None` for a drive absent) and whose levers'
/// power sums are `levers` ([`progression_powers`]). `gain(g, y)` is g·y.
pub(crate) fn states_from_cycles<R: Number>(
    system: &ErrorStateSystem,
    moments: impl Fn(Drive) -> Option<Vec<Vector3<R>>>,
    levers: &[R],
    gain: impl Fn(Gain, &Vector3<R>) -> Vector3<R>,
) -> Vec<Vector3<R>> {
    let n = system.states.len();
    // Per state, the input's S_j = Σ_k ∫(L_k − τ)^j·u for every j: the
    // weight of F^j picks its own (the series' "shadow" list).
    let mut start: Vec<Vec<Vector3<R>>> = vec![vec![Vector3::zeros(); n]; n];
    for input in system.inputs {
        let Some(mu) = moments(input.from) else {
            continue;
        };
        let slot = &mut start[system.index(input.to)];
        for (j, s) in slot.iter_mut().enumerate() {
            let mut sum = Vector3::zeros();
            let mut binomial = 1.0; // C(j, i)
            for (i, m) in mu.iter().enumerate().take(j + 1) {
                let sign = if i % 2 == 0 { R::one() } else { -R::one() };
                sum += m * (R::from_f64(binomial) * levers[j - i] * sign);
                binomial = binomial * (j - i) as f64 / (i as f64 + 1.0);
            }
            *s += gain(input.gain, &sum);
        }
    }
    let mut factorial = vec![R::one(); n];
    for p in 1..n {
        factorial[p] = factorial[p - 1] * R::from_f64(p as f64);
    }
    system.weighted_response(
        &start,
        |g, list: &Vec<Vector3<R>>| list.iter().map(|y| gain(g, y)).collect(),
        |list, p| list[p as usize].map(|x| x / factorial[p as usize]),
        |a, b| a + b,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::propagation::ErrorState;

    #[test]
    fn the_power_sums_are_the_sums_of_powers() {
        // Levers 10, 7, 4, 1: Λ = (4, 22, 166, 1408), exact in f64.
        let sums = progression_powers(10.0, 3.0, 4.0, 4);
        assert_eq!(sums, vec![4.0, 22.0, 166.0, 1408.0]);
        assert_eq!(progression_powers(5.0, 2.0, 1.0, 3), vec![1.0, 5.0, 25.0]);
    }

    #[test]
    fn a_constant_input_gives_the_double_integral() {
        // u = (1, 0, 0) over one cycle of 2 s ending at T (lever 2): ΔV = 2,
        // ΔS = ∫(2 − τ) = 2; moments μ_0 = 2, μ_1 = 2.
        let system = ErrorStateSystem::ACCELEROMETERS;
        let x = Vector3::x();
        let states = states_from_cycles(
            &system,
            |_| Some(vec![x * 2.0, x * 2.0]),
            &progression_powers(2.0, 2.0, 1.0, 2),
            |_, y| *y,
        );
        assert_eq!(states[system.index(ErrorState::Velocity)], x * 2.0);
        assert_eq!(states[system.index(ErrorState::Position)], x * 2.0);
    }
}
