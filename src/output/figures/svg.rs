//! Drawing the figures ([`Fig3`], [`Efficiency`], computed in
//! [`data`](super::data)) with plotters' SVG backend (text as
//! SVG `<text>`, no system fonts).

use plotters::prelude::*;

use plotters::coord::Shift;

use crate::numeric::simulate::SAMPLE_RATE;
use crate::output::figures::curve::{Curve, Role};
use crate::output::figures::data::{Efficiency, Fig3, Panel};

const COLOURS: [RGBColor; 2] = [RGBColor(31, 119, 180), RGBColor(214, 39, 40)];

/// The colour of an axis's curves: blue for x, red for z.
fn colour(axis: char) -> RGBColor {
    if axis == 'x' { COLOURS[0] } else { COLOURS[1] }
}

/// A darker shade, for the mean drawn over its light band.
fn dark(c: RGBColor) -> RGBColor {
    RGBColor(c.0 / 2, c.1 / 2, c.2 / 2)
}

/// The range of the values of `curves`, with 5 % to spare.
fn bounds(curves: &[&Curve]) -> (f64, f64) {
    let values = curves.iter().flat_map(|c| c.points.iter().map(|p| p.1));
    let (y0, y1) = values.fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(y), b.max(y)));
    let pad = ((y1 - y0) * 0.05).max(1e-12);
    (y0 - pad, y1 + pad)
}

/// The opacity of the noise's ±1σ and ±3σ bands: light enough that the
/// closed forms' own bands (0.3) and lines show through them.
const NOISE_MIX: [f64; 2] = [0.16, 0.08];

/// `range` widened to hold the panel's noise bands at ±3σ, with 5 % to
/// spare.
fn widen((y0, y1): (f64, f64), panel: &Panel) -> (f64, f64) {
    let points = panel.noise.iter().flat_map(|b| &b.points);
    let (lo, hi) = points.fold((y0, y1), |(a, b), p| {
        (
            a.min(p.lower - 3.0 * p.sigma),
            b.max(p.upper + 3.0 * p.sigma),
        )
    });
    if (lo, hi) == (y0, y1) {
        return (y0, y1);
    }
    let pad = (hi - lo) * 0.05;
    (lo - pad, hi + pad)
}

/// Tick labels with as many decimals as the axis's range needs, and no
/// "-0.0".
fn tick_format(range: f64) -> impl Fn(&f64) -> String {
    let decimals = (-(range / 5.0).log10()).ceil().clamp(0.0, 12.0) as usize;
    move |v: &f64| {
        let text = format!("{v:.decimals$}");
        if text
            .trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            text.trim_start_matches('-').to_string()
        } else {
            text
        }
    }
}

type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

/// The curve of `axis` with `role` in `curves`.
fn find(curves: &[Curve], axis: char, role: Role) -> Option<&Curve> {
    curves.iter().find(|c| c.axis == axis && c.role == role)
}

fn axes(panel: &Panel) -> Vec<char> {
    let mut out: Vec<char> = panel.closed.iter().map(|c| c.axis).collect();
    out.dedup();
    out
}

/// What a legend entry shows next to its text.
enum Glyph {
    Line(RGBColor),
    Band(RGBColor),
    Marker(RGBColor),
    /// The noise's ±1σ and ±3σ bands.
    Noise(RGBColor),
}

/// The legend of a panel: one entry per axis and source, then the
/// panel's note on sampling.
fn legend(panel: &Panel, noise: &str) -> (Vec<(Glyph, String)>, String) {
    let mut entries = Vec::new();
    for band in &panel.noise {
        let c = colour(band.axis);
        entries.push((
            Glyph::Noise(c),
            format!("{}, noise alone ±1σ, ±3σ", band.axis),
        ));
    }
    let enveloped = panel.closed.iter().any(|c| c.role == Role::Upper);
    for axis in axes(panel) {
        let c = colour(axis);
        let glyph = if enveloped {
            Glyph::Band(c)
        } else {
            Glyph::Line(c)
        };
        entries.push((glyph, format!("{axis}, closed form")));
    }
    for axis in axes(panel) {
        if panel.simulated.iter().any(|s| s.axis == axis) {
            let text = format!("{axis}, simulated at {SAMPLE_RATE} Hz");
            entries.push((Glyph::Marker(colour(axis)), text));
        }
    }
    let mut note = panel.sampling.clone();
    if !panel.noise.is_empty() && !noise.is_empty() {
        if !note.is_empty() {
            note.push_str("; ");
        }
        note.push_str(noise);
    }
    (entries, note)
}

const LEGEND_HEIGHT: u32 = 140;
const PANEL_HEIGHT: u32 = 500;

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    noise: &str,
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let (entries, note) = legend(panel, noise);
    let font = ("sans-serif", 12).into_font();
    let (width, _) = area.dim_in_pixel();
    let column = (width as i32 - 80) / 2;
    for (i, (glyph, text)) in entries.iter().enumerate() {
        let (x, y) = (70 + column * (i as i32 % 2), 8 + 17 * (i as i32 / 2));
        match glyph {
            Glyph::Line(c) => area.draw(&PathElement::new(
                vec![(x, y + 6), (x + 22, y + 6)],
                c.stroke_width(2),
            ))?,
            Glyph::Band(c) => {
                area.draw(&Rectangle::new(
                    [(x, y), (x + 22, y + 12)],
                    c.mix(0.3).filled(),
                ))?;
                area.draw(&PathElement::new(
                    vec![(x, y + 6), (x + 22, y + 6)],
                    dark(*c).stroke_width(2),
                ))?;
            }
            Glyph::Marker(c) => area.draw(&Circle::new((x + 11, y + 6), 3, c.filled()))?,
            Glyph::Noise(c) => {
                area.draw(&Rectangle::new(
                    [(x, y), (x + 22, y + 12)],
                    c.mix(NOISE_MIX[1]).filled(),
                ))?;
                area.draw(&Rectangle::new(
                    [(x, y + 3), (x + 22, y + 9)],
                    c.mix(NOISE_MIX[0]).filled(),
                ))?;
            }
        }
        area.draw(&Text::new(text.clone(), (x + 28, y), font.clone()))?;
    }
    // The note, a clause a line.
    let below = 8 + 17 * entries.len().div_ceil(2) as i32;
    for (i, clause) in note.split("; ").filter(|c| !c.is_empty()).enumerate() {
        area.draw(&Text::new(
            clause.to_string(),
            (70, below + 15 * i as i32),
            font.clone(),
        ))?;
    }
    Ok(())
}

/// Draws Fig. 3 as SVG text: two panels a row, each with its legend
/// beneath it (never over the data).
pub fn fig3_svg(fig: &Fig3) -> DrawResult<String> {
    let mut svg = String::new();
    {
        // Panels A-D two a row; a detail (a few periods in time) wide,
        // one a row.
        let (pairs, wide) = fig.panels.split_at(fig.panels.len().min(4));
        let rows = pairs.len().div_ceil(2) + wide.len();
        let root = SVGBackend::with_string(&mut svg, (1100, PANEL_HEIGHT * rows as u32))
            .into_drawing_area();
        root.fill(&WHITE)?;
        let (top, bottom) = root.split_vertically(PANEL_HEIGHT * pairs.len().div_ceil(2) as u32);
        let mut areas = top.split_evenly((pairs.len().div_ceil(2), 2));
        areas.extend(bottom.split_evenly((wide.len().max(1), 1)));
        for (panel, area) in fig.panels.iter().zip(areas.iter()) {
            let (_, height) = area.dim_in_pixel();
            let (plot, strip) = area.split_vertically(height - LEGEND_HEIGHT);
            let all: Vec<&Curve> = panel.closed.iter().chain(&panel.simulated).collect();
            let (y0, y1) = widen(bounds(&all), panel);
            let (x0, x1) = panel.window;
            let mut chart = ChartBuilder::on(&plot)
                .caption(&panel.title, ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(70)
                .build_cartesian_2d(x0..x1, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc("time, min")
                .y_desc(panel.y_label.as_str())
                .x_label_formatter(&tick_format(x1 - x0))
                .y_label_formatter(&tick_format(y1 - y0))
                .label_style(("sans-serif", 13))
                .draw()?;
            for band in &panel.noise {
                let c = colour(band.axis);
                // ±3σ first, lighter, then ±1σ over it.
                for (k, mix) in [(3.0, NOISE_MIX[1]), (1.0, NOISE_MIX[0])] {
                    let outline: Vec<(f64, f64)> = (band.points.iter())
                        .map(|p| (p.time, p.upper + k * p.sigma))
                        .chain((band.points.iter().rev()).map(|p| (p.time, p.lower - k * p.sigma)))
                        .collect();
                    chart
                        .draw_series(std::iter::once(Polygon::new(outline, c.mix(mix).filled())))?;
                }
            }
            for axis in axes(panel) {
                let c = colour(axis);
                let (upper, lower) = (
                    find(&panel.closed, axis, Role::Upper),
                    find(&panel.closed, axis, Role::Lower),
                );
                if let (Some(u), Some(l)) = (upper, lower) {
                    let outline: Vec<(f64, f64)> = u
                        .points
                        .iter()
                        .chain(l.points.iter().rev())
                        .copied()
                        .collect();
                    chart
                        .draw_series(std::iter::once(Polygon::new(outline, c.mix(0.3).filled())))?;
                    for edge in [u, l] {
                        chart.draw_series(LineSeries::new(
                            edge.points.iter().copied(),
                            c.stroke_width(1),
                        ))?;
                    }
                }
                for (role, style) in [
                    (Role::Value, c.stroke_width(1)),
                    (Role::Mean, dark(c).stroke_width(2)),
                ] {
                    if let Some(curve) = find(&panel.closed, axis, role) {
                        chart.draw_series(LineSeries::new(curve.points.iter().copied(), style))?;
                    }
                }
            }
            for curve in &panel.simulated {
                let c = colour(curve.axis);
                let fill = if curve.role == Role::Mean { dark(c) } else { c };
                chart.draw_series(
                    curve
                        .points
                        .iter()
                        .map(|&p| Circle::new(p, 3, fill.filled())),
                )?;
            }
            draw_legend(&strip, panel, &fig.noise)?;
        }
        root.present()?;
    }
    Ok(svg)
}

/// Picks one ratio from an efficiency point.
type Pick = fn(&(f64, f64, f64)) -> f64;

/// Draws the efficiency figure as SVG text (log-log).
pub fn efficiency_svg(e: &Efficiency) -> DrawResult<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 520)).into_drawing_area();
        root.fill(&WHITE)?;
        let (x0, x1) = (e.points[0].0, e.points[e.points.len() - 1].0);
        let ys = e.points.iter().flat_map(|p| [p.1, p.2]);
        let (y0, y1) = ys.fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(y), b.max(y)));
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Auto-compensation: static error / rotating error",
                ("sans-serif", 18),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d((x0..x1).log_scale(), ((y0 * 0.8)..(y1 * 1.25)).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("operating time T, h")
            .y_desc("ratio static / rotating")
            .label_style(("sans-serif", 13))
            .draw()?;
        let series: [(&str, Pick); 2] = [
            ("velocity: |dV| static / max |dV| rotating", |p| p.1),
            ("position: |dS| static / |dS| rotating", |p| p.2),
        ];
        // The two ratios nearly coincide (both grow as ωT/2): the velocity
        // one is drawn wide and light beneath the position one.
        for (((label, pick), colour), width) in series.into_iter().zip(COLOURS).zip([6, 2]) {
            let style = if width > 2 {
                colour.mix(0.45).stroke_width(width)
            } else {
                colour.stroke_width(width)
            };
            chart
                .draw_series(LineSeries::new(
                    e.points.iter().map(|p| (p.0, pick(p))),
                    style,
                ))?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}
