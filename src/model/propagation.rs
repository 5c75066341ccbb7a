//! The propagation of the errors, written as the linear error-state system
//! it is: states x (3-vectors in the instrument frame), their coupling F and
//! the input B·u from the error sources,
//!
//! $$ \dot x = F\,x + B\,u, \qquad x(0) = 0. $$
//!
//! Today's model ([`ErrorStateSystem::ACCELEROMETERS`]) has two states and
//! one input: ΔV̇ = ΔA_P (17) and ΔṠ = ΔV. A solver reads the system, not
//! the double integrator: the symbolic derivation integrates the states
//! in [`ErrorStateSystem::integration_order`] (repeated exact integration,
//! while F is nilpotent), a segment's end carries its start through the
//! free response Φ(d) = e^{F·d} ([`ErrorStateSystem::free_response`]), and
//! the noise covariance builds its drift from [`ErrorStateSystem::coupling`].
//!
//! A new capability is a change to this description: the gyro errors add
//! an attitude state ψ driven by the angular-rate sources and the coupling
//! ψ × A_P into ΔV̇ (a new [`Gain`]); the navigation loop
//! ([`model::navigation`](crate::model::navigation)) adds the Schuler and
//! Earth-rate couplings, which make F not nilpotent: they are terms of
//! their own gain type, so that no nilpotent solver can be handed one,
//! and the navigation's solver (`numeric::navigation`) reads them.
//!
//! ```
//! use rotmod::model::propagation::{ErrorState, ErrorStateSystem};
//! let system = ErrorStateSystem::ACCELEROMETERS;
//! assert_eq!(system.integration_order(), Some(vec![ErrorState::Velocity, ErrorState::Position]));
//! // From ΔV = 2, ΔS = 1 with no input, d = 3 s later: ΔV = 2, ΔS = 1 + 2·3.
//! let d = 3.0;
//! let end = system.free_response(vec![2.0, 1.0], |a, b| *a += b, |_, y: &f64, k| y * d / k as f64);
//! assert_eq!(end, vec![2.0, 7.0]);
//! ```

use nalgebra::Vector3;

use crate::model::signal::Signal;

/// A state of the error system, a 3-vector in the instrument frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorState {
    /// ΔV, m/s.
    Velocity,
    /// ΔS, m.
    Position,
    /// ψ, rad: the attitude error, the small rotation in P for which the
    /// computed block-to-P transform is (I + [ψ×])·Cᵀ (issue 18).
    Attitude,
}

/// What drives a state from outside: the error of a sensed quantity,
/// resolved into the instrument frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Drive {
    /// ΔA_P, the error of the specific force (17), from the sources that
    /// corrupt it.
    Acceleration,
    /// The rate of the attitude error, the gyro errors resolved into P:
    /// C(t)ᵀ·Δω_O with the gyros on the block, G0 with them on the platform.
    AngularRate,
}

/// The 3×3 block of F (or B) a term carries. Each solver maps it to its
/// own numbers (a matrix of signals, or of `f64`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Gain {
    /// I: the state is the integral of what drives it.
    Identity,
    /// y ↦ y × A_P (= −[A_P×]·y): an attitude error misresolves the
    /// specific force A_P into a velocity error (issue 18).
    CrossAcceleration,
}

/// One term of the system: d(`to`)/dt gains `gain`·`from`. The gain's
/// type is [`Gain`] for the couplings every solver reads; the navigation
/// loop's couplings carry their own
/// ([`LoopGain`](crate::model::navigation::LoopGain)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Term<From, G = Gain> {
    /// The state whose derivative the term enters.
    pub to: ErrorState,
    /// What it is proportional to: another state (a coupling) or a drive.
    pub from: From,
    /// The block it is multiplied by.
    pub gain: G,
}

/// The linear error-state system ẋ = F·x + B·u.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ErrorStateSystem {
    /// The states, in the order of the outputs (and of a covariance).
    pub states: &'static [ErrorState],
    /// B·u: which drive enters which state's derivative.
    pub inputs: &'static [Term<Drive>],
    /// F: which state enters which state's derivative.
    pub couplings: &'static [Term<ErrorState>],
}

impl ErrorStateSystem {
    /// The accelerometer errors integrated open loop, as in the paper:
    /// ΔV̇ = ΔA_P, ΔṠ = ΔV.
    pub const ACCELEROMETERS: ErrorStateSystem = ErrorStateSystem {
        states: &[ErrorState::Velocity, ErrorState::Position],
        inputs: &[Term {
            to: ErrorState::Velocity,
            from: Drive::Acceleration,
            gain: Gain::Identity,
        }],
        couplings: &[Term {
            to: ErrorState::Position,
            from: ErrorState::Velocity,
            gain: Gain::Identity,
        }],
    };

    /// The gyro errors with the accelerometers', as issue 18 states them:
    /// ψ̇ = ω_ψ (the drive [`Drive::AngularRate`]),
    /// ΔV̇ = ΔA_P + ψ × A_P, ΔṠ = ΔV. The mount ("block" or "platform")
    /// changes the drives, not the system.
    pub const GYROSCOPES: ErrorStateSystem = ErrorStateSystem {
        states: &[
            ErrorState::Attitude,
            ErrorState::Velocity,
            ErrorState::Position,
        ],
        inputs: &[
            Term {
                to: ErrorState::Attitude,
                from: Drive::AngularRate,
                gain: Gain::Identity,
            },
            Term {
                to: ErrorState::Velocity,
                from: Drive::Acceleration,
                gain: Gain::Identity,
            },
        ],
        couplings: &[
            Term {
                to: ErrorState::Velocity,
                from: ErrorState::Attitude,
                gain: Gain::CrossAcceleration,
            },
            Term {
                to: ErrorState::Position,
                from: ErrorState::Velocity,
                gain: Gain::Identity,
            },
        ],
    };

    /// The position of `state` in [`states`](Self::states).
    ///
    /// **Panics** if the system has no such state (a solver asking for a
    /// state it was not given).
    pub fn index(&self, state: ErrorState) -> usize {
        self.states
            .iter()
            .position(|&s| s == state)
            .expect("a state of the system")
    }

    /// The states ordered so that each is coupled only from states before
    /// it: `Some` exactly when F is nilpotent, so that repeated exact
    /// integration solves the system; `None` for a loop (a state coupled,
    /// directly or not, from itself).
    pub fn integration_order(&self) -> Option<Vec<ErrorState>> {
        let mut order: Vec<ErrorState> = Vec::new();
        while order.len() < self.states.len() {
            let ready = self.states.iter().copied().find(|s| {
                !order.contains(s)
                    && self
                        .couplings
                        .iter()
                        .filter(|c| c.to == *s)
                        .all(|c| order.contains(&c.from))
            })?;
            order.push(ready);
        }
        Some(order)
    }

    /// F·x for the states `x` (in the order of [`states`](Self::states)):
    /// per state, the sum (by `add`) of its couplings' gains applied to
    /// their source states (by `apply`); `None` where no coupling enters.
    pub fn coupling<T: Clone>(
        &self,
        x: &[T],
        add: impl Fn(&T, &T) -> T,
        apply: impl Fn(Gain, &T) -> T,
    ) -> Vec<Option<T>> {
        let mut out: Vec<Option<T>> = vec![None; self.states.len()];
        for c in self.couplings {
            let term = apply(c.gain, &x[self.index(c.from)]);
            let slot = &mut out[self.index(c.to)];
            *slot = Some(match slot.take() {
                Some(sum) => add(&sum, &term),
                None => term,
            });
        }
        out
    }

    /// Φ(d)·x = e^{F·d}·x, the states `x` carried d seconds on with no
    /// input: Σ_k F^k·x·d^k/k!, a finite sum while F is nilpotent (k below
    /// the number of states). `step(gain, y, k)` is gain·y·d/k, so the k-th
    /// term is built from the one before; `add(sum, term)` adds a term into
    /// a sum in place. Each term is built once and moved into the sum (the
    /// symbolic core's states are long sums, and a copy would cost as much
    /// as the term): the terms are added in the order of k.
    ///
    /// **Panics** if F is not nilpotent ([`integration_order`](Self::integration_order)
    /// is `None`): the series would not end.
    pub fn free_response<T>(
        &self,
        x: Vec<T>,
        add: impl Fn(&mut T, T),
        step: impl Fn(Gain, &T, u32) -> T,
    ) -> Vec<T> {
        assert!(
            self.integration_order().is_some(),
            "free_response needs a nilpotent coupling"
        );
        let n = self.states.len();
        let mut out = x;
        if n < 2 {
            return out;
        }
        // The first terms from x itself, which `out` still is.
        let mut term = self.next_terms(|i| Some(&out[i]), 1, &add, &step);
        for k in 2..u32::try_from(n).expect("a handful of states") {
            let next = self.next_terms(|i| term[i].as_ref(), k, &add, &step);
            for (o, t) in out.iter_mut().zip(std::mem::replace(&mut term, next)) {
                if let Some(t) = t {
                    add(o, t);
                }
            }
        }
        for (o, t) in out.iter_mut().zip(term) {
            if let Some(t) = t {
                add(o, t);
            }
        }
        out
    }
}

impl ErrorStateSystem {
    /// The k-th terms of [`free_response`](Self::free_response) from the
    /// (k−1)-th, `from(state)`, per coupling into its target.
    fn next_terms<'a, T: 'a>(
        &self,
        from: impl Fn(usize) -> Option<&'a T>,
        k: u32,
        add: &impl Fn(&mut T, T),
        step: &impl Fn(Gain, &T, u32) -> T,
    ) -> Vec<Option<T>> {
        let mut next: Vec<Option<T>> = self.states.iter().map(|_| None).collect();
        for c in self.couplings {
            if let Some(y) = from(self.index(c.from)) {
                let t = step(c.gain, y, k);
                match &mut next[self.index(c.to)] {
                    Some(sum) => add(sum, t),
                    slot @ None => *slot = Some(t),
                }
            }
        }
        next
    }

    /// Σ_p w_p(F^p·x): the free response with the weight of each power of
    /// F left to the solver. Φ(d)·x is the case w_p(y) = y·d^p/p!; a sum
    /// over many cycles Σ_k Φ(d_k)·x takes w_p(y) = y·Σ_k d_k^p/p!, so the
    /// cycles are summed in closed form from the power sums of their
    /// levers; and an input whose moments ∫τ^i·u are known takes, per
    /// power, its own combination of them (the proof's quadrature).
    /// `apply(gain, y)` is gain·y; `add` sums the weighted terms.
    ///
    /// **Panics** if F is not nilpotent ([`integration_order`](Self::integration_order)
    /// is `None`): the series would not end.
    pub fn weighted_response<T: Clone, U>(
        &self,
        x: &[T],
        apply: impl Fn(Gain, &T) -> T,
        weight: impl Fn(&T, u32) -> U,
        add: impl Fn(&U, &U) -> U,
    ) -> Vec<U> {
        assert!(
            self.integration_order().is_some(),
            "weighted_response needs a nilpotent coupling"
        );
        let mut out: Vec<U> = x.iter().map(|y| weight(y, 0)).collect();
        // F^p·x kept as its paths through the couplings (a term per path,
        // not summed: T needs no addition, and the weight is linear).
        let mut term: Vec<Vec<T>> = x.iter().map(|y| vec![y.clone()]).collect();
        for p in 1..self.states.len() as u32 {
            let mut next: Vec<Vec<T>> = vec![Vec::new(); self.states.len()];
            for c in self.couplings {
                for y in &term[self.index(c.from)] {
                    next[self.index(c.to)].push(apply(c.gain, y));
                }
            }
            for (o, paths) in out.iter_mut().zip(&next) {
                for t in paths {
                    *o = add(o, &weight(t, p));
                }
            }
            term = next;
        }
        out
    }
}

/// The symbolic solver: the states as signals in time, for the drive
/// ΔA_P = `acceleration` alone ([`integrate_drives`]).
pub fn integrate_signals(
    system: &ErrorStateSystem,
    acceleration: &Vector3<Signal>,
    integral: impl Fn(&Signal) -> Signal,
) -> Option<Vec<Vector3<Signal>>> {
    integrate_drives(
        system,
        |d| match d {
            Drive::Acceleration => Some(acceleration.clone()),
            Drive::AngularRate => None,
        },
        integral,
    )
}

/// The symbolic solver: the states as signals in time, for the drives
/// `drive(d)` (ΔA_P, the attitude's rate; `None` for a drive absent,
/// which enters as zero), by repeated exact integration in
/// [`ErrorStateSystem::integration_order`] (`integral` is ∫₀ᵗ, or the
/// antiderivative of a convention without constants). `None` when F is
/// not nilpotent.
pub fn integrate_drives(
    system: &ErrorStateSystem,
    drive: impl Fn(Drive) -> Option<Vector3<Signal>>,
    integral: impl Fn(&Signal) -> Signal,
) -> Option<Vec<Vector3<Signal>>> {
    let add = |a: &Vector3<Signal>, b: &Vector3<Signal>| Vector3::from_fn(|i, _| &a[i] + &b[i]);
    let gain = |g: Gain, x: &Vector3<Signal>| signal_gain(g, x);
    let mut solved: Vec<Option<Vector3<Signal>>> = vec![None; system.states.len()];
    for state in system.integration_order()? {
        let mut rate: Option<Vector3<Signal>> = None;
        let mut enter = |term: Vector3<Signal>| {
            rate = Some(match rate.take() {
                Some(sum) => add(&sum, &term),
                None => term,
            });
        };
        for input in system.inputs.iter().filter(|t| t.to == state) {
            if let Some(u) = drive(input.from) {
                enter(gain(input.gain, &u));
            }
        }
        for c in system.couplings.iter().filter(|t| t.to == state) {
            let from = solved[system.index(c.from)].as_ref()?;
            enter(gain(c.gain, from));
        }
        let rate = rate.unwrap_or_else(|| Vector3::from_element(Signal::default()));
        solved[system.index(state)] = Some(rate.map(|x| integral(&x)));
    }
    solved.into_iter().collect()
}

/// A gain applied to a vector of signals: A_P is the symbols a_x, a_y, a_z.
pub fn signal_gain(g: Gain, x: &Vector3<Signal>) -> Vector3<Signal> {
    match g {
        Gain::Identity => x.clone(),
        Gain::CrossAcceleration => {
            let a = crate::model::frames::acceleration_vector().map(Signal::constant);
            Vector3::new(
                &(&x[1] * &a[2]) - &(&x[2] * &a[1]),
                &(&x[2] * &a[0]) - &(&x[0] * &a[2]),
                &(&x[0] * &a[1]) - &(&x[1] * &a[0]),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_accelerometer_system_is_the_double_integrator() {
        let s = ErrorStateSystem::ACCELEROMETERS;
        assert_eq!(
            s.integration_order(),
            Some(vec![ErrorState::Velocity, ErrorState::Position])
        );
        // F·(v, s) = (0, v): nothing enters ΔV̇ but the input.
        let add = |a: &f64, b: &f64| a + b;
        assert_eq!(
            s.coupling(&[5.0, 7.0], add, |_, x: &f64| *x),
            vec![None, Some(5.0)]
        );
    }

    #[test]
    fn a_loop_has_no_integration_order() {
        // ΔV coupled from ΔS as well (the shape of the Schuler loop): F is
        // not nilpotent, and the order must say so rather than loop.
        let looped = ErrorStateSystem {
            couplings: &[
                Term {
                    to: ErrorState::Position,
                    from: ErrorState::Velocity,
                    gain: Gain::Identity,
                },
                Term {
                    to: ErrorState::Velocity,
                    from: ErrorState::Position,
                    gain: Gain::Identity,
                },
            ],
            ..ErrorStateSystem::ACCELEROMETERS
        };
        assert_eq!(looped.integration_order(), None);
    }

    #[test]
    fn the_weighted_response_sums_free_responses() {
        // Weights d^p/p! give Φ(d)·x; weights Σ_k d_k^p/p! give Σ_k Φ(d_k)·x
        // (levers 0.5, 2 and 4: Λ = (3, 6.5)). Exact in f64.
        let add = |a: &f64, b: &f64| a + b;
        let s = ErrorStateSystem::ACCELEROMETERS;
        let x = [3.0, -1.0];
        let one = s.weighted_response(&x, |_, y| *y, |y, p| y * 0.5f64.powi(p as i32), add);
        assert_eq!(one, vec![3.0, 0.5]);
        let levers = [3.0, 6.5];
        let many = s.weighted_response(&x, |_, y| *y, |y, p| y * levers[p as usize], add);
        let by = |d: f64| move |_: Gain, y: &f64, k: u32| y * d / f64::from(k);
        let separately: Vec<f64> = [0.5, 2.0, 4.0]
            .map(|d| s.free_response(x.to_vec(), |a, b| *a += b, by(d)))
            .iter()
            .fold(vec![0.0, 0.0], |acc, r| vec![acc[0] + r[0], acc[1] + r[1]]);
        assert_eq!(many, separately);
    }

    #[test]
    fn the_free_response_is_the_exponential_of_f() {
        // With two states e^{F·d} = [[1, 0], [d, 1]]. Exact in f64 for
        // these small binary fractions.
        let add = |a: &mut f64, b: f64| *a += b;
        let by = |d: f64| move |_: Gain, y: &f64, k: u32| y * d / f64::from(k);
        let s = ErrorStateSystem::ACCELEROMETERS;
        assert_eq!(
            s.free_response(vec![3.0, -1.0], add, by(0.5)),
            vec![3.0, 0.5]
        );
        assert_eq!(
            s.free_response(vec![0.0, 4.0], add, by(9.0)),
            vec![0.0, 4.0]
        );
        // The states listed the other way round: the order is found, not
        // assumed, and Φ acts on the listed order.
        let reversed = ErrorStateSystem {
            states: &[ErrorState::Position, ErrorState::Velocity],
            ..ErrorStateSystem::ACCELEROMETERS
        };
        assert_eq!(
            reversed.integration_order(),
            Some(vec![ErrorState::Velocity, ErrorState::Position])
        );
        assert_eq!(
            reversed.free_response(vec![-1.0, 3.0], add, by(0.5)),
            vec![0.5, 3.0]
        );
    }
}
