//! A schedule's exact closed forms evaluated at any T, in O(1) per call:
//! the run is N super-cycles (after which C = I and the integrand repeats)
//! plus a remainder r inside one, so
//!
//! V(NP + r) = N·V_P + V_c(r),
//! S(NP + r) = N·S_P + P·N(N−1)/2·V_P + N·V_P·r + S_c(r),
//!
//! with V_c, S_c the errors within a super-cycle from zero: the start values
//! of the segment holding r and its own signals at local time τ, evaluated
//! stably (the series in the segment's rate when |wτ| < 1, as by
//! [`Stable`]). Thousands of cycles cost
//! one evaluation, not thousands of symbolic steps; and the segments of one
//! shape share its prepared forms (`ShapeForms`), bound once per segment
//! to a few numbers.

use num_traits::ToPrimitive;

use crate::algebra::symbol::Var;
use crate::model::derivation::derive;
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::propagation::{ErrorState, ErrorStateSystem, Gain};
use crate::model::schedule::Platform;
use crate::model::schedule::derivation::{ScheduleDerivation, derive_schedule};
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::numeric::forms::evaluate::{ClosedForms, Compiled, Stable};
use crate::numeric::forms::shapes::{BoundShape, ShapeForms};

/// One segment, prepared.
#[derive(Clone, Debug)]
struct SegmentForms {
    start: f64,
    length: f64,
    rate: f64,
    shape: usize,
    orientation: nalgebra::Matrix3<f64>,
    velocity_start: [Compiled<f64>; 3],
    position_start: [Compiled<f64>; 3],
}

/// The closed forms of a schedule, prepared for evaluation at any T.
#[derive(Clone, Debug)]
pub struct ScheduleForms {
    shapes: Vec<ShapeForms>,
    segments: Vec<SegmentForms>,
    period: f64,
    velocity_end: [Compiled<f64>; 3],
    position_end: [Compiled<f64>; 3],
}

fn pi_or(value: &dyn Fn(&Var) -> Option<f64>, v: &Var) -> Option<f64> {
    match v {
        Var::Pi => Some(std::f64::consts::PI),
        other => value(other),
    }
}

impl ScheduleForms {
    /// Prepares the forms of `d`.
    pub fn new(d: &ScheduleDerivation) -> ScheduleForms {
        let compile = |v: &nalgebra::Vector3<crate::algebra::expr::Expr>| {
            [0, 1, 2].map(|i| Compiled::new(&v[i]))
        };
        let segments = d
            .segments
            .iter()
            .map(|s| {
                let rate = s.rate.as_ref().map_or(0.0, |w| {
                    crate::numeric::forms::evaluate::eval_direct(w, &|v: &Var| pi_or(&|_| None, v))
                        .expect("a rate is a number times pi")
                });
                SegmentForms {
                    start: s.start.to_f64().unwrap_or(f64::NAN),
                    length: s.length.to_f64().unwrap_or(f64::NAN),
                    rate,
                    shape: s.shape,
                    // Exact numbers (cos(k*pi/M) atoms at most), each
                    // rounded once.
                    orientation: s.orientation.map(|e| {
                        crate::numeric::forms::evaluate::eval_direct(&e, &|v: &Var| {
                            pi_or(&|_| None, v)
                        })
                        .expect("an orientation entry is a number")
                    }),
                    velocity_start: compile(&s.velocity_start),
                    position_start: compile(&s.position_start),
                }
            })
            .collect();
        let cycles = d.cycles_to_identity as f64;
        ScheduleForms {
            shapes: d.shapes.iter().map(ShapeForms::new).collect(),
            segments,
            period: d.cycle.to_f64().unwrap_or(f64::NAN) * cycles,
            velocity_end: compile(&d.super_cycle_end.0),
            position_end: compile(&d.super_cycle_end.1),
        }
    }

    /// The forms with the error values bound once: the start and end values
    /// of every segment become numbers, so each evaluation costs the six
    /// forms of one segment (a scan for the maximum makes thousands).
    /// `None` when a value is missing.
    pub fn bind<'a>(&'a self, value: &'a dyn Fn(&Var) -> Option<f64>) -> Option<BoundSchedule<'a>> {
        let fixed = |v: &Var| pi_or(value, v);
        let numbers = |forms: &[Compiled<f64>; 3]| -> Option<[f64; 3]> {
            Some([
                forms[0].eval(&fixed)?,
                forms[1].eval(&fixed)?,
                forms[2].eval(&fixed)?,
            ])
        };
        let starts = self
            .segments
            .iter()
            .map(|s| Some((numbers(&s.velocity_start)?, numbers(&s.position_start)?)))
            .collect::<Option<Vec<_>>>()?;
        let bound = (0..self.segments.len())
            .map(|j| self.bind_segment(j, value))
            .collect::<Option<Vec<_>>>()?;
        let start_powers = starts.iter().map(start_powers).collect();
        Some(BoundSchedule {
            forms: self,
            starts,
            start_powers,
            bound,
            end: (numbers(&self.velocity_end)?, numbers(&self.position_end)?),
        })
    }

    /// Segment `j`'s shape bound to its rate, orientation and the values.
    fn bind_segment(&self, j: usize, value: &dyn Fn(&Var) -> Option<f64>) -> Option<BoundShape> {
        let s = &self.segments[j];
        let fixed = |v: &Var| pi_or(value, v);
        self.shapes[s.shape].bind(&s.orientation, s.rate, &fixed)
    }

    /// The segment holding t: N whole super-cycles, the remainder r, the
    /// segment's index and its local time τ.
    fn locate(&self, t: f64) -> (f64, f64, usize, f64) {
        let mut n = (t / self.period).floor();
        // t − n·P in double-double: in f64 the product's rounding is an
        // ulp of t (16 s at 1e17 s), here an ulp of r.
        let dd = crate::numeric::real::dd::DoubleDouble::from;
        let mut r = (dd(t) - dd(n) * dd(self.period)).leading();
        // The quotient's rounding can leave r one period off.
        if r < 0.0 {
            n -= 1.0;
            r += self.period;
        } else if r >= self.period {
            n += 1.0;
            r -= self.period;
        }
        let r = r.clamp(0.0, self.period);
        let j = self
            .segments
            .partition_point(|s| s.start <= r)
            .saturating_sub(1);
        let seg = &self.segments[j];
        (n, r, j, (r - seg.start).clamp(0.0, seg.length))
    }

    /// The super-cycle P, seconds: C = I again after it.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// ΔV(T) and ΔS(T), x y z, for the error values given by `value` (T,
    /// w and π are supplied here). `None` when a value is missing or T < 0.
    pub fn eval(
        &self,
        value: &dyn Fn(&Var) -> Option<f64>,
        t: f64,
    ) -> Option<([f64; 3], [f64; 3])> {
        if !(t >= 0.0 && t.is_finite()) {
            return None;
        }
        let fixed = |v: &Var| pi_or(value, v);
        let numbers = |forms: &[Compiled<f64>; 3]| -> Option<[f64; 3]> {
            Some([
                forms[0].eval(&fixed)?,
                forms[1].eval(&fixed)?,
                forms[2].eval(&fixed)?,
            ])
        };
        let (n, r, j, tau) = self.locate(t);
        let seg = &self.segments[j];
        let start = (numbers(&seg.velocity_start)?, numbers(&seg.position_start)?);
        let end = (numbers(&self.velocity_end)?, numbers(&self.position_end)?);
        let local = self.bind_segment(j, value)?.eval(tau);
        Some(combine(self.period, n, r, tau, start, end, local))
    }

    /// The fastest turn's rate, rad/s (0 for a schedule of dwells): what a
    /// search for the maximum over [0, T] must resolve.
    pub fn fastest_rate(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| s.rate.abs())
            .fold(0.0, f64::max)
    }
}

/// The most times whose errors [`PlatformForms::with_values`] keeps for a
/// schedule: about 4 MB, the coarse scans of a run of 1000 periods.
const MEMO_LIMIT: usize = 1 << 16;

/// ΔV and ΔS, x y z.
pub type ErrorVectors = ([f64; 3], [f64; 3]);

/// The errors as a function of time alone, the values bound.
pub type Errors<'a> = Box<dyn Fn(f64) -> Option<ErrorVectors> + 'a>;

/// The closed forms of any platform, continuous or scheduled, prepared.
#[derive(Clone, Debug)]
pub enum PlatformForms {
    /// Continuous rotation at `rate` (0: static): the general-T forms.
    Continuous {
        /// The forms of [`derive`](fn@crate::model::derivation::derive) at any T.
        forms: Box<ClosedForms>,
        /// The same forms by basis, for binding the values once.
        shape: Box<ShapeForms>,
        /// ω, rad/s.
        rate: f64,
        /// ΔV, ΔS at T = n·2π/ω: at T = 2π/ω, a period's exact drift.
        whole_periods: Box<[Stable; 6]>,
    },
    /// A schedule.
    Schedule(Box<ScheduleForms>),
}

impl PlatformForms {
    /// Derives and prepares the forms of `platform` for the model and Δφ
    /// treatment given (`angle_error` only says whether Δφ is present).
    pub fn new(
        platform: &Platform,
        model: Model,
        angle: AngleTreatment,
        angle_error: f64,
    ) -> Result<PlatformForms, ScheduleDerivationError> {
        Ok(match platform {
            Platform::Continuous(rate) => {
                let d = derive(Variant::new(model, angle, Periods::Any));
                PlatformForms::Continuous {
                    forms: Box::new(ClosedForms::new(&d)),
                    shape: Box::new(ShapeForms::from_signals(&d.velocity, &d.position)),
                    rate: *rate,
                    whole_periods: Box::new(std::array::from_fn(|c| {
                        let mut components = d.velocity.iter().chain(&d.position);
                        Stable::new(&components.nth(c).expect("six").at_whole_periods())
                    })),
                }
            }
            Platform::Schedule(s) => {
                PlatformForms::of_schedule(&derive_schedule(s, model, angle, angle_error)?)
            }
        })
    }

    /// The forms of a schedule's derivation `d` (for a caller that reads
    /// `d` for more: the gyros' forms take its segments' geometry).
    pub fn of_schedule(d: &ScheduleDerivation) -> PlatformForms {
        PlatformForms::Schedule(Box::new(ScheduleForms::new(d)))
    }

    /// ΔV(t), ΔS(t), x y z.
    pub fn eval(
        &self,
        value: &dyn Fn(&Var) -> Option<f64>,
        t: f64,
    ) -> Option<([f64; 3], [f64; 3])> {
        match self {
            PlatformForms::Continuous { forms, rate, .. } => forms.eval(&|v: &Var| match v {
                Var::Time => Some(t),
                Var::Rate => Some(*rate),
                other => pi_or(value, other),
            }),
            PlatformForms::Schedule(s) => s.eval(value, t),
        }
    }

    /// ΔV(t), ΔS(t) as a function of t alone, the values bound once (for a
    /// schedule, see [`ScheduleForms::bind`]); `None` when a value is missing.
    pub fn with_values<'a>(&'a self, value: &'a dyn Fn(&Var) -> Option<f64>) -> Option<Errors<'a>> {
        Some(match self {
            PlatformForms::Continuous { shape, rate, .. } => {
                let identity = nalgebra::Matrix3::identity();
                let bound = shape.bind(&identity, *rate, &|v: &Var| pi_or(value, v))?;
                Box::new(move |t| {
                    let e = bound.eval(t);
                    Some(([e[0], e[1], e[2]], [e[3], e[4], e[5]]))
                })
            }
            PlatformForms::Schedule(s) => {
                // A search for the maximum of each of the six components
                // samples the same times six times: each time's errors are
                // kept (up to MEMO_LIMIT of them), so the later scans reuse
                // the numbers the first computed, bit for bit.
                let bound = s.bind(value)?;
                let memo = std::cell::RefCell::new(std::collections::HashMap::new());
                Box::new(move |t| {
                    if let Some(e) = memo.borrow().get(&t.to_bits()) {
                        return Some(*e);
                    }
                    let e = bound.eval(t)?;
                    let mut memo = memo.borrow_mut();
                    if memo.len() < MEMO_LIMIT {
                        memo.insert(t.to_bits(), e);
                    }
                    Some(e)
                })
            }
        })
    }

    /// The rate a search for the maximum over [0, T] must resolve, rad/s:
    /// the platform's rate, or for a schedule its fastest turn and at least
    /// 16 samples' worth per cycle (the kinks between dwells and turns).
    pub fn scan_rate(&self) -> f64 {
        match self {
            PlatformForms::Continuous { rate, .. } => rate.abs(),
            PlatformForms::Schedule(s) => s
                .fastest_rate()
                .max(16.0 * std::f64::consts::TAU / s.period()),
        }
    }
}

/// V and S at NP + r from the super-cycle's end values, the segment's
/// start values and its own errors at τ (see the module docs), through
/// the error-state system: the N super-cycles' ends carried by their
/// free responses, Σ_{i<N} Φ(r + iP)·x_P = Σ_p F^p·x_P·Λ_p/p! with
/// Λ_p = Σ_i (r + iP)^p, the segment's start carried by Φ(τ).
fn combine(
    period: f64,
    n: f64,
    r: f64,
    tau: f64,
    (v0, s0): ErrorVectors,
    (vp, sp): ErrorVectors,
    local: [f64; 6],
) -> ErrorVectors {
    let system = ErrorStateSystem::ACCELEROMETERS;
    let (iv, is) = (
        system.index(ErrorState::Velocity),
        system.index(ErrorState::Position),
    );
    let states = |v: [f64; 3], s: [f64; 3]| {
        let mut x = vec![v; system.states.len()];
        x[is] = s;
        x
    };
    let gain = |g: Gain, y: &[f64; 3]| match g {
        Gain::Identity => *y,
        // ACCELEROMETERS has no attitude state, so no ψ × A_P.
        Gain::CrossAcceleration => unreachable!("the accelerometer system has no ψ × A_P"),
    };
    let add = |a: &[f64; 3], b: &[f64; 3]| std::array::from_fn(|i| a[i] + b[i]);
    // In the first super-cycle (n = 0, where the maxima's search samples)
    // no cycle is carried: every Λ_p is an empty sum.
    let cycles = if n == 0.0 {
        vec![[0.0; 3]; system.states.len()]
    } else {
        let levers = lever_powers(r, period, n, system.states.len());
        system.weighted_response(
            &states(vp, sp),
            gain,
            |y, p| y.map(|x| x * levers[p as usize]),
            add,
        )
    };
    let add_into = |a: &mut [f64; 3], b: [f64; 3]| *a = add(a, &b);
    let start = system.free_response(states(v0, s0), add_into, |g, y, k| {
        gain(g, y).map(|x| x * tau / f64::from(k))
    });
    let velocity = std::array::from_fn(|i| cycles[iv][i] + start[iv][i] + local[i]);
    let position = std::array::from_fn(|i| cycles[is][i] + start[is][i] + local[3 + i]);
    (velocity, position)
}

/// Λ_p/p! for Λ_p = Σ_{i<count} (first + i·step)^p, p < `powers`, in
/// closed form (Σ i^q by its recurrence from c^{q+1}), O(powers²).
fn lever_powers(first: f64, step: f64, count: f64, powers: usize) -> Vec<f64> {
    let mut index_sums: Vec<f64> = Vec::with_capacity(powers);
    for q in 0..powers {
        let mut rest = count.powi(q as i32 + 1);
        let mut binomial = 1.0; // C(q+1, m)
        for (m, s) in index_sums.iter().enumerate() {
            rest -= binomial * s;
            binomial = binomial * (q + 1 - m) as f64 / (m as f64 + 1.0);
        }
        index_sums.push(rest / (q as f64 + 1.0));
    }
    let mut factorial = 1.0;
    (0..powers)
        .map(|p| {
            if p > 0 {
                factorial *= p as f64;
            }
            let mut sum = 0.0;
            let mut binomial = 1.0; // C(p, q)
            for (q, s) in index_sums.iter().enumerate().take(p + 1) {
                sum += binomial * first.powi((p - q) as i32) * step.powi(q as i32) * s;
                binomial = binomial * (p - q) as f64 / (q as f64 + 1.0);
            }
            sum / factorial
        })
        .collect()
}

/// The free response Φ(τ)·x₀ of a segment's start x₀ = (ΔV, ΔS) as
/// powers of the local time, per state (velocity, position): c_p =
/// F^p·x₀/p!, from the system's description once per segment, so that a
/// sample of the maxima's search (thousands per run) allocates nothing and
/// walks no system. The sums are [`combine`]'s, term for term: the same
/// numbers.
fn start_powers(&(v0, s0): &ErrorVectors) -> [Vec<[f64; 3]>; 2] {
    let system = ErrorStateSystem::ACCELEROMETERS;
    let (iv, is) = (
        system.index(ErrorState::Velocity),
        system.index(ErrorState::Position),
    );
    let powers = system.states.len();
    let mut x = vec![v0; powers];
    x[is] = s0;
    let by_state = system.weighted_response(
        &x,
        |gain, y| match gain {
            Gain::Identity => *y,
            Gain::CrossAcceleration => unreachable!("the accelerometer system has no ψ × A_P"),
        },
        |y, p| {
            let factorial: f64 = (1..=p).map(f64::from).product();
            let mut c = vec![[0.0; 3]; powers];
            c[p as usize] = y.map(|x| x / factorial);
            c
        },
        |a, b| {
            a.iter()
                .zip(b)
                .map(|(a, b)| std::array::from_fn(|i| a[i] + b[i]))
                .collect()
        },
    );
    [by_state[iv].clone(), by_state[is].clone()]
}

/// Σ_p c_p·τ^p of [`start_powers`].
fn started(powers: &[[f64; 3]], tau: f64) -> [f64; 3] {
    let mut out = powers[0];
    let mut power = 1.0;
    for c in &powers[1..] {
        power *= tau;
        for (o, c) in out.iter_mut().zip(c) {
            *o += c * power;
        }
    }
    out
}

/// Component `i` of [`started`], the same sums in the same order.
fn started_component(powers: &[[f64; 3]], i: usize, tau: f64) -> f64 {
    let mut out = powers[0][i];
    let mut power = 1.0;
    for c in &powers[1..] {
        power *= tau;
        out += c[i] * power;
    }
    out
}

/// A schedule's forms with the error values bound ([`ScheduleForms::bind`]).
pub struct BoundSchedule<'a> {
    forms: &'a ScheduleForms,
    starts: Vec<ErrorVectors>,
    /// Each start's free response as powers of the local time
    /// ([`start_powers`]), velocity then position.
    start_powers: Vec<[Vec<[f64; 3]>; 2]>,
    bound: Vec<BoundShape>,
    end: ErrorVectors,
}

impl BoundSchedule<'_> {
    /// Each segment's start, length (s) and fastest harmonic (rad/s).
    pub fn segments(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        self.forms
            .segments
            .iter()
            .zip(&self.bound)
            .map(|(s, b)| (s.start, s.length, b.fastest_frequency()))
    }

    /// ΔV, ΔS over one super-cycle from zero: its drift (module docs).
    pub fn super_cycle_end(&self) -> ErrorVectors {
        self.end
    }

    /// ΔV x y z, ΔS x y z of the first super-cycle at local time τ of
    /// segment `j`, as [`BoundSchedule::eval`] computes them.
    pub fn in_first_super_cycle(&self, j: usize, tau: f64) -> [f64; 6] {
        let local = self.bound[j].eval(tau);
        let [v_powers, s_powers] = &self.start_powers[j];
        let (v, s) = (started(v_powers, tau), started(s_powers, tau));
        // combine's sums at n = 0, in its order: no cycle (0), the start
        // carried, the segment's own errors.
        std::array::from_fn(|c| {
            let start = if c < 3 { v[c] } else { s[c - 3] };
            0.0 + start + local[c]
        })
    }

    /// Component `c` (ΔV x y z, ΔS x y z) of
    /// [`in_first_super_cycle`](Self::in_first_super_cycle) alone, the same
    /// number bit for bit: the search's refinement follows one component.
    pub fn component_in_first_super_cycle(&self, j: usize, c: usize, tau: f64) -> f64 {
        let local = self.bound[j].component(c, tau);
        let [v_powers, s_powers] = &self.start_powers[j];
        let start = if c < 3 {
            started_component(v_powers, c, tau)
        } else {
            started_component(s_powers, c - 3, tau)
        };
        0.0 + start + local
    }

    /// ΔV(t), ΔS(t), x y z: the same numbers as [`ScheduleForms::eval`].
    pub fn eval(&self, t: f64) -> Option<ErrorVectors> {
        if !(t >= 0.0 && t.is_finite()) {
            return None;
        }
        let (n, r, j, tau) = self.forms.locate(t);
        let local = self.bound[j].eval(tau);
        Some(combine(
            self.forms.period,
            n,
            r,
            tau,
            self.starts[j],
            self.end,
            local,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;
    use crate::model::schedule::schemes::shipped_scheme;
    use crate::model::symbols::acceleration;

    /// The search's path through a segment (the start's powers of τ) and
    /// the evaluation's ([`combine`] at n = 0) give the same numbers, bit
    /// for bit: the same sums in the same order. Two paths compared, on
    /// every segment of the 16-position scheme with every error nonzero.
    #[test]
    fn the_search_path_gives_combines_numbers() {
        let Platform::Schedule(s) = shipped_scheme("dual-axis-16").expect("shipped").platform
        else {
            panic!("a schedule")
        };
        let d = derive_schedule(&s, Model::Complete, AngleTreatment::Exact, 0.0).expect("derives");
        let forms = ScheduleForms::new(&d);
        let value = |v: &Var| {
            let a = [0.3, 9.81, -0.2];
            Some(match v {
                v if *v == acceleration(Axis::X) => a[0],
                v if *v == acceleration(Axis::Y) => a[1],
                v if *v == acceleration(Axis::Z) => a[2],
                // Every error source's symbol a distinct small value.
                other => 1e-4 * (1.0 + (format!("{other:?}").len() % 7) as f64),
            })
        };
        let bound = forms.bind(&value).expect("every value");
        let mut compared = 0;
        for (j, segment) in forms.segments.iter().enumerate() {
            for k in 0..=8 {
                let tau = segment.length * f64::from(k) / 8.0;
                let (v, s) = combine(
                    forms.period,
                    0.0,
                    segment.start + tau,
                    tau,
                    bound.starts[j],
                    bound.end,
                    bound.bound[j].eval(tau),
                );
                let fast = bound.in_first_super_cycle(j, tau);
                let slow = [v[0], v[1], v[2], s[0], s[1], s[2]];
                assert_eq!(
                    fast.map(f64::to_bits),
                    slow.map(f64::to_bits),
                    "segment {j}, tau {tau}"
                );
                compared += 1;
            }
        }
        assert!(compared > 400, "{compared} times compared");
    }
}
