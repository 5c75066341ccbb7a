//! `ScheduleOrientation::locate` at huge run lengths: the cycle count is a
//! `u64`, so a time of 2⁶³ cycles or more is `None`, never a panic (debug)
//! or a wrapped count (release), and below that the count is exact.

use rotmod::algebra::symbol::Axis;
use rotmod::model::frames::AngleTreatment;
use rotmod::model::schedule::{Schedule, Stage};
use rotmod::numeric::proof::schedule_orientation::{MAX_CYCLES, ScheduleOrientation};

/// One 180° turn about y in 7 s after 3 s of dwell: T_c = 10 s, a cycle
/// of no exact binary fraction of the times below.
fn orientation(duration: f64) -> ScheduleOrientation<f64> {
    let stage = Stage {
        axis: Axis::Y,
        angle: 180.0,
        duration,
        dwell_before: 3.0,
        dwell_after: 0.0,
    };
    ScheduleOrientation::new(
        &Schedule::new(vec![stage]).unwrap(),
        0.0,
        AngleTreatment::Exact,
    )
    .unwrap()
}

#[test]
fn past_the_counted_cycles_is_none_not_a_panic() {
    let o = orientation(7.0);
    // 1e300 s is 1e299 cycles: the old count saturated at u64::MAX and
    // `k += 1` overflowed.
    for t in [1e300, f64::MAX, MAX_CYCLES * 10.0, MAX_CYCLES * 10.0 * 1.5] {
        assert_eq!(o.locate(t), None, "t = {t}");
        assert!(o.at(t).is_none(), "t = {t}");
    }
}

#[test]
fn below_the_limit_the_count_is_exact() {
    let o = orientation(7.0);
    // 2^62 cycles and 3.5 s: T_c·2^62 is exact in f64, and so is t
    // (ulp(t) = 2^10 s here, so take whole multiples of it).
    let whole = 2f64.powi(62);
    let t = whole * 10.0;
    let (k, segment, local) = o.locate(t).unwrap();
    assert_eq!((k, segment, local), (1 << 62, 0, 0.0));
    // Just under 2^63 cycles: t = (2^63 − 2^11)·10 s, exact in f64; the
    // quotient t/T_c rounds, the count must not.
    let k_exact = (1u64 << 63) - (1 << 11);
    let t = k_exact as f64 * 10.0;
    let (k, _, local) = o.locate(t).unwrap();
    assert_eq!(k, k_exact);
    // Tolerance: t − k·T_c is rounded in f64 at |t| ≈ 9e19, ulp(t) = 2^14 s
    // > T_c, so the local time is only known to within the cycle: in [0, T_c].
    assert!((0.0..=10.0).contains(&local), "local = {local}");
}
