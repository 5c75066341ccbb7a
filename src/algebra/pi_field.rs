//! Expressions whose `cos(k*pi/M)` atoms belong to several fields: the
//! least common field and the rewriting into it, so that two fields compare
//! structurally ([`cyclotomic`](crate::algebra::cyclotomic)).

use crate::algebra::cyclotomic::{MAX_PI_DENOMINATOR, reduce};
use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::symbol::Angle;

impl Expr {
    /// The least common M of the expression's `cos(k*pi/M)` atoms; `None`
    /// when it has none, or when that M is past [`MAX_PI_DENOMINATOR`].
    pub fn pi_field(&self) -> Option<u32> {
        let mut l: Option<u64> = None;
        for (m, _) in self.terms() {
            for (angle, _) in m.trig() {
                if let Angle::PiOver(k) = angle {
                    let k = u64::from(k);
                    l = Some(match l {
                        None => k,
                        Some(x) => num_integer::lcm(x, k),
                    });
                    if l > Some(u64::from(MAX_PI_DENOMINATOR)) {
                        return None;
                    }
                }
            }
        }
        l.map(|x| u32::try_from(x).expect("at most MAX_PI_DENOMINATOR"))
    }

    /// The same number with every `cos(k*pi/M)` atom rewritten in the field
    /// of `m` (each M must divide m): expressions of two fields compare
    /// structurally once both are in a common one. `None` when an M does not
    /// divide `m`, or `m` is odd or past [`MAX_PI_DENOMINATOR`].
    pub fn in_pi_field(&self, m: u32) -> Option<Expr> {
        if !m.is_multiple_of(2) || m > MAX_PI_DENOMINATOR {
            return None;
        }
        let mut out = Expr::zero();
        for (mono, c) in self.terms() {
            let mut rest = mono.clone();
            let mut factor = Expr::one();
            for (angle, t) in mono.trig() {
                if let Angle::PiOver(k) = angle {
                    if !m.is_multiple_of(k) {
                        return None;
                    }
                    if k == m {
                        continue;
                    }
                    rest = rest.with_trig(angle, None);
                    let multiple = i128::from(t.multiple) * i128::from(m / k);
                    let mut e = Expr::zero();
                    for (c, atom) in reduce(m, t.func, multiple) {
                        e += Expr::term(c, Monomial::default().with_trig(Angle::PiOver(m), atom));
                    }
                    factor *= e;
                }
            }
            out += factor * Expr::term(c.clone(), rest);
        }
        Some(out)
    }

    /// The expression in the least common field of its atoms (itself when
    /// it has at most one field); `None` past [`MAX_PI_DENOMINATOR`].
    pub fn in_common_pi_field(&self) -> Option<Expr> {
        match self.pi_field() {
            None if self.has_pi_atoms() => None,
            None => Some(self.clone()),
            Some(m) => self.in_pi_field(m),
        }
    }

    fn has_pi_atoms(&self) -> bool {
        self.terms()
            .any(|(m, _)| m.trig().any(|(a, _)| matches!(a, Angle::PiOver(_))))
    }
}
