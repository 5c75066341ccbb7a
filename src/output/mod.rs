//! Layer 5, outputs: text, LaTeX, JSON and Markdown renderings, tables,
//! figures (SVG), and `reproduce`, which writes every artifact of the paper.
//!
//! Nothing below imports from here.

pub mod figures;
pub mod format;
pub mod reports;
