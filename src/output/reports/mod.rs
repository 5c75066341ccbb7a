//! The documents a reader gets: the verdicts, the errata, the paper's
//! tables, the schemes compared, a schedule's report, the SymPy script, the
//! LaTeX report and its PDF, and `reproduce`, which writes them all.

pub(crate) mod entry_tex;
pub mod errata;
pub mod navigation_section;
pub mod out_folder;
pub(crate) mod pdf;
pub mod reproduce;
pub mod reproduce_error;
pub mod reproduce_work;
pub mod schedule;
pub mod schemes;
pub mod schemes_gyro;
pub mod schemes_gyro_comparison;
pub mod schemes_gyro_section;
pub mod schemes_navigation;
pub mod schemes_section;
pub mod sympy;
pub mod sympy_gyro;
pub mod sympy_navigation;
pub mod table2_noise;
pub mod tables;
pub mod tex;
pub mod verdicts;
