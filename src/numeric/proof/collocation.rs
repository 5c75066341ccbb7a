//! Gauss–Legendre collocation, the implicit Runge–Kutta method of order 2s
//! with s stages, for the numeric proof's ODE integrations (issue 19).
//!
//! The tableau: c_i = (1 + x_i)/2 and b_i = w_i/2 from the Gauss–Legendre
//! rule (x_i, w_i) on [−1, 1], and a_ij = ∫₀^{c_i} ℓ_j(τ) dτ, ℓ_j the
//! Lagrange polynomial of the nodes (degree s − 1, so the s-point rule on
//! [0, c_i] gives it exactly). A step from x at t:
//! k_i = f(t + c_i h, x + h·Σ_j a_ij k_j), x' = x + h·Σ_i b_i k_i.
//!
//! For a linear system dx/dt = F·x + u(t) with F constant the stage
//! equations are linear, (I − h·A⊗F)·k = 1⊗(F·x) + U, and the step is
//! x' = Φ·x + Σ_j Γ_j·u(t + c_j h): [`LinearStep`] holds Φ and the Γ_j,
//! found once per step length by one solve of the transposed system
//! (its matrix is 9s × 9s), so a step costs s + 1 matrix-vector products.
//!
//! ```
//! use rotmod::numeric::proof::collocation::{Collocation, LinearStep};
//! // dx/dt = −x from x = 1: one step of h = 0.25 with 4 stages (order 8),
//! // the (4, 4) Padé approximant of e^{−h}, off by
//! // (4!)²/(8!·9!)·h⁹ = 1.5e-13.
//! let tableau = Collocation::<f64>::new(4);
//! let f = nalgebra::SMatrix::<f64, 1, 1>::new(-1.0);
//! let step = LinearStep::new(&tableau, &f, 0.25);
//! assert!((step.transition[(0, 0)] - (-0.25f64).exp()).abs() < 2e-13);
//! ```

use nalgebra::SMatrix;

use crate::numeric::proof::quadrature::gauss_legendre;
use crate::numeric::real::scalar::Number;

/// The Butcher tableau of s-stage Gauss–Legendre collocation.
#[derive(Clone, Debug, PartialEq)]
pub struct Collocation<R> {
    /// c_i ∈ (0, 1).
    pub nodes: Vec<R>,
    /// b_i, summing to 1.
    pub weights: Vec<R>,
    /// a_ij, row i = stage i.
    pub matrix: Vec<Vec<R>>,
}

impl<R: Number> Collocation<R> {
    /// The tableau with `stages` stages (≥ 1), in the working type's
    /// precision.
    pub fn new(stages: usize) -> Collocation<R> {
        let rule = gauss_legendre::<R>(stages.max(1));
        let half = R::from_f64(0.5);
        let nodes: Vec<R> = rule.iter().map(|&(x, _)| (x + R::one()) * half).collect();
        let weights = rule.iter().map(|&(_, w)| w * half).collect();
        let lagrange = |j: usize, t: R| {
            nodes
                .iter()
                .enumerate()
                .filter(|&(m, _)| m != j)
                .fold(R::one(), |p, (_, &c)| p * (t - c) / (nodes[j] - c))
        };
        let matrix = nodes
            .iter()
            .map(|&ci| {
                (0..nodes.len())
                    .map(|j| {
                        rule.iter().fold(R::zero(), |sum, &(x, w)| {
                            sum + w * half * ci * lagrange(j, ci * (x + R::one()) * half)
                        })
                    })
                    .collect()
            })
            .collect();
        Collocation {
            nodes,
            weights,
            matrix,
        }
    }

    /// s, the number of stages.
    pub fn stages(&self) -> usize {
        self.nodes.len()
    }
}

/// One collocation step of a linear system with constant F:
/// x' = Φ·x + Σ_j Γ_j·u(t + c_j·h).
#[derive(Clone, Debug, PartialEq)]
pub struct LinearStep<R, const N: usize> {
    /// The step length h, s.
    pub length: R,
    /// Φ, the diagonal Padé approximant of e^{hF}.
    pub transition: SMatrix<R, N, N>,
    /// Γ_j, one per stage.
    pub inputs: Vec<SMatrix<R, N, N>>,
}

impl<R: Number, const N: usize> LinearStep<R, N> {
    /// Φ and the Γ_j of a step of `length` for dx/dt = `f`·x + u.
    ///
    /// **Panics** if I − h·A⊗F is singular, which needs h·F to have an
    /// eigenvalue where the Padé approximant has a pole (Re > 0, |hλ| of
    /// the order of the stage count): never for the proof's stable, slowly
    /// growing systems at the step lengths used.
    pub fn new(tableau: &Collocation<R>, f: &SMatrix<R, N, N>, length: R) -> LinearStep<R, N> {
        let s = tableau.stages();
        let size = s * N;
        // W = h(bᵀ⊗I)·M⁻¹, M = I − h·A⊗F, from Mᵀ·Wᵀ = h·(b⊗I).
        let mut m = vec![vec![R::zero(); size]; size];
        let mut rhs = vec![vec![R::zero(); N]; size];
        for i in 0..s {
            for j in 0..s {
                let a = tableau.matrix[j][i] * length;
                for r in 0..N {
                    for c in 0..N {
                        // (Mᵀ)_(iN + r, jN + c) = δ − h·a_ji·F_(c, r).
                        let delta = if i == j && r == c {
                            R::one()
                        } else {
                            R::zero()
                        };
                        m[i * N + r][j * N + c] = delta - a * f[(c, r)];
                    }
                }
            }
            for r in 0..N {
                rhs[i * N + r][r] = tableau.weights[i] * length;
            }
        }
        let solution = solve(m, rhs);
        let inputs: Vec<SMatrix<R, N, N>> = (0..s)
            .map(|j| SMatrix::from_fn(|r, c| solution[j * N + c][r]))
            .collect();
        let mut transition = SMatrix::<R, N, N>::identity();
        for w in &inputs {
            transition += w * f;
        }
        LinearStep {
            length,
            transition,
            inputs,
        }
    }
}

/// X with A·X = B, by Gaussian elimination with partial pivoting.
///
/// **Panics** on a singular A (a zero pivot).
fn solve<R: Number>(mut a: Vec<Vec<R>>, mut b: Vec<Vec<R>>) -> Vec<Vec<R>> {
    let n = a.len();
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&p, &q| {
                a[p][col]
                    .abs()
                    .partial_cmp(&a[q][col].abs())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
            .expect("a non-empty column");
        assert!(a[pivot][col].to_f64() != 0.0, "singular collocation system");
        a.swap(col, pivot);
        b.swap(col, pivot);
        let (done, rest) = a.split_at_mut(col + 1);
        let (done_b, rest_b) = b.split_at_mut(col + 1);
        let (pivot_row, pivot_b) = (&done[col], &done_b[col]);
        for (row, row_b) in rest.iter_mut().zip(rest_b.iter_mut()) {
            let factor = row[col] / pivot_row[col];
            if factor.to_f64() == 0.0 {
                continue;
            }
            for (x, &p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= factor * p;
            }
            for (x, &p) in row_b.iter_mut().zip(pivot_b) {
                *x -= factor * p;
            }
        }
    }
    for col in (0..n).rev() {
        for k in 0..b[col].len() {
            let mut v = b[col][k];
            for j in col + 1..n {
                v -= a[col][j] * b[j][k];
            }
            b[col][k] = v / a[col][col];
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::real::dd::DoubleDouble as D;
    use crate::numeric::real::scalar::Real;

    #[test]
    fn the_tableau_satisfies_the_collocation_conditions() {
        // Σ_j a_ij c_j^(k−1) = c_i^k / k for k ≤ s (C(s)) and
        // Σ b_i c_i^(k−1) = 1/k for k ≤ 2s (B(2s)): what makes the method
        // of order 2s. 1e-30: a few dozen double-double roundings.
        let t = Collocation::<D>::new(6);
        for k in 1..=12 {
            let sum = (0..6).fold(D::from(0.0), |acc, i| {
                acc + t.weights[i] * t.nodes[i].powi(k - 1)
            });
            assert!((sum - D::from(1.0) / D::from(k as f64)).abs().to_f64() < 1e-30);
        }
        for i in 0..6 {
            for k in 1..=6 {
                let sum = (0..6).fold(D::from(0.0), |acc, j| {
                    acc + t.matrix[i][j] * t.nodes[j].powi(k - 1)
                });
                let want = t.nodes[i].powi(k) / D::from(k as f64);
                assert!((sum - want).abs().to_f64() < 1e-30, "{i} {k}");
            }
        }
    }

    #[test]
    fn a_rotation_step_is_the_pade_approximant_of_order_2s() {
        // dx/dt = [[0, −1], [1, 0]]·x: e^{hF} is the rotation by h, whose
        // eigenvalues e^{±ih} the (s, s) Padé approximant misses by
        // (s!)²/((2s)!·(2s+1)!)·h^(2s+1) = 1.50e-13 for s = 4, h = 0.25
        // (mpmath), so the Frobenius norm of the difference is √2 times
        // that: 10 % leaves room for the next term (h² smaller) and
        // rejects any other order. It is orthogonal to rounding (the Padé
        // approximant of a skew matrix is a rotation), 1e-15.
        let f = SMatrix::<f64, 2, 2>::new(0.0, -1.0, 1.0, 0.0);
        let step = LinearStep::new(&Collocation::new(4), &f, 0.25);
        let (c, s) = (0.25f64.cos(), 0.25f64.sin());
        let exact = SMatrix::<f64, 2, 2>::new(c, -s, s, c);
        let ratio = (step.transition - exact).norm() / (2f64.sqrt() * 1.501_754_7e-13);
        assert!((0.9..1.1).contains(&ratio), "{ratio}");
        let orthogonality = step.transition.transpose() * step.transition;
        assert!((orthogonality - SMatrix::<f64, 2, 2>::identity()).norm() < 1e-15);
        // A constant input u = (1, 0): x' = Σ Γ_j·u = ∫₀ʰ e^{(h−τ)F} dτ·u.
        let forced = step
            .inputs
            .iter()
            .fold(SMatrix::<f64, 2, 1>::zeros(), |acc, g| {
                acc + g * SMatrix::<f64, 2, 1>::new(1.0, 0.0)
            });
        let integral = SMatrix::<f64, 2, 1>::new(0.25f64.sin(), 1.0 - 0.25f64.cos());
        // The same order of error as Φ's: 1e-12.
        assert!((forced - integral).norm() < 1e-12);
    }
}
