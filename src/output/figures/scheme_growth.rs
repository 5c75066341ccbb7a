//! The figure of error growth per scheme: the horizontal position error
//! |ΔS_xz|(t) over (0, T] under each shipped scheme, for one scenario's
//! errors, on a log axis; drawn as SVG (plotters) and as pgfplots data and
//! code for the report.
//!
//! A log axis cannot show 0: t = 0 (where every error starts at 0) is not
//! sampled, values under the axis's floor (a power of ten,
//! [`GROWTH_DECADES`] below the largest value) are drawn at the floor and
//! the figure's note says so, and a curve that never reaches the floor is
//! not drawn and its legend entry says why.

use std::fmt::Write as _;

use plotters::prelude::*;

use crate::output::format::escape::escape;

/// Samples per curve, evenly spaced in (0, T]: at T = 90 min one every
/// 2.7 s, a tenth of the shortest turn of a shipped scheme (30 s).
pub const GROWTH_SAMPLES: usize = 2000;

/// Points per curve: each the maximum of the samples in its 1/250 of the
/// run (its upper envelope), so that an error that oscillates through 0
/// does not draw as spikes to the floor of the log axis.
pub const GROWTH_POINTS: usize = 250;

/// Decades the figure spans below its largest value.
pub const GROWTH_DECADES: i32 = 7;

/// The data file of the figure, for pgfplots.
pub const GROWTH_DATA_FILE: &str = "schemes-growth.dat";

/// What a growth figure draws: its axis label as text and LaTeX, and the
/// unit of its values.
#[derive(Clone, Debug, PartialEq)]
pub struct GrowthQuantity {
    /// The axis label before the symbol: `horizontal position error`.
    pub name: String,
    /// The symbol as text: `|dS_xz|`.
    pub symbol: String,
    /// The symbol as LaTeX: `$|\Delta S_{xz}|$`.
    pub symbol_tex: String,
    /// The unit of the values: `km`.
    pub unit: String,
}

impl GrowthQuantity {
    /// The horizontal position error |ΔS_xz|, km.
    pub fn horizontal_position() -> GrowthQuantity {
        GrowthQuantity {
            name: "horizontal position error".into(),
            symbol: "|dS_xz|".into(),
            symbol_tex: "$|\\Delta S_{xz}|$".into(),
            unit: "km".into(),
        }
    }

    /// The axis label: name, `symbol` and unit.
    fn label(&self, symbol: &str) -> String {
        format!("{} {symbol}, {}", self.name, self.unit)
    }
}

/// One scheme's curve.
#[derive(Clone, Debug, PartialEq)]
pub struct GrowthCurve {
    /// The scheme's name.
    pub scheme: String,
    /// The maximum of the quantity over the bin ending at each time of
    /// the figure, in its unit.
    pub values: Vec<f64>,
}

impl GrowthCurve {
    /// The curve of `scheme` from its samples at `growth_times`, km:
    /// the maximum of each [`GROWTH_POINTS`]-th of them.
    pub fn from_samples(scheme: &str, samples: &[f64]) -> GrowthCurve {
        let per_bin = samples.len().div_ceil(GROWTH_POINTS).max(1);
        GrowthCurve {
            scheme: scheme.to_string(),
            values: (samples.chunks(per_bin))
                .map(|bin| bin.iter().copied().fold(0.0, f64::max))
                .collect(),
        }
    }
}

/// The figure of error growth per scheme.
#[derive(Clone, Debug, PartialEq)]
pub struct SchemeGrowth {
    /// The title.
    pub title: String,
    /// Whose errors, which model: the first line of the note.
    pub errors: String,
    /// The times of the points (the ends of the bins), minutes.
    pub times: Vec<f64>,
    /// One curve per scheme, in the order of the comparison table.
    pub curves: Vec<GrowthCurve>,
    /// What the curves are.
    pub quantity: GrowthQuantity,
    /// The name of its pgfplots data file ([`GROWTH_DATA_FILE`] for the
    /// schemes' position error).
    pub data_file: String,
}

/// The sample times, s: [`GROWTH_SAMPLES`] evenly spaced in (0, T].
pub fn growth_times(duration: f64) -> Vec<f64> {
    (1..=GROWTH_SAMPLES)
        .map(|k| duration * k as f64 / GROWTH_SAMPLES as f64)
        .collect()
}

/// The times of the figure's points, minutes: the end of each bin.
pub fn growth_point_times(duration: f64) -> Vec<f64> {
    (1..=GROWTH_POINTS)
        .map(|k| duration / 60.0 * k as f64 / GROWTH_POINTS as f64)
        .collect()
}

impl SchemeGrowth {
    /// The axis's floor, km: a power of ten `GROWTH_DECADES` below the
    /// largest value; `None` when no value is positive and finite.
    pub fn floor(&self) -> Option<f64> {
        let top = self
            .curves
            .iter()
            .flat_map(|c| c.values.iter().copied())
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        (top > 0.0).then(|| 10f64.powi(top.log10().floor() as i32 - GROWTH_DECADES + 1))
    }

    /// The largest value, km, and the floor.
    fn range(&self) -> Option<(f64, f64)> {
        let floor = self.floor()?;
        let top = (self.curves.iter().flat_map(|c| c.values.iter().copied())).fold(0.0, f64::max);
        Some((
            floor,
            10f64.powi(top.log10().ceil() as i32).max(floor * 10.0),
        ))
    }

    /// Whether `curve` reaches the floor anywhere (is drawn).
    fn drawn(&self, curve: &GrowthCurve) -> bool {
        self.floor()
            .is_some_and(|f| curve.values.iter().any(|&v| v >= f))
    }

    /// A curve's legend entry.
    fn label(&self, curve: &GrowthCurve) -> String {
        if self.drawn(curve) {
            curve.scheme.clone()
        } else {
            let top = curve.values.iter().copied().fold(0.0, f64::max);
            format!(
                "{}: not drawn, max {top:.1e} {}",
                curve.scheme, self.quantity.unit
            )
        }
    }

    /// The note under the figure.
    pub fn note(&self) -> String {
        match self.floor() {
            Some(f) => format!(
                "each line: the maximum of {} over each 1/{GROWTH_POINTS} of the run, from {GROWTH_SAMPLES} samples; values under {f:.0e} {unit} drawn at {f:.0e} {unit}",
                self.quantity.symbol,
                unit = self.quantity.unit
            ),
            None => "every value is 0: nothing to draw on a log axis".into(),
        }
    }

    fn clamped(&self, v: f64) -> f64 {
        self.floor().map_or(v, |f| v.max(f))
    }
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

const LEGEND_HEIGHT: u32 = 90;

/// Draws the figure as SVG text: a log y axis, the legend beneath the
/// axes, three entries a row, then the note.
pub fn growth_svg(g: &SchemeGrowth) -> Result<String, Box<dyn std::error::Error>> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let (_, height) = root.dim_in_pixel();
        let (plot, strip) = root.split_vertically(height - LEGEND_HEIGHT);
        let (x0, x1) = (0.0, g.times.last().copied().unwrap_or(1.0));
        let (y0, y1) = g.range().unwrap_or((1e-6, 1.0));
        let mut chart = ChartBuilder::on(&plot)
            .caption(&g.title, ("sans-serif", 15))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("time, min")
            .y_desc(g.quantity.label(&g.quantity.symbol))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 13))
            .draw()?;
        for (c, colour) in g.curves.iter().zip(COLOURS.iter().cycle()) {
            if g.drawn(c) {
                let points = g.times.iter().zip(&c.values);
                chart.draw_series(LineSeries::new(
                    points.map(|(&t, &v)| (t, g.clamped(v))),
                    colour.stroke_width(2),
                ))?;
            }
        }
        let font = ("sans-serif", 13).into_font();
        let (width, _) = strip.dim_in_pixel();
        let column = (width as i32 - 90) / 3;
        for (i, (c, colour)) in g.curves.iter().zip(COLOURS.iter().cycle()).enumerate() {
            let (x, y) = (80 + column * (i as i32 % 3), 4 + 18 * (i as i32 / 3));
            if g.drawn(c) {
                strip.draw(&PathElement::new(
                    vec![(x, y + 7), (x + 22, y + 7)],
                    colour.stroke_width(2),
                ))?;
            }
            strip.draw(&Text::new(g.label(c), (x + 28, y), font.clone()))?;
        }
        let below = 4 + 18 * g.curves.len().div_ceil(3) as i32 + 4;
        strip.draw(&Text::new(g.errors.clone(), (80, below), font.clone()))?;
        strip.draw(&Text::new(g.note(), (80, below + 16), font))?;
        root.present()?;
    }
    Ok(svg)
}

/// A scheme's column name in the data file: its name without the
/// characters pgfplots keys do not take.
fn column(scheme: &str) -> String {
    scheme
        .chars()
        .filter(|c| c.is_ascii_alphanumeric())
        .collect()
}

/// The data file: a comment line naming the columns and units, the
/// column names, a row per time; values under the floor written as the
/// floor (the note says so).
pub fn growth_data(g: &SchemeGrowth) -> String {
    let mut text = String::from("# t: time (minutes)");
    for c in &g.curves {
        let _ = write!(
            text,
            "; {}: {} under scheme {} ({})",
            column(&c.scheme),
            g.quantity.symbol,
            c.scheme,
            g.quantity.unit
        );
    }
    let _ = write!(text, "\n# {}; {}; {}\nt", g.title, g.errors, g.note());
    for c in &g.curves {
        let _ = write!(text, " {}", column(&c.scheme));
    }
    text.push('\n');
    for (k, t) in g.times.iter().enumerate() {
        let _ = write!(text, "{t:.6e}");
        for c in &g.curves {
            let _ = write!(text, " {:.6e}", g.clamped(c.values[k]));
        }
        text.push('\n');
    }
    text
}

/// The pgfplots colours of the curves, for the preamble.
pub(crate) fn growth_preamble() -> String {
    let mut out = String::new();
    for (i, c) in COLOURS.iter().enumerate() {
        let _ = writeln!(
            out,
            "\\definecolor{{scheme{i}}}{{RGB}}{{{},{},{}}}",
            c.0, c.1, c.2
        );
    }
    out
}

/// The figure in pgfplots, full width, the legend and note beneath it.
pub(crate) fn growth_tex(g: &SchemeGrowth) -> String {
    let Some((y0, y1)) = g.range() else {
        return format!("{}\\par\n", escape(&g.note()));
    };
    let mut plots = String::new();
    for (i, c) in g.curves.iter().enumerate() {
        let colour = format!("scheme{}", i % COLOURS.len());
        if g.drawn(c) {
            let _ = writeln!(
                plots,
                "\\addplot[{colour}, thick, no marks] table[x=t, y={}] {{{}}};",
                column(&c.scheme),
                g.data_file
            );
        } else {
            // An entry with no line: the curve is not drawn.
            let _ = writeln!(plots, "\\addlegendimage{{empty legend}}");
        }
        let _ = writeln!(plots, "\\addlegendentry{{{}}}", escape(&g.label(c)));
    }
    format!(
        "\\noindent\\begin{{minipage}}{{\\textwidth}}\\centering\n\\begin{{tikzpicture}}\n\\begin{{semilogyaxis}}[scale only axis, width=\\linewidth-2.8cm, height=6cm, title={{{}}}, title style={{font=\\small, text width=\\linewidth-2.8cm, align=center}}, xlabel={{time, min}}, ylabel={{{}}}, xmin=0, xmax={}, ymin={y0:e}, ymax={y1:e}, enlarge x limits=false, label style={{font=\\footnotesize}}, tick label style={{font=\\tiny}}, legend style={{font=\\tiny, draw=none, at={{(0.5,0)}}, anchor=north, yshift=-1.0cm}}, legend columns=3, legend cell align=left]\n{plots}\\end{{semilogyaxis}}\n\\end{{tikzpicture}}\n\\\\[-0.5ex]{{\\tiny {}; {}\\par}}\n\\end{{minipage}}\n",
        escape(&g.title),
        g.quantity.label(&g.quantity.symbol_tex),
        g.times.last().copied().unwrap_or(1.0),
        escape(&g.errors),
        escape(&g.note())
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn growth(curves: &[(&str, Vec<f64>)]) -> SchemeGrowth {
        SchemeGrowth {
            title: "growth".into(),
            errors: "errors of a test".into(),
            times: (1..=curves[0].1.len()).map(|k| k as f64).collect(),
            curves: (curves.iter())
                .map(|(s, v)| GrowthCurve {
                    scheme: s.to_string(),
                    values: v.clone(),
                })
                .collect(),
            quantity: GrowthQuantity::horizontal_position(),
            data_file: GROWTH_DATA_FILE.into(),
        }
    }

    #[test]
    fn a_bin_is_drawn_at_its_maximum() {
        let samples: Vec<f64> = (0..2 * GROWTH_POINTS).map(|k| (k % 2) as f64).collect();
        let c = GrowthCurve::from_samples("s", &samples);
        assert_eq!(c.values, vec![1.0; GROWTH_POINTS]);
    }

    #[test]
    fn zeros_are_not_drawn_on_the_log_axis() {
        let g = growth(&[
            ("big", vec![0.0, 2e3]),
            ("zero", vec![0.0, 0.0]),
            ("tiny", vec![1e-9, 0.0]),
        ]);
        // 2e3 km: top decade 1e3, floor 7 decades down.
        assert_eq!(g.floor(), Some(1e-3));
        assert_eq!(g.range(), Some((1e-3, 1e4)));
        assert!(g.drawn(&g.curves[0]));
        assert_eq!(g.label(&g.curves[1]), "zero: not drawn, max 0.0e0 km");
        assert_eq!(g.label(&g.curves[2]), "tiny: not drawn, max 1.0e-9 km");
        let data = growth_data(&g);
        // Under the floor, written at the floor, as the note says.
        assert!(data.ends_with("\n1.000000e0 1.000000e-3 1.000000e-3 1.000000e-3\n2.000000e0 2.000000e3 1.000000e-3 1.000000e-3\n"), "{data}");
        assert!(
            data.contains("values under 1e-3 km drawn at 1e-3 km"),
            "{data}"
        );
        let tex = growth_tex(&g);
        assert_eq!(tex.matches("\\addplot[").count(), 1, "{tex}");
        assert_eq!(
            tex.matches("\\addlegendimage{empty legend}").count(),
            2,
            "{tex}"
        );
        let svg = growth_svg(&g).unwrap();
        assert!(svg.contains("zero: not drawn, max 0.0e0 km"));
        // Nothing positive: no axis at all, and the note says why.
        let none = growth(&[("zero", vec![0.0, 0.0])]);
        assert_eq!(none.floor(), None);
        assert_eq!(
            growth_tex(&none),
            "every value is 0: nothing to draw on a log axis\\par\n"
        );
        assert!(growth_svg(&none).is_ok());
    }
}
