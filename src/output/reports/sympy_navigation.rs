//! The Schuler loop's data for the SymPy export (issue 19): every
//! per-parameter form of ψ, δV, δS that `rotmod derive --navigation`
//! prints, under continuous rotation and on the static block.
//! `check_sympy.py` builds the forcing on its own (ΔA_P and ψ × A_P from
//! its model) and checks each form by substitution into the oscillator:
//! δS̈ + ω_s²δS = f, δṠ = δV, δS(0) = δV(0) = 0, with
//! Q_m = 1/(m²ω² − ω_s²), and ψ against its own.

use nalgebra::Vector3;
use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::model::navigation_forms::{ParameterForms, navigation_forms};

/// `DATA["navigation"]`.
#[derive(Serialize)]
pub struct NavigationData {
    continuous: Vec<ParameterData>,
    #[serde(rename = "static")]
    still: Vec<ParameterData>,
}

/// One parameter's forms, in the claim syntax.
#[derive(Serialize)]
struct ParameterData {
    #[serde(rename = "dS")]
    position: [String; 3],
    psi: [String; 3],
    symbol: String,
    #[serde(rename = "dV")]
    velocity: [String; 3],
}

fn data(forms: Vec<ParameterForms>) -> Vec<ParameterData> {
    let strings = |v: &Vector3<Expr>| [0, 1, 2].map(|i| v[i].to_string());
    forms
        .into_iter()
        .map(|(v, [psi, dv, ds])| ParameterData {
            position: strings(&ds),
            psi: strings(&psi),
            symbol: v.to_string(),
            velocity: strings(&dv),
        })
        .collect()
}

/// The data. **Panics** if the forms do not derive, which no input can
/// cause (`model::navigation_forms`' tests derive them).
pub fn navigation_data() -> NavigationData {
    let forms =
        |rotating| navigation_forms(rotating).expect("(12)'s forcings have harmonics m <= 2");
    NavigationData {
        continuous: data(forms(true)),
        still: data(forms(false)),
    }
}

/// The script's navigation checks: one per parameter (its ψ, δV, δS on
/// every axis) and platform (continuous, static).
pub fn exported_navigation_checks() -> usize {
    2 * navigation_forms(true).map_or(0, |f| f.len())
}
