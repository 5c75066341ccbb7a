//! What each rotation scheme does to the gyro errors (issue 18), and what
//! it cancels of every error family: the exact residual of ψ and ΔV per
//! cycle for each of the 12 gyro parameters (gyros on the block), and a
//! summary of which parameters leave a residual growing with T in ΔV and
//! ΔS, and as which power of T, read from the exact per-cycle forms and
//! the growth laws, not from numbers.
//!
//! Over N stretches of P s after which C = I (the super-cycle; one period
//! 2π/ω of continuous rotation), with x_P the stretch's end from zero:
//!
//! - accelerometers: ΔV(NP) = N·ΔV_P, ΔS(NP) = N·ΔS_P + P·N(N−1)/2·ΔV_P;
//! - gyros: ψ(NP) = N·ψ_P, ΔV(NP) = N·ΔV_P + P·N(N−1)/2·ψ_P × A_P,
//!   ΔS(NP) = N·ΔS_P + P·N(N−1)/2·ΔV_P + P²·N(N−1)(2N−1)/12·ψ_P × A_P.
//!
//! So, with T = NP, ΔV grows as T² when ψ_P × A_P ≠ 0, else as T when
//! ΔV_P ≠ 0; ΔS as T³, T², T likewise (A_P symbolic: "≠ 0" is for a
//! general A_P; a special one, e.g. along the rotation axis, can make
//! ψ_P × A_P vanish). On a static platform the forms are polynomials in T
//! and the growth is their degree in T.

use nalgebra::Vector3;

use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::algebra::rational::rational;
use crate::algebra::symbol::Var;
use crate::model::frames::{Periods, acceleration_vector};
use crate::model::gyro::{GyroDerivation, Mount};
use crate::model::schedule::Platform;
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::model::schedule::gyro::GyroScheduleDerivation;
use crate::model::schedule::schemes::Scheme;
use crate::model::sources::Source;
use crate::output::format::table::{Align, Cell, Table};
use crate::output::reports::schemes::{CycleErrors, cycle_errors};

/// ψ, ΔV, ΔS of the gyros alone over the stretch after which C = I (or
/// at T on a static platform), and whether that is one cycle.
pub struct GyroCycle {
    /// What "per cycle" means for this scheme.
    pub per: String,
    /// ψ, ΔV, ΔS.
    pub states: [Vector3<Expr>; 3],
    /// True on a static platform: the forms are in T, not per stretch.
    pub at_t: bool,
}

/// The gyros' residuals of `platform`, mount block.
pub fn gyro_cycle(platform: &Platform) -> Result<GyroCycle, ScheduleDerivationError> {
    Ok(match platform {
        Platform::Continuous(rate) if *rate == 0.0 => {
            let d = GyroDerivation::static_platform(Mount::Block);
            GyroCycle {
                per: "at T (no rotation)".into(),
                states: [
                    d.attitude_at_end(),
                    d.velocity_at_end(),
                    d.position_at_end(),
                ],
                at_t: true,
            }
        }
        Platform::Continuous(_) => {
            let d = GyroDerivation::continuous(Mount::Block, Periods::Whole);
            let period = Expr::constant(rational(2, 1))
                * Expr::var(Var::Pi)
                * Expr::var(Var::Rate).inverse().expect("w is a monomial");
            let at = |v: Vector3<Expr>| {
                v.map(|e| {
                    e.substitute(&Var::Time, &period)
                        .expect("T is a polynomial variable")
                })
            };
            GyroCycle {
                per: "per period T_c = 2*pi/w".into(),
                states: [
                    at(d.attitude_at_end()),
                    at(d.velocity_at_end()),
                    at(d.position_at_end()),
                ],
                at_t: false,
            }
        }
        Platform::Schedule(s) => {
            let d = GyroScheduleDerivation::new(s)?;
            let one = d.cycles_to_identity == 1;
            let x = if one {
                &d.cycle_end
            } else {
                &d.super_cycle_end
            };
            let state = |s| GyroScheduleDerivation::state(x, s).clone();
            use crate::model::propagation::ErrorState;
            GyroCycle {
                per: if one {
                    format!("per cycle T_c = {} s", Expr::constant(d.cycle.clone()))
                } else {
                    format!(
                        "per super-cycle of {} cycles, {} s",
                        d.cycles_to_identity,
                        Expr::constant(d.super_cycle())
                    )
                },
                states: [
                    state(ErrorState::Attitude),
                    state(ErrorState::Velocity),
                    state(ErrorState::Position),
                ],
                at_t: false,
            }
        }
    })
}

/// The 12 gyro parameters, in the registry's order.
pub fn gyro_parameters() -> Vec<Var> {
    Source::GYROSCOPES
        .iter()
        .flat_map(|s| s.symbols())
        .collect()
}

fn vector_cell(v: &Vector3<Expr>) -> Cell {
    if v.iter().all(Expr::is_empty) {
        return Cell::math("0 (cancelled)", "0");
    }
    let plain: Vec<String> = v.iter().map(|e| e.collected().to_string()).collect();
    let latex: Vec<String> = v.iter().map(|e| e.collected().latex()).collect();
    Cell::math(
        &format!("[{}]", plain.join(", ")),
        &format!("\\begin{{bmatrix}}{}\\end{{bmatrix}}^T", latex.join(" & ")),
    )
}

/// The gyro residual table: one row per gyro parameter, ψ and ΔV.
pub fn gyro_residual_table(scheme: &Scheme, cycle: &GyroCycle) -> Table {
    let mut t = Table::new(
        &format!(
            "{}: what each gyro parameter alone leaves, {} (gyros on the block; psi in rad, dV in m/s, per unit of the parameter; A_P symbolic, m/s^2)",
            scheme.name, cycle.per
        ),
        &[
            ("parameter", Align::Left),
            ("psi", Align::Left),
            ("dV", Align::Left),
        ],
    );
    for p in gyro_parameters() {
        let [psi, dv, _] = cycle
            .states
            .clone()
            .map(|v| v.map(|e| e.coefficient(&p, 1)));
        t.push(vec![
            Cell::math(&p.to_string(), &p.latex()),
            vector_cell(&psi),
            vector_cell(&dv),
        ]);
    }
    t
}

/// The power of T at which a residual grows (0: bounded), for ΔV and ΔS.
pub type Growth = [u32; 2];

fn nonzero(v: &Vector3<Expr>) -> bool {
    v.iter().any(|e| !e.is_empty())
}

fn degree(v: &Vector3<Expr>) -> u32 {
    let d = v
        .iter()
        .filter_map(|e| e.degree(&Var::Time))
        .max()
        .unwrap_or(0);
    u32::try_from(d.max(0)).expect("non-negative")
}

/// How parameter `p`'s residual grows, from a gyro stretch.
pub fn gyro_growth(cycle: &GyroCycle, p: &Var) -> Growth {
    let [psi, dv, ds] = cycle.states.clone().map(|v| v.map(|e| e.coefficient(p, 1)));
    if cycle.at_t {
        return [degree(&dv), degree(&ds)];
    }
    let coupled = nonzero(&psi.cross(&acceleration_vector()));
    let velocity = if coupled { 2 } else { u32::from(nonzero(&dv)) };
    let position = if coupled {
        3
    } else if nonzero(&dv) {
        2
    } else {
        u32::from(nonzero(&ds))
    };
    [velocity, position]
}

/// How parameter `p`'s residual grows, from an accelerometer stretch.
pub fn accelerometer_growth(errors: &CycleErrors, p: &Var, at_t: bool) -> Growth {
    let alone = |v: &Vector3<Expr>| {
        v.map(|e| {
            e.filter(|m| m.power(p) == 1)
                .substitute(p, &Expr::one())
                .expect("a polynomial variable")
        })
    };
    let (dv, ds) = (alone(&errors.velocity), alone(&errors.position));
    if at_t {
        return [degree(&dv), degree(&ds)];
    }
    let velocity = u32::from(nonzero(&dv));
    let position = if nonzero(&dv) {
        2
    } else {
        u32::from(nonzero(&ds))
    };
    [velocity, position]
}

fn rate(power: u32) -> String {
    match power {
        1 => "T".into(),
        k => format!("T^{k}"),
    }
}

/// "T^2: G0x, G0z; T: G1y" for the parameters whose growth (entry `q` of
/// [`Growth`]) is at least T, fastest first; "none" when all are bounded.
fn growing(rows: &[(Var, Growth)], q: usize) -> String {
    let mut groups = Vec::new();
    for power in (1..=3).rev() {
        let names: Vec<String> = (rows.iter())
            .filter(|(_, g)| g[q] == power)
            .map(|(v, _)| v.to_string())
            .collect();
        if !names.is_empty() {
            groups.push(format!("{}: {}", rate(power), names.join(", ")));
        }
    }
    if groups.is_empty() {
        "none (bounded)".into()
    } else {
        groups.join("; ")
    }
}

/// The "what each scheme cancels" summary: for every shipped scheme and
/// every error family, the parameters whose residual grows with T in ΔV
/// and in ΔS, by power of T.
pub fn cancels_table(schemes: &[Scheme]) -> Result<Table, ScheduleDerivationError> {
    let mut t = Table::new(
        "What each scheme cancels: the parameters whose residual grows with T, and as which power of T, in dV and dS (exact per-cycle forms and growth laws; accelerometers: the paper's model with dphi = 0; gyros on the block; for a general A_P)",
        &[
            ("scheme", Align::Left),
            ("family", Align::Left),
            ("dV grows as", Align::Left),
            ("dS grows as", Align::Left),
        ],
    );
    for scheme in schemes {
        let errors = cycle_errors(&scheme.platform)?;
        let gyro = gyro_cycle(&scheme.platform)?;
        let accelerometers = [Source::Bias, Source::ScaleFactor, Source::NonOrthogonality];
        let families = accelerometers.iter().chain(Source::GYROSCOPES.iter());
        for source in families {
            let rows: Vec<(Var, Growth)> = (source.symbols().into_iter())
                .map(|p| {
                    let g = if Source::GYROSCOPES.contains(source) {
                        gyro_growth(&gyro, &p)
                    } else {
                        accelerometer_growth(&errors, &p, gyro.at_t)
                    };
                    (p, g)
                })
                .collect();
            let family = source.family();
            t.push(vec![
                Cell::from(scheme.name.as_str()),
                Cell::from(format!("{}.{}", family.table, family.key)),
                Cell::from(growing(&rows, 0)),
                Cell::from(growing(&rows, 1)),
            ]);
        }
    }
    Ok(t)
}
