//! The navigation's numbers: F of dx/dt = F·x + u read from the model's
//! description ([`NAVIGATION_SYSTEM`] and [`NAVIGATION_LOOP`], each gain
//! mapped to its 3×3 block), and the error sources of a scenario as the
//! matrices each family's layout makes of them.
//!
//! ```
//! use nalgebra::Vector3;
//! use rotmod::model::navigation::Navigation;
//! use rotmod::numeric::navigation::system::state_matrix;
//! let f = state_matrix::<f64>(&Navigation::default(), &Vector3::new(0.0, 9.8, 0.0));
//! // δg: dδV_x/dt = −ω_s²·δS_x, the loop closed by default.
//! assert!((f[(3, 6)] + 9.80665 / 6_371_000.0).abs() < 1e-20);
//! ```

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::model::navigation::{
    HELD_VERTICAL, LoopGain, NAVIGATION_LOOP, NAVIGATION_SYSTEM, Navigation, Vertical,
};
use crate::model::propagation::{ErrorState, Gain};
use crate::model::scenario::Scenario;
use crate::model::sources::{FAMILIES, Layout, SensedQuantity};
use crate::numeric::real::scalar::Number;

/// 9×9 over (ψ, δV, δS).
pub type Matrix9<R> = SMatrix<R, 9, 9>;

/// cos and sin of `degrees`, exact at multiples of 90°.
pub fn cos_sin_degrees<R: Number>(degrees: f64) -> (R, R) {
    let reduced = degrees % 360.0;
    let (o, l) = (R::zero(), R::one());
    if reduced % 90.0 == 0.0 {
        match ((reduced / 90.0) as i64).rem_euclid(4) {
            0 => (l, o),
            1 => (o, l),
            2 => (-l, o),
            _ => (o, -l),
        }
    } else {
        (R::from_f64(reduced) * R::tau() / R::from_f64(360.0)).cos_sin()
    }
}

/// Ω_P = Ω·(cos L, sin L, 0), rad/s; zero without a latitude.
pub fn earth_rate_vector<R: Number>(nav: &Navigation) -> Vector3<R> {
    match nav.latitude {
        None => Vector3::zeros(),
        Some(l) => {
            let (c, s) = cos_sin_degrees::<R>(l);
            Vector3::new(c, s, R::zero()) * R::from_f64(nav.earth_rate)
        }
    }
}

/// [v×].
pub fn cross<R: Number>(v: &Vector3<R>) -> Matrix3<R> {
    let o = R::zero();
    Matrix3::new(o, -v[2], v[1], v[2], o, -v[0], -v[1], v[0], o)
}

/// The first of a state's three rows in x.
fn offset(state: ErrorState) -> usize {
    3 * NAVIGATION_SYSTEM.index(state)
}

/// Where the held vertical's components sit in x (none for an open one).
pub fn held_rows(nav: &Navigation) -> Vec<usize> {
    match nav.vertical {
        Vertical::Open => Vec::new(),
        Vertical::Held => HELD_VERTICAL
            .iter()
            .map(|&(state, axis)| offset(state) + axis)
            .collect(),
    }
}

/// F for the specific force `specific_force` (A_P): every coupling of the
/// description as its block, the held vertical's rows removed.
pub fn state_matrix<R: Number>(nav: &Navigation, specific_force: &Vector3<R>) -> Matrix9<R> {
    let omega = cross(&earth_rate_vector::<R>(nav));
    let schuler = if nav.schuler {
        R::from_f64(nav.gravity) / R::from_f64(nav.earth_radius)
    } else {
        R::zero()
    };
    let block = |gain: Gain| match gain {
        Gain::Identity => Matrix3::identity(),
        // y × A_P = −[A_P×]·y.
        Gain::CrossAcceleration => -cross(specific_force),
    };
    let loop_block = |gain: LoopGain| match gain {
        LoopGain::EarthRate => -omega,
        LoopGain::Coriolis => -(omega * R::from_f64(2.0)),
        LoopGain::Schuler => Matrix3::from_diagonal(&Vector3::new(-schuler, R::zero(), -schuler)),
    };
    let mut f = Matrix9::<R>::zeros();
    let mut place = |to: ErrorState, from: ErrorState, m: Matrix3<R>| {
        let (i, j) = (offset(to), offset(from));
        for r in 0..3 {
            for c in 0..3 {
                f[(i + r, j + c)] += m[(r, c)];
            }
        }
    };
    for t in NAVIGATION_SYSTEM.couplings {
        place(t.to, t.from, block(t.gain));
    }
    for t in NAVIGATION_LOOP {
        place(t.to, t.from, loop_block(t.gain));
    }
    for row in held_rows(nav) {
        for j in 0..9 {
            f[(row, j)] = R::zero();
        }
    }
    f
}

/// A sensor's errors as matrices: `gain` (scale and non-orthogonality,
/// term_i = Σ_j gain_ij·q_j) and `bias` (term_i = bias_i).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorErrors<R> {
    /// K1 + K2 (or G1 + G2).
    pub gain: Matrix3<R>,
    /// K0 (or G0).
    pub bias: Vector3<R>,
}

/// The scenario's errors of the sensors of `quantity`, by each family's
/// declared layout.
pub fn sensor_errors<R: Number>(scenario: &Scenario, quantity: SensedQuantity) -> SensorErrors<R> {
    let mut out = SensorErrors {
        gain: Matrix3::zeros(),
        bias: Vector3::zeros(),
    };
    for family in FAMILIES.iter().filter(|f| f.corrupts == quantity) {
        let m = scenario.error(family.source);
        for i in 0..3 {
            for j in 0..3 {
                let v = R::from_f64(m[(i, j)]);
                match family.layout {
                    Layout::Added if i == j => out.bias[i] += v,
                    Layout::Diagonal if i == j => out.gain[(i, i)] += v,
                    Layout::OffDiagonal if i != j => out.gain[(i, j)] += v,
                    _ => {}
                }
            }
        }
    }
    out
}
