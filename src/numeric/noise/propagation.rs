//! The propagation of the noise covariance over a run: one affine map
//! P ↦ Γ·P·Γᵀ + Q of the covariance of Y = (n, ΔV, ΔS) per segment, composed
//! over one (super-)cycle and raised to the number of cycles by squaring.
//! The method is explained in [`noise_covariance`](crate::numeric::noise::covariance).

use nalgebra::{Matrix3, Vector3};

use crate::algebra::symbol::Axis;
use crate::model::frames::AngleTreatment;
use crate::model::schedule::{Motion, Platform};
use crate::numeric::noise::error::NoiseError;
use crate::numeric::noise::gain::Gain;
use crate::numeric::noise::process::Process;
use crate::numeric::noise::segment::{M9, noise_columns, transition};
use crate::numeric::proof::orientation::rotation_about;
use crate::numeric::proof::schedule_orientation::{MAX_CYCLES, ScheduleOrientation, matrix_power};
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Number;
use crate::numeric::real::scalar::Real;
use num_traits::Zero;

type D = DoubleDouble;

/// How the segments' maps are computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Precision {
    /// The gain's noise columns in double-double, the added covariance in
    /// f64 (`noise_covariance`).
    Fast,
    /// Everything from the full 9×9 transition in double-double (the
    /// reference, `R` = double-double).
    Reference,
}

/// The affine map P ↦ Γ·P·Γᵀ + Q of the covariance of (n, ΔV, ΔS): Γ kept
/// in double-double blocks ([`Gain`]) and as a matrix in `R`.
#[derive(Clone, Copy)]
pub(crate) struct Step<R: Number> {
    gain: Gain,
    matrix: M9<R>,
    added: M9<R>,
}

impl<R: Number> Step<R> {
    fn new(gain: Gain, added: M9<R>) -> Step<R> {
        Step {
            gain,
            matrix: gain.matrix(),
            added,
        }
    }

    fn identity() -> Step<R> {
        Step::new(Gain::identity(), M9::zeros())
    }

    pub(crate) fn apply(&self, p: &M9<R>) -> M9<R> {
        self.matrix * p * self.matrix.transpose() + self.added
    }

    /// `self` after `first`.
    fn after(&self, first: &Step<R>) -> Step<R> {
        Step::new(self.gain.after(&first.gain), self.apply(&first.added))
    }

    /// The change of frame of a cycle that starts from B instead of I: ΔV
    /// and ΔS turned by Bᵀ, n kept.
    fn frame(b: &Matrix3<D>) -> Step<R> {
        Step::new(Gain::frame(b), M9::zeros())
    }

    /// The same map in a cycle that starts from B instead of I: the
    /// segments' C is C·B, so ΔV and ΔS rotate by Bᵀ: F∘self∘F⁻¹.
    fn rotated(&self, b: &Matrix3<D>) -> Step<R> {
        let g = Gain::frame(b).matrix::<R>();
        Step::new(self.gain.rotated(b), g * self.added * g.transpose())
    }

    fn power(&self, mut k: u128) -> Step<R> {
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

/// What the accuracy of a run's map depends on: the rounding of the added
/// covariance in f64 grows with the squarings (log₂ of the cycles) and with
/// the phase of the longest single step (its doublings double the rounding
/// of the angle); the gain's double-double residue of a cycle, 1e-32 of
/// its turn, is carried by the power over the whole rotation.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Accuracy {
    /// Cycles (revolutions, or the schedule's cycles) raised by squaring.
    pub(crate) cycles: f64,
    /// The largest angle of one step, rad.
    pub(crate) largest_turn: f64,
    /// The angle turned over the run, rad.
    pub(crate) total_turn: f64,
}

impl Accuracy {
    /// The estimated relative error of each entry, of its scale
    /// √(P_ii·P_jj), the added covariance rounded to `rounding` (f64's
    /// eps, or double-double's for the reference): 8·eps per squaring (measured: below 7e-15 up to 1e12
    /// cycles, where this gives 3e-13), eps per rad of the longest step,
    /// 1e-31 per rad turned (the double-double residue, ~10 units of
    /// 2⁻¹⁰⁶, as f64's was eps·ωT measured: 8e-33 per rad for the random
    /// walk against its analytic covariance up to 1e23 rad) when the noise
    /// state is `persistent`; white noise has no n state for the residue to
    /// act on (1e-15 at 1e22 rad, where this estimated 1e-9).
    pub(crate) fn estimate(&self, rounding: f64, persistent: bool) -> f64 {
        let residue = if persistent {
            1e-31 * self.total_turn
        } else {
            0.0
        };
        rounding * (8.0 * (1.0 + (1.0 + self.cycles).log2()) + self.largest_turn) + residue
    }
}

/// A segment's axis and the bits of its rate and length.
type SegmentKey = (Axis, [u64; 4]);

/// The local blocks (E, Φ_qn, Φ_pn) of the noise columns.
type Columns = (Vector3<D>, Matrix3<D>, Matrix3<D>);

/// The local maps per distinct (axis, rate, length) of one process.
struct Cache<'a, R: Number> {
    process: &'a Process,
    /// The largest |angle| of a step taken, rad.
    largest_turn: f64,
    precision: Precision,
    entries: Vec<(SegmentKey, (Columns, M9<R>))>,
}

/// `x` rounded to `R`.
fn to<R: Number>(x: D) -> R {
    R::from_f64(x.hi) + R::from_f64(x.lo)
}

impl<R: Number> Cache<'_, R> {
    /// The step over a segment of `length` turning at `rate` about `axis`
    /// and ending at C = `end`; `None` on overflow.
    fn step(&mut self, axis: Axis, rate: D, length: D, end: &Matrix3<D>) -> Option<Step<R>> {
        let key = (
            axis,
            [rate.hi, rate.lo, length.hi, length.lo].map(f64::to_bits),
        );
        self.largest_turn = self.largest_turn.max((rate * length).to_f64().abs());
        let (columns, q) = match self.entries.iter().find(|(k, _)| *k == key) {
            Some((_, found)) => *found,
            None => {
                let found = self.local(axis, rate, length)?;
                self.entries.push((key, found));
                found
            }
        };
        let back = end.transpose().map(to::<R>);
        let mut spread = M9::<R>::identity();
        spread.fixed_view_mut::<3, 3>(3, 3).copy_from(&back);
        spread.fixed_view_mut::<3, 3>(6, 6).copy_from(&back);
        Some(Step::new(
            Gain::segment(columns, length, end),
            spread * q * spread.transpose(),
        ))
    }

    fn local(&self, axis: Axis, rate: D, length: D) -> Option<(Columns, M9<R>)> {
        let drive = self.process.drive.map(R::from_f64);
        match self.precision {
            Precision::Fast => {
                let decay = self.process.decay.map(R::from_f64);
                let (_, q) = transition(&decay, axis, to::<R>(rate), &drive, to::<R>(length))?;
                // White noise never reaches n (no drive, no start): its n
                // columns multiply exact zeros, whatever they are.
                let p = self.process;
                let columns = if p.quiet() {
                    (
                        Vector3::repeat(D::from(1.0)),
                        Matrix3::zeros(),
                        Matrix3::zeros(),
                    )
                } else {
                    noise_columns(&p.decay, axis, rate, length)
                };
                Some((columns, q))
            }
            Precision::Reference => {
                let decay = self.process.decay.map(D::from);
                let drive = self.process.drive.map(D::from);
                let (phi, q) = transition(&decay, axis, rate, &drive, length)?;
                let e = Vector3::from_fn(|i, _| phi[(i, i)]);
                let columns = (
                    e,
                    phi.fixed_view::<3, 3>(3, 0).into_owned(),
                    phi.fixed_view::<3, 3>(6, 0).into_owned(),
                );
                Some((columns, q.map(to::<R>)))
            }
        }
    }
}

/// The map of the whole run [0, t] and what its accuracy depends on;
/// `None` on overflow.
pub(crate) fn run_map<R: Number>(
    platform: &Platform,
    process: &Process,
    t: f64,
    precision: Precision,
) -> Result<Option<(Step<R>, Accuracy)>, NoiseError> {
    let mut cache = Cache {
        process,
        largest_turn: 0.0,
        precision,
        entries: Vec::new(),
    };
    let schedule = match platform {
        Platform::Continuous(rate) => {
            let map = continuous(&mut cache, *rate, t);
            let accuracy = |cycles| Accuracy {
                cycles,
                largest_turn: cache.largest_turn,
                total_turn: (rate * t).abs(),
            };
            return Ok(map.map(|(step, cycles)| (step, accuracy(cycles))));
        }
        Platform::Schedule(s) => s,
    };
    let orientation = ScheduleOrientation::<D>::new(schedule, D::zero(), AngleTreatment::Exact)
        .expect("Δφ = 0 is valid for every schedule");
    // locate() counts at most MAX_CYCLES (2⁶³) cycles.
    let count = t / orientation.cycle().to_f64();
    if count >= MAX_CYCLES {
        return Err(NoiseError::TooManyCycles {
            value: t,
            cycles: count,
        });
    }
    let Some((cycles, last, local)) = orientation.locate(D::from(t)) else {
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
            if local > D::zero() {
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
            rest.after(&sup.power((cycles / order).into()))
        }
        // Cycle k is cycle 0 in the frame R_cᵏ: with F the frame map of R_c,
        // M_{n−1}∘…∘M_0 = Fⁿ∘(F⁻¹∘M)ⁿ, a power by squaring again.
        None => Step::frame(&orientation.cycle_start(cycles)).after(
            &Step::frame(&net.transpose())
                .after(&cycle)
                .power(cycles.into()),
        ),
    };
    let start = orientation.cycle_start(cycles);
    let per_cycle: f64 = segments
        .iter()
        .map(|s| match s.motion {
            Motion::Dwell => 0.0,
            Motion::Turn { angle, .. } => angle.to_radians().abs(),
        })
        .sum();
    let accuracy = Accuracy {
        cycles: cycles as f64,
        largest_turn: cache.largest_turn,
        total_turn: per_cycle * (cycles as f64 + 1.0),
    };
    Ok(Some((partial.rotated(&start).after(&whole), accuracy)))
}

/// Continuous rotation at `rate` for `t` s: whole revolutions, each back
/// at C = I, as one map raised to their number, then the rest, and the
/// number of revolutions. One segment of length t would be as exact but not
/// as accurate: its doublings double the rounding of the phase, a relative
/// error of about ‖A‖·t·eps (1e-12 at ωt = 3400 rad), where a revolution
/// takes about 2π·eps. The period 2π/ω and the rest are in double-double:
/// a period rounded in f64 would not return to I by ~eps, and that residue
/// too is taken k times. Up to 2¹²⁸ revolutions are counted (ωt ≈ 2e39 rad).
fn continuous<R: Number>(cache: &mut Cache<R>, rate: f64, t: f64) -> Option<(Step<R>, f64)> {
    let omega = D::from(rate);
    let period = D::tau() / omega.abs();
    let revolutions = (D::from(t) / period).to_f64().floor();
    let turn = |theta: D| {
        let (c, s) = theta.cos_sin();
        rotation_about(Axis::Y, c, s)
    };
    if !(period.to_f64().is_finite() && revolutions >= 1.0 && revolutions < u128::MAX as f64) {
        let whole = cache.step(Axis::Y, omega, D::from(t), &turn(omega * D::from(t)))?;
        return Some((whole, 0.0));
    }
    let revolution = cache.step(Axis::Y, omega, period, &Matrix3::identity())?;
    // Past 2⁵³ revolutions the quotient's rounding leaves whole ones in the
    // rest: count them too (the product and difference are double-double).
    let mut rest = D::from(t) - D::from(revolutions) * period;
    let more = (rest / period).to_f64().floor().max(0.0);
    rest -= D::from(more) * period;
    if rest < D::zero() {
        rest = D::zero();
    }
    let count = revolutions as u128 + more as u128;
    let last = cache.step(Axis::Y, omega, rest, &turn(omega * rest))?;
    Some((last.after(&revolution.power(count)), count as f64))
}

/// The axis and rate (rad/s) of a segment; a dwell is a rate 0 about y.
fn motion(motion: &Motion, length: D) -> (Axis, D) {
    match *motion {
        Motion::Dwell => (Axis::Y, D::zero()),
        Motion::Turn { axis, angle } => (axis, D::from(angle) * D::tau() / D::from(360.0) / length),
    }
}
