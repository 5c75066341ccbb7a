//! ψ(T), δV(T), δS(T) per accelerometer and gyro parameter under the
//! Schuler loop without the Earth rate, the vertical held, the gyros on the
//! block (issue 19's `rotmod derive --navigation`): the horizontal
//! channels are [`driven_oscillator`]s forced by the open loop's δV̇, the
//! vertical's rows are zero, ψ is the gyro channel's (the loop has no ψ
//! term without Ω).
//!
//! The forcing is read from the two channels as they are written once:
//! ΔA_P = Cᵀ·ΔA_B(C·A_P) ([`resolved_acceleration_error`] with the
//! resolution Cᵀ: no angle sensor, Δφ = 0) and ψ × A_P of
//! [`GyroDerivation`] (mount "block").
//!
//! ```
//! use rotmod::model::navigation_forms::navigation_forms;
//! use rotmod::algebra::expr::Expr;
//! let forms = navigation_forms(true).unwrap();
//! let (_, [psi, _, position]) = forms.iter().find(|(v, _)| v.to_string() == "D0x").unwrap();
//! assert!(psi[0].is_empty());
//! // The block's x bias turns at ω: the forced cos ωT and the free cos ω_sT
//! // (per unit of D0x).
//! let by_hand: Expr = "Q_1*(cos(w_s*T) - cos(w*T))".parse().unwrap();
//! assert_eq!(position[0], by_hand);
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;
use crate::model::frames::{
    Convention, Model, Periods, instrument_to_platform, resolved_acceleration_error,
};
use crate::model::gyro::{GyroDerivation, Mount};
use crate::model::propagation::{Gain, signal_gain};
use crate::model::schuler::{SchulerError, driven_oscillator};
use crate::model::signal::Signal;
use crate::model::sources::Source;

/// The forms of one parameter: ψ(T), δV(T), δS(T), each per axis of P.
pub type ParameterForms = (Var, [Vector3<Expr>; 3]);

/// Per parameter (the accelerometers' then the gyros', in the registry's
/// order), ψ, δV and δS at T: under continuous rotation (12) when
/// `rotating`, else on a static block (C = I, the exact forms of ω = 0,
/// nothing divided by ω).
///
/// An error only if a forcing had a harmonic past the declared resonance
/// factors, which (12)'s at most quadratic drives cannot give.
pub fn navigation_forms(rotating: bool) -> Result<Vec<ParameterForms>, SchulerError> {
    let orientation = if rotating {
        instrument_to_platform(Convention::default())
    } else {
        Matrix3::from_fn(|i, j| Signal::constant(if i == j { Expr::one() } else { Expr::zero() }))
    };
    let acceleration = resolved_acceleration_error(
        &orientation,
        &orientation.transpose(),
        &Source::ALL,
        Model::Paper,
    );
    let gyro = if rotating {
        GyroDerivation::continuous(Mount::Block, Periods::Any)
    } else {
        GyroDerivation::static_platform(Mount::Block)
    };
    let misresolution = signal_gain(Gain::CrossAcceleration, &gyro.attitude);
    let attitude = gyro.attitude_at_end();
    let mut out = Vec::new();
    for (sources, forcing) in [
        (&Source::ALL[..], &acceleration),
        (&Source::GYROSCOPES[..], &misresolution),
    ] {
        for v in sources.iter().flat_map(|s| s.symbols()) {
            let psi = attitude.map(|x| x.coefficient(&v, 1));
            let (mut velocity, mut position) = (Vector3::zeros(), Vector3::zeros());
            // x and z: the loop's channels; y: the held vertical, 0.
            for i in [0, 2] {
                let f = forcing[i].map_coefficients(|c| c.coefficient(&v, 1));
                (velocity[i], position[i]) = driven_oscillator(&f)?;
            }
            out.push((v, [psi, velocity, position]));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_static_bias_swings_and_a_static_gyro_bias_tilts() {
        let forms = navigation_forms(false).unwrap();
        let of = |name: &str| {
            forms
                .iter()
                .find(|(v, _)| v.to_string() == name)
                .unwrap()
                .1
                .clone()
        };
        let e = |s: &str| s.parse::<Expr>().unwrap();
        let [_, v, s] = of("D0z");
        // Per parameter: the coefficient of D0z.
        assert_eq!(v[2], e("sin(w_s*T)/w_s"));
        assert_eq!(s[2], e("(1 - cos(w_s*T))/w_s^2"));
        assert!(v[0].is_empty() && s[1].is_empty());
        // ψ_z = G0z·T tilts the level: ψ × A_P = (−G0z·a_y·t, …, …) on x.
        let [psi, _, s] = of("G0z");
        assert_eq!(psi[2], e("T"));
        assert_eq!(s[0], e("-a_y*(T/w_s^2 - sin(w_s*T)/w_s^3)"));
    }

    #[test]
    fn every_parameter_has_its_forms() {
        let forms = navigation_forms(true).unwrap();
        let count: usize = Source::ALL
            .iter()
            .chain(&Source::GYROSCOPES)
            .map(|s| s.symbols().len())
            .sum();
        assert_eq!(forms.len(), count);
        assert!(
            forms
                .iter()
                .all(|(_, [_, v, s])| v[1].is_empty() && s[1].is_empty())
        );
    }
}
