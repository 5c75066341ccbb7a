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

mod cli;
mod derivation;
mod double_double;
mod expr;
mod extending;
mod fuzz;
mod hostile;
mod layers;
mod noise;
mod noise_cli;
mod noise_derivation;
mod noise_exact;
mod noise_gauss_markov;
mod noise_precision;
mod noise_quadrature;
mod numeric;
mod paper;
mod reproduce;
mod scenario;
mod schedule;
mod schedule_crosscheck;
mod schedule_forms;
mod schedule_locate;
mod schedule_numeric;
mod schedule_schemes;
mod signal;
mod simulate;
mod strategies;
mod sympy;
mod table2_noise;
