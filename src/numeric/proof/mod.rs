//! The numeric proof: its own orientation C(t) and error sources of (4) as
//! matrices of numbers, Gauss–Legendre quadrature of ΔA_P, the same for
//! rotation schedules, and the cross-check against the closed forms. No
//! `Expr` or `Signal`.

pub mod collocation;
pub mod crosscheck;
pub mod cycle_sum;
pub mod gyro_quadrature;
pub mod gyro_rate;
pub mod integrand;
pub mod navigation_model;
pub mod navigation_ode;
pub mod orientation;
pub mod parameters;
pub mod quadrature;
pub mod quadrature_fallback;
pub mod rate_plan;
pub mod schedule_orientation;
pub mod schedule_quadrature;
pub mod segment_walk;
pub mod sources;
