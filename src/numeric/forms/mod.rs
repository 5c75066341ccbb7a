//! The closed forms as numbers: stable evaluation (the exact series where
//! |ωT| < 1), a schedule's segment shapes bound to a few numbers per
//! segment, and the maximum of |error| over [0, T].

pub mod evaluate;
pub mod gyro;
pub(crate) mod gyro_carry;
pub mod gyro_maxima;
pub mod gyro_second_order;
pub mod maximum;
pub mod norm_maximum;
pub mod resolved;
pub mod run_maximum;
pub mod schedule;
pub(crate) mod shapes;
