//! The closed forms as numbers: stable evaluation (the exact series where
//! |ωT| < 1), a schedule's segment shapes bound to a few numbers per
//! segment, and the maximum of |error| over [0, T].

pub(crate) mod evaluate;
pub(crate) mod maximum;
pub(crate) mod norm_maximum;
pub(crate) mod run_maximum;
pub(crate) mod schedule;
pub(crate) mod shapes;
