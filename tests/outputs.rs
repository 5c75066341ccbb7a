//! The outputs of the tree before the one-error-model rewrite (issue 17),
//! kept in `tests/fixtures/outputs/`: every later tree gives the same, the
//! numbers to 1e-13 relative and everything else (forms, verdicts, words)
//! exactly. An output meant to change is regenerated with
//! `tests/fixtures/outputs/generate.sh`, in a commit that says why.

use std::path::Path;
use std::process::Command;

/// Relative agreement of two printed decimals: the old tree printed them
/// from the same closed forms, so only the last of 17 digits may move
/// (a different but equivalent summation order).
const RELATIVE: f64 = 1e-13;

fn fixtures() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/outputs")
}

/// `text` cut into alternating runs of non-numbers and numbers.
fn tokens(text: &str) -> Vec<(bool, &str)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut start) = (0, 0);
    while i < bytes.len() {
        let digit_at = |k: usize| k < bytes.len() && bytes[k].is_ascii_digit();
        let begins = digit_at(i) || (bytes[i] == b'-' && digit_at(i + 1));
        if !begins {
            i += 1;
            continue;
        }
        let mut j = i + 1;
        while digit_at(j) {
            j += 1;
        }
        if j < bytes.len() && bytes[j] == b'.' && digit_at(j + 1) {
            j += 1;
            while digit_at(j) {
                j += 1;
            }
        }
        if j < bytes.len() && (bytes[j] == b'e' || bytes[j] == b'E') {
            let k = j + 1 + usize::from(matches!(bytes.get(j + 1), Some(b'-' | b'+')));
            if digit_at(k) {
                j = k;
                while digit_at(j) {
                    j += 1;
                }
            }
        }
        out.push((false, &text[start..i]));
        out.push((true, &text[i..j]));
        start = j;
        i = j;
    }
    out.push((false, &text[start..]));
    out
}

/// Whether `got` is `want` up to [`RELATIVE`] in its decimals; integers
/// (exponents, rational coefficients, counts) must be equal.
fn agrees(got: &str, want: &str) -> Result<(), String> {
    let (g, w) = (tokens(got), tokens(want));
    if g.len() != w.len() {
        return Err(format!("{} tokens, expected {}", g.len(), w.len()));
    }
    for ((gn, gt), (_, wt)) in g.iter().zip(&w) {
        if gt == wt {
            continue;
        }
        let decimal = |t: &str| t.contains(['.', 'e', 'E']);
        if !*gn || !(decimal(gt) || decimal(wt)) {
            return Err(format!("`{gt}` where the old tree printed `{wt}`"));
        }
        let (x, y): (f64, f64) = (gt.parse().unwrap(), wt.parse().unwrap());
        if (x - y).abs() > RELATIVE * x.abs().max(y.abs()) {
            return Err(format!("{gt} where the old tree printed {wt}"));
        }
    }
    Ok(())
}

#[test]
fn every_output_is_the_old_trees() {
    let commands = std::fs::read_to_string(fixtures().join("commands.txt")).unwrap();
    let lines: Vec<&str> = commands
        .lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect();
    assert!(lines.len() >= 60, "the fixture lost commands");
    let mut bad = Vec::new();
    for (n, line) in lines.iter().enumerate() {
        let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
            .args(line.split_whitespace())
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        let got = format!(
            "exit {}\n{}\n--- stderr\n{}",
            out.status.code().unwrap_or(-1),
            String::from_utf8_lossy(&out.stdout).trim_end_matches('\n'),
            String::from_utf8_lossy(&out.stderr)
        );
        let file = fixtures().join(format!("{:03}.out", n + 1));
        let want = std::fs::read_to_string(&file).unwrap();
        if let Err(why) = agrees(got.trim_end(), want.trim_end()) {
            bad.push(format!("rotmod {line} ({}): {why}", file.display()));
        }
    }
    assert!(bad.is_empty(), "outputs changed:\n{}", bad.join("\n"));
}

#[test]
fn the_output_comparison_rejects_a_moved_number_or_word() {
    assert!(agrees("dV 0.1538461538461538 m/s", "dV 0.1538461538461539 m/s").is_ok());
    assert!(agrees("dV 0.1538461538462 m/s", "dV 0.1538461538461 m/s").is_err());
    assert!(agrees("30*D0x", "31*D0x").is_err());
    assert!(agrees("1/2*D0y*T^2", "1/2*D0y*T^3").is_err());
    assert!(agrees("agrees", "differs").is_err());
    assert!(agrees("1e-5", "1.0000000000001e-5").is_ok());
    assert!(agrees("a 1 b", "a 1 b c").is_err());
}
