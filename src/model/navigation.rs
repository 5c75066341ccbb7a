//! The navigation loop of issue 19 as a change to the error-state system
//! ([`ErrorStateSystem`]): the gyro system's states (ψ, δV, δS) and terms,
//! plus the couplings a navigating INS adds, and the settings of a
//! `[navigation]` table that give them their numbers.
//!
//! P is the local-level frame (x north, y up, z east), the vehicle at rest,
//! Ω_P = Ω·(cos L, sin L, 0) (zero without a latitude), ω_s² = g/R:
//!
//! $$\dot\psi = -\Omega_P\times\psi + C^\mathsf{T}\Delta\omega_O,\quad
//! \dot{\delta V} = \Delta A_P + \psi\times A_P - 2\,\Omega_P\times\delta V + \delta g,\quad
//! \dot{\delta S} = \delta V,$$
//!
//! δg = −ω_s²·(δS_x, 0, δS_z) with the loop closed. The three loop terms
//! are [`NAVIGATION_LOOP`]; a held vertical removes the y rows of δV and δS
//! ([`HELD_VERTICAL`]). Each solver maps a [`LoopGain`] to its own numbers.
//!
//! ```
//! use rotmod::model::navigation::{Navigation, NAVIGATION_LOOP, LoopGain};
//! let nav = Navigation { latitude: Some(50.45), ..Navigation::default() };
//! nav.check().unwrap();
//! assert_eq!(NAVIGATION_LOOP.len(), 3);
//! assert!(NAVIGATION_LOOP.iter().any(|t| t.gain == LoopGain::Schuler));
//! // ω_s = √(g/R): the Schuler period of 84.4 minutes.
//! assert!((std::f64::consts::TAU / nav.schuler_frequency() / 60.0 - 84.4).abs() < 0.05);
//! ```

use crate::model::propagation::{ErrorState, ErrorStateSystem, Term};

/// The block of F a navigation coupling carries, y ↦ gain·y.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LoopGain {
    /// y ↦ −Ω_P × y: the computed frame turns with the Earth (ψ).
    EarthRate,
    /// y ↦ −2Ω_P × y: the Coriolis term of a velocity error (δV).
    Coriolis,
    /// y ↦ −ω_s²·(y_x, 0, y_z): gravity computed at the wrong position
    /// (δg of δS); zero with `schuler = false`.
    Schuler,
}

/// The loop's couplings, added to [`ErrorStateSystem::GYROSCOPES`]'s.
pub const NAVIGATION_LOOP: &[Term<ErrorState, LoopGain>] = &[
    Term {
        to: ErrorState::Attitude,
        from: ErrorState::Attitude,
        gain: LoopGain::EarthRate,
    },
    Term {
        to: ErrorState::Velocity,
        from: ErrorState::Velocity,
        gain: LoopGain::Coriolis,
    },
    Term {
        to: ErrorState::Velocity,
        from: ErrorState::Position,
        gain: LoopGain::Schuler,
    },
];

/// The components a held (aided) vertical keeps at zero: their rows take
/// no input and no coupling, so they stay at their start, 0.
pub const HELD_VERTICAL: &[(ErrorState, usize)] =
    &[(ErrorState::Velocity, 1), (ErrorState::Position, 1)];

/// The system the navigation's solver reads: the gyro channel's states,
/// inputs and couplings; the loop's terms are [`NAVIGATION_LOOP`].
pub const NAVIGATION_SYSTEM: ErrorStateSystem = ErrorStateSystem::GYROSCOPES;

/// The vertical channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vertical {
    /// Aided: δV_y = δS_y = 0.
    Held,
    /// Free: δV_y integrates its forcing and feeds −2Ω_P × δV.
    Open,
}

impl Vertical {
    /// Its name in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Vertical::Held => "held",
            Vertical::Open => "open",
        }
    }
}

/// The settings of a `[navigation]` table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Navigation {
    /// Gravity feedback on the horizontal position error.
    pub schuler: bool,
    /// Latitude L, degrees; `None`: no Earth rate.
    pub latitude: Option<f64>,
    /// The vertical channel.
    pub vertical: Vertical,
    /// Ω, rad/s.
    pub earth_rate: f64,
    /// R, m.
    pub earth_radius: f64,
    /// g, m/s².
    pub gravity: f64,
}

impl Default for Navigation {
    /// The issue's defaults: vertical held, Ω = 7.292115e-5 rad/s,
    /// R = 6 371 000 m, g = 9.80665 m/s², no latitude; and the loop closed,
    /// which the issue leaves open: a table that asks for navigation asks
    /// for the navigating INS, whose gravity is computed where it thinks it
    /// is (docs/navigation-notes.md).
    fn default() -> Navigation {
        Navigation {
            schuler: true,
            latitude: None,
            vertical: Vertical::Held,
            earth_rate: 7.292115e-5,
            earth_radius: 6_371_000.0,
            gravity: 9.80665,
        }
    }
}

/// A `[navigation]` value out of its range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NavigationError {
    /// |latitude| > 90° or not finite.
    #[error("navigation.latitude = {value}: must be a finite number of degrees in [-90, 90]")]
    Latitude {
        /// The latitude given, degrees.
        value: f64,
    },
    /// A radius, gravity or Earth rate that is not positive and finite.
    #[error("navigation.{key} = {value}: must be a positive finite number")]
    NotPositive {
        /// `earth_rate`, `earth_radius` or `gravity`.
        key: &'static str,
        /// The value given.
        value: f64,
    },
}

impl Navigation {
    /// An error naming the first key out of its range.
    pub fn check(&self) -> Result<(), NavigationError> {
        if let Some(l) = self.latitude
            && !(l.is_finite() && l.abs() <= 90.0)
        {
            return Err(NavigationError::Latitude { value: l });
        }
        for (key, value) in [
            ("earth_rate", self.earth_rate),
            ("earth_radius", self.earth_radius),
            ("gravity", self.gravity),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(NavigationError::NotPositive { key, value });
            }
        }
        Ok(())
    }

    /// ω_s = √(g/R), rad/s (whether or not the loop is closed).
    pub fn schuler_frequency(&self) -> f64 {
        (self.gravity / self.earth_radius).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_loop_closes_the_system() {
        // The gyro system alone is nilpotent; with a loop term it is not,
        // which is why the loop's terms have a gain no nilpotent solver
        // reads. The loop's own terms, followed from each state: ψ → ψ,
        // δV → δV, δS → δV.
        assert!(NAVIGATION_SYSTEM.integration_order().is_some());
        let from: Vec<_> = NAVIGATION_LOOP.iter().map(|t| (t.from, t.to)).collect();
        assert_eq!(
            from,
            vec![
                (ErrorState::Attitude, ErrorState::Attitude),
                (ErrorState::Velocity, ErrorState::Velocity),
                (ErrorState::Position, ErrorState::Velocity),
            ]
        );
    }

    #[test]
    fn bad_settings_name_their_key() {
        let bad = Navigation {
            latitude: Some(-90.5),
            ..Navigation::default()
        };
        assert_eq!(
            bad.check().unwrap_err().to_string(),
            "navigation.latitude = -90.5: must be a finite number of degrees in [-90, 90]"
        );
        let bad = Navigation {
            gravity: f64::INFINITY,
            ..Navigation::default()
        };
        assert_eq!(
            bad.check().unwrap_err().to_string(),
            "navigation.gravity = inf: must be a positive finite number"
        );
        assert!(Navigation::default().check().is_ok());
    }
}
