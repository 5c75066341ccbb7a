//! Checked derivations: Markdown files whose ```` ```claim ```` blocks hold
//! claim lines (see [`ClaimLine`]) that must agree exactly with the engine.
//!
//! The text is read as CommonMark reads it (by `pulldown-cmark`):
//! a claim block is a fenced code block of language `claim`, with backticks
//! or tildes, inside a blockquote or a list item too. A block line is a
//! claim, a blank line, or a `#` comment. A claim that is
//! false, dimensionally wrong, unparsable or not derivable is a failure
//! naming the file, the line, the column when there is one, the claim and,
//! for a false one, the exact difference. A text without any claim is an
//! error ([`NoClaims`]): a mistyped fence must not pass as "0 failed".
//!
//! ```
//! use rotmod::paper::check::{CheckFailure, check_text};
//! let doc = "Intro.\n```claim\ndV.b[y] @ whole = D0y*T\ndV.b[y] @ whole = D0y*T^2\n```\n";
//! let results = check_text(doc, "doc.md").unwrap();
//! assert!(results[0].failure.is_none());
//! assert!(matches!(results[1].failure, Some(CheckFailure::Claim(_))));
//! assert!(results[1].to_string().contains("wrong dimension"));
//! assert!(check_text("```clam\nint(D0x) = D0x*T\n```\n", "doc.md").is_err());
//! ```

use std::error::Error;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;
use crate::paper::claim::ClaimLine;
use crate::paper::claim::error::ClaimError;
use crate::paper::claim::eval::DeriveError;
use crate::paper::claim_blocks::claim_blocks;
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
    /// (```` ```Claim ````, ```` ```clam ````, ```` ``claim ````, a fence
    /// indented into an indented code block): its lines would go
    /// unchecked, so the fence itself fails.
    #[error(
        "this opens a block that is not a ```claim block, so its lines are not checked: a claim block opens with ``` or ~~~ and the language `claim` in lower case, indented by at most 3 spaces"
    )]
    Fence,
    /// A claim block with no claim line (only blank lines and comments, or
    /// nothing: a blockquote's block cut short by a line without `>`).
    #[error("this claim block holds no claim, so it checks nothing")]
    EmptyBlock,
    /// The claim is false.
    #[error("derived - claimed = {}", .difference.collected())]
    Differs {
        /// Derived − claimed, exactly.
        difference: Expr,
    },
}

/// A text that states no claim at all.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("no claims found in {file}{}", .near_miss.as_ref().map_or(String::new(), |(line, text)| if *.near_miss_in_html {
    format!(" (line {line}, {text}, is inside an HTML block: CommonMark reads it as HTML, not as a claim block; end the HTML block with a blank line before the fence)")
} else {
    format!(" (line {line} opens a block with {text}: a mistyped ```claim?)")
}))]
pub struct NoClaims {
    /// The file, as given.
    pub file: String,
    /// The first line that looks like a mistyped claim fence, and its text.
    pub near_miss: Option<(usize, String)>,
    /// True when that line lies inside an HTML block, where CommonMark
    /// reads a fence as HTML: the hint says so rather than "mistyped".
    pub near_miss_in_html: bool,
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

impl Checked {
    /// True for a failure of a fence or a block ([`CheckFailure::Fence`],
    /// [`CheckFailure::EmptyBlock`]), not of a claim line: counted apart.
    pub fn is_fence_failure(&self) -> bool {
        matches!(
            self.failure,
            Some(CheckFailure::Fence | CheckFailure::EmptyBlock)
        )
    }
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

/// Checks every claim block of one Markdown text; [`NoClaims`] when it has
/// none (no block, empty blocks, or a mistyped fence). A mistyped fence in
/// a text that has claims is a failure ([`CheckFailure::Fence`]) at its line.
pub fn check_text(text: &str, file: &str) -> Result<Vec<Checked>, NoClaims> {
    let blocks = claim_blocks(text);
    let mut out = Vec::new();
    // Claim blocks that hold no claim: failures once the text has a claim.
    let mut empty_blocks = Vec::new();
    for block in &blocks.blocks {
        let claims_before = out.len();
        for block_line in &block.lines {
            let trimmed = block_line.text.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            let failure = check_line(trimmed).err();
            let indent = block_line.offset
                + block_line.text[..block_line.text.len() - block_line.text.trim_start().len()]
                    .chars()
                    .count();
            let column = match &failure {
                Some(CheckFailure::Claim(e)) => e.column().map(|c| c + indent),
                _ => None,
            };
            out.push(Checked {
                file: file.to_string(),
                line: block_line.line,
                column,
                claim: trimmed.to_string(),
                failure,
            });
        }
        if out.len() == claims_before {
            empty_blocks.push(Checked {
                file: file.to_string(),
                line: block.line,
                column: None,
                claim: block.fence.clone(),
                failure: Some(CheckFailure::EmptyBlock),
            });
        }
    }
    if out.is_empty() {
        return Err(NoClaims {
            file: file.to_string(),
            near_miss: blocks.near_misses.first().map(|m| (m.line, m.text.clone())),
            near_miss_in_html: blocks.near_misses.first().is_some_and(|m| m.in_html),
        });
    }
    // Near misses: failures of their own once the text has a claim.
    out.extend(blocks.near_misses.into_iter().map(|m| Checked {
        file: file.to_string(),
        line: m.line,
        column: None,
        claim: m.text,
        failure: Some(CheckFailure::Fence),
    }));
    out.extend(empty_blocks);
    out.sort_by_key(|c| c.line);
    Ok(out)
}
