//! The claim checker against hostile input, in the library: each case of
//! issue 9's table is rejected with a clear error, at once, without a panic.

use std::time::{Duration, Instant};

use rotmod::algebra::expr::Expr;
use rotmod::algebra::limits::LimitError;
use rotmod::algebra::parse::ParseErrorKind;
use rotmod::algebra::symbol::Angle;
use rotmod::algebra::trig::Func;
use rotmod::paper::check::{CheckFailure, check_text};
use rotmod::paper::claim::ClaimLine;
use rotmod::paper::claim::error::ClaimError;
use rotmod::paper::claim::eval::DeriveError;
use rotmod::paper::verdict::verdict;

fn block(line: &str) -> String {
    format!("# t\n```claim\n{line}\n```\n")
}

/// The one result of a one-claim document.
fn check_one(line: &str) -> rotmod::paper::check::Checked {
    let mut results = check_text(&block(line), "t.md").unwrap();
    assert_eq!(results.len(), 1);
    results.remove(0)
}

/// A bound far above the milliseconds these take, far below a hang; wall
/// time on a loaded 2-core machine in a debug build.
const AT_ONCE: Duration = Duration::from_secs(5);

#[test]
fn a_multiple_past_32_bits_is_kept_exact() {
    // Truncated to 32 bits, cos(4294967297ωT) was cos(ωT) and this passed.
    let r = check_one("int(D0x*cos(4294967297*w*T)) = D0x*sin(w*T)/w");
    match &r.failure {
        Some(CheckFailure::Differs { difference }) => assert_eq!(
            difference.to_string(),
            "-D0x*w^-1*sin(w*T) + 1/4294967297*D0x*w^-1*sin(4294967297*w*T)"
        ),
        other => panic!("{other:?}"),
    }
    let big = Expr::trig(Func::Cos, 4_294_967_297, Angle::RateTime);
    assert_ne!(big, Expr::trig(Func::Cos, 1, Angle::RateTime));
    // cos² of it, by product-to-sum, keeps the doubled multiple exactly.
    assert_eq!((&big * &big).to_string(), "1/2 + 1/2*cos(8589934594*w*T)");
    assert!(
        check_one("int(cos(4294967297*w*T)) = sin(4294967297*w*T)/(4294967297*w)")
            .failure
            .is_none()
    );
}

#[test]
fn a_huge_exponent_is_an_error_at_once() {
    let started = Instant::now();
    let r = check_one("int(D0x*dphi^100000000) = D0x*dphi^100000000*T");
    assert!(started.elapsed() < AT_ONCE, "{:?}", started.elapsed());
    assert_eq!(r.column, Some(14));
    match &r.failure {
        Some(CheckFailure::Claim(ClaimError::Formula(e))) => {
            assert!(
                matches!(e.reason, ParseErrorKind::Limit(LimitError::Power { .. })),
                "{e}"
            );
        }
        other => panic!("{other:?}"),
    }
    insta::assert_snapshot!(r, @"t.md:3:14: FAILED: int(D0x*dphi^100000000) = D0x*dphi^100000000*T: cannot parse `int(D0x*dphi^100000000) = D0x*dphi^100000000*T` at column 14: the power 100000000 of `dphi` is past the limit of 1000000");
    // In the engine, a power of a symbol is computed at once, not by 10^8 products.
    let started = Instant::now();
    let p = Expr::var(rotmod::model::symbols::angle_error()).pow(100_000_000);
    assert!(started.elapsed() < AT_ONCE);
    assert_eq!(p.to_string(), "dphi^100000000");
    // Up to the limit the claim is checked, and true.
    assert!(
        check_one("int(D0x*dphi^1000000) = D0x*dphi^1000000*T")
            .failure
            .is_none()
    );
}

#[test]
fn a_negative_power_of_t_is_not_integrable() {
    let claim: ClaimLine = "int(T^-1) = 0".parse().unwrap();
    match verdict(&claim) {
        Err(DeriveError::NotIntegrable { term, .. }) => assert_eq!(term.to_string(), "T^-1"),
        other => panic!("{other:?}"),
    }
    let r = check_one("int(T^-1) = 0");
    assert!(matches!(r.failure, Some(CheckFailure::Derive(_))), "{r}");
    insta::assert_snapshot!(r, @"t.md:3: FAILED: int(T^-1) = 0: `T^-1` is not integrable in closed form: its term `T^-1` has a negative power of T (rotmod integrates T^k*cos/sin(m*w*T), k >= 0)");
    let r = check_one("int2(D0x + D0z*T^-2) = 0");
    assert!(
        r.to_string()
            .contains("`D0z*T^-2` has a negative power of T"),
        "{r}"
    );
    // Integration by parts past the stated degree is refused, not run.
    let r = check_one("int(T^101*cos(w*T)) = 0");
    assert!(r.to_string().contains("past the limit of 100"), "{r}");
}

#[test]
fn a_no_break_space_is_a_parse_error_at_its_line_and_column() {
    let e = "D0x\u{a0}*T".parse::<Expr>().unwrap_err();
    assert_eq!(e.column, 4);
    assert_eq!(e.reason, ParseErrorKind::NonAscii('\u{a0}'));
    // Before the first token, in a cos, after a number: never a panic.
    for s in [
        "\u{a0}T",
        "cos(\u{a0}w*T)",
        "2\u{a0}",
        "T^\u{a0}2",
        "?\u{a0}k",
        "é",
        "T*é*T",
    ] {
        let e = s.parse::<Expr>().unwrap_err();
        assert!(e.column <= s.chars().count() + 1, "{s}: {e}");
    }
    let doc = "# t\n```claim\n  int(D0x) = D0x\u{a0}*T\n```\n";
    let r = check_text(doc, "t.md").unwrap().remove(0);
    assert_eq!((r.line, r.column), (3, Some(17)));
    assert!(r.to_string().starts_with("t.md:3:17: FAILED:"), "{r}");
    assert!(r.to_string().contains("U+00A0"), "{r}");
    // Between the tokens of the claim line too (before: accepted, as
    // `trim` takes it for a space).
    for (line, column) in [
        ("int(D0x)\u{a0}= D0x*T", 9),
        ("int(D0x) =\u{a0}D0x*T", 11),
        ("dV.b[y] @\u{a0}whole = D0y*T", 10),
    ] {
        let r = check_one(line);
        assert_eq!(r.column, Some(column), "{r}");
        assert!(r.to_string().contains("U+00A0"), "{r}");
    }
    // The column counts characters: a non-ASCII target name before the error.
    let r = check_one("int(Δ) = 0");
    assert_eq!(r.column, Some(5), "{r}");
}

#[test]
fn a_text_without_claims_is_an_error() {
    for (text, message) in [
        ("", "no claims found in t.md"),
        ("# A title\n\nNo claim block.\n", "no claims found in t.md"),
        (
            "```claim\n# only a comment\n\n```\n",
            "no claims found in t.md",
        ),
        (
            "```clam\nint(D0x) = D0x*T\n```\n",
            "no claims found in t.md (line 1 opens a block with ```clam: a mistyped ```claim?)",
        ),
        (
            "```Claim\nint(D0x) = D0x*T\n```\n",
            "no claims found in t.md (line 1 opens a block with ```Claim: a mistyped ```claim?)",
        ),
        (
            "``` Claims\nint(D0x) = D0x*T\n```\n",
            "no claims found in t.md (line 1 opens a block with ``` Claims: a mistyped ```claim?)",
        ),
        // A fence inside an HTML block is HTML to CommonMark: not a typo.
        (
            "<div>\n```claim\nint(D0x) = 0\n```\n</div>\n",
            "no claims found in t.md (line 2, ```claim, is inside an HTML block: CommonMark reads it as HTML, not as a claim block; end the HTML block with a blank line before the fence)",
        ),
    ] {
        let err = check_text(text, "t.md").unwrap_err();
        assert_eq!(err.to_string(), message, "{text:?}");
    }
    // A block of another language is no near miss.
    let err = check_text("```rust\nfn main() {}\n```\n", "t.md").unwrap_err();
    assert_eq!(err.near_miss, None);
    // A claim block inside a blockquote is one for CommonMark: checked
    // (tests/check.rs has the other containers).
    let results = check_text("> ```claim\n> int(D0x) = D0x*T\n> ```\n", "t.md").unwrap();
    assert_eq!((results.len(), results[0].line), (1, 2));
}

#[test]
fn a_false_claim_behind_a_mistyped_fence_fails_even_beside_a_valid_block() {
    // Before: with one valid block in the text, the other blocks' false
    // claims were skipped in silence and the file passed.
    let valid = "```claim\nint(D0x) = D0x*T\n```\n";
    // `~~~claim` and `> ```claim` open claim blocks (tests/check.rs).
    for (fence, close) in [("```Claim", "```"), ("``claim", "``")] {
        let text = format!("{valid}\n{fence}\nint(D0x) = 7*D0x*T\n{close}\n");
        let results = check_text(&text, "t.md").unwrap();
        assert_eq!(results.len(), 2, "{fence}");
        assert!(results[0].failure.is_none());
        assert_eq!(results[1].line, 5);
        assert_eq!(
            results[1].failure,
            Some(rotmod::paper::check::CheckFailure::Fence),
            "{fence}"
        );
        assert!(
            results[1].to_string().contains("not a ```claim block"),
            "{}",
            results[1]
        );
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_named_md_is_an_error_not_a_hang() {
    // Before: `rotmod check DIR` opened the FIFO and waited for a writer.
    let dir = std::env::temp_dir().join(format!("rotmod-fifo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("pipe.md");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("mkfifo unavailable: skipped");
        return;
    }
    let err = rotmod::paper::markdown_files::markdown_files(&dir).unwrap_err();
    assert!(
        matches!(
            err,
            rotmod::paper::markdown_files::MarkdownError::NotAFile {
                kind: "a named pipe",
                ..
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string().ends_with(
            "pipe.md: a named pipe, not a regular file: not opened (a read could wait for ever)"
        ),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
