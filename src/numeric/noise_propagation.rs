//! The propagation of the noise covariance over a run: one affine map
//! P ↦ Γ·P·Γᵀ + Q of the covariance of Y = (n, ΔV, ΔS) per segment, composed
//! over one (super-)cycle and raised to the number of cycles by squaring.
//! The method is explained in [`noise_covariance`](crate::numeric::noise_covariance).

use nalgebra::Matrix3;

use crate::algebra::symbol::Axis;
use crate::model::frames::AngleTreatment;
use crate::model::schedule::{Motion, Platform};
use crate::numeric::noise_covariance::{NoiseError, Process};
use crate::numeric::noise_segment::{M9, drift, transition};
use crate::numeric::orientation::rotation_y;
use crate::numeric::schedule_orientation::{MAX_CYCLES, ScheduleOrientation, matrix_power};

/// The affine map P ↦ Γ·P·Γᵀ + Q of the covariance of (n, ΔV, ΔS).
#[derive(Clone, Copy)]
pub(crate) struct Step {
    gain: M9,
    added: M9,
}

impl Step {
    fn identity() -> Step {
        Step {
            gain: M9::identity(),
            added: M9::zeros(),
        }
    }

    pub(crate) fn apply(&self, p: &M9) -> M9 {
        self.gain * p * self.gain.transpose() + self.added
    }

    /// `self` after `first`.
    fn after(&self, first: &Step) -> Step {
        Step {
            gain: self.gain * first.gain,
            added: self.apply(&first.added),
        }
    }

    /// The change of frame of a cycle that starts from B instead of I: ΔV
    /// and ΔS turned by Bᵀ, n kept.
    fn frame(b: &Matrix3<f64>) -> Step {
        let mut gain = M9::identity();
        gain.fixed_view_mut::<3, 3>(3, 3).copy_from(&b.transpose());
        gain.fixed_view_mut::<3, 3>(6, 6).copy_from(&b.transpose());
        Step {
            gain,
            added: M9::zeros(),
        }
    }

    /// The same map in a cycle that starts from B instead of I: the
    /// segments' C is C·B, so ΔV and ΔS rotate by Bᵀ: F∘self∘F⁻¹.
    fn rotated(&self, b: &Matrix3<f64>) -> Step {
        let g = Step::frame(b).gain;
        Step {
            gain: g * self.gain * g.transpose(),
            added: g * self.added * g.transpose(),
        }
    }

    fn power(&self, mut k: u64) -> Step {
        let mut acc = Step::identity();
        let mut base = *self;
        while k > 0 {
            if k & 1 == 1 {
                acc = base.after(&acc);
            }
            base = base.after(&base);
            k >>= 1;
        }
        acc
    }
}

/// A segment's axis and the bits of its rate and length.
type SegmentKey = (Axis, u64, u64);

/// (Φ, Q) per distinct (axis, rate, length) of one process.
struct Cache<'a> {
    process: &'a Process,
    entries: Vec<(SegmentKey, (M9, M9))>,
}

impl Cache<'_> {
    /// The step over a segment of `length` turning at `rate` about `axis`
    /// and ending at C = `end`; `None` on overflow.
    fn step(&mut self, axis: Axis, rate: f64, length: f64, end: &Matrix3<f64>) -> Option<Step> {
        let key = (axis, rate.to_bits(), length.to_bits());
        let (phi, q) = match self.entries.iter().find(|(k, _)| *k == key) {
            Some((_, found)) => *found,
            None => {
                let a = drift(&self.process.decay, axis, rate);
                let found = transition(&a, &self.process.drive, length)?;
                self.entries.push((key, found));
                found
            }
        };
        let back = end.transpose();
        let mut gain = M9::identity();
        gain.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&phi.fixed_view::<3, 3>(0, 0));
        gain.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(back * phi.fixed_view::<3, 3>(3, 0)));
        gain.fixed_view_mut::<3, 3>(6, 0)
            .copy_from(&(back * phi.fixed_view::<3, 3>(6, 0)));
        for i in 0..3 {
            gain[(6 + i, 3 + i)] = length;
        }
        let mut spread = M9::identity();
        spread.fixed_view_mut::<3, 3>(3, 3).copy_from(&back);
        spread.fixed_view_mut::<3, 3>(6, 6).copy_from(&back);
        Some(Step {
            gain,
            added: spread * q * spread.transpose(),
        })
    }
}

/// The map of the whole run [0, t]; `None` on overflow.
pub(crate) fn run_map(
    platform: &Platform,
    process: &Process,
    t: f64,
) -> Result<Option<Step>, NoiseError> {
    let mut cache = Cache {
        process,
        entries: Vec::new(),
    };
    let schedule = match platform {
        Platform::Continuous(rate) => return Ok(continuous(&mut cache, *rate, t)),
        Platform::Schedule(s) => s,
    };
    let orientation = ScheduleOrientation::<f64>::new(schedule, 0.0, AngleTreatment::Exact)
        .expect("Δφ = 0 is valid for every schedule");
    // locate() counts at most MAX_CYCLES (2⁶³) cycles.
    let count = t / orientation.cycle();
    if count >= MAX_CYCLES {
        return Err(NoiseError::TooManyCycles {
            value: t,
            cycles: count,
        });
    }
    let Some((cycles, last, local)) = orientation.locate(t) else {
        return Err(NoiseError::Duration { value: t });
    };
    let segments = orientation.segments();
    // One cycle's segments, and the map of each prefix of the last one.
    let mut cycle = Step::identity();
    let mut partial = Step::identity();
    for (i, s) in segments.iter().enumerate() {
        let (axis, rate) = motion(&s.motion, s.length);
        if i == last {
            partial = cycle;
            if local > 0.0 {
                let (end, _) = s.at(local);
                let Some(step) = cache.step(axis, rate, local, &end) else {
                    return Ok(None);
                };
                partial = step.after(&partial);
            }
        }
        let end = segments
            .get(i + 1)
            .map_or(orientation.net_rotation(), |n| n.initial);
        let Some(step) = cache.step(axis, rate, s.length, &end) else {
            return Ok(None);
        };
        cycle = step.after(&cycle);
    }
    let net = orientation.net_rotation();
    let whole = match orientation.order() {
        Some(order) => {
            let order = order as u64;
            let mut sup = Step::identity();
            let mut rest = Step::identity();
            for k in 0..order {
                if k == cycles % order {
                    rest = sup;
                }
                sup = cycle.rotated(&matrix_power(&net, k)).after(&sup);
            }
            rest.after(&sup.power(cycles / order))
        }
        // Cycle k is cycle 0 in the frame R_cᵏ: with F the frame map of R_c,
        // M_{n−1}∘…∘M_0 = Fⁿ∘(F⁻¹∘M)ⁿ, a power by squaring again.
        None => Step::frame(&orientation.cycle_start(cycles))
            .after(&Step::frame(&net.transpose()).after(&cycle).power(cycles)),
    };
    let start = orientation.cycle_start(cycles);
    Ok(Some(partial.rotated(&start).after(&whole)))
}

/// Continuous rotation at `rate` for `t` s: whole revolutions, each back
/// at C = I, as one map raised to their number, then the rest. One segment
/// of length t would be as exact but not as accurate: its doublings double
/// the rounding of the phase, a relative error of about ‖A‖·t·eps
/// (1e-12 at ωt = 3400 rad), where a revolution takes about 2π·eps.
fn continuous(cache: &mut Cache, rate: f64, t: f64) -> Option<Step> {
    let period = std::f64::consts::TAU / rate.abs();
    let revolutions = (t / period).floor();
    if !(period.is_finite() && revolutions >= 1.0 && revolutions < u64::MAX as f64) {
        let theta = rate * t;
        return cache.step(Axis::Y, rate, t, &rotation_y(theta.cos(), theta.sin()));
    }
    let revolution = cache.step(Axis::Y, rate, period, &Matrix3::identity())?;
    let rest = (t - revolutions * period).max(0.0);
    let theta = rate * rest;
    let last = cache.step(Axis::Y, rate, rest, &rotation_y(theta.cos(), theta.sin()))?;
    Some(last.after(&revolution.power(revolutions as u64)))
}

/// The axis and rate (rad/s) of a segment; a dwell is a rate 0 about y.
fn motion(motion: &Motion, length: f64) -> (Axis, f64) {
    match *motion {
        Motion::Dwell => (Axis::Y, 0.0),
        Motion::Turn { axis, angle } => (axis, angle.to_radians() / length),
    }
}
