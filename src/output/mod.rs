//! Layer 5, outputs: text, LaTeX, JSON and Markdown renderings, tables,
//! figures (SVG), and `reproduce`, which writes every artifact of the paper.
//!
//! Nothing below imports from here.

pub(crate) mod curve;
pub(crate) mod entry_tex;
pub(crate) mod envelope;
pub(crate) mod errata;
pub(crate) mod escape;
pub(crate) mod figure_data;
pub(crate) mod figures;
pub(crate) mod inline_math;
pub(crate) mod noise_bands;
pub(crate) mod out_folder;
pub(crate) mod pdf;
pub(crate) mod pgfplots;
pub(crate) mod render;
pub(crate) mod reproduce;
pub(crate) mod reproduce_work;
pub(crate) mod schedule_report;
pub(crate) mod scheme_growth;
pub(crate) mod schemes;
pub(crate) mod schemes_section;
pub(crate) mod sympy;
pub(crate) mod table;
pub(crate) mod table2_noise;
pub(crate) mod tables;
pub(crate) mod tex;
pub(crate) mod verdicts;
