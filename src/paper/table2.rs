//! Table 2 of the paper: its analytic columns recomputed from its own
//! formulas ((7), (8) for mode 1; (25), (26) for mode 2) with the
//! experiment's values, beside rotmod's figures for the same run from the
//! derived general-T closed forms, and the experiment's columns.
//!
//! rotmod's figures, for both modes, come from one model: [`MODEL`] (the
//! command line's default), exact in Δφ, any T; mode 1 is that model at
//! ω = 0. So they are what `rotmod eval` gives for the same scenario. Mode
//! 1 is the same turntable stopped: the navigation still resolves the
//! block's output through the measured angle φ̃ = Δφ, a constant
//! misresolution that rotation would not have averaged either. The paper's
//! (7), (8) are the static INS without a turntable and have no Δφ: with an
//! angle error the two differ by that misresolution (on the paper's
//! experiment Δφ = 0 and they agree).
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::paper::table2::table2;
//! let mode2 = Scenario::parse(include_str!("../../scenarios/paper-stim300.toml"), "mode2").unwrap();
//! let rows = table2(&mode2.with_rate(0.0), &mode2);
//! assert_eq!(rows[0].quantity, "V_x");
//! assert!(rows.iter().all(|r| r.modes.iter().all(|m| m.printed_agrees())));
//! ```

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;
use crate::model::derivation::derive;
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::scenario::Scenario;
use crate::model::sources::Source;
use crate::model::symbols::acceleration;
use crate::numeric::forms::evaluate::{ClosedForms, eval_direct};
use crate::numeric::forms::maximum::maximum_abs;
use crate::paper::claims::paper_claims;

/// One mode's figures for one quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeFigures {
    /// The paper's printed analytic value, as printed.
    pub printed: &'static str,
    /// The paper's formula it comes from, e.g. `(25) row x`.
    pub formula: String,
    /// That formula evaluated with the experiment's values (magnitude, in
    /// the table's unit).
    pub recomputed: f64,
    /// rotmod: the derived error at T (signed, table's unit), from the
    /// complete model with the exact Δφ (mode 1: at ω = 0), as `rotmod eval`.
    pub at_end: f64,
    /// rotmod: max over [0, T] of the derived |error| (table's unit).
    pub maximum: f64,
    /// The experiment's value, as printed.
    pub experiment: &'static str,
}

impl ModeFigures {
    /// Decimals shown in the printed value.
    pub fn decimals(&self) -> usize {
        self.printed.split_once('.').map_or(0, |(_, d)| d.len())
    }

    /// The recomputed value, rounded as the paper rounds.
    pub fn recomputed_rounded(&self) -> String {
        format!("{:.*}", self.decimals(), self.recomputed)
    }

    /// True when the recomputed value rounds to the printed one.
    pub fn printed_agrees(&self) -> bool {
        self.recomputed_rounded() == self.printed
    }

    fn experiment_value(&self) -> f64 {
        self.experiment.parse().expect("Table 2 data are numbers")
    }

    /// Experiment / the paper's analysis (unrounded).
    pub fn ratio_to_analysis(&self) -> f64 {
        self.experiment_value() / self.recomputed
    }

    /// The experiment's excess over rotmod's maximum: experiment − maximum
    /// (table's unit; negative when the experiment is below it).
    pub fn excess(&self) -> f64 {
        self.experiment_value() - self.maximum
    }

    /// Experiment / rotmod's maximum.
    pub fn ratio_to_maximum(&self) -> f64 {
        self.experiment_value() / self.maximum
    }
}

/// One row of Table 2.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The quantity, e.g. `V_x`.
    pub quantity: &'static str,
    /// Its unit in the table: m/s or km.
    pub unit: &'static str,
    /// Mode 1 (ω = 0) and mode 2 (rotating).
    pub modes: [ModeFigures; 2],
}

/// Table 2 as printed: (quantity, unit, axis, analytic 1, analytic 2,
/// experiment 1, experiment 2). Values from PAPER.md.
const PRINTED: [(&str, &str, usize, &str, &str, &str, &str); 4] = [
    ("V_x", "m/s", 0, "124", "0.02", "125", "0.16"),
    ("V_z", "m/s", 2, "70", "0.04", "70", "0.22"),
    ("S_x", "km", 0, "335", "0.1", "342", "0.2"),
    ("S_z", "km", 2, "190", "0.2", "188", "0.6"),
];

/// The printed formula of a paper claim, by equation and entry.
fn printed_formula(equation: &str, entry: &str) -> Expr {
    paper_claims()
        .into_iter()
        .find(|c| c.equation == equation && c.entry == entry)
        .and_then(|c| c.claim)
        .unwrap_or_else(|| panic!("paper claim ({equation}) {entry}"))
        .formula
}

/// The printed formula of the full entry of (25)/(26): M·A_P + b.
fn ideal_entry(equation: &str, velocity: bool, axis: usize) -> (Expr, String) {
    let (m, b) = if velocity {
        ("K^P (ideal)", "K0^P (ideal)")
    } else {
        ("K^P' (ideal)", "K0^P' (ideal)")
    };
    let row = ['x', 'y', 'z'][axis];
    let mut e = printed_formula(equation, &format!("{b}[{row}]"));
    for (j, a) in ['x', 'y', 'z'].into_iter().enumerate() {
        let m = printed_formula(equation, &format!("{m}[{row}{a}]"));
        e += m * Expr::var(acceleration(crate::algebra::symbol::Axis::ALL[j]));
    }
    (e, format!("({equation}) row {row}"))
}

/// What the paper's formula leaves out that the scenario has, as a note
/// after the formula's name: (7), (8) have no Δφ; (25), (26) are the ideal
/// case, without Δφ and non-orthogonality. Empty when nothing is left out,
/// as on the paper's experiment.
fn left_out(scenario: &Scenario, mode: usize) -> String {
    let mut missing = Vec::new();
    if scenario.angle_error != 0.0 {
        missing.push("dphi");
    }
    if mode == 2
        && scenario
            .error(Source::NonOrthogonality)
            .iter()
            .any(|&a| a != 0.0)
    {
        missing.push("alpha");
    }
    if missing.is_empty() {
        String::new()
    } else {
        format!(", without {}", missing.join(", "))
    }
}

/// The model of rotmod's figures in Table 2, for both modes: the complete
/// one, as every command's default.
pub const MODEL: Model = Model::Complete;

/// Table 2 for two scenarios: mode 1 (static, rate 0) and mode 2 (rotating).
pub fn table2(mode1: &Scenario, mode2: &Scenario) -> Vec<Row> {
    let forms = ClosedForms::new(&derive(Variant::new(
        MODEL,
        AngleTreatment::Exact,
        Periods::Any,
    )));
    PRINTED
        .iter()
        .map(|&(quantity, unit, axis, a1, a2, e1, e2)| {
            let velocity = quantity.starts_with('V');
            let scale = if velocity { 1.0 } else { 1e-3 };
            let figures = |mode: usize, printed, experiment| {
                let scenario = if mode == 1 { mode1 } else { mode2 };
                let (formula, mut name) = if mode == 1 {
                    let (eq, q) = if velocity { ("7", "dV") } else { ("8", "dS") };
                    let row = ['x', 'y', 'z'][axis];
                    (
                        printed_formula(eq, &format!("{q}[{row}]")),
                        format!("({eq}) {q}[{row}]"),
                    )
                } else {
                    ideal_entry(if velocity { "25" } else { "26" }, velocity, axis)
                };
                name.push_str(&left_out(scenario, mode));
                let value = |v: &Var| scenario.value(v);
                let recomputed = eval_direct(&formula, &value)
                    .expect("the experiment gives every value")
                    .abs()
                    * scale;
                let form = forms.form(!velocity, axis);
                let at = |t: f64| {
                    let value = |x: &Var| match x {
                        Var::Time => Some(t.max(0.0)),
                        other => scenario.value(other),
                    };
                    form.eval(&value).expect("every value is given") * scale
                };
                ModeFigures {
                    printed,
                    formula: name,
                    recomputed,
                    at_end: at(scenario.duration),
                    maximum: maximum_abs(
                        &at,
                        0.0,
                        scenario.duration,
                        scenario.rate().unwrap_or(0.0),
                    )
                    .value,
                    experiment,
                }
            };
            Row {
                quantity,
                unit,
                modes: [figures(1, a1, e1), figures(2, a2, e2)],
            }
        })
        .collect()
}
