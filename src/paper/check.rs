//! Checked derivations: Markdown files whose ```` ```claim ```` blocks hold
//! claim lines (see [`ClaimLine`]) that must agree exactly with the engine.
//!
//! A block line is a claim, a blank line, or a `#` comment. A claim that is
//! false, dimensionally wrong, unparsable or not derivable is a failure
//! naming the file, the line, the column when there is one, the claim and,
//! for a false one, the exact difference. A text without any claim is an
//! error ([`NoClaims`]): a mistyped fence must not pass as "0 failed".
//!
//! ```
//! use rotmod::{CheckFailure, check_text};
//! let doc = "Intro.\n```claim\ndV.b[y] @ whole = D0y*T\ndV.b[y] @ whole = D0y*T^2\n```\n";
//! let results = check_text(doc, "doc.md").unwrap();
//! assert!(results[0].failure.is_none());
//! assert!(matches!(results[1].failure, Some(CheckFailure::Claim(_))));
//! assert!(results[1].to_string().contains("wrong dimension"));
//! assert!(check_text("```clam\nint(D0x) = D0x*T\n```\n", "doc.md").is_err());
//! ```

use std::error::Error;
use std::path::{Path, PathBuf};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;
use crate::paper::claim::ClaimLine;
use crate::paper::claim::error::ClaimError;
use crate::paper::claim::eval::DeriveError;
use crate::paper::verdict::{Verdict, verdict};

/// The result of one claim line.
#[derive(Clone, Debug, PartialEq)]
pub struct Checked {
    /// Name of the Markdown file, as given.
    pub file: String,
    /// 1-based line of the claim in the file.
    pub line: usize,
    /// 1-based column (in characters) in that line of what failed, when the
    /// failure points at one.
    pub column: Option<usize>,
    /// The claim line, trimmed.
    pub claim: String,
    /// `None` when the claim holds; otherwise why not.
    pub failure: Option<CheckFailure>,
}

/// Why a claim of a checked derivation fails.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CheckFailure {
    /// The claim cannot be read, or its formula is dimensionally wrong.
    #[error(transparent)]
    Claim(#[from] ClaimError),
    /// The engine cannot derive its target.
    #[error(transparent)]
    Derive(#[from] DeriveError),
    /// The formula has unknowns: a checked derivation states what it claims.
    #[error("a checked derivation states no unknowns, but this claim has {}", .0.join(", "))]
    Unknowns(Vec<String>),
    /// A line that opens what looks like a claim block but is not one
    /// (```` ```Claim ````, `~~~claim`, a fence inside a blockquote): its
    /// lines would go unchecked, so the fence itself fails.
    #[error(
        "this opens a block that is not a ```claim block, so its lines are not checked: write ```claim at the start of the line"
    )]
    Fence,
    /// The claim is false.
    #[error("derived - claimed = {}", .difference.collected())]
    Differs {
        /// Derived − claimed, exactly.
        difference: Expr,
    },
}

/// A text that states no claim at all.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("no claims found in {file}{}", .near_miss.as_ref().map_or(String::new(), |(line, text)| format!(
    " (line {line} opens a block with {text}: a mistyped ```claim?)"
)))]
pub struct NoClaims {
    /// The file, as given.
    pub file: String,
    /// The first line that looks like a mistyped claim fence, and its text.
    pub near_miss: Option<(usize, String)>,
}

/// The error with its causes, `: `-separated.
fn with_causes(e: &dyn Error) -> String {
    let mut text = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        text.push_str(": ");
        text.push_str(&c.to_string());
        cause = c.source();
    }
    text
}

impl std::fmt::Display for Checked {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}", self.file, self.line)?;
        if let Some(c) = self.column {
            write!(f, ":{c}")?;
        }
        match &self.failure {
            None => write!(f, ": ok: {}", self.claim),
            Some(why) => write!(f, ": FAILED: {}: {}", self.claim, with_causes(why)),
        }
    }
}

fn check_line(text: &str) -> Result<(), CheckFailure> {
    let claim: ClaimLine = text.parse()?;
    claim.check_dimension()?;
    let unknowns: Vec<String> = claim
        .formula
        .terms()
        .flat_map(|(m, _)| m.powers().map(|(v, _)| v.clone()).collect::<Vec<_>>())
        .filter(|v| matches!(v, Var::Unknown(_)))
        .map(|v| v.to_string())
        .collect();
    if !unknowns.is_empty() {
        let mut unknowns = unknowns;
        unknowns.sort();
        unknowns.dedup();
        return Err(CheckFailure::Unknowns(unknowns));
    }
    match verdict(&claim)? {
        Verdict::Agrees { .. } => Ok(()),
        Verdict::Differs { difference, .. } => Err(CheckFailure::Differs { difference }),
        // Without unknowns a comparison agrees or differs.
        Verdict::Unsolved { .. } | Verdict::Illegible => {
            unreachable!("a claim without unknowns agrees or differs")
        }
    }
}

/// Edit distance between two short strings.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != *cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(previous + 1).min(row[j] + 1);
        }
    }
    row[b.len()]
}

/// True for the line that opens a claim block.
fn claim_fence(trimmed: &str) -> bool {
    trimmed.starts_with("```") && trimmed.trim_start_matches('`').trim() == "claim"
}

/// True for a line that looks like a claim fence but is not one:
/// ```` ```clam ````, ```` ```Claims ````, `~~~claim`, ```` ``claim ````,
/// or any of these (or a true fence) behind a blockquote's `>`.
fn near_fence(trimmed: &str) -> bool {
    let unquoted = trimmed.trim_start_matches(|c: char| c == '>' || c.is_whitespace());
    if unquoted.len() < trimmed.len() {
        return claim_fence(unquoted) || near_fence(unquoted);
    }
    let info = trimmed.trim_start_matches(['`', '~']);
    let fence = trimmed.len() - info.len();
    let info = info.trim().to_lowercase();
    fence >= 2 && !claim_fence(trimmed) && distance(&info, "claim") <= 2
}

/// Checks every claim block of one Markdown text; [`NoClaims`] when it has
/// none (no block, empty blocks, or a mistyped fence). A mistyped fence in
/// a text that has claims is a failure ([`CheckFailure::Fence`]) at its line.
pub fn check_text(text: &str, file: &str) -> Result<Vec<Checked>, NoClaims> {
    let mut out = Vec::new();
    let mut in_block = false;
    let mut near_miss = None;
    // Near-miss fences: failures of their own once the text has a claim.
    let mut fences = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim();
        if !in_block && near_fence(trimmed) {
            near_miss.get_or_insert((i + 1, trimmed.to_string()));
            fences.push(Checked {
                file: file.to_string(),
                line: i + 1,
                column: None,
                claim: trimmed.to_string(),
                failure: Some(CheckFailure::Fence),
            });
        }
        if trimmed.starts_with("```") {
            in_block = !in_block && claim_fence(trimmed);
            continue;
        }
        if !in_block || trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let failure = check_line(trimmed).err();
        let indent = line[..line.len() - line.trim_start().len()].chars().count();
        let column = match &failure {
            Some(CheckFailure::Claim(e)) => e.column().map(|c| c + indent),
            _ => None,
        };
        out.push(Checked {
            file: file.to_string(),
            line: i + 1,
            column,
            claim: trimmed.to_string(),
            failure,
        });
    }
    if !out.is_empty() {
        out.extend(fences);
        out.sort_by_key(|c| c.line);
    }
    if out.is_empty() {
        return Err(NoClaims {
            file: file.to_string(),
            near_miss,
        });
    }
    Ok(out)
}

/// The Markdown files under `path` (itself if a file), sorted. A `.md`
/// entry that is not a regular file (a FIFO, a device) is an error, not a
/// read that would wait for ever.
pub fn markdown_files(path: &Path) -> std::io::Result<Vec<PathBuf>> {
    if path.is_file() {
        return Ok(vec![path.to_path_buf()]);
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(path)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    if let Some(odd) = files.iter().find(|p| !p.is_file() && !p.is_dir()) {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("{} is not a regular file", odd.display()),
        ));
    }
    files.sort();
    Ok(files)
}
