//! The documents a reader gets: the verdicts, the errata, the paper's
//! tables, the schemes compared, a schedule's report, the SymPy script, the
//! LaTeX report and its PDF, and `reproduce`, which writes them all.

pub(crate) mod entry_tex;
pub(crate) mod errata;
pub(crate) mod out_folder;
pub(crate) mod pdf;
pub(crate) mod reproduce;
pub(crate) mod reproduce_error;
pub(crate) mod reproduce_work;
pub(crate) mod schedule;
pub(crate) mod schemes;
pub(crate) mod schemes_section;
pub(crate) mod sympy;
pub(crate) mod table2_noise;
pub(crate) mod tables;
pub(crate) mod tex;
pub(crate) mod verdicts;
