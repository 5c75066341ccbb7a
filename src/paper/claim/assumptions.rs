//! The conditions a claim is stated under: `whole` or `any` periods,
//! `exact` or `first-order` in Δφ, the `paper` or `complete` model, and
//! `ideal` (α_ij = 0, Δφ = 0), `isotropic` (the same noise on every axis).
//!
//! ```
//! use rotmod::paper::claim::assumptions::Assumptions;
//! let a: Assumptions = "whole, first-order".parse().unwrap();
//! assert_eq!(a.to_string(), "whole periods, first order in dphi, paper's model (17)");
//! ```

use std::fmt;
use std::str::FromStr;

use crate::model::frames::{AngleTreatment, Model, Periods};
use crate::paper::claim::error::ClaimError;

/// The conditions under which a claim is stated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assumptions {
    /// Whole periods or any T.
    pub periods: Periods,
    /// Exact or first order in Δφ.
    pub angle: AngleTreatment,
    /// The paper's model (17) or the complete one.
    pub model: Model,
    /// α_ij = 0 and Δφ = 0 (the paper's (25)-(26)).
    pub ideal: bool,
    /// `isotropic`: the noise is the same on every axis, so the derived
    /// value has each y and z noise symbol replaced by its x one (`N_z` →
    /// `N_x`); the claim writes the x symbols.
    pub isotropic: bool,
}

impl Default for Assumptions {
    /// Any T, exact in Δφ, the paper's model, no ideal case.
    fn default() -> Assumptions {
        Assumptions {
            periods: Periods::Any,
            angle: AngleTreatment::Exact,
            model: Model::Paper,
            ideal: false,
            isotropic: false,
        }
    }
}

impl FromStr for Assumptions {
    type Err = ClaimError;

    fn from_str(s: &str) -> Result<Assumptions, ClaimError> {
        let mut a = Assumptions::default();
        for word in s.split(',').map(str::trim).filter(|w| !w.is_empty()) {
            match word {
                "whole" => a.periods = Periods::Whole,
                "any" => a.periods = Periods::Any,
                "exact" => a.angle = AngleTreatment::Exact,
                "first-order" => a.angle = AngleTreatment::FirstOrder,
                "paper" => a.model = Model::Paper,
                "complete" => a.model = Model::Complete,
                "ideal" => a.ideal = true,
                "isotropic" => a.isotropic = true,
                other => return Err(ClaimError::Assumption(other.to_string())),
            }
        }
        Ok(a)
    }
}

impl fmt::Display for Assumptions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut words = vec![
            match self.periods {
                Periods::Whole => "whole periods",
                Periods::Any => "any T",
            },
            match self.angle {
                AngleTreatment::Exact => "exact in dphi",
                AngleTreatment::FirstOrder => "first order in dphi",
            },
            match self.model {
                Model::Paper => "paper's model (17)",
                Model::Complete => "complete model",
            },
        ];
        if self.ideal {
            words.push("alpha = 0, dphi = 0");
        }
        if self.isotropic {
            words.push("the same noise on every axis");
        }
        f.write_str(&words.join(", "))
    }
}
