//! The Gauss–Markov covariance of (ΔV(T), ΔS(T)), static and under
//! continuous rotation, in closed form: entries polynomial in the symbols
//! `E_x` = e^{−T/τ_x} and `L_x` = 1/(1 + ω²τ_x²) (`NoiseParameter::Decay`,
//! `NoiseParameter::Lorentz`), which the algebra has no atom for. The
//! engine does not derive them: the static forms are derived by hand, the
//! rotating ones by SymPy (`derivations/09-noise-gm-sympy.py`); both are
//! checked against the engine-independent numeric closed form and a
//! quadrature of the kernel double integral (`tests/noise_derivation.rs`).
//!
//! Per block axis k, with R_k(u) = σ_k²e^{−|u|/τ_k} and the weights
//! w_V = 1, w_S = T − t, three families of kernel integrals make up every
//! entry: A_pq = ∫∫ w_p(t)w_q(s) cos ωt cos ωs R_k, B_pq (sin sin) and
//! D_pq (cos ωt sin ωs). Row x of C(t)ᵀ is (cos ωt, 0, −sin ωt), row z
//! (sin ωt, 0, cos ωt), so
//! Cov(p_x, q_x) = A_pq[x] + B_pq[z], Cov(p_z, q_z) = B_pq[x] + A_pq[z],
//! Cov(p_x, q_z) = D_pq[x] − D_qp[z], and the y axis is the static one.
//!
//! **The canonical form.** L and ω, τ are tied by L·(1 + ω²τ²) = 1, so an
//! entry has many spellings. rotmod writes each in one: every term holding
//! L_k has ω to the power 0 or 1 ([`lorentz_reduced`]). In x = ωτ_k this
//! is the partial-fraction decomposition in x (a Laurent polynomial in x
//! plus Σ L^j·(a_j + b_j·x), a_j and b_j free of x), which is unique, so
//! two spellings of one function reduce to the same expression and a
//! claim's difference is zero or not, as everywhere in rotmod.

use nalgebra::SMatrix;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Var};
use crate::model::noise::parameter::NoiseParameter;

fn noise_var(p: NoiseParameter, a: Axis) -> Expr {
    Expr::var(p.var(a))
}

/// `template` with `A` written as the axis letter, parsed, times σ_a².
fn per_axis(template: &str, a: Axis) -> Expr {
    let text = template.replace('A', &a.letter().to_string());
    let e: Expr = text.parse().expect("the Gauss-Markov forms parse");
    e * noise_var(NoiseParameter::Instability, a).pow(2)
}

fn assemble(block: impl Fn(usize, usize, usize, usize) -> Expr) -> SMatrix<Expr, 6, 6> {
    SMatrix::from_fn(|r, c| block(r / 3, c / 3, r % 3, c % 3))
}

/// Hand-derived, per axis, divided by σ²: with E = e^{−T/τ},
/// ∫∫ R = 2σ²τ(T − τ + τE), ∫∫ (T−s)R = σ²τ(T² − τT + τTE),
/// ∫∫ (T−t)(T−s)R = σ²τ(2T³/3 − τT² + 2τ³ − 2τ²TE − 2τ³E).
const STATIC: [[&str; 2]; 2] = [
    [
        "2*tau_A*T - 2*tau_A^2 + 2*tau_A^2*E_A",
        "tau_A*T^2 - tau_A^2*T + tau_A^2*T*E_A",
    ],
    [
        "tau_A*T^2 - tau_A^2*T + tau_A^2*T*E_A",
        "2/3*tau_A*T^3 - tau_A^2*T^2 + 2*tau_A^4 - 2*tau_A^3*T*E_A - 2*tau_A^4*E_A",
    ],
];

/// A_pq/σ², ∫∫ w_p(t)w_q(s) cos ωt cos ωs e^{−|t−s|/τ} (SymPy, canonical form).
const COS_COS: [[&str; 2]; 2] = [
    [
        "2*E_A*L_A^2*cos(w*T)*tau_A^2 - 2*E_A*L_A^2*sin(w*T)*tau_A^3*w - 2*L_A^2*tau_A^2 + L_A*T*tau_A - L_A*cos(2*w*T)*tau_A^2/2 - L_A*sin(2*w*T)*tau_A^3*w/2 + L_A*tau_A^2/2 + sin(2*w*T)*tau_A/(2*w)",
        "E_A*L_A^2*T*cos(w*T)*tau_A^2 - E_A*L_A^2*T*sin(w*T)*tau_A^3*w + E_A*L_A^2*sin(w*T)*tau_A^4*w - L_A^2*T*tau_A^2 - L_A^2*cos(2*w*T)*tau_A^3/2 - L_A^2*sin(2*w*T)*tau_A^4*w/2 + L_A^2*tau_A^3/2 + L_A*T^2*tau_A/2 + L_A*cos(2*w*T)*tau_A^3/4 - L_A*tau_A^3/4 - cos(2*w*T)*tau_A/(4*w^2) + tau_A/(4*w^2)",
    ],
    [
        "E_A*L_A^2*T*cos(w*T)*tau_A^2 - E_A*L_A^2*T*sin(w*T)*tau_A^3*w + E_A*L_A^2*sin(w*T)*tau_A^4*w - L_A^2*T*tau_A^2 - L_A^2*cos(2*w*T)*tau_A^3/2 - L_A^2*sin(2*w*T)*tau_A^4*w/2 + L_A^2*tau_A^3/2 + L_A*T^2*tau_A/2 + L_A*cos(2*w*T)*tau_A^3/4 - L_A*tau_A^3/4 - cos(2*w*T)*tau_A/(4*w^2) + tau_A/(4*w^2)",
        "-8*E_A*L_A^4*cos(w*T)*tau_A^4 + 8*E_A*L_A^4*sin(w*T)*tau_A^5*w - 4*E_A*L_A^3*T*cos(w*T)*tau_A^3 + 4*E_A*L_A^3*T*sin(w*T)*tau_A^4*w + 8*E_A*L_A^3*cos(w*T)*tau_A^4 - 4*E_A*L_A^3*sin(w*T)*tau_A^5*w + 2*E_A*L_A^2*T*cos(w*T)*tau_A^3 - 2*E_A*L_A^2*cos(w*T)*tau_A^4 + 8*L_A^4*tau_A^4 - 8*L_A^3*tau_A^4 - L_A^2*T^2*tau_A^2 + L_A^2*T*tau_A^3 + L_A^2*cos(2*w*T)*tau_A^4/2 + L_A^2*sin(2*w*T)*tau_A^5*w/2 + 3*L_A^2*tau_A^4/2 + L_A*T^3*tau_A/3 - L_A*T*tau_A^3/2 + L_A*sin(2*w*T)*tau_A^5*w/4 + T*tau_A/(2*w^2) - sin(2*w*T)*tau_A^3/(4*w) - sin(2*w*T)*tau_A/(4*w^3)",
    ],
];

/// B_pq/σ², the same with sin ωt sin ωs.
const SIN_SIN: [[&str; 2]; 2] = [
    [
        "2*E_A*L_A^2*cos(w*T)*tau_A^2 - 2*E_A*L_A^2*sin(w*T)*tau_A^3*w - 2*E_A*L_A*cos(w*T)*tau_A^2 - 2*L_A^2*tau_A^2 + L_A*T*tau_A + L_A*cos(2*w*T)*tau_A^2/2 + L_A*sin(2*w*T)*tau_A^3*w/2 + 3*L_A*tau_A^2/2 - sin(2*w*T)*tau_A/(2*w)",
        "E_A*L_A^2*T*cos(w*T)*tau_A^2 - E_A*L_A^2*T*sin(w*T)*tau_A^3*w - E_A*L_A^2*sin(w*T)*tau_A^4*w - E_A*L_A*T*cos(w*T)*tau_A^2 - L_A^2*T*tau_A^2 + L_A^2*cos(2*w*T)*tau_A^3/2 + L_A^2*sin(2*w*T)*tau_A^4*w/2 - L_A^2*tau_A^3/2 + L_A*T^2*tau_A/2 + L_A*T*tau_A^2 - L_A*cos(2*w*T)*tau_A^3/4 + L_A*tau_A^3/4 + cos(2*w*T)*tau_A/(4*w^2) - tau_A/(4*w^2)",
    ],
    [
        "E_A*L_A^2*T*cos(w*T)*tau_A^2 - E_A*L_A^2*T*sin(w*T)*tau_A^3*w - E_A*L_A^2*sin(w*T)*tau_A^4*w - E_A*L_A*T*cos(w*T)*tau_A^2 - L_A^2*T*tau_A^2 + L_A^2*cos(2*w*T)*tau_A^3/2 + L_A^2*sin(2*w*T)*tau_A^4*w/2 - L_A^2*tau_A^3/2 + L_A*T^2*tau_A/2 + L_A*T*tau_A^2 - L_A*cos(2*w*T)*tau_A^3/4 + L_A*tau_A^3/4 + cos(2*w*T)*tau_A/(4*w^2) - tau_A/(4*w^2)",
        "-8*E_A*L_A^4*cos(w*T)*tau_A^4 + 8*E_A*L_A^4*sin(w*T)*tau_A^5*w - 4*E_A*L_A^3*T*cos(w*T)*tau_A^3 + 4*E_A*L_A^3*T*sin(w*T)*tau_A^4*w + 8*E_A*L_A^3*cos(w*T)*tau_A^4 - 4*E_A*L_A^3*sin(w*T)*tau_A^5*w + 4*E_A*L_A^2*T*cos(w*T)*tau_A^3 - 2*E_A*L_A^2*T*sin(w*T)*tau_A^4*w + 8*L_A^4*tau_A^4 - 8*L_A^3*tau_A^4 - L_A^2*T^2*tau_A^2 - L_A^2*T*tau_A^3 - L_A^2*cos(2*w*T)*tau_A^4/2 - L_A^2*sin(2*w*T)*tau_A^5*w/2 + L_A^2*tau_A^4/2 + L_A*T^3*tau_A/3 + L_A*T^2*tau_A^2 + L_A*T*tau_A^3/2 - L_A*sin(2*w*T)*tau_A^5*w/4 - T*tau_A/(2*w^2) + sin(2*w*T)*tau_A^3/(4*w) + sin(2*w*T)*tau_A/(4*w^3)",
    ],
];

/// D_pq/σ², the same with cos ωt sin ωs.
const COS_SIN: [[&str; 2]; 2] = [
    [
        "E_A*L_A*sin(w*T)*tau_A^2 + L_A*cos(2*w*T)*tau_A^3*w/2 - L_A*sin(2*w*T)*tau_A^2/2 - L_A*tau_A^3*w/2 - cos(2*w*T)*tau_A/(2*w) + tau_A/(2*w)",
        "-4*E_A*L_A^3*cos(w*T)*tau_A^4*w - 4*E_A*L_A^3*sin(w*T)*tau_A^3 - E_A*L_A^2*T*cos(w*T)*tau_A^3*w - E_A*L_A^2*T*sin(w*T)*tau_A^2 + 3*E_A*L_A^2*sin(w*T)*tau_A^3 + E_A*L_A*T*sin(w*T)*tau_A^2 + 4*L_A^3*tau_A^4*w - L_A^2*T*tau_A^3*w + L_A^2*cos(2*w*T)*tau_A^4*w/2 - L_A^2*sin(2*w*T)*tau_A^3/2 - L_A^2*tau_A^4*w/2 - L_A*T*tau_A^3*w/2 + L_A*sin(2*w*T)*tau_A^3/4 + T*tau_A/(2*w) - sin(2*w*T)*tau_A/(4*w^2)",
    ],
    [
        "4*E_A*L_A^3*cos(w*T)*tau_A^4*w + 4*E_A*L_A^3*sin(w*T)*tau_A^3 + E_A*L_A^2*T*cos(w*T)*tau_A^3*w + E_A*L_A^2*T*sin(w*T)*tau_A^2 - 2*E_A*L_A^2*cos(w*T)*tau_A^4*w - 3*E_A*L_A^2*sin(w*T)*tau_A^3 - 4*L_A^3*tau_A^4*w + L_A^2*T*tau_A^3*w + L_A^2*cos(2*w*T)*tau_A^4*w/2 - L_A^2*sin(2*w*T)*tau_A^3/2 + 3*L_A^2*tau_A^4*w/2 - L_A*T*tau_A^3*w/2 + L_A*sin(2*w*T)*tau_A^3/4 + T*tau_A/(2*w) - sin(2*w*T)*tau_A/(4*w^2)",
        "-E_A*L_A^2*T*cos(w*T)*tau_A^4*w - E_A*L_A^2*T*sin(w*T)*tau_A^3 - E_A*L_A^2*sin(w*T)*tau_A^4 + L_A^2*T*tau_A^4*w - L_A^2*cos(2*w*T)*tau_A^5*w/2 + L_A^2*sin(2*w*T)*tau_A^4/2 + L_A^2*tau_A^5*w/2 - L_A*T^2*tau_A^3*w/2 - L_A*cos(2*w*T)*tau_A^5*w/4 + L_A*tau_A^5*w/4 + T^2*tau_A/(2*w) + cos(2*w*T)*tau_A^3/(4*w) + cos(2*w*T)*tau_A/(4*w^3) - tau_A^3/(4*w) - tau_A/(4*w^3)",
    ],
];

/// The static Gauss–Markov covariance (C = I): diagonal in the axes.
pub(crate) fn gauss_markov_static() -> SMatrix<Expr, 6, 6> {
    assemble(|p, q, i, j| {
        if i != j {
            return Expr::zero();
        }
        per_axis(STATIC[p][q], Axis::ALL[i])
    })
}

/// The Gauss–Markov covariance under C(t) = R_y(ωt), in the canonical form.
pub(crate) fn gauss_markov_rotating() -> SMatrix<Expr, 6, 6> {
    let form = |table: &[[&str; 2]; 2], p: usize, q: usize, a: Axis| per_axis(table[p][q], a);
    let (x, z) = (Axis::X, Axis::Z);
    assemble(|p, q, i, j| {
        let e = match (i, j) {
            (0, 0) => &form(&COS_COS, p, q, x) + &form(&SIN_SIN, p, q, z),
            (2, 2) => &form(&SIN_SIN, p, q, x) + &form(&COS_COS, p, q, z),
            (0, 2) => &form(&COS_SIN, p, q, x) - &form(&COS_SIN, q, p, z),
            (2, 0) => &form(&COS_SIN, q, p, x) - &form(&COS_SIN, p, q, z),
            (1, 1) => per_axis(STATIC[p][q], Axis::Y),
            _ => Expr::zero(),
        };
        lorentz_reduced(&e)
    })
}

/// `e` in the canonical form of the Lorentz symbols: L_k·(1 + ω²τ_k²) = 1
/// applied until no term holding L_k has ω to a power other than 0 or 1:
/// ω^m τ^n L^j = ω^(m−2) τ^(n−2) (L^(j−1) − L^j) for m ≥ 2, and
/// ω^m L^j = ω^m L^(j−1) − ω^(m+2) τ² L^j for m < 0. Each step
/// moves m towards {0, 1}, so it ends. An expression without L is returned
/// as it is. A term holding the L of two axes is left as it is (no form of
/// rotmod has one; its canonical form would need a choice of axis).
pub(crate) fn lorentz_reduced(e: &Expr) -> Expr {
    let mut current = e.clone();
    loop {
        let mut changed = false;
        let next = current.map_terms(|m, c| {
            let term = Expr::term(c.clone(), m.clone());
            let lorentz: Vec<Axis> = Axis::ALL
                .into_iter()
                .filter(|a| m.power(&NoiseParameter::Lorentz.var(*a)) > 0)
                .collect();
            let [a] = lorentz[..] else {
                return term;
            };
            let rate = m.power(&Var::Rate);
            if rate == 0 || rate == 1 {
                return term;
            }
            changed = true;
            let l = NoiseParameter::Lorentz.var(a);
            let tau = NoiseParameter::CorrelationTime.var(a);
            let j = m.power(&l);
            let n = m.power(&tau);
            let with = |rate: i32, tau_power: i32, l_power: i32| {
                Expr::term(
                    c.clone(),
                    m.clone()
                        .with_power(Var::Rate, rate)
                        .with_power(tau.clone(), tau_power)
                        .with_power(l.clone(), l_power),
                )
            };
            if rate >= 2 {
                &with(rate - 2, n - 2, j - 1) - &with(rate - 2, n - 2, j)
            } else {
                &with(rate, n, j - 1) - &with(rate + 2, n + 2, j)
            }
        });
        if !changed {
            return next;
        }
        current = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(s: &str) -> Expr {
        s.parse().unwrap()
    }

    #[test]
    fn the_reduction_is_canonical() {
        // w^2*tau^2*L = 1 - L, and 1/w = w*tau^2*L + L/w... reduced back.
        let cases = [
            ("w^2*tau_x^2*L_x", "1 - L_x"),
            ("L_x + w^2*tau_x^2*L_x", "1"),
            ("w^3*tau_x^2*L_x^2", "w*L_x - w*L_x^2"),
            ("w^-1*L_x", "w^-1 - w*tau_x^2*L_x"),
            ("T*w^-1 - T*w*tau_x^2*L_x", "T*w^-1 - T*w*tau_x^2*L_x"),
            ("L_x*L_z*w^2", "L_x*L_z*w^2"),
            ("w^2*T", "w^2*T"),
        ];
        for (input, reduced) in cases {
            assert_eq!(lorentz_reduced(&e(input)), e(reduced), "{input}");
        }
    }

    #[test]
    fn every_entry_is_canonical_and_symmetric() {
        let m = gauss_markov_rotating();
        for i in 0..6 {
            for j in 0..6 {
                assert_eq!(lorentz_reduced(&m[(i, j)]), m[(i, j)], "{i} {j}");
                assert_eq!(m[(i, j)], m[(j, i)], "{i} {j}");
            }
        }
    }
}
