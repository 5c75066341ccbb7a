//! `reproduce`'s section "the same IMU in a navigating INS" (issue 19):
//! the figures the README and the report quote, measured from the closed
//! forms of the loop, and the finding's verdict both ways.

use rotmod::Scenario;
use rotmod::output::reports::navigation_section::{
    EFFICIENCY_DATA, NAVIGATION_TEX, NavigationFigures, efficiency_data, navigation_figures,
    navigation_finding, navigation_section_tex,
};
use rotmod::paper::table2::{Row, table2};

fn paper() -> (Scenario, Vec<Row>) {
    let s = Scenario::paper_experiment();
    let rows = table2(&s.with_rate(0.0), &s);
    (s, rows)
}

#[test]
fn the_figures_the_readme_quotes_are_measured() {
    let (s, rows) = paper();
    let f = navigation_figures(&s, &rows).unwrap();
    let z = rows.iter().position(|r| r.quantity == "S_z").unwrap();
    let [open, closed] = f.sigma[z].map(|x| x * 1e3);
    let excess = rows[z].modes[1].excess() * 1e3;
    // The README's and the figures, to the digits they are quoted.
    assert_eq!(format!("{open:.0} {closed:.0} {excess:.0}"), "229 41 403");
    assert_eq!(
        format!("{:.1} {:.1}", excess / open, excess / closed),
        "1.8 9.9"
    );
    // 229 m is the open-loop σ of Table 2's noise section for τ = 3600 s
    // (numeric::noise, another implementation), as the issue quotes it;
    // the efficiency at T = 90 min: open loop the hand
    // formula ωT/2 = 1701.0 (to 0.1 %: the static error's ω-independent
    // terms), closed 351 at 50.45° (docs/navigation-notes.md: 351.9).
    let at_t = f
        .efficiency
        .iter()
        .find(|p| (p.0 - s.duration / 60.0).abs() < 1e-9)
        .expect("a point at T");
    let hand = 0.63 * s.duration / 2.0;
    assert!(
        (at_t.1 / hand - 1.0).abs() < 1e-3,
        "{at_t:?} against {hand}"
    );
    assert_eq!(format!("{:.0} {:.0}", at_t.1, at_t.2), "1701 351");
    let finding = navigation_finding(&rows, &f);
    assert!(
        finding.contains("is 1.8σ open and 9.9σ closed, over 3σ: in a navigating INS the noise could not explain it"),
        "{finding}"
    );
    let tex = navigation_section_tex(&rows, &f);
    assert!(
        tex.contains(&format!("\\input{{{NAVIGATION_TEX}}}")),
        "{tex}"
    );
    assert!(tex.contains(&format!("{{{EFFICIENCY_DATA}}}")), "{tex}");
    let data = efficiency_data(&f);
    assert_eq!(data.lines().count(), 2 + f.efficiency.len());
}

#[test]
fn the_finding_says_when_the_noise_could_explain_the_excess() {
    // The verdict follows the figures: a σ of 1 km closed makes the
    // 403 m excess 0.4σ.
    let (_, rows) = paper();
    let f = NavigationFigures {
        closed: vec![[0.0; 3]; 4],
        sigma: vec![[1.0, 1.0]; 4],
        efficiency: vec![(90.0, 1.0, 1.0), (180.0, 1.0, 1.0)],
    };
    let finding = navigation_finding(&rows, &f);
    assert!(
        finding.contains("within 3σ: in a navigating INS the noise could still explain it"),
        "{finding}"
    );
}
