//! A schedule's exact errors for a reader: ΔV(T_c) = M·A_P + b and ΔS(T_c)
//! after one cycle, and the growth law over N cycles, in text, LaTeX and
//! JSON.

use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::model::schedule::derivation::ScheduleDerivation;
use crate::output::format::render::{
    Grouping, MatricesJson, Quantities, matrices_json, quantities_latex, quantities_text,
};

fn rational_text(e: &Expr) -> String {
    e.collected().to_string()
}

fn matrix_text(m: &nalgebra::Matrix3<Expr>) -> String {
    let rows: Vec<String> = (0..3)
        .map(|i| {
            let cells: Vec<String> = (0..3).map(|j| m[(i, j)].to_string()).collect();
            format!("[{}]", cells.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

/// The growth law over N cycles, in words and formulas.
pub fn growth_law(d: &ScheduleDerivation) -> String {
    let tc = rational_text(&Expr::constant(d.cycle.clone()));
    if d.cycles_to_identity == 1 {
        format!(
            "The cycle returns to C = I, so over N cycles (T_c = {tc} s):\n  \
             dV(N*T_c) = N*dV(T_c)\n  \
             dS(N*T_c) = N*dS(T_c) + T_c*N*(N-1)/2*dV(T_c)\n"
        )
    } else {
        let n = d.cycles_to_identity;
        format!(
            "The cycle does not return to C = I: after one cycle C = R_c = {}.\n\
             Cycle k (from 0) is the first cycle seen through R_c^k: with dphi = 0,\n  \
             dV_k = R_c^-k * (M*R_c^k*A_P + b),  dV(T_c) = M*A_P + b,\n\
             so the errors of one cycle do not simply add up. After n = {n} cycles\n\
             C = I again, and the growth law holds for the super-cycle T_s = {n}*T_c\n\
             (T_c = {tc} s):\n  \
             dV(N*T_s) = N*dV(T_s)\n  \
             dS(N*T_s) = N*dS(T_s) + T_s*N*(N-1)/2*dV(T_s)\n",
            matrix_text(&d.net_rotation)
        )
    }
}

fn quantities(d: &ScheduleDerivation) -> Vec<(String, Quantities)> {
    let mut out = vec![(
        "after one cycle".to_string(),
        Quantities::of_cycle(["dV(T_c)", "dS(T_c)"], &d.cycle_end.0, &d.cycle_end.1),
    )];
    if d.cycles_to_identity > 1 {
        out.push((
            format!("after the super-cycle of {} cycles", d.cycles_to_identity),
            Quantities::of_cycle(
                ["dV(T_s)", "dS(T_s)"],
                &d.super_cycle_end.0,
                &d.super_cycle_end.1,
            ),
        ));
    }
    out
}

/// The text report: the errors after one cycle (and the super-cycle), then
/// the growth law.
pub fn schedule_text(d: &ScheduleDerivation, title: &str, grouping: Grouping) -> String {
    let mut out = String::new();
    for (when, q) in quantities(d) {
        out += &quantities_text(&q, &format!("{title}, {when}"), grouping);
        out.push('\n');
    }
    out + &growth_law(d)
}

/// LaTeX of the same.
pub fn schedule_latex(d: &ScheduleDerivation, title: &str, grouping: Grouping) -> String {
    let mut out = String::new();
    for (when, q) in quantities(d) {
        out += &quantities_latex(&q, &format!("{title}, {when}"), grouping);
    }
    let tc = Expr::constant(d.cycle.clone()).latex();
    out += &format!(
        "% growth law over N cycles (super-cycle of {n} cycles, T_c = {tc} s)\n\\begin{{gather*}}\n\\Delta V(N T_s) = N\\,\\Delta V(T_s), \\\\\n\\Delta S(N T_s) = N\\,\\Delta S(T_s) + T_s\\frac{{N(N-1)}}{{2}}\\Delta V(T_s), \\\\\nT_s = {n}\\,T_c\n\\end{{gather*}}\n",
        n = d.cycles_to_identity
    );
    out
}

/// The JSON of `rotmod derive --scenario` for a schedule. Fields in sorted
/// order, as every JSON object of rotmod lists its keys (docs/json.md).
#[derive(Serialize)]
pub struct ScheduleJson<V> {
    /// T_c in seconds (null if it does not fit a float).
    pub cycle: Option<f64>,
    /// T_c exactly.
    pub cycle_exact: String,
    /// How many cycles bring C back to I.
    pub cycles_to_identity: usize,
    /// ΔS(T_c).
    #[serde(rename = "dS")]
    pub position: MatricesJson,
    /// ΔV(T_c).
    #[serde(rename = "dV")]
    pub velocity: MatricesJson,
    /// The errors after N cycles.
    pub growth_law: String,
    /// C at the end of one cycle, entries exact.
    pub net_rotation: Vec<Vec<String>>,
    /// Whether one cycle brings C back to I.
    pub returns_to_identity: bool,
    /// The errors after the super-cycle, when one cycle does not return to I.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub super_cycle: Option<SuperCycleJson>,
    /// What was derived, as the caller describes it.
    pub variant: V,
}

/// The errors after the super-cycle of [`ScheduleJson`].
#[derive(Serialize)]
pub struct SuperCycleJson {
    /// Cycles in the super-cycle.
    pub cycles: usize,
    /// ΔS after the super-cycle.
    #[serde(rename = "dS")]
    pub position: MatricesJson,
    /// ΔV after the super-cycle.
    #[serde(rename = "dV")]
    pub velocity: MatricesJson,
}

/// JSON: `dV`, `dS` after one cycle (as `derive`'s JSON), `cycle` in
/// seconds, and the super-cycle when the cycle does not return to C = I.
pub fn schedule_json<V: Serialize>(d: &ScheduleDerivation, info: V) -> ScheduleJson<V> {
    let q = quantities(d);
    let (_, one) = &q[0];
    let [v, s] = one.matrices();
    ScheduleJson {
        cycle: num_traits::ToPrimitive::to_f64(&d.cycle),
        cycle_exact: Expr::constant(d.cycle.clone()).to_string(),
        cycles_to_identity: d.cycles_to_identity,
        position: matrices_json(s),
        velocity: matrices_json(v),
        growth_law: growth_law(d),
        net_rotation: (0..3)
            .map(|i| (0..3).map(|j| d.net_rotation[(i, j)].to_string()).collect())
            .collect(),
        returns_to_identity: d.cycles_to_identity == 1,
        super_cycle: q.get(1).map(|(_, sup)| {
            let [v, s] = sup.matrices();
            SuperCycleJson {
                cycles: d.cycles_to_identity,
                position: matrices_json(s),
                velocity: matrices_json(v),
            }
        }),
        variant: info,
    }
}
