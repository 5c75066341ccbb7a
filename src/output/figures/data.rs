//! The data of the figures: Fig. 3 (the paper's, re-drawn from the closed
//! forms and the simulation) and the efficiency of auto-compensation
//! against operating time. Drawn by [`svg`](super::svg).

use crate::algebra::symbol::Var;
use crate::model::derivation::{derive, static_errors};
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::scenario::Scenario;
use crate::numeric::forms::evaluate::ClosedForms;
use crate::numeric::forms::maximum::maximum_abs;
use crate::numeric::simulate::{SAMPLE_RATE, Series, SeriesRequest, simulate};
use crate::output::figures::curve::{Curve, Role};
use crate::output::figures::envelope::{Bin, bins, every_nth};

/// One panel of Fig. 3.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The panel's title, with its letter.
    pub title: String,
    /// The y axis label, with its unit.
    pub y_label: String,
    /// The unit of the values, `m/s` or `km`.
    pub unit: String,
    /// The time the panel spans, minutes.
    pub window: (f64, f64),
    /// How an envelope was taken, e.g. "band: envelope of each period
    /// (9.973 s), thick line: its mean; markers: every 10th"; empty for a
    /// panel of plain curves.
    pub sampling: String,
    /// Closed-form curves (lines; an upper and lower envelope as a band).
    pub closed: Vec<Curve>,
    /// Simulated samples (markers).
    pub simulated: Vec<Curve>,
    /// The mode, 1 (static) or 2 (rotating).
    pub mode: usize,
    /// Bands of the noise around the closed forms (empty for none; see
    /// `output::noise_bands::add_noise_bands`).
    pub noise: Vec<crate::output::figures::curve::Band>,
}

/// Fig. 3: velocity (A, B) and position (C, D) errors, mode 1 then mode 2;
/// when mode 2 spans many periods and oscillates visibly, its panel draws
/// the envelope and mean of each period, and a detail panel ("B, detail")
/// shows its last few periods in full.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig3 {
    /// Panels A-D, then the details.
    pub panels: Vec<Panel>,
    /// What the noise bands show, for the legend; empty for none.
    pub noise: String,
}

/// Mode 2 over more periods than this draws as envelope and mean (when
/// its oscillation shows), with a detail panel of its last periods: up to
/// 20 periods, a line still shows each period.
pub const ENVELOPE_MIN_PERIODS: f64 = 20.0;
/// The periods a detail panel shows in full, the last of the run.
pub const DETAIL_PERIODS: f64 = 4.0;
/// At most this many bins (of whole periods) per envelope.
const MAX_BINS: f64 = 600.0;
/// Closed-form samples per period for the envelope: the peak of the
/// second harmonic is then found within 1 − cos(π/128) ≈ 0.03 % of its
/// amplitude.
pub(crate) const CLOSED_SAMPLES_PER_PERIOD: f64 = 256.0;
/// Simulated samples kept per period for the envelope: the peak of the
/// second harmonic within 0.03 % of the amplitude, its mean (trapezoidal
/// over the period) within (4π/256)²/12 = 0.02 %; and the fewest with
/// which it is drawn at all.
const SIMULATED_SAMPLES_PER_PERIOD: f64 = 256.0;
const FEWEST_SIMULATED_PER_PERIOD: f64 = 32.0;
/// The most simulated samples kept (7 f64 each: 56 MB).
const MAX_SIMULATED_SAMPLES: f64 = 1e6;
/// Markers per simulated curve in a panel of the whole run.
const MARKERS: usize = 60;
/// Markers per period in a detail panel.
const DETAIL_MARKERS_PER_PERIOD: f64 = 16.0;
/// An oscillation narrower than this fraction of the panel's range does
/// not show: the curve is drawn as it is.
const VISIBLE: f64 = 0.01;

fn forms(rotating: bool) -> ClosedForms {
    if rotating {
        ClosedForms::new(&derive(Variant::new(
            Model::Paper,
            AngleTreatment::Exact,
            Periods::Any,
        )))
    } else {
        ClosedForms::new(&static_errors())
    }
}

/// The paper's ω of `s`: its continuous rate. The paper's figures are of
/// continuous rotation (`reproduce` refuses a schedule before it comes
/// here); a schedule is drawn as the static platform it would be at ω = 0.
pub(crate) fn paper_rate(s: &Scenario) -> f64 {
    s.rate().unwrap_or(0.0)
}

/// The platform period of `s`, when it turns.
fn period(s: &Scenario) -> Option<f64> {
    (s.rate().filter(|&w| w > 0.0)).map(|w| std::f64::consts::TAU / w)
}

/// The period of `s` when its run is long enough for an envelope.
pub(crate) fn many_periods(s: &Scenario) -> Option<f64> {
    period(s).filter(|p| s.duration / p >= ENVELOPE_MIN_PERIODS)
}

/// One quantity (velocity or position) of one mode: its closed forms and
/// its simulation, in the panel's units.
struct Source<'a> {
    scenario: &'a Scenario,
    forms: &'a ClosedForms,
    series: &'a Series,
    position: bool,
    scale: f64,
    quantity: &'static str,
}

impl Source<'_> {
    fn closed(&self, axis: usize, t: f64) -> f64 {
        let s = self.scenario;
        let value = |v: &Var| if *v == Var::Time { Some(t) } else { s.value(v) };
        self.forms
            .form(self.position, axis)
            .eval(&value)
            .expect("every value is given")
            * self.scale
    }

    /// The simulated samples of `axis` as (t in s, value).
    fn simulated(&self, axis: usize) -> Vec<(f64, f64)> {
        let values = if self.position {
            &self.series.position
        } else {
            &self.series.velocity
        };
        (self.series.time.iter().zip(values))
            .map(|(t, v)| (*t, v[axis] * self.scale))
            .collect()
    }

    fn label(&self, letter: char, simulated: bool, role: Role) -> String {
        let source = if simulated {
            format!("simulated at {SAMPLE_RATE} Hz")
        } else {
            "closed form".into()
        };
        format!("{} error {letter}, {source}{}", self.quantity, role.words())
    }

    /// The closed form at `points` + 1 times over [from, to], and the
    /// simulation at about `markers` of its own samples in that window.
    fn plain(&self, from: f64, to: f64, points: usize, markers: f64) -> (Vec<Curve>, Vec<Curve>) {
        let (mut closed, mut simulated) = (Vec::new(), Vec::new());
        for (axis, letter) in AXES {
            let pts = (0..=points)
                .map(|k| {
                    let t = from + (to - from) * k as f64 / points as f64;
                    (t / 60.0, self.closed(axis, t))
                })
                .collect();
            closed.push(self.curve(letter, false, Role::Value, pts));
            let window: Vec<(f64, f64)> = (self.simulated(axis).into_iter())
                .filter(|(t, _)| *t >= from - 1e-9 * to)
                .map(|(t, v)| (t / 60.0, v))
                .collect();
            let n = (window.len() as f64 / markers).floor() as usize;
            simulated.push(self.curve(letter, true, Role::Value, every_nth(&window, n)));
        }
        (closed, simulated)
    }

    /// Envelope and mean over bins of whole periods, closed form and
    /// simulated; `None` when the oscillation would not show.
    fn envelope(&self, period: f64) -> Option<(Vec<Curve>, Vec<Curve>, String)> {
        let end = self.scenario.duration;
        let periods = end / period;
        let per_bin = (periods / MAX_BINS).ceil();
        let width = per_bin * period;
        let step = period / CLOSED_SAMPLES_PER_PERIOD;
        let count = (end / step).floor() as usize;
        let mut closed = Vec::new();
        let (mut widest, mut top, mut bottom) = (0.0f64, f64::MIN, f64::MAX);
        for (axis, letter) in AXES {
            let times = (0..=count).map(|k| k as f64 * step).chain([end]);
            let b = bins(times.map(|t| (t, self.closed(axis, t))), width, end);
            for bin in &b {
                widest = widest.max(bin.upper - bin.lower);
                top = top.max(bin.upper);
                bottom = bottom.min(bin.lower);
            }
            closed.extend(self.bin_curves(letter, false, &b));
        }
        if widest <= VISIBLE * (top - bottom) {
            return None;
        }
        let kept_per_period = self.series.time.len() as f64 / periods;
        let mut simulated = Vec::new();
        let (bin, unit) = if per_bin == 1.0 {
            (format!("period ({width:.3} s)"), "period")
        } else {
            (format!("bin of {per_bin} periods ({width:.3} s)"), "bin")
        };
        let mut sampling = format!("band: envelope of each {bin}, thick line: its mean");
        if kept_per_period >= FEWEST_SIMULATED_PER_PERIOD {
            let mut every = 1;
            for (axis, letter) in AXES {
                let b = bins(self.simulated(axis).into_iter(), width, end);
                every = b.len().div_ceil(MARKERS);
                simulated.extend(self.bin_curves(letter, true, &every_nth(&b, every)));
            }
            if every > 1 {
                sampling.push_str(&format!("; markers: every {} {unit}", ordinal(every)));
            }
        } else {
            sampling.push_str(&format!(
                "; simulation not shown: {kept_per_period:.0} samples kept per period, fewer than {FEWEST_SIMULATED_PER_PERIOD}"
            ));
        }
        Some((closed, simulated, sampling))
    }

    fn bin_curves(&self, letter: char, simulated: bool, b: &[Bin]) -> [Curve; 3] {
        let pick = |f: fn(&Bin) -> f64| b.iter().map(|x| (x.middle / 60.0, f(x))).collect();
        [
            self.curve(letter, simulated, Role::Upper, pick(|x| x.upper)),
            self.curve(letter, simulated, Role::Lower, pick(|x| x.lower)),
            self.curve(letter, simulated, Role::Mean, pick(|x| x.mean)),
        ]
    }

    fn curve(&self, letter: char, simulated: bool, role: Role, points: Vec<(f64, f64)>) -> Curve {
        Curve {
            label: self.label(letter, simulated, role),
            axis: letter,
            role,
            points,
        }
    }
}

/// "2nd", "9th", "21st".
fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

const AXES: [(usize, char); 2] = [(0, 'x'), (2, 'z')];

/// The simulated samples to keep for `s`: enough for the envelope of
/// every period when there are many, else a marker every 90 s or so.
fn kept_samples(s: &Scenario) -> usize {
    match many_periods(s) {
        Some(p) => {
            (s.duration / p * SIMULATED_SAMPLES_PER_PERIOD).min(MAX_SIMULATED_SAMPLES) as usize
        }
        None => MARKERS * 10,
    }
}

/// The data of Fig. 3 for `scenario` (mode 2) and the same at rate 0
/// (mode 1): `points` closed-form samples per curve drawn point by point.
pub fn fig3(scenario: &Scenario, points: usize) -> Fig3 {
    let modes = [scenario.with_rate(0.0), scenario.clone()];
    let forms = [forms(false), forms(true)];
    let series: Vec<Series> = (modes.iter())
        .map(|s| {
            // No more rows than the run has samples; a run too short for
            // two samples (under a millisecond) is drawn without points.
            let samples = (s.duration * SAMPLE_RATE).ceil() + 1.0;
            let rows = (kept_samples(s) as f64).min(samples).max(2.0) as u64;
            simulate(
                s,
                Model::Paper,
                SAMPLE_RATE,
                SeriesRequest {
                    points: rows,
                    run: 0,
                },
            )
            .unwrap_or_default()
        })
        .collect();
    let (mut panels, mut details) = (Vec::new(), Vec::new());
    for (quantity, unit, position, scale) in [
        ("velocity", "m/s", false, 1.0),
        ("position", "km", true, 1e-3),
    ] {
        for (mode, s) in modes.iter().enumerate() {
            let source = Source {
                scenario: s,
                forms: &forms[mode],
                series: &series[mode],
                position,
                scale,
                quantity,
            };
            let letter = ["A", "B", "C", "D"][panels.len()];
            let panel =
                |title: String, sampling: String, window: (f64, f64), (closed, simulated)| Panel {
                    title,
                    y_label: format!("{quantity} error, {unit}"),
                    unit: unit.into(),
                    window: (window.0 / 60.0, window.1 / 60.0),
                    sampling,
                    closed,
                    simulated,
                    mode: mode + 1,
                    noise: Vec::new(),
                };
            let title = format!(
                "{letter}: {quantity} error, mode {} (ω = {} rad/s)",
                mode + 1,
                paper_rate(s)
            );
            let run = (0.0, s.duration);
            let envelope = many_periods(s).and_then(|p| Some((p, source.envelope(p)?)));
            match envelope {
                Some((p, (closed, simulated, sampling))) => {
                    let title = format!("{title}: envelope and mean");
                    panels.push(panel(title, sampling, run, (closed, simulated)));
                    let from = s.duration - DETAIL_PERIODS * p;
                    let markers = DETAIL_PERIODS * DETAIL_MARKERS_PER_PERIOD;
                    details.push(panel(
                        format!(
                            "{letter}, detail: {quantity} error, mode {}, the last {DETAIL_PERIODS} periods",
                            mode + 1
                        ),
                        String::new(),
                        (from, s.duration),
                        source.plain(from, s.duration, 800, markers),
                    ));
                }
                None => {
                    let curves = source.plain(0.0, s.duration, points, MARKERS as f64);
                    panels.push(panel(title, String::new(), run, curves));
                }
            }
        }
    }
    // Paper order: A, B velocity (modes 1, 2); C, D position; then details.
    panels.extend(details);
    Fig3 {
        panels,
        noise: String::new(),
    }
}

/// The efficiency of auto-compensation: static over rotating error.
#[derive(Clone, Debug, PartialEq)]
pub struct Efficiency {
    /// (T in hours, |ΔV| static / max |ΔV| rotating over the last period,
    /// |ΔS| static / |ΔS| rotating), horizontal norms.
    pub points: Vec<(f64, f64, f64)>,
}

/// Efficiency against operating time, from 1 min to 24 h, log-spaced.
pub fn efficiency(scenario: &Scenario) -> Efficiency {
    let (rot, sta) = (forms(true), forms(false));
    let horizontal = |v: [f64; 3]| v[0].hypot(v[2]);
    let stat = scenario.with_rate(0.0);
    let points = (0..=40)
        .map(|k| {
            let t = 60.0 * 1440f64.powf(k as f64 / 40.0);
            let at = |f: &ClosedForms, s: &Scenario, t: f64| {
                f.eval(&|v: &Var| if *v == Var::Time { Some(t) } else { s.value(v) })
                    .expect("values")
            };
            let (sv, ss) = at(&sta, &stat, t);
            let period = period(scenario).unwrap_or(t);
            let velocity = maximum_abs(
                &|u| horizontal(at(&rot, scenario, u).0),
                (t - period).max(0.0),
                t,
                paper_rate(scenario),
            )
            .value;
            let (_, rs) = at(&rot, scenario, t);
            (
                t / 3600.0,
                horizontal(sv) / velocity,
                horizontal(ss) / horizontal(rs),
            )
        })
        .collect();
    Efficiency { points }
}
