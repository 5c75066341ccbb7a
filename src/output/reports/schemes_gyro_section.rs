//! The gyro section of `reproduce`'s report (issue 18): the gyros' part
//! of the errors at T under each shipped scheme (the table of `rotmod
//! schemes --scenario` for a scenario with `[gyroscopes]`), a figure of
//! |ψ| and one of the gyro-induced horizontal position error against
//! time per scheme, and a sentence on what they show.
//!
//! The paper models the accelerometers alone, and its STIM300 scenario
//! has no gyro figures: without a `[gyroscopes]` table of its own, the
//! report's scenario takes the gyro errors of the shipped
//! `scenarios/rins-tactical.toml` ([`GYRO_SOURCE_FILE`]: bias 1 deg/h,
//! scale 100 ppm, non-orthogonality 50 µrad, gyros on the block), and the
//! section says so. Its motion, rate and T are the report's scenario's.

use crate::model::gyro::Mount;
use crate::model::scenario::Scenario;
use crate::model::sources::Source;
use crate::numeric::forms::gyro::GyroForms;
use crate::numeric::gyro_evaluation::GyroEvaluation;
use crate::output::figures::scheme_growth::{
    GrowthCurve, GrowthQuantity, SchemeGrowth, growth_point_times, growth_times,
};
use crate::output::format::escape::escape;
use crate::output::format::table::Table;
use crate::output::reports::schemes_gyro_comparison::{gyro_at_end, gyro_comparison_table};
use crate::output::reports::schemes_section::SchemesError;

/// The shipped scenario whose `[gyroscopes]` table the report takes when
/// its own scenario has none.
pub const GYRO_SOURCE_FILE: &str = "scenarios/rins-tactical.toml";

const GYRO_SOURCE: &str = include_str!("../../../scenarios/rins-tactical.toml");

/// The pgfplots data of the figure of |ψ|.
pub const GYRO_ATTITUDE_DATA_FILE: &str = "gyro-psi.dat";

/// The pgfplots data of the figure of the gyros' |ΔS_xz|.
pub const GYRO_POSITION_DATA_FILE: &str = "gyro-position.dat";

/// One arcsecond, rad.
const ARCSEC: f64 = std::f64::consts::PI / 180.0 / 3600.0;

/// The gyro section: its table, its two figures and what they show.
pub struct GyroSection {
    /// The gyros' part at T per scheme (`gyro-schemes.tex`, `.md`).
    pub table: Table,
    /// |ψ|(t) per scheme, arcsec.
    pub attitude: SchemeGrowth,
    /// The gyros' |ΔS_xz|(t) per scheme, km.
    pub position: SchemeGrowth,
    /// Where the gyro errors come from and what the table shows, LaTeX.
    pub text: String,
}

/// `scenario` with its gyro errors: its own `[gyroscopes]` table, or that
/// of [`GYRO_SOURCE_FILE`]; and where they come from, in words.
pub fn with_gyros(scenario: &Scenario) -> Result<(Scenario, String), SchemesError> {
    if let Some(mount) = scenario.gyro_mount {
        return Ok((
            scenario.clone(),
            format!(
                "the [gyroscopes] table of the scenario itself (mount = \"{}\")",
                mount.name()
            ),
        ));
    }
    let source = Scenario::parse(GYRO_SOURCE, GYRO_SOURCE_FILE).map_err(|e| SchemesError {
        scheme: "(gyro errors)".into(),
        reason: e.to_string(),
    })?;
    let mut with = scenario.clone();
    for family in Source::GYROSCOPES {
        with.errors.insert(family, source.error(family));
    }
    with.gyro_mount = source.gyro_mount;
    let mount = source.gyro_mount.map_or("none", Mount::name);
    Ok((
        with,
        format!(
            "those of the [gyroscopes] table of {GYRO_SOURCE_FILE} (bias 1 deg/h, scale 100 ppm, non-orthogonality 50 urad per axis, signs as in the file; mount = \"{mount}\"), since the paper gives none for its STIM300"
        ),
    ))
}

/// The gyro section for `scenario` ([`with_gyros`] supplies its gyros).
pub fn gyro_section(scenario: &Scenario) -> Result<GyroSection, SchemesError> {
    let own = scenario.gyro_mount.is_some();
    let (scenario, source) = with_gyros(scenario)?;
    let mount = scenario.gyro_mount.unwrap_or(Mount::Block);
    let times = growth_times(scenario.duration);
    let value = |v: &crate::algebra::symbol::Var| scenario.value(v);
    let mut rows = Vec::new();
    let (mut attitude, mut position) = (Vec::new(), Vec::new());
    for scheme in crate::model::schedule::schemes::shipped_schemes() {
        let failed = |reason: String| SchemesError {
            scheme: scheme.name.clone(),
            reason: format!("the gyros: {reason}"),
        };
        let at_end = gyro_at_end(&scenario, &scheme.platform).map_err(|e| failed(e.to_string()))?;
        // The curves from the forms `gyro_at_end` evaluates at T.
        let forms = GyroForms::new(&scheme.platform, mount).map_err(|e| failed(e.to_string()))?;
        let bound = forms
            .bind(&value)
            .ok_or_else(|| failed("a value of the gyro forms is missing".into()))?;
        let (mut psi, mut s) = (Vec::new(), Vec::new());
        for &t in &times {
            let [p, _, ds] = bound.eval(t);
            psi.push(p.norm() / ARCSEC);
            s.push(ds[0].hypot(ds[2]) / 1e3);
        }
        if !psi.iter().chain(&s).all(|x| x.is_finite()) {
            return Err(failed(format!(
                "the gyro errors of {} are not finite numbers over [0, {} s]",
                scenario.name, scenario.duration
            )));
        }
        attitude.push(GrowthCurve::from_samples(&scheme.name, &psi));
        position.push(GrowthCurve::from_samples(&scheme.name, &s));
        rows.push((scheme.name.clone(), at_end));
    }
    let table = gyro_comparison_table(&scenario, &rows);
    let errors = format!(
        "gyro errors: {}; motion and T of {}",
        if own {
            "the scenario's own [gyroscopes]"
        } else {
            GYRO_SOURCE_FILE
        },
        scenario.name
    );
    let growth = |title: &str, quantity, data_file: &str, curves| SchemeGrowth {
        title: title.into(),
        errors: errors.clone(),
        times: growth_point_times(scenario.duration),
        curves,
        quantity,
        data_file: data_file.into(),
    };
    let attitude = growth(
        "Attitude error per rotation scheme: |psi| of the gyros",
        GrowthQuantity {
            name: "attitude error".into(),
            symbol: "|psi|".into(),
            symbol_tex: "$|\\psi|$".into(),
            unit: "arcsec".into(),
        },
        GYRO_ATTITUDE_DATA_FILE,
        attitude,
    );
    let position = growth(
        "Gyro-induced horizontal position error per rotation scheme",
        GrowthQuantity {
            name: "gyro-induced horizontal position error".into(),
            ..GrowthQuantity::horizontal_position()
        },
        GYRO_POSITION_DATA_FILE,
        position,
    );
    let text = format!(
        "{} Table: {}.",
        gyro_sentence(&scenario, &source, &rows),
        escape(&table.caption)
    );
    Ok(GyroSection {
        table,
        attitude,
        position,
        text,
    })
}

/// Where the gyro errors come from, and which schemes leave the largest
/// and smallest |ψ(T)| and gyro |ΔS_xz(T)|, as LaTeX.
fn gyro_sentence(scenario: &Scenario, source: &str, rows: &[(String, GyroEvaluation)]) -> String {
    let psi = |g: &GyroEvaluation| {
        let [x, y, z] = g.attitude_error;
        (x * x + y * y + z * z).sqrt() / ARCSEC
    };
    let position = |g: &GyroEvaluation| g.position_error[0].hypot(g.position_error[2]);
    let extremes = |f: &dyn Fn(&GyroEvaluation) -> f64| {
        let by = |a: &&(String, _), b: &&(String, _)| f(&a.1).total_cmp(&f(&b.1));
        let low = rows.iter().min_by(by)?;
        let high = rows.iter().max_by(by)?;
        Some(((high.0.clone(), f(&high.1)), (low.0.clone(), f(&low.1))))
    };
    let mut text = format!(
        "The paper models the accelerometers alone. The gyro errors of this section are {source}, with the motion, rate and T of {}; the sections above leave the gyros out.",
        scenario.name
    );
    if let (Some(((hp, vp), (lp, wp))), Some(((hs, vs), (ls, ws)))) =
        (extremes(&psi), extremes(&position))
    {
        text += &format!(
            " At T = {} s, |psi| is {vp:.3e} arcsec under {hp} (the largest) and {wp:.3e} arcsec under {lp} (the smallest); the gyros add {vs:.3e} m of horizontal position error under {hs} and {ws:.3e} m under {ls}.",
            scenario.duration
        );
    }
    escape(&text)
}
