//! The numeric proof: its own orientation C(t) and error sources of (4) as
//! matrices of numbers, Gauss–Legendre quadrature of ΔA_P, the same for
//! rotation schedules, and the cross-check against the closed forms. No
//! `Expr` or `Signal`.

pub(crate) mod collocation;
pub(crate) mod crosscheck;
pub(crate) mod cycle_sum;
pub(crate) mod gyro_quadrature;
pub(crate) mod gyro_rate;
pub(crate) mod integrand;
pub(crate) mod navigation_model;
pub(crate) mod navigation_ode;
pub(crate) mod orientation;
pub(crate) mod parameters;
pub(crate) mod quadrature;
pub(crate) mod quadrature_fallback;
pub(crate) mod rate_plan;
pub(crate) mod schedule_orientation;
pub(crate) mod schedule_quadrature;
pub(crate) mod segment_walk;
pub(crate) mod sources;
