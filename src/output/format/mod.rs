//! Renderings of one value: a table as text, Markdown and LaTeX; derived
//! matrices as text, LaTeX and JSON; expressions as inline math; text
//! escaped for LaTeX.

pub mod escape;
pub(crate) mod inline_math;
pub mod render;
pub mod table;
