//! The distributions a Monte-Carlo is judged by: the normal CDF and the
//! chi-square quantiles of a sample σ.

pub mod chi_square;
