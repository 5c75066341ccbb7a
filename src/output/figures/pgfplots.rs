//! Fig. 3 for the PDF: its data as `.dat` files (a closed-form and a
//! simulated file per panel, each opening with a comment line naming its
//! columns and their units) and the pgfplots code that draws them, with
//! the legends beneath the axes.

use std::fmt::Write as _;

use crate::output::figures::curve::{Curve, Role};
use crate::output::figures::data::{Fig3, Panel};
use crate::output::format::escape::escape;

/// Points per closed-form curve drawn point by point in the PDF: a point
/// every 0.3 mm of an 8 cm axis, a smooth line (the SVG keeps every point
/// of the figure). Envelopes
/// (at most 600 bins) and simulated markers are written whole.
pub const PGF_POINTS: usize = 300;

/// The closed-form data file of panel `i` (0-based) of Fig. 3:
/// `fig3-a.dat`, `fig3-b.dat`, …
pub fn fig3_data_file(i: usize) -> String {
    format!("fig3-{}.dat", panel_letter(i))
}

/// The simulated data file of panel `i`: `fig3-a-sim.dat`, …
pub fn fig3_simulated_file(i: usize) -> String {
    format!("fig3-{}-sim.dat", panel_letter(i))
}

fn panel_letter(i: usize) -> char {
    char::from(b'a' + u8::try_from(i % 26).unwrap_or(0))
}

/// Every `step`-th index of `0..len` and the last one.
fn thinned(len: usize, most: usize) -> Vec<usize> {
    let step = len.div_ceil(most.max(1)).max(1);
    let mut out: Vec<usize> = (0..len).step_by(step).collect();
    if len > 0 && out.last() != Some(&(len - 1)) {
        out.push(len - 1);
    }
    out
}

/// One data file: the comment lines, the column names, a row per time.
/// The curves of a file share their times (the closed forms of a panel
/// are sampled together, and so are its simulated curves).
fn data_file(panel: &Panel, curves: &[Curve], source: &str) -> String {
    let mut text = String::from("# t: time (minutes)");
    for c in curves {
        let _ = write!(
            text,
            "; {}: {} ({})",
            c.role.column(c.axis),
            c.label,
            panel.unit
        );
    }
    let _ = write!(text, "\n# Fig. 3 {}; {source}", panel.title);
    if !panel.sampling.is_empty() {
        let _ = write!(text, "; {}", panel.sampling);
    }
    text.push_str("\nt");
    for c in curves {
        let _ = write!(text, " {}", c.role.column(c.axis));
    }
    text.push('\n');
    let len = curves.iter().map(|c| c.points.len()).min().unwrap_or(0);
    let rows = match curves.first().map(|c| c.role) {
        Some(Role::Value) if source.starts_with("closed") => thinned(len, PGF_POINTS),
        _ => (0..len).collect(),
    };
    // 7 significant digits: the plot resolves 1e-4 of its range, and
    // pgfplots reads short numbers faster.
    for k in rows {
        let _ = write!(text, "{:.6e}", curves[0].points[k].0);
        for c in curves {
            let _ = write!(text, " {:.6e}", c.points[k].1);
        }
        text.push('\n');
    }
    text
}

/// pgfplots data: per panel, the closed forms (`fig3-a.dat`) and, when
/// the panel has them, the simulated samples (`fig3-a-sim.dat`).
pub(crate) fn fig3_data(fig: &Fig3) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (i, p) in fig.panels.iter().enumerate() {
        let closed = "closed form: the paper's model (17), exact in dphi";
        out.push((fig3_data_file(i), data_file(p, &p.closed, closed)));
        if !p.simulated.is_empty() {
            let simulated = "simulated sample by sample at 1000 Hz, trapezoidal rule";
            out.push((
                fig3_simulated_file(i),
                data_file(p, &p.simulated, simulated),
            ));
        }
        let (noise, envelope) = filled_bands(p);
        if !noise.is_empty() {
            let source = format!("the error from noise alone: {}", fig.noise);
            out.push((fig3_noise_file(i), polygon_file(p, &noise, &source)));
        }
        if !envelope.is_empty() {
            let source = "closed form: the paper's model (17), exact in dphi";
            out.push((fig3_envelope_file(i), polygon_file(p, &envelope, source)));
        }
    }
    out
}

/// The noise bands' file of panel `i`: `fig3-a-noise.dat`, …
pub fn fig3_noise_file(i: usize) -> String {
    format!("fig3-{}-noise.dat", panel_letter(i))
}

/// The closed form's envelope band of panel `i`: `fig3-b-envelope.dat`, …
pub fn fig3_envelope_file(i: usize) -> String {
    format!("fig3-{}-envelope.dat", panel_letter(i))
}

/// A region the PDF fills: its column in its file, what it is, its
/// colour, its opacity, and its edges as (time, upper, lower) in time
/// order.
struct FilledBand {
    column: String,
    label: String,
    colour: &'static str,
    opacity: &'static str,
    edges: Vec<(f64, f64, f64)>,
}

/// The regions a panel fills, in drawing order, as (noise bands, the
/// closed form's envelopes): per axis the noise's ±3σ, then ±1σ
/// (translucent, so that two overlap visibly), around the closed form
/// (its envelope); and the band between the closed form's envelopes of
/// each enveloped axis.
fn filled_bands(panel: &Panel) -> (Vec<FilledBand>, Vec<FilledBand>) {
    let mut noise = Vec::new();
    for b in &panel.noise {
        for (k, opacity) in [(3.0, "0.08"), (1.0, "0.16")] {
            noise.push(FilledBand {
                column: format!("{}{k}", b.axis),
                label: format!(
                    "the closed form of {} (its envelope) -{k} sigma (lower edge), +{k} sigma (upper edge)",
                    b.axis
                ),
                colour: colour(b.axis),
                opacity,
                edges: (b.points.iter())
                    .map(|p| (p.time, p.upper + k * p.sigma, p.lower - k * p.sigma))
                    .collect(),
            });
        }
    }
    let envelope = (enveloped(panel).into_iter())
        .map(|(upper, lower)| FilledBand {
            column: format!("{}env", upper.axis),
            label: format!(
                "the closed form of {}: lower envelope (lower edge), upper envelope (upper edge)",
                upper.axis
            ),
            colour: colour(upper.axis),
            opacity: "0.3",
            edges: (upper.points.iter().zip(&lower.points))
                .map(|(&(t, hi), &(_, lo))| (t, hi, lo))
                .collect(),
        })
        .collect();
    (noise, envelope)
}

/// The closed form's (upper, lower) envelopes of each enveloped axis.
fn enveloped(panel: &Panel) -> Vec<(&Curve, &Curve)> {
    let of =
        |axis: char, role: Role| (panel.closed.iter()).find(|c| c.axis == axis && c.role == role);
    let mut axes: Vec<char> = panel.closed.iter().map(|c| c.axis).collect();
    axes.dedup();
    (axes.into_iter())
        .filter_map(|a| of(a, Role::Upper).zip(of(a, Role::Lower)))
        .collect()
}

/// Bands of one time grid as closed polygons, a column each: the rows go
/// forward in time along the upper edges, then back along the lower
/// edges. pgfplots fills a polygon at once; its `fill between` of two
/// curves cost a third of the report's typesetting time.
fn polygon_file(panel: &Panel, bands: &[FilledBand], source: &str) -> String {
    let mut text = String::from("# t: time (minutes)");
    for b in bands {
        let _ = write!(text, "; {}: {} ({})", b.column, b.label, panel.unit);
    }
    let _ = write!(
        text,
        "\n# closed polygons: the rows go forward in time along the upper edges, then back along the lower edges\n# Fig. 3 {}; {source}\nt",
        panel.title
    );
    for b in bands {
        let _ = write!(text, " {}", b.column);
    }
    text.push('\n');
    // The bands of a file share their times (those of the noise, or of
    // the closed forms).
    let len = bands.iter().map(|b| b.edges.len()).min().unwrap_or(0);
    let rows = (0..len)
        .map(|k| (k, true))
        .chain((0..len).rev().map(|k| (k, false)));
    for (k, upper) in rows {
        let _ = write!(text, "{:.6e}", bands[0].edges[k].0);
        for b in bands {
            let (_, hi, lo) = b.edges[k];
            let _ = write!(text, " {:.6e}", if upper { hi } else { lo });
        }
        text.push('\n');
    }
    text
}

/// The pgfplots colour of an axis (the SVG's).
fn colour(axis: char) -> &'static str {
    if axis == 'x' { "xcurve" } else { "zcurve" }
}

/// The colour definitions and libraries Fig. 3 needs, for the preamble.
pub(crate) const PREAMBLE: &str =
    "\\definecolor{xcurve}{RGB}{31,119,180}\n\\definecolor{zcurve}{RGB}{214,39,40}\n";

/// The plots of one panel: bands first (translucent, so that two overlap
/// visibly), then lines, then markers.
fn plots(i: usize, panel: &Panel) -> String {
    let (data, sim) = (fig3_data_file(i), fig3_simulated_file(i));
    let mut out = String::new();
    let mut axes: Vec<char> = panel.closed.iter().map(|c| c.axis).collect();
    axes.dedup();
    let banded =
        |axis: char| (panel.closed.iter()).any(|k| k.axis == axis && k.role == Role::Upper);
    let (noise, envelope) = filled_bands(panel);
    for (file, bands, edge) in [
        (fig3_noise_file(i), noise, "draw=none"),
        (fig3_envelope_file(i), envelope, "very thin"),
    ] {
        for b in bands {
            let _ = writeln!(
                out,
                "\\addplot[{0}, fill={0}, fill opacity={1}, {edge}, forget plot] table[x=t, y={2}] {{{file}}} -- cycle;",
                b.colour, b.opacity, b.column
            );
        }
    }
    for &axis in &axes {
        let c = colour(axis);
        if banded(axis) {
            let mean = Role::Mean.column(axis);
            let _ = writeln!(
                out,
                "\\addplot[{c}!50!black, thick, legend image code/.code={{\\fill[{c}, fill opacity=0.3] (0cm,-0.1cm) rectangle (0.5cm,0.1cm); \\draw[{c}!50!black, thick] (0cm,0cm) -- (0.5cm,0cm);}}] table[x=t, y={mean}] {{{data}}};"
            );
        } else {
            let _ = writeln!(
                out,
                "\\addplot[{c}, no marks] table[x=t, y={axis}] {{{data}}};"
            );
        }
        let _ = writeln!(out, "\\addlegendentry{{${axis}$, closed form}}");
    }
    for &axis in &axes {
        let c = colour(axis);
        let columns: Vec<String> = (panel.simulated.iter())
            .filter(|k| k.axis == axis)
            .map(|k| k.role.column(axis))
            .collect();
        for (n, column) in columns.iter().enumerate() {
            let _ = writeln!(
                out,
                "\\addplot[{c}, only marks, mark=*, mark size=0.9pt{}] table[x=t, y={column}] {{{sim}}};",
                if n == 0 { "" } else { ", forget plot" }
            );
            if n == 0 {
                let _ = writeln!(out, "\\addlegendentry{{${axis}$, simulated at 1000 Hz}}");
            }
        }
    }
    out
}

/// Fig. 3 in pgfplots, by rows: A-D two a row, a detail panel full width,
/// each with its legend and note beneath it, and the note on the shading
/// after the last. Each row is (its panels' letters, its LaTeX), so that
/// the report can draw each row by its own job; each row's LaTeX ends with
/// the space that follows it, so the rows one after the other are the
/// figure.
pub(crate) fn fig3_rows(fig: &Fig3) -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = Vec::new();
    let mut out = String::new();
    let mut letters = String::new();
    for (i, p) in fig.panels.iter().enumerate() {
        let wide = i >= 4;
        let width = if wide {
            "\\textwidth"
        } else {
            "0.48\\textwidth"
        };
        let _ = write!(
            out,
            "\\noindent\\begin{{minipage}}[t]{{{width}}}\\centering\n\\begin{{tikzpicture}}\n\\begin{{axis}}[scale only axis, width=\\linewidth-1.9cm, height={}, title={{{}}}, title style={{font=\\small, text width=\\linewidth-1.9cm, align=center}}, xlabel={{time, min}}, ylabel={{{}}}, xmin={}, xmax={}, enlarge x limits=false, label style={{font=\\footnotesize}}, scaled ticks=false, tick label style={{font=\\tiny, /pgf/number format/fixed}}, legend style={{font=\\tiny, draw=none, at={{(0.5,0)}}, anchor=north, yshift=-1.0cm}}, legend columns=2, legend cell align=left]\n{}\\end{{axis}}\n\\end{{tikzpicture}}\n",
            if wide { "4.2cm" } else { "4cm" },
            escape(&p.title),
            escape(&p.y_label),
            p.window.0,
            p.window.1,
            plots(i, p)
        );
        if !p.sampling.is_empty() {
            let _ = writeln!(out, "\\\\[-0.5ex]{{\\tiny {}\\par}}", escape(&p.sampling));
        }
        letters.push(panel_letter(i));
        let row_ends = !(i % 2 == 0 && !wide && i + 1 < fig.panels.len().min(4));
        let _ = writeln!(
            out,
            "\\end{{minipage}}{}",
            if row_ends { "\n\n\\medskip" } else { "\\hfill" }
        );
        if row_ends {
            rows.push((std::mem::take(&mut letters), std::mem::take(&mut out)));
        }
    }
    if !fig.noise.is_empty() {
        let _ = writeln!(
            out,
            "\\noindent{{\\footnotesize Shaded: {}.\\par}}",
            escape(&fig.noise)
        );
    }
    match rows.last_mut() {
        Some((_, last)) => last.push_str(&out),
        None => rows.push((String::new(), out)),
    }
    rows
}
