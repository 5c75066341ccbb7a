//! The paper's tables as [`Table`]s: Table 1 derived, Table 2 recomputed.
//! Each is built once here and rendered as text, Markdown or LaTeX.

use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::model::signal::Signal;
use crate::output::format::table::{Align, Cell, Table};
use crate::paper::table2::Row;

/// Table 1: the first and second integrals from 0 of a constant and a
/// harmonic error (eqs. (1)-(3)), derived.
pub fn table1() -> Table {
    let a0 = || Signal::constant("D0x".parse::<Expr>().expect("a symbol"));
    let forms = [
        (
            Cell::math("(1) D0x const", "(1)\\ \\Delta A\\ \\text{const}"),
            a0(),
        ),
        (
            Cell::math("(2) D0x sin(wt)", "(2)\\ \\Delta A_0 \\sin\\omega t"),
            a0() * Signal::sin(1),
        ),
        (
            Cell::math("(3) D0x cos(wt)", "(3)\\ \\Delta A_0 \\cos\\omega t"),
            a0() * Signal::cos(1),
        ),
    ];
    let mut columns = vec![(Cell::from(""), Align::Left)];
    columns.extend(forms.iter().map(|(c, _)| (c.clone(), Align::Left)));
    let mut table = Table::with_columns(
        "Table 1, derived by rotmod (errors from zero at t = 0; D0x stands for the error)",
        columns,
    );
    let cell = |e: Expr| {
        let c = e.collected();
        Cell::math(&c.to_string(), &c.latex())
    };
    let velocity = forms.iter().map(|(_, s)| cell(s.integral().at_time()));
    let position = forms
        .iter()
        .map(|(_, s)| cell(s.integral().integral().at_time()));
    let mut row = vec![Cell::math("dV(T)", "\\Delta V(T)")];
    row.extend(velocity);
    table.push(row);
    let mut row = vec![Cell::math("dS(T)", "\\Delta S(T)")];
    row.extend(position);
    table.push(row);
    table
}

/// Table 2: for the paper's own experiment (`is_paper`), the paper's
/// printed analytic value, its recomputation from the paper's formula,
/// rotmod's error at T and its maximum over [0, T], the experiment and
/// the ratios; for any other scenario, only the paper's formula and
/// rotmod's figures (there is no printed value or experiment to show).
pub fn table2_table(rows: &[Row], is_paper: bool) -> Table {
    let mut columns = vec![("quantity", Align::Left), ("mode", Align::Right)];
    if is_paper {
        columns.extend([("paper", Align::Right), ("recomputed", Align::Right)]);
    } else {
        columns.push(("paper's formula", Align::Right));
    }
    columns.extend([
        ("from", Align::Left),
        ("rotmod at T", Align::Right),
        ("rotmod max", Align::Right),
    ]);
    if is_paper {
        columns.extend([
            ("experiment", Align::Right),
            ("exp/paper", Align::Right),
            ("exp/max", Align::Right),
        ]);
    }
    let caption = format!(
        "Table 2: navigation errors, the paper's analysis recomputed, rotmod ({} model, exact dphi; mode 1 at w = 0), the experiment",
        crate::paper::table2::MODEL.name()
    );
    let mut table = Table::new(&caption, &columns);
    for r in rows {
        for (i, m) in r.modes.iter().enumerate() {
            let mut cells: Vec<Cell> = vec![
                format!("{}, {}", r.quantity, r.unit).into(),
                (i + 1).to_string().into(),
            ];
            if is_paper {
                let mark = if m.printed_agrees() { "" } else { " (differs)" };
                cells.extend([
                    m.printed.into(),
                    format!("{}{mark}", m.recomputed_rounded()).into(),
                ]);
            } else {
                cells.push(format!("{:.4}", m.recomputed).into());
            }
            cells.extend([
                m.formula.clone().into(),
                format!("{:.4}", m.at_end).into(),
                format!("{:.4}", m.maximum).into(),
            ]);
            if is_paper {
                cells.extend([
                    m.experiment.into(),
                    format!("{:.2}", m.ratio_to_analysis()).into(),
                    format!("{:.2}", m.ratio_to_maximum()).into(),
                ]);
            }
            table.push(cells);
        }
    }
    table
}
