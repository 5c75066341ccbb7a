//! The paper's claims and their verdicts. Verdicts, solved values and
//! differences are computed by the code and held in snapshots, never
//! written here.

use rotmod::Scenario;
use rotmod::paper::check::check_text;
use rotmod::paper::claim::ClaimLine;
use rotmod::paper::claims::{paper_claims, verify_paper};
use rotmod::paper::counts::Counts;
use rotmod::paper::table2::table2;
use rotmod::paper::verdict::{Verdict, verdict};

#[test]
fn every_numbered_equation_has_a_claim() {
    let claims = paper_claims();
    for n in 1..=26 {
        let eq = n.to_string();
        assert!(
            claims.iter().any(|c| c.equation == eq),
            "equation ({n}) has no claim"
        );
    }
}

#[test]
fn every_claim_is_dimensionally_consistent() {
    for c in paper_claims() {
        if let Some(line) = &c.claim {
            line.check_dimension()
                .unwrap_or_else(|e| panic!("({}) {}: {e}", c.equation, c.entry));
        }
    }
}

#[test]
fn verdicts_text_and_json() {
    let findings = verify_paper();
    snapshot!(
        "verify-text",
        rotmod::output::reports::verdicts::text(&findings)
    );
    let json = serde_json::to_value(rotmod::output::reports::verdicts::json(&findings)).unwrap();
    for record in json.as_array().unwrap() {
        for key in ["equation", "entry", "verdict", "detail", "solved"] {
            assert!(record.get(key).is_some(), "{key} missing in {record}");
        }
        let word = record["verdict"].as_str().unwrap();
        assert!(
            ["agrees", "differs", "unsolved", "illegible"].contains(&word),
            "{word}"
        );
        assert!(record["solved"].is_object());
        assert!(record["filled_in"].is_boolean());
    }
    snapshot!("verify-json", serde_json::to_string_pretty(&json).unwrap());
}

#[test]
fn errata_document_is_up_to_date() {
    let (rows, noise) = crate::fixtures::table2_with_noise();
    let generated = rotmod::output::reports::errata::markdown(&verify_paper(), rows, Some(noise));
    let committed = include_str!("../docs/errata.md");
    assert!(
        committed == generated,
        "docs/errata.md is stale: regenerate it with `cargo run -- verify --format markdown > docs/errata.md` and review the diff"
    );
}

#[test]
fn table_2_is_recomputed_to_the_papers_rounding() {
    let mode2 = Scenario::paper_experiment();
    let rows = table2(&mode2.with_rate(0.0), &mode2);
    assert_eq!(rows.len(), 4);
    for r in &rows {
        for m in &r.modes {
            assert!(
                m.printed_agrees(),
                "{} {}: recomputed {} rounds to {}, printed {}",
                r.quantity,
                m.formula,
                m.recomputed,
                m.recomputed_rounded(),
                m.printed
            );
        }
    }
    snapshot!(
        "table2",
        rotmod::output::reports::tables::table2_table(&rows, true).text()
    );
}

#[test]
fn table_2_check_rejects_a_misprint() {
    let mode2 = Scenario::paper_experiment();
    let mut rows = table2(&mode2.with_rate(0.0), &mode2);
    rows[0].modes[0].printed = "125";
    assert!(!rows[0].modes[0].printed_agrees());
}

fn line(s: &str) -> ClaimLine {
    s.parse().unwrap()
}

#[test]
fn a_flipped_sign_differs() {
    let right = line("dV.M[xx] @ whole, ideal = (D1x + D1z)*T/2");
    let flipped = line("dV.M[xx] @ whole, ideal = -(D1x + D1z)*T/2");
    assert_eq!(verdict(&right).unwrap().word(), "agrees");
    assert_eq!(verdict(&flipped).unwrap().word(), "differs");
}

#[test]
fn t_instead_of_t_squared_is_dimensionally_rejected() {
    let wrong = line("dS.M[yy] = D1y*T/2");
    let err = wrong.check_dimension().unwrap_err();
    insta::assert_snapshot!(err, @"wrong dimension: the formula's terms are in s but dS.M[yy] is in s^2");
    let mixed = line("dS.b[y] = D0y*T^2/2 + D0y*T");
    assert!(mixed.check_dimension().is_err());
}

#[test]
fn an_unknown_factor_is_solved_from_the_derivation() {
    // Replace a factor of every derived entry by an unknown: the solver must
    // find a value that makes the claim agree, and substituting it must give
    // back the derivation.
    for target in ["dS.M[xx]", "dS.M[xz]", "dS.b[x]", "dV.M[yy]"] {
        let base = line(&format!("{target} @ whole, first-order = 0"));
        let derived = base.derived(Default::default()).unwrap();
        let printed = derived.clone()
            * rotmod::algebra::expr::Expr::var(rotmod::algebra::symbol::Var::Unknown("k".into()));
        let claim = ClaimLine {
            formula: printed.clone(),
            ..base
        };
        match verdict(&claim).unwrap() {
            Verdict::Agrees { solved } => {
                let k = &solved.values["k"];
                let back = printed
                    .substitute(&rotmod::algebra::symbol::Var::Unknown("k".into()), k)
                    .unwrap();
                assert_eq!(back, derived, "{target}");
            }
            other => panic!("{target}: {other:?}"),
        }
    }
}

#[test]
fn the_checker_passes_true_claims_and_rejects_false_and_unparsable_ones() {
    let doc = "# t\n```claim\nint(D0x) = D0x*T\nint(D0x) = 2*D0x*T\nint(D0x) = D0x**T\ndV.q[x] = 0\n```\n";
    let results = check_text(doc, "t.md").unwrap();
    let report: Vec<String> = results.iter().map(|r| r.to_string()).collect();
    insta::assert_snapshot!(report.join("\n"), @r"
    t.md:3: ok: int(D0x) = D0x*T
    t.md:4: FAILED: int(D0x) = 2*D0x*T: derived - claimed = -D0x*T
    t.md:5:16: FAILED: int(D0x) = D0x**T: cannot parse `int(D0x) = D0x**T` at column 16: unexpected `*`
    t.md:6: FAILED: dV.q[x] = 0: unknown target `dV.q[x]`
    ");
}

#[test]
fn the_derivations_check() {
    for file in rotmod::paper::markdown_files::markdown_files(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/derivations"
    )))
    .unwrap()
    {
        let text = std::fs::read_to_string(&file).unwrap();
        let results = check_text(&text, &file.display().to_string()).unwrap();
        for r in results {
            assert!(r.failure.is_none(), "{r}");
        }
    }
}

/// The entries whose illegible factor was solved but whose rest still
/// differs: each must be a `differs`, never counted as agreeing.
#[test]
fn solved_factors_whose_rest_differs_are_differences() {
    let findings = verify_paper();
    let verdict_of = |eq: &str, entry: &str| {
        let f = findings
            .iter()
            .find(|f| f.claim.equation == eq && f.claim.entry.starts_with(entry))
            .unwrap_or_else(|| panic!("({eq}) {entry} not found"));
        (f.verdict.word(), f.verdict.solved().map(|s| s.is_empty()))
    };
    for (eq, entry) in [
        ("19", "dS_P[x]"),
        ("19", "dS_P[z]"),
        ("21", "K1^P'[xx]"),
        ("21", "K1^P'[zz]"),
        ("23", "K2^P'[xz]"),
        ("23", "K2^P'[zx]"),
    ] {
        assert_eq!(
            verdict_of(eq, entry),
            ("differs", Some(false)),
            "({eq}) {entry}"
        );
    }
    let json = serde_json::to_value(rotmod::output::reports::verdicts::json(&findings)).unwrap();
    let differs = json
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["verdict"] == "differs")
        .count();
    let counts = Counts::of(&findings);
    assert_eq!(differs, counts.differ.total);
    assert_eq!(
        counts.claims,
        counts.agree.total + counts.differ.total + counts.unsolved + counts.illegible
    );
    // Every differing entry, solved or not, is a `differs` in the JSON; the
    // count itself is frozen by the snapshots.
    assert!(counts.differ.solved >= 6, "{counts}");
}

#[test]
fn whole_terms_taken_from_the_derivation_are_filled_in_not_solved() {
    let findings = verify_paper();
    let filled: Vec<String> = findings
        .iter()
        .filter(|f| f.verdict.solved().is_some_and(|s| s.is_filled_in()))
        .map(|f| format!("({}) {}", f.claim.equation, f.claim.entry))
        .collect();
    insta::assert_snapshot!(filled.join("\n"), @r"
    (18) dV_P[y]
    (19) dS_P[x]
    (19) dS_P[y]
    (23) K2^P'[yx]
    (23) K2^P'[yz]
    (24) K0^P[y]
    (24) K0^P'[y]
    ");
    // The sign of (15) is a factor: solved, and evidence.
    let c = findings.iter().find(|f| f.claim.equation == "15").unwrap();
    let solved = c.verdict.solved().unwrap();
    assert!(!solved.is_empty() && !solved.is_filled_in());
}

#[test]
fn the_readme_states_the_counts() {
    let counts = Counts::of(&verify_paper()).to_string();
    let readme = include_str!("../README.md");
    let flat: String = readme.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        flat.contains(&counts),
        "README.md does not state the counts `{counts}`: update its summary sentence"
    );
}

/// The fields of `eval`'s row `error` (value at T, maximum, its first time
/// and its repeat, split on whitespace), on `scenario`.
fn eval_row(scenario: &str, error: &str) -> Vec<String> {
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", scenario]);
    assert_eq!(code, 0, "{err}");
    let row = out
        .lines()
        .find(|l| l.starts_with(&format!("{error} ")))
        .unwrap_or_else(|| panic!("no row {error} in {out}"));
    row.split_whitespace().map(str::to_string).collect()
}

/// The figures the README quotes from `eval` are the program's: the paper's
/// ΔV_x at T, its maximum over [0, T], the first time it is reached and its
/// repeat; the 1σ line of slow-rotation.toml. (It said "at t = 2530 s" for
/// a maximum that `eval` reaches first at 6.66339 s.)
#[test]
fn the_readme_quotes_the_eval_figures() {
    let readme = include_str!("../README.md");
    let flat: String = readme.split_whitespace().collect::<Vec<_>>().join(" ");
    let row = eval_row("scenarios/paper-stim300.toml", "dV_x");
    // dV_x m/s -0.02771 0.06257 6.66339, again every 9.97331
    let (at_t, maximum, first, period) = (&row[2], &row[3], row[4].trim_end_matches(','), &row[7]);
    let quoted = format!(
        "ΔV_x = {} m/s at T, but {maximum} m/s at t = {first} s, and again every {period} s",
        at_t.replace('-', "−")
    );
    assert!(
        flat.contains(&quoted),
        "README.md should quote `{quoted}` (rotmod eval --scenario scenarios/paper-stim300.toml)"
    );
    let row = eval_row("scenarios/slow-rotation.toml", "dV_x");
    // README's `dV_x  m/s  -1.974 ± 0.3484`, its spaces collapsed as in `flat`.
    let quoted = format!("`{} {} {} ± {}`", row[0], row[1], row[2], row[4]);
    assert!(
        flat.contains(&quoted),
        "README.md should quote {quoted} (rotmod eval --scenario scenarios/slow-rotation.toml)"
    );
}

/// The other figures the docs quote from a command (hostile try of issue
/// 17: "8e-23 at 1000 periods" where reproduce prints 1.1e-22): the worst
/// closed-form vs quadrature discrepancy at 1000 periods (`verify
/// --numeric`, the same computation as reproduce's line), the chi-square
/// interval simulate prints for 400 runs, and the complete model's share of
/// tactical-grade's dV_x that `eval --help` and docs/cli.md quote.
#[test]
fn the_docs_quote_the_commands_other_figures() {
    let flat = |text: &str| text.split_whitespace().collect::<Vec<_>>().join(" ");
    let readme = flat(include_str!("../README.md"));
    let (code, out, err) = crate::cli::rotmod(&["verify", "--numeric"]);
    assert_eq!(code, 0, "{err}");
    // "744 entries at 1000 periods; worst relative discrepancy 1.11e-22 (…"
    let worst: f64 = out
        .split("worst relative discrepancy ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no worst discrepancy in {out}"));
    let quoted = format!("discrepancy ({worst:.1e} at 1000 periods");
    assert!(
        readme.contains(&quoted),
        "README.md should quote `{quoted}`"
    );

    let (low, high) = rotmod::numeric::stats::chi_square::sd_ratio_interval(400, 0.999).unwrap();
    let quoted = format!("[{low:.4}, {high:.4}] for 400 runs");
    assert!(
        readme.contains(&quoted),
        "README.md should quote `{quoted}`"
    );

    let dv_x = |model: &str| -> f64 {
        let (code, out, err) = crate::cli::rotmod(&[
            "eval",
            "--scenario",
            "scenarios/tactical-grade.toml",
            "--model",
            model,
            "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["dV"][0]
            .as_f64()
            .unwrap_or_else(|| panic!("no dV[0] in {out}"))
    };
    let (complete, paper) = (dv_x("complete"), dv_x("paper"));
    let quoted = format!(
        "it is {:.3} m/s of the {complete:.3} m/s of dV_x at T",
        complete - paper
    );
    let cli = flat(include_str!("../docs/cli.md"));
    let help = flat(include_str!("../src/cli/args.rs"));
    assert!(cli.contains(&quoted), "docs/cli.md should quote `{quoted}`");
    assert!(
        help.contains(&quoted),
        "eval --help should quote `{quoted}`"
    );
}
