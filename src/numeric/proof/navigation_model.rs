//! Issue 19's navigation loop for the numeric proof: the settings of a
//! `[navigation]` table and the linear error equations of ψ, δV, δS as
//! plain numbers (no `Expr`, no `Signal`), the gyros on the block.
//!
//! P is the local-level frame (x north, y up, z east), the vehicle at rest,
//! Ω_P = Ω·(cos L, sin L, 0) (0 without a latitude), ω_s² = g/R:
//!
//! - dψ/dt = −Ω_P × ψ + C(t)ᵀ·Δω_O, Δω_O = (G1 + G2)(C·Ω_P + ω_rel) + G0;
//! - dδV/dt = C(t)ᵀ(K1 + K2)C(t)·A_P + C(t)ᵀK0 + ψ × A_P − 2Ω_P × δV + δg,
//!   δg = −ω_s²·(δS_x, 0, δS_z) with the Schuler loop, 0 without;
//! - dδS/dt = δV; a held vertical keeps δV_y = δS_y = 0 (their rows are
//!   zero), an open one integrates δV_y freely.
//!
//! The state is x = (ψ, δV, δS) ∈ R⁹ and dx/dt = F·x + u(t):
//! [`NavigationSettings::state_matrix`] is F (constant: the vehicle is at
//! rest), [`NavigationSettings::forcing`] is u at one instant.
//!
//! ```
//! use rotmod::numeric::proof::navigation_model::NavigationSettings;
//! let s = NavigationSettings { latitude: Some(50.45), ..NavigationSettings::default() };
//! s.check().unwrap();
//! let w = s.schuler_frequency();
//! assert!((std::f64::consts::TAU / w / 60.0 - 84.4).abs() < 0.05); // the 84.4-min period
//! ```

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::numeric::proof::gyro_rate::GyroErrors;
use crate::numeric::proof::orientation::cos_sin_degrees;
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::sources::block_error_numeric;
use crate::numeric::real::scalar::Number;

/// The error state (ψ, δV, δS), 9 numbers.
pub type NavigationState<R> = SVector<R, 9>;

/// Where δV_y sits in the state (δS_y is three further).
const VERTICAL_VELOCITY: usize = 4;
const VERTICAL_POSITION: usize = 7;

/// The vertical channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vertical {
    /// Aided: δV_y = δS_y = 0.
    Held,
    /// Free: δV_y integrates its forcing and feeds −2Ω_P × δV.
    Open,
}

/// A `[navigation]` table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigationSettings {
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

impl Default for NavigationSettings {
    /// The issue's defaults: vertical held, Ω = 7.292115e-5 rad/s,
    /// R = 6 371 000 m, g = 9.80665 m/s², no latitude. The issue gives no
    /// default for `schuler`; this one has the loop closed.
    fn default() -> NavigationSettings {
        NavigationSettings {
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

impl NavigationSettings {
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

    /// (cos L, sin L), exact at multiples of 90°; L = 0 without a latitude
    /// (where only the geometry of δθ needs it, see
    /// [`NavigationSettings::frame_rotation`]).
    pub fn latitude_cos_sin<R: Number>(&self) -> (R, R) {
        cos_sin_degrees(self.latitude.unwrap_or(0.0))
    }

    /// Ω_P = Ω·(cos L, sin L, 0) in P, rad/s; 0 without a latitude.
    pub fn earth_rate_vector<R: Number>(&self) -> Vector3<R> {
        match self.latitude {
            None => Vector3::zeros(),
            Some(_) => {
                let (c, s) = self.latitude_cos_sin::<R>();
                Vector3::new(c, s, R::zero()) * R::from_f64(self.earth_rate)
            }
        }
    }

    /// δθ = (δS_z/R, δS_z·tan L/R, −δS_x/R): the rotation of the computed
    /// local-level frame from the true one for a position error δS. At
    /// |L| = 90° tan L is infinite and so is δθ_y; without a latitude
    /// tan L is taken as 0 (the issue does not say).
    pub fn frame_rotation<R: Number>(&self, position: &Vector3<R>) -> Vector3<R> {
        let radius = R::from_f64(self.earth_radius);
        let (c, s) = self.latitude_cos_sin::<R>();
        Vector3::new(
            position[2] / radius,
            position[2] * s / (c * radius),
            -(position[0] / radius),
        )
    }

    /// F of dx/dt = F·x + u for the specific force `specific_force` (A_P).
    pub fn state_matrix<R: Number>(&self, specific_force: &Vector3<R>) -> SMatrix<R, 9, 9> {
        let omega = cross_matrix(&self.earth_rate_vector::<R>());
        let force = cross_matrix(specific_force);
        let two = R::from_f64(2.0);
        let schuler = if self.schuler {
            R::from_f64(self.gravity) / R::from_f64(self.earth_radius)
        } else {
            R::zero()
        };
        let mut f = SMatrix::<R, 9, 9>::zeros();
        for i in 0..3 {
            for j in 0..3 {
                f[(i, j)] = -omega[(i, j)];
                // ψ × A_P = −[A_P×]·ψ.
                f[(3 + i, j)] = -force[(i, j)];
                f[(3 + i, 3 + j)] = -(two * omega[(i, j)]);
            }
            f[(6 + i, 3 + i)] = R::one();
        }
        f[(3, 6)] = -schuler;
        f[(5, 8)] = -schuler;
        if self.vertical == Vertical::Held {
            for j in 0..9 {
                f[(VERTICAL_VELOCITY, j)] = R::zero();
                f[(VERTICAL_POSITION, j)] = R::zero();
            }
        }
        f
    }

    /// u at one instant: C(t)ᵀ·Δω_O and C(t)ᵀ·ΔA_B(C·A_P), for the block's
    /// orientation `orientation` = C(t) and its rate `relative_rate` =
    /// ω_rel (block coordinates).
    pub fn forcing<R: Number>(
        &self,
        accel: &Parameters<R>,
        gyro: &GyroErrors<R>,
        orientation: &Matrix3<R>,
        relative_rate: &Vector3<R>,
    ) -> NavigationState<R> {
        let back = orientation.transpose();
        let sensed_rate = orientation * self.earth_rate_vector::<R>() + relative_rate;
        let attitude = back * gyro.rate_error(&sensed_rate);
        let force = orientation * Vector3::from(accel.acceleration);
        let velocity = back * block_error_numeric(accel, &force);
        let mut u = NavigationState::zeros();
        for i in 0..3 {
            u[i] = attitude[i];
            u[3 + i] = velocity[i];
        }
        if self.vertical == Vertical::Held {
            u[VERTICAL_VELOCITY] = R::zero();
        }
        u
    }
}

/// [v×], the cross-product matrix.
pub fn cross_matrix<R: Number>(v: &Vector3<R>) -> Matrix3<R> {
    let o = R::zero();
    Matrix3::new(o, -v[2], v[1], v[2], o, -v[0], -v[1], v[0], o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_matrix_has_the_issues_terms() {
        // Each entry read off the issue's equations by hand, at L = 30°
        // (cos = √3/2, sin = 1/2), Ω = 1, g/R = 4, A_P = (0, 10, 0):
        // entries are a few products of f64s, so 1e-15.
        let s = NavigationSettings {
            latitude: Some(30.0),
            vertical: Vertical::Open,
            earth_rate: 1.0,
            earth_radius: 1.0,
            gravity: 4.0,
            schuler: true,
        };
        let f = s.state_matrix(&Vector3::new(0.0, 10.0, 0.0));
        let (c, sn) = (3f64.sqrt() / 2.0, 0.5);
        // dψ_x/dt = −(Ω_y ψ_z − Ω_z ψ_y) = −sin L·ψ_z.
        assert!((f[(0, 2)] + sn).abs() < 1e-15);
        // dψ_z/dt = −(Ω_x ψ_y − Ω_y ψ_x) = −cos L·ψ_y + sin L·ψ_x.
        assert!((f[(2, 1)] + c).abs() < 1e-15 && (f[(2, 0)] - sn).abs() < 1e-15);
        // (ψ × A_P)_x = ψ_y A_z − ψ_z A_y = −10 ψ_z; _z = ψ_x A_y = 10 ψ_x.
        assert_eq!((f[(3, 2)], f[(5, 0)], f[(4, 0)]), (-10.0, 10.0, 0.0));
        // −2(Ω × δV)_z = −2(Ω_x δV_y − Ω_y δV_x): the open vertical's feed.
        assert!((f[(5, 4)] + 2.0 * c).abs() < 1e-15 && (f[(5, 3)] - 2.0 * sn).abs() < 1e-15);
        // δg and dδS/dt = δV.
        assert_eq!((f[(3, 6)], f[(5, 8)], f[(4, 7)]), (-4.0, -4.0, 0.0));
        assert_eq!((f[(6, 3)], f[(7, 4)], f[(8, 5)]), (1.0, 1.0, 1.0));
        // Held: the vertical rows take no part.
        let held = NavigationSettings {
            vertical: Vertical::Held,
            ..s
        }
        .state_matrix(&Vector3::new(0.0, 10.0, 0.0));
        assert!((0..9).all(|j| held[(4, j)] == 0.0 && held[(7, j)] == 0.0));
    }

    #[test]
    fn bad_settings_name_their_key() {
        let bad = NavigationSettings {
            latitude: Some(90.5),
            ..NavigationSettings::default()
        };
        assert_eq!(
            bad.check().unwrap_err().to_string(),
            "navigation.latitude = 90.5: must be a finite number of degrees in [-90, 90]"
        );
        let bad = NavigationSettings {
            earth_radius: 0.0,
            ..NavigationSettings::default()
        };
        assert_eq!(
            bad.check().unwrap_err().to_string(),
            "navigation.earth_radius = 0: must be a positive finite number"
        );
        assert!(NavigationSettings::default().check().is_ok());
    }
}
