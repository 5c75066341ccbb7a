//! rotmod's integration tests: one binary, one module per part of `src/`.
//! File snapshots live in the top-level `snapshots/`.

/// `insta::assert_snapshot!` with the snapshot in the top-level `snapshots/`.
macro_rules! snapshot {
    ($name:expr, $value:expr) => {
        insta::with_settings!({
            snapshot_path => "../snapshots",
            prepend_module_to_snapshot => false,
            omit_expression => true,
        }, {
            insta::assert_snapshot!($name, $value);
        })
    };
}

/// A pattern for a declared symbol by its kind's name and its axes:
/// `symbol!("D0#", a)` matches `D0x` (a = X), `symbol!("dphi")` matches Δφ.
/// Tests match names as the user writes them, not a list of the model's
/// symbols that a new source family would have to extend.
macro_rules! symbol {
    ($text:literal) => {
        rotmod::algebra::symbol::Var::Symbol(rotmod::algebra::symbol::Symbol {
            kind: rotmod::algebra::symbol::SymbolKind { text: $text, .. },
            index: rotmod::algebra::symbol::Index::None,
        })
    };
    ($text:literal, $i:pat) => {
        rotmod::algebra::symbol::Var::Symbol(rotmod::algebra::symbol::Symbol {
            kind: rotmod::algebra::symbol::SymbolKind { text: $text, .. },
            index: rotmod::algebra::symbol::Index::One($i),
        })
    };
    ($text:literal, $i:pat, $j:pat) => {
        rotmod::algebra::symbol::Var::Symbol(rotmod::algebra::symbol::Symbol {
            kind: rotmod::algebra::symbol::SymbolKind { text: $text, .. },
            index: rotmod::algebra::symbol::Index::Pair($i, $j),
        })
    };
}

/// `text` with every decimal number of its comma-separated fields written
/// to `digits` significant digits (`1.234567890e-2`), for a snapshot of
/// floats: a change of the last bits (1e-15 relative, a reordered sum)
/// does not move the snapshot, a change in the `digits`-th digit does.
/// Lines starting with `#` are text and stay as they are.
pub fn rounded_floats(text: &str, digits: usize) -> String {
    let round = |field: &str| match field.parse::<f64>() {
        Ok(x) if field.contains('.') || field.contains('e') => {
            format!("{x:.*e}", digits - 1)
        }
        _ => field.to_string(),
    };
    text.lines()
        .map(|line| {
            if line.starts_with('#') {
                line.to_string()
            } else {
                line.split(',').map(round).collect::<Vec<_>>().join(",")
            }
        })
        .map(|line| line + "\n")
        .collect()
}

#[test]
fn rounded_floats_rounds_decimal_fields_only() {
    assert_eq!(
        rounded_floats("# 0.123456789\nq,1,0.011094835483205142,-1.5e-3\n", 4),
        "# 0.123456789\nq,1,1.109e-2,-1.500e-3\n"
    );
}

mod cancellation;
mod check;
mod cli;
mod derivation;
mod derive_cli;
mod double_double;
mod eval_rules;
mod expr;
mod extending;
mod fixtures;
mod fuzz;
mod gyro;
mod gyro_cancels;
mod gyro_claims;
mod gyro_eval;
mod gyro_run_maximum;
mod gyro_scenario;
mod gyro_schemes;
mod gyro_second_order;
mod gyro_static;
mod gyro_strapdown;
mod gyro_symbolic;
mod hostile;
mod independence;
mod json_schema;
mod layers;
mod navigation_efficiency;
mod navigation_eval;
mod navigation_forms;
mod navigation_maxima;
mod navigation_noise;
mod navigation_noise_monte_carlo;
mod navigation_proof;
mod navigation_reproduce;
mod navigation_scenario;
mod navigation_simulate;
mod navigation_strapdown;
mod navigation_symbolic;
mod noise;
mod noise_cli;
mod noise_derivation;
mod noise_exact;
mod noise_gauss_markov;
mod noise_precision;
mod noise_quadrature;
mod norm_maximum;
mod numeric;
mod outputs;
mod paper;
mod reproduce;
mod run_maximum;
mod scenario;
mod schedule;
mod schedule_crosscheck;
mod schedule_forms;
mod schedule_locate;
mod schedule_numeric;
mod schedule_schemes;
mod schemes_gyro_comparison;
mod schemes_navigation;
mod signal;
mod simulate;
mod simulate_gyro;
mod strategies;
// libtest starts the tests in the order of their names, two at a time on
// this machine's two cores. The SymPy re-check is one python process of
// about a minute, the longest test by far: under its own name it started
// last but a few and ran on alone at the end; named to sort first (`_` is
// before every letter), it runs beside the rest.
#[path = "sympy.rs"]
mod _sympy_first;
mod table2_noise;
mod tactical_imu;
mod tools;
mod vocabulary;
