//! Renderings of one value: a table as text, Markdown and LaTeX; derived
//! matrices as text, LaTeX and JSON; expressions as inline math; text
//! escaped for LaTeX.

pub(crate) mod escape;
pub(crate) mod inline_math;
pub(crate) mod render;
pub(crate) mod table;
