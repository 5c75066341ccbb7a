//! What each rotation scheme cancels: for every error parameter alone, the
//! exact residual of ΔV and ΔS per cycle; and, for one scenario's errors,
//! the error at T and its maximum over [0, T] under each scheme.

use nalgebra::Vector3;

use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::algebra::rational::rational;
use crate::algebra::symbol::Var;
use crate::model::derivation::{derive, static_errors};
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::model::schedule::derivation::derive_schedule;
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::model::schedule::schemes::Scheme;
use crate::model::sources::Source;
use crate::model::symbols::angle_error;
use crate::numeric::forms::norm_maximum::run_horizontal_maxima;
use crate::numeric::forms::run_maximum::{RunMaximum, RunMaximumError};
use crate::numeric::forms::schedule::{ErrorVectors, PlatformForms};
use crate::numeric::proof::quadrature_fallback::{
    QuadratureError, QuadratureValues, quadrature_at_end,
};
use crate::output::format::table::{Align, Cell, Table};

/// ΔV and ΔS after one cycle (or at T for a static platform), exactly.
pub struct CycleErrors {
    /// `T_c = …` in words: what "per cycle" means for this scheme.
    pub per: String,
    /// ΔV.
    pub velocity: Vector3<Expr>,
    /// ΔS.
    pub position: Vector3<Expr>,
}

/// The errors of one cycle of `platform`, in the paper's model with Δφ = 0
/// (what a scheme cancels by itself): for continuous rotation, one period
/// T = 2π/ω (ω stays a symbol); for a static platform, at T.
pub fn cycle_errors(platform: &Platform) -> Result<CycleErrors, ScheduleDerivationError> {
    // Δφ = 0: cos(mΔφ) → 1, sin(mΔφ) → 0.
    let dphi0 = |e: &Expr| e.first_order_in_angle_error().order_in_angle_error(0);
    Ok(match platform {
        Platform::Continuous(rate) if *rate == 0.0 => {
            let d = static_errors();
            CycleErrors {
                per: "at T (no rotation, nothing is modulated)".into(),
                velocity: d.velocity_at_end().map(|e| dphi0(&e)),
                position: d.position_at_end().map(|e| dphi0(&e)),
            }
        }
        Platform::Continuous(_) => {
            let d = derive(Variant::new(
                Model::Paper,
                AngleTreatment::Exact,
                Periods::Whole,
            ));
            let period = Expr::constant(rational(2, 1))
                * Expr::var(Var::Pi)
                * Expr::var(Var::Rate).inverse().expect("w is a monomial");
            let at_period = |e: &Expr| {
                dphi0(
                    &e.substitute(&Var::Time, &period)
                        .expect("T is a polynomial variable"),
                )
            };
            CycleErrors {
                per: "per period T_c = 2*pi/w".into(),
                velocity: d.velocity_at_end().map(|e| at_period(&e)),
                position: d.position_at_end().map(|e| at_period(&e)),
            }
        }
        Platform::Schedule(s) => {
            let d = derive_schedule(s, Model::Paper, AngleTreatment::Exact, 0.0)?;
            let (v, p) = if d.cycles_to_identity == 1 {
                d.cycle_end
            } else {
                d.super_cycle_end
            };
            CycleErrors {
                per: if d.cycles_to_identity == 1 {
                    format!("per cycle T_c = {} s", Expr::constant(d.cycle.clone()))
                } else {
                    format!(
                        "per super-cycle of {} cycles, {} s (the cycle alone does not return to C = I)",
                        d.cycles_to_identity,
                        Expr::constant(d.cycle.clone() * rational(d.cycles_to_identity as i64, 1))
                    )
                },
                velocity: v,
                position: p,
            }
        }
    })
}

/// Every error parameter of the specific force, family by family in the
/// canonical order of their terms (their symbols' declared `order`): Δ0x
/// … α_zy.
pub fn parameters() -> Vec<Var> {
    let mut families = Source::ALL.map(|s| s.family());
    families.sort_by_key(|f| f.symbols.order);
    families.iter().flat_map(|f| f.symbols()).collect()
}

/// The part of `e` that parameter `p` alone leaves (its terms of degree 1).
fn alone(e: &Expr, p: &Var) -> Expr {
    e.filter(|m| m.power(p) == 1)
        .substitute(p, &Expr::one())
        .expect("a polynomial variable")
}

/// The residual table: one row per parameter, ΔV and ΔS per cycle.
pub fn residual_table(scheme: &Scheme, errors: &CycleErrors) -> Table {
    let mut t = Table::new(
        &format!(
            "{}: what each error parameter alone leaves, {} (the paper's model (17) with dphi = 0; dV in m/s, dS in m, per unit of the parameter; A_P symbolic, m/s^2)",
            scheme.name, errors.per
        ),
        &[
            ("parameter", Align::Left),
            ("dV", Align::Left),
            ("dS", Align::Left),
        ],
    );
    let vector = |v: &Vector3<Expr>| {
        let plain: Vec<String> = v.iter().map(|e| e.collected().to_string()).collect();
        let latex: Vec<String> = v.iter().map(|e| e.collected().latex()).collect();
        if v.iter().all(Expr::is_empty) {
            Cell::math("0 (cancelled)", "0")
        } else {
            Cell::math(
                &format!("[{}]", plain.join(", ")),
                &format!("\\begin{{bmatrix}}{}\\end{{bmatrix}}^T", latex.join(" & ")),
            )
        }
    };
    for p in parameters() {
        let v = errors.velocity.map(|e| alone(&e, &p));
        let s = errors.position.map(|e| alone(&e, &p));
        t.push(vec![
            Cell::math(&p.to_string(), &p.latex()),
            vector(&v),
            vector(&s),
        ]);
    }
    t
}

/// One scheme's figures for a scenario: value at T and max over [0, T] of
/// the horizontal (x, z) norm, and the vertical (y) channel at T.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SchemeFigures {
    /// The angle error Δφ applied, rad: the scenario's for a scheme that
    /// turns about y only, 0 for one that turns about x or z (Δφ is the
    /// y angle sensor's error).
    pub angle_error: f64,
    /// |ΔV_xz(T)|, m/s.
    pub velocity_at_end: f64,
    /// max over [0, T] of |ΔV_xz|, m/s, for any T from one period's forms
    /// and the growth law ([`run_horizontal_maxima`]); NaN when not
    /// computed (`max_refused`, or the own platform by quadrature).
    pub velocity_max: f64,
    /// |ΔS_xz(T)|, m.
    pub position_at_end: f64,
    /// max over [0, T] of |ΔS_xz|, m, likewise.
    pub position_max: f64,
    /// max |ΔV_xz| and max |ΔS_xz| with the first time each is reached
    /// and whether it is reached again every period (no horizontal drift);
    /// `None` when not computed.
    pub maxima: [Option<RunMaximum>; 2],
    /// Why the maxima were not computed (one period's search refused).
    pub max_refused: Option<RunMaximumError>,
    /// ΔV_y(T), m/s.
    pub vertical_velocity: f64,
    /// ΔS_y(T), m.
    pub vertical_position: f64,
}

/// The figures of `scheme` for the errors, motion and T of `scenario`, in
/// `model` (Δφ taken from the scenario only for schemes about y).
pub fn figures(
    scenario: &Scenario,
    scheme: &Scheme,
    model: Model,
) -> Result<SchemeFigures, ScheduleDerivationError> {
    Ok(figures_and_samples(scenario, scheme, model, &[])?.0)
}

/// [`figures`], and ΔV, ΔS (x y z) at each of `times`, from the same
/// closed forms (derived once): the data of a figure of error growth.
pub fn figures_and_samples(
    scenario: &Scenario,
    scheme: &Scheme,
    model: Model,
    times: &[f64],
) -> Result<(SchemeFigures, Vec<ErrorVectors>), ScheduleDerivationError> {
    let about_y = match &scheme.platform {
        Platform::Continuous(_) => true,
        Platform::Schedule(s) => s.about_y_only(),
    };
    let dphi = if about_y { scenario.angle_error } else { 0.0 };
    let forms = PlatformForms::new(&scheme.platform, model, AngleTreatment::Exact, dphi)?;
    Ok(figures_from_forms(scenario, &forms, dphi, times))
}

/// Why the scenario's own platform has no row in the comparison.
#[derive(Debug, thiserror::Error)]
pub enum OwnPlatformError {
    /// Its exact forms are refused for a reason the quadrature shares.
    #[error(transparent)]
    Derivation(ScheduleDerivationError),
    /// Its exact forms are refused for their size, and the quadrature too.
    #[error("{refused}; and the quadrature instead: {quadrature}")]
    Quadrature {
        /// Why the exact forms were refused.
        refused: ScheduleDerivationError,
        /// Why the quadrature was.
        quadrature: QuadratureError,
    },
}

/// The figures of the scenario's own platform, under `eval`'s rules: its
/// Δφ as given (an error when a stage turns off y, not a silent 0), and
/// for a schedule whose exact forms are refused for their size
/// ([`ScheduleDerivationError::is_size_limit`]), its values at T by the
/// double-double quadrature within `max_quadrature_work`, its maxima not
/// searched (NaN); the quadrature's values are returned then.
pub fn own_platform_figures(
    scenario: &Scenario,
    model: Model,
    max_quadrature_work: f64,
) -> Result<(SchemeFigures, Option<QuadratureValues>), OwnPlatformError> {
    let dphi = scenario.angle_error;
    match PlatformForms::new(&scenario.platform, model, AngleTreatment::Exact, dphi) {
        Ok(forms) => Ok((figures_from_forms(scenario, &forms, dphi, &[]).0, None)),
        Err(refused) if refused.is_size_limit() => {
            let q = quadrature_at_end(scenario, model, AngleTreatment::Exact, max_quadrature_work)
                .map_err(|quadrature| OwnPlatformError::Quadrature {
                    refused,
                    quadrature,
                })?;
            let horizontal = |v: [f64; 3]| v[0].hypot(v[2]);
            let figures = SchemeFigures {
                angle_error: dphi,
                velocity_at_end: horizontal(q.velocity),
                velocity_max: f64::NAN,
                position_at_end: horizontal(q.position),
                position_max: f64::NAN,
                maxima: [None; 2],
                max_refused: None,
                vertical_velocity: q.velocity[1],
                vertical_position: q.position[1],
            };
            Ok((figures, Some(q)))
        }
        Err(e) => Err(OwnPlatformError::Derivation(e)),
    }
}

/// [`figures_and_samples`] from prepared forms.
fn figures_from_forms(
    scenario: &Scenario,
    forms: &PlatformForms,
    dphi: f64,
    times: &[f64],
) -> (SchemeFigures, Vec<ErrorVectors>) {
    let value = |v: &Var| match v {
        v if *v == angle_error() => Some(dphi),
        other => scenario.value(other),
    };
    let bound = forms.with_values(&value).expect("every value is given");
    let at = |t: f64| bound(t).expect("every value is given");
    let horizontal = |v: [f64; 3]| v[0].hypot(v[2]);
    let (v, s) = at(scenario.duration);
    let maxima = run_horizontal_maxima(forms, &value, scenario.duration);
    let (max, max_refused) = match maxima {
        Ok(m) => (m.map(Some), None),
        Err(e) => ([None; 2], Some(e)),
    };
    let figures = SchemeFigures {
        angle_error: dphi,
        velocity_at_end: horizontal(v),
        velocity_max: max[0].map_or(f64::NAN, |m| m.value),
        position_at_end: horizontal(s),
        position_max: max[1].map_or(f64::NAN, |m| m.value),
        maxima: max,
        max_refused,
        vertical_velocity: v[1],
        vertical_position: s[1],
    };
    (figures, times.iter().map(|&t| at(t)).collect())
}

/// The comparison table of `schemes` for one scenario.
pub fn comparison_table(
    scenario: &Scenario,
    rows: &[(String, SchemeFigures)],
    model: Model,
) -> Table {
    let mut t = Table::new(
        &format!(
            "{}: errors at T = {} s under each scheme ({} model; horizontal = |(x, z)|, y = the vertical axis; each scheme's own platform replaces the scenario's; dphi applies only to schemes that turn about y, being the y angle sensor's error; max over [0, T] for any T, from one period's forms and the growth law; '-': max not computed){}",
            scenario.name,
            scenario.duration,
            model.name(),
            maxima_notes(rows)
        ),
        &[
            ("scheme", Align::Left),
            ("dphi, rad", Align::Right),
            ("dV_xz at T, m/s", Align::Right),
            ("max dV_xz, m/s", Align::Right),
            ("dS_xz at T, m", Align::Right),
            ("max dS_xz, m", Align::Right),
            ("dV_y at T, m/s", Align::Right),
            ("dS_y at T, m", Align::Right),
        ],
    );
    // Five significant digits, as `1.4267e2` in text, 1.4267×10² in LaTeX.
    let g = |x: f64| Cell::scientific(x, 4);
    for (name, f) in rows {
        t.push(vec![
            name.clone().into(),
            format!("{}", f.angle_error).into(),
            g(f.velocity_at_end),
            g(f.velocity_max),
            g(f.position_at_end),
            g(f.position_max),
            g(f.vertical_velocity),
            g(f.vertical_position),
        ]);
    }
    t
}

/// What the table's max columns do not show: the rows whose maximum
/// repeats every period (as `eval` says), and why a max was not computed.
fn maxima_notes(rows: &[(String, SchemeFigures)]) -> String {
    let mut notes = String::new();
    for (column, which) in [("max dV_xz", 0), ("max dS_xz", 1)] {
        let repeating: Vec<String> = rows
            .iter()
            .filter_map(|(name, f)| {
                let m = f.maxima[which]?;
                m.repeats_every.map(|p| {
                    format!(
                        "{name} (first at t = {} s, again every {} s)",
                        six_digits(m.time),
                        six_digits(p)
                    )
                })
            })
            .collect();
        if !repeating.is_empty() {
            notes += &format!(
                "; {column} repeats every period under {}",
                repeating.join(", ")
            );
        }
    }
    for (name, f) in rows {
        if let Some(e) = &f.max_refused {
            notes += &format!("; {name}: max not computed, {e}");
        }
    }
    notes
}

/// A time in s, to 6 significant digits (as `1.23457e9` past 1e6 s).
fn six_digits(t: f64) -> String {
    if t == 0.0 || !(1e-3..1e6).contains(&t.abs()) {
        return format!("{t:.5e}");
    }
    // 1e-3 ≤ |t| < 1e6: 0 to 8 decimals.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let decimals = (5 - t.abs().log10().floor() as i32).max(0) as usize;
    format!("{t:.decimals$}")
}
