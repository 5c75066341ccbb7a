//! Table 2 against the STIM300 datasheet noise, as [`Table`]s and as the
//! finding: the σ at T and the excess in σ ([`sigma_table`]), the law of
//! the maximum over [0, T] from noise alone ([`maximum_table`]), and what
//! they say of the excess of mode 2 ([`finding`]), every figure from
//! [`Table2Noise`].

use crate::model::scenario::Scenario;
use crate::output::figures::data::Fig3;
use crate::output::figures::noise_bands::add_noise_bands;
use crate::output::format::escape::escape;
use crate::output::format::table::{Align, Table};
use crate::paper::stim300_noise::{BIAS_INSTABILITY, VELOCITY_RANDOM_WALK};
use crate::paper::stim300_noise::{CORRELATION_TIMES, stim300_noise};
use crate::paper::table2::Row;
use crate::paper::table2_noise::{NoiseRow, Table2Noise, Table2NoiseError, table2_noise};

/// The level below which a fraction of runs is called rare, in the
/// finding: the usual 5 %.
pub const RARE: f64 = 0.05;

/// The noise, in words, for captions.
fn noise_words() -> String {
    format!(
        "STIM300 datasheet noise (TS1524 rev. 9, 10 g accelerometers; 0.07 m/s/√h would give 7/6 of the white part): VRW {VELOCITY_RANDOM_WALK} m/s/√h, Gauss–Markov bias σ = 0.05 mg = {BIAS_INSTABILITY:.4e} m/s²"
    )
}

/// Decimals for a value of `unit`.
fn value(x: f64) -> String {
    format!("{x:.4}")
}

/// "33.0 ± 2.7 %".
fn percent(fraction: f64, standard_error: f64) -> String {
    format!("{:.1} ± {:.1} %", 100.0 * fraction, 100.0 * standard_error)
}

/// Table 2, noise: per row and mode, the experiment's excess over rotmod's
/// maximum, and for each τ the σ at T from noise alone and the excess in σ.
pub fn sigma_table(noise: &Table2Noise) -> Table {
    let [t1, t2] = noise.correlation_times;
    let (s1, k1) = (
        format!("σ at T, τ = {t1} s"),
        format!("excess/σ, τ = {t1} s"),
    );
    let (s2, k2) = (
        format!("σ at T, τ = {t2} s"),
        format!("excess/σ, τ = {t2} s"),
    );
    let columns = [
        ("quantity", Align::Left),
        ("mode", Align::Right),
        ("excess = experiment − max", Align::Right),
        (s1.as_str(), Align::Right),
        (k1.as_str(), Align::Right),
        (s2.as_str(), Align::Right),
        (k2.as_str(), Align::Right),
    ];
    let caption = format!(
        "Table 2, noise: the experiment's excess over rotmod's maximum, and the 1σ at T of the error from noise alone (closed form), {}",
        noise_words()
    );
    let mut table = Table::new(&caption, &columns);
    for r in &noise.rows {
        for mode in 0..2 {
            table.push(vec![
                format!("{}, {}", r.quantity, r.unit).into(),
                (mode + 1).to_string().into(),
                value(r.excess[mode]).into(),
                value(r.sigma[0][mode]).into(),
                format!("{:.2}", r.excess_sigmas(0, mode)).into(),
                value(r.sigma[1][mode]).into(),
                format!("{:.2}", r.excess_sigmas(1, mode)).into(),
            ]);
        }
    }
    table
}

/// The Monte-Carlo's setting, in words: runs, rate, seed.
pub fn monte_carlo_words(noise: &Table2Noise) -> String {
    format!(
        "{} runs for mode 1 and {} for mode 2 per τ, sampled at {} Hz, seeds {} + k (the sampled maximum of ΔV falls short by about {:.1e} m/s)",
        noise.runs[0],
        noise.runs[1],
        noise.rate,
        noise.seed,
        noise.velocity_sampling_bias()
    )
}

/// Table 2, maximum: per row, mode and τ, the median and 95th percentile
/// of max |error| over [0, T] from noise alone, and the fraction of runs
/// in which it reaches the row's excess.
pub fn maximum_table(noise: &Table2Noise) -> Table {
    let columns = [
        ("quantity", Align::Left),
        ("mode", Align::Right),
        ("τ, s", Align::Right),
        ("excess", Align::Right),
        ("median of max", Align::Right),
        ("95 % of max", Align::Right),
        ("P(max ≥ excess)", Align::Right),
    ];
    let caption = format!(
        "Table 2, maximum over [0, T] of the |error| from noise alone (Monte-Carlo: {}), {}",
        monte_carlo_words(noise),
        noise_words()
    );
    let mut table = Table::new(&caption, &columns);
    for r in &noise.rows {
        for mode in 0..2 {
            for (k, tau) in noise.correlation_times.iter().enumerate() {
                let law = &r.maximum[k][mode];
                table.push(vec![
                    format!("{}, {}", r.quantity, r.unit).into(),
                    (mode + 1).to_string().into(),
                    tau.to_string().into(),
                    value(r.excess[mode]).into(),
                    value(law.median).into(),
                    value(law.p95).into(),
                    // No excess (the experiment under rotmod's maximum):
                    // "reached in 100 %" would read as a finding.
                    if r.excess[mode] <= 0.0 {
                        "no excess".into()
                    } else {
                        percent(law.reach, law.standard_error).into()
                    },
                ]);
            }
        }
    }
    table
}

/// How the runs place the fraction p̂ ± s against [`RARE`]: −1 below it
/// (p̂ + 2s < 5 %, or no run at all reaching, then under 3/N at 95 %),
/// +1 above (p̂ − 2s > 5 %), 0 when they cannot tell.
fn against_rare(fraction: f64, standard_error: f64, runs: u64) -> i8 {
    let upper = if fraction == 0.0 {
        3.0 / runs as f64
    } else {
        fraction + 2.0 * standard_error
    };
    if upper < RARE {
        -1
    } else if fraction - 2.0 * standard_error > RARE {
        1
    } else {
        0
    }
}

/// One mode-2 row in words: its excess in σ and how often noise reaches it,
/// for both τ.
fn row_words(noise: &Table2Noise, r: &NoiseRow) -> (String, Vec<i8>) {
    let runs = noise.runs[1];
    let mut parts = Vec::new();
    let mut places = Vec::new();
    for (k, tau) in noise.correlation_times.iter().enumerate() {
        let law = &r.maximum[k][1];
        parts.push(format!(
            "τ = {tau} s: {:.2} σ (σ = {} {}), reached in {}",
            r.excess_sigmas(k, 1),
            value(r.sigma[k][1]),
            r.unit,
            percent(law.reach, law.standard_error)
        ));
        places.push(against_rare(law.reach, law.standard_error, runs));
    }
    let text = format!(
        "{}: excess {} {} ({})",
        r.quantity,
        value(r.excess[1]),
        r.unit,
        parts.join("; ")
    );
    (text, places)
}

/// The finding: does noise alone explain the excess of mode 2 over
/// rotmod's maximum, in x and in z? Every figure is computed; the
/// conclusion per axis is only what the fractions allow against [`RARE`]
/// (two standard errors).
pub fn finding(noise: &Table2Noise) -> String {
    let mut out = format!(
        "Does the noise explain the excess of mode 2? With the {}, the experiment's excess over rotmod's maximum in mode 2, in σ at T of the error from noise alone, and the fraction of Monte-Carlo runs ({} runs, {} Hz, seeds {} + k) in which the maximum over [0, T] of the |error| from noise alone reaches it:",
        noise_words(),
        noise.runs[1],
        noise.rate,
        noise.seed
    );
    for axis in ['x', 'z'] {
        let rows: Vec<&NoiseRow> = noise
            .rows
            .iter()
            .filter(|r| r.quantity.ends_with(axis))
            .collect();
        let mut places = Vec::new();
        let mut texts = Vec::new();
        for r in rows {
            let (text, p) = row_words(noise, r);
            texts.push(text);
            places.extend(p);
        }
        let verdict = if places.iter().any(|p| *p < 0) {
            format!(
                "noise alone reaches an excess of {axis} in fewer than {:.0} % of runs: it does not explain it alone",
                100.0 * RARE
            )
        } else if places.iter().all(|p| *p > 0) {
            format!(
                "noise alone reaches both excesses of {axis} in more than {:.0} % of runs: noise can explain them",
                100.0 * RARE
            )
        } else {
            format!(
                "the runs cannot tell whether noise alone reaches the excesses of {axis} in more or fewer than {:.0} % of runs: noise may explain them or not",
                100.0 * RARE
            )
        };
        out.push_str(&format!(" In {axis}, {}; {verdict}.", texts.join("; ")));
    }
    out
}

/// The files of the two tables' LaTeX, as `reproduce` writes them.
pub const SIGMA_TEX: &str = "table2-noise.tex";
/// See [`SIGMA_TEX`].
pub const MAXIMUM_TEX: &str = "table2-maximum.tex";

/// The report's section on the noise: the finding and the two tables
/// ([`SIGMA_TEX`], [`MAXIMUM_TEX`]), each scaled to the text width when
/// wider.
pub fn noise_section_tex(noise: &Table2Noise) -> String {
    let fit = |file: &str| {
        format!(
            "\\resizebox{{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}}{{!}}{{\\input{{{file}}}}}"
        )
    };
    format!(
        "\\section*{{Table 2 against the sensor noise}}\n\\noindent {}\n\n\\medskip\n\\noindent {}\n\n\\noindent{{\\small {}}}\n\n\\medskip\n\\noindent {}\n\n\\noindent{{\\small {}}}\n",
        escape(&finding(noise)),
        escape(&sigma_table(noise).caption),
        fit(SIGMA_TEX),
        escape(&maximum_table(noise).caption),
        fit(MAXIMUM_TEX)
    )
}

/// What `reproduce` writes of Table 2 against the noise.
pub(crate) struct NoiseArtifacts {
    /// The figures.
    pub figures: Table2Noise,
    /// The files: name and text.
    pub files: Vec<(String, String)>,
    /// The report's section.
    pub section: String,
}

/// The noise figures of Table 2 and their files, for the paper's own
/// experiment (`is_paper`; another scenario has no experiment to weigh):
/// [`SIGMA_TEX`], [`MAXIMUM_TEX`] and `table2-noise.md`.
pub(crate) fn noise_artifacts(
    scenario: &Scenario,
    rows: &[Row],
    is_paper: bool,
) -> Result<Option<NoiseArtifacts>, Table2NoiseError> {
    if !is_paper {
        return Ok(None);
    }
    let figures = table2_noise(rows, &scenario.with_rate(0.0), scenario)?;
    let files = vec![
        (SIGMA_TEX.to_string(), sigma_table(&figures).latex()),
        (MAXIMUM_TEX.to_string(), maximum_table(&figures).latex()),
        ("table2-noise.md".to_string(), noise_markdown(&figures)),
    ];
    let section = noise_section_tex(&figures);
    Ok(Some(NoiseArtifacts {
        figures,
        files,
        section,
    }))
}

/// The correlation time of the bands of Fig. 3, s: the longer one, whose
/// σ is the larger in mode 1 (in mode 2 the two differ by under 0.2 %).
pub const FIG3_CORRELATION_TIME: f64 = CORRELATION_TIMES[1];

/// Fig. 3's noise bands: the datasheet noise (τ = [`FIG3_CORRELATION_TIME`])
/// on the paper's experiment, the scenario's own `[noise]` on another, none
/// when it has none.
pub(crate) fn fig3_noise(
    fig: &mut Fig3,
    scenario: &Scenario,
    is_paper: bool,
) -> Result<(), Table2NoiseError> {
    let (noise, words) = if is_paper {
        (
            stim300_noise(FIG3_CORRELATION_TIME),
            format!(
                "noise bands: ±1σ, ±3σ of the error from noise alone; STIM300 datasheet: VRW {VELOCITY_RANDOM_WALK} m/s/√h, Gauss–Markov bias σ = 0.05 mg, τ = {FIG3_CORRELATION_TIME} s"
            ),
        )
    } else if let Some(n) = &scenario.noise {
        (
            n.clone(),
            "noise bands: ±1σ, ±3σ of the error from the scenario's [noise] alone".to_string(),
        )
    } else {
        return Ok(());
    };
    add_noise_bands(fig, scenario, &noise, &words)
        .map_err(|source| Table2NoiseError::Bands { source })
}

/// The Markdown of both tables with their captions, and the finding.
pub fn noise_markdown(noise: &Table2Noise) -> String {
    let (sigma, maximum) = (sigma_table(noise), maximum_table(noise));
    format!(
        "{}\n\n{}\n{}\n\n{}\n{}\n",
        sigma.caption,
        sigma.markdown(),
        maximum.caption,
        maximum.markdown(),
        finding(noise)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_place_against_five_percent_follows_two_standard_errors() {
        assert_eq!(against_rare(0.33, 0.027, 300), 1);
        assert_eq!(against_rare(0.07, 0.015, 300), 0);
        assert_eq!(against_rare(0.01, 0.006, 300), -1);
        // None of 300: under 1 % at 95 %.
        assert_eq!(against_rare(0.0, 0.0, 300), -1);
        // None of 20 says nothing against 5 %.
        assert_eq!(against_rare(0.0, 0.0, 20), 0);
    }
}
