//! The claim blocks of a Markdown text, read as CommonMark reads them.
//!
//! A claim block is a fenced code block whose language (the first word of
//! its info string, up to whitespace) is `claim`: ```` ```claim ````, `~~~claim`,
//! ```` ```claim title="x" ````, inside a blockquote or a list item too, so
//! that what a Markdown viewer shows as a claim block is what is checked.
//! The parser ([`pulldown_cmark`]) decides where a block opens and closes; a
//! ```` ````claim ```` block is closed by four backticks only.
//!
//! What looks like a claim block and is not one is a *near miss*, so that
//! its lines are never skipped in silence: a fenced block whose language is
//! a misspelt `claim` (```` ```clam ````, ```` ```Claim ````,
//! ```` ```claims ````, ```` ```claim{.x} ````), and a line outside every
//! fenced block holding what looks like a claim fence the parser did not
//! take as one (```` ``claim ````, a fence indented into an indented code
//! block or inside an HTML comment, ```` # ```claim ````).
//! Line endings are CommonMark's: LF, CRLF and a lone CR.

use pulldown_cmark::{CodeBlockKind, Event, Parser, Tag, TagEnd};

/// The one language of claim blocks. Compared exactly: one spelling, so
/// that a search for ```` ```claim ```` finds every claim.
const LANGUAGE: &str = "claim";

/// One line of a claim block, where it is in the source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct BlockLine {
    /// 1-based line in the source.
    pub line: usize,
    /// Characters before the line's content in the source line (a
    /// blockquote's `> `, a list item's indent), for columns.
    pub offset: usize,
    /// The line's content, as the parser gives it (without its newline).
    pub text: String,
}

/// A line that looks like a claim fence but opens no claim block.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct NearMiss {
    /// 1-based line in the source.
    pub line: usize,
    /// The source line, trimmed.
    pub text: String,
    /// True when the line lies in an HTML block (a `<div>` on the line
    /// before): CommonMark reads it as HTML, so the hint says so instead
    /// of suggesting a misspelling.
    pub in_html: bool,
}

/// One claim block: where it opens and its lines.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct ClaimBlock {
    /// 1-based line of the opening fence.
    pub line: usize,
    /// The opening fence's source line, trimmed.
    pub fence: String,
    /// Every line of the block, in source order.
    pub lines: Vec<BlockLine>,
}

/// What a Markdown text holds for the claim checker.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct ClaimBlocks {
    /// Every claim block, in source order.
    pub blocks: Vec<ClaimBlock>,
    /// The near misses, in source order.
    pub near_misses: Vec<NearMiss>,
}

/// The byte offsets at which the lines of `text` start.
fn line_starts(text: &str) -> Vec<usize> {
    std::iter::once(0)
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect()
}

/// The 1-based line holding byte `offset`.
fn line_of(starts: &[usize], offset: usize) -> usize {
    starts.partition_point(|&s| s <= offset)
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

/// The language of an info string: its first word, up to whitespace, as
/// CommonMark has it (```` ```claim{.x} ```` has the language `claim{.x}`).
fn language(info: &str) -> &str {
    info.split_whitespace().next().unwrap_or_default()
}

/// True for a language that is a misspelt `claim` (up to two edits, any
/// case) or `claim` with more attached (`Claim`, `claim{.x}`, `claim,x`),
/// but not `claim` itself.
fn misspelt(language: &str) -> bool {
    language != LANGUAGE
        && (distance(&language.to_lowercase(), LANGUAGE) <= 2
            || language.to_lowercase().starts_with(LANGUAGE))
}

/// The byte offsets in `line` where a claim fence seems to start: a run of
/// two or more backticks or tildes, then (after spaces) a word that is
/// `claim` or a misspelt `claim`. Anywhere in the line, so that a fence the
/// parser took for text (```` \```claim ````, ```` # ```claim ````,
/// ```` text ```claim ````, a zero-width space before it) is found too.
fn fence_like_runs(line: &str) -> Vec<usize> {
    let bytes = line.as_bytes();
    let mut found = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        let mark = bytes[at];
        if mark != b'`' && mark != b'~' {
            at += 1;
            continue;
        }
        let start = at;
        while at < bytes.len() && bytes[at] == mark {
            at += 1;
        }
        if at - start < 2 {
            continue;
        }
        let word = language(&line[at..]);
        let word = word.split(['`', '~']).next().unwrap_or_default();
        if word == LANGUAGE || misspelt(word) {
            found.push(start);
        }
    }
    found
}

/// Line endings made LF: CommonMark ends a line at LF, CRLF or a lone CR
/// (§2.1), the parser and the line counts at LF only. Columns do not move:
/// only line-ending characters go.
fn with_lf_endings(text: &str) -> std::borrow::Cow<'_, str> {
    if text.contains('\r') {
        text.replace("\r\n", "\n").replace('\r', "\n").into()
    } else {
        text.into()
    }
}

/// The claim blocks and near misses of a Markdown text. A leading UTF-8
/// byte-order mark is not part of the first line (CommonMark leaves it to
/// the reader; the parser would take it for text, and hide a fence).
pub(crate) fn claim_blocks(text: &str) -> ClaimBlocks {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let text = &*with_lf_endings(text);
    let starts = line_starts(text);
    let mut found = ClaimBlocks::default();
    // Lines inside a fenced block (of any language): the parser has read
    // them, so a fence-like line there is content, not a near miss.
    let mut fenced = vec![false; starts.len() + 1];
    // Inline code spans on one line (```` ``claim`` ````): what they show
    // is not a fence. One over lines (```` ``claim ```` … ```` `` ````) reads
    // as a block, and is a near miss.
    let mut inline_code: Vec<std::ops::Range<usize>> = Vec::new();
    // The content of the claim block being read: each character with its
    // source offset, so that every line finds its place in the source.
    let mut content: Option<Vec<(usize, char)>> = None;
    // Lines inside an HTML block: a fence there is HTML to CommonMark.
    let mut in_html = vec![false; starts.len() + 1];
    for (event, range) in Parser::new(text).into_offset_iter() {
        match event {
            Event::Start(Tag::HtmlBlock) => {
                let first = line_of(&starts, range.start);
                let last = line_of(&starts, range.end.saturating_sub(1).max(range.start));
                in_html[first..=last].iter_mut().for_each(|h| *h = true);
            }
            Event::Start(Tag::CodeBlock(CodeBlockKind::Fenced(info))) => {
                let first = line_of(&starts, range.start);
                let last = line_of(&starts, range.end.saturating_sub(1).max(range.start));
                fenced[first..=last].iter_mut().for_each(|f| *f = true);
                let language = language(&info);
                let fence = source_line(text, &starts, first).trim().to_string();
                if language == LANGUAGE {
                    found.blocks.push(ClaimBlock {
                        line: first,
                        fence,
                        lines: Vec::new(),
                    });
                    content = Some(Vec::new());
                } else if misspelt(language) {
                    found.near_misses.push(NearMiss {
                        line: first,
                        text: fence,
                        in_html: false,
                    });
                }
            }
            Event::Code(_) if !text[range.clone()].contains('\n') => inline_code.push(range),
            Event::Text(piece) if content.is_some() => {
                let chars = content.as_mut().expect("inside a claim block");
                // The parser's text is the source slice, except where it
                // rewrites (a tab split by an indent): then the piece's
                // start stands for each of its characters.
                let verbatim = text.get(range.clone()) == Some(&*piece);
                let mut at = range.start;
                for c in piece.chars() {
                    chars.push((at, c));
                    if verbatim {
                        at += c.len_utf8();
                    }
                }
            }
            Event::End(TagEnd::CodeBlock) => {
                if let Some(chars) = content.take() {
                    let block = found.blocks.last_mut().expect("a claim block is open");
                    push_lines(text, &starts, &chars, &mut block.lines);
                }
            }
            _ => {}
        }
    }
    for (index, line) in text.split('\n').enumerate() {
        let line_start = starts[index];
        // The spans are in source order and do not overlap.
        let in_code = |at: usize| {
            let at = line_start + at;
            let after = inline_code.partition_point(|r| r.end <= at);
            inline_code.get(after).is_some_and(|r| r.contains(&at))
        };
        if !fenced[index + 1] && fence_like_runs(line).into_iter().any(|at| !in_code(at)) {
            found.near_misses.push(NearMiss {
                line: index + 1,
                text: line.trim().to_string(),
                in_html: in_html[index + 1],
            });
        }
    }
    found.near_misses.sort_by_key(|m| m.line);
    found
}

/// Line `line` (1-based) of `text`, without its line ending.
fn source_line<'a>(text: &'a str, starts: &[usize], line: usize) -> &'a str {
    let start = starts[line - 1];
    let end = starts.get(line).map_or(text.len(), |&next| next - 1);
    &text[start..end]
}

/// Splits a claim block's content into its lines, each placed in the source.
fn push_lines(text: &str, starts: &[usize], chars: &[(usize, char)], out: &mut Vec<BlockLine>) {
    for line in chars.split_inclusive(|&(_, c)| c == '\n') {
        let Some(&(first, _)) = line.first() else {
            continue;
        };
        let number = line_of(starts, first);
        let content: String = line
            .iter()
            .map(|&(_, c)| c)
            .filter(|&c| c != '\n')
            .collect();
        let offset = text[starts[number - 1]..first].chars().count();
        out.push(BlockLine {
            line: number,
            offset,
            text: content,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (line, offset, text) of every claim line.
    fn lines(text: &str) -> Vec<(usize, usize, String)> {
        claim_blocks(text)
            .blocks
            .into_iter()
            .flat_map(|b| b.lines)
            .map(|l| (l.line, l.offset, l.text))
            .collect()
    }

    #[test]
    fn block_lines_are_placed_in_the_source() {
        let expected = |v: &[(usize, usize, &str)]| -> Vec<(usize, usize, String)> {
            v.iter().map(|&(l, o, t)| (l, o, t.to_string())).collect()
        };
        assert_eq!(
            lines("> ```claim\n> a = b\n>   c = d\n> ```\n"),
            expected(&[(2, 2, "a = b"), (3, 2, "  c = d")])
        );
        assert_eq!(
            lines("1. ```claim\n   a\n   b\n   ```\n"),
            expected(&[(2, 3, "a"), (3, 3, "b")])
        );
        assert_eq!(
            lines("```claim\r\na\r\n\r\nb\r\n```\r\n"),
            expected(&[(2, 0, "a"), (3, 0, ""), (4, 0, "b")])
        );
        // A lone CR ends a line too (CommonMark §2.1).
        assert_eq!(
            lines("```claim\ra\r# c\rb\n```\r"),
            expected(&[(2, 0, "a"), (3, 0, "# c"), (4, 0, "b")])
        );
        assert_eq!(
            lines("\u{feff}```claim\na\n```\n"),
            expected(&[(2, 0, "a")])
        );
        assert_eq!(
            lines("````claim\na\n```\nb\n````\n"),
            expected(&[(2, 0, "a"), (3, 0, "```"), (4, 0, "b")])
        );
    }

    #[test]
    fn languages_and_near_misses() {
        for info in ["claim", "claim title=\"x\"", "claim {.numbered}"] {
            assert_eq!(lines(&format!("```{info}\na\n```\n")).len(), 1, "{info}");
        }
        let near = |text: &str| -> Vec<usize> {
            claim_blocks(text)
                .near_misses
                .iter()
                .map(|m| m.line)
                .collect()
        };
        assert_eq!(near("```clam\na\n```\n"), [1]);
        // CommonMark's language is the first word: `{` or `,` does not end it.
        assert_eq!(near("```claim{.x}\na\n```\n"), [1]);
        assert_eq!(near("```claim,x\na\n```\n"), [1]);
        // Fence-like text the parser reads as a paragraph or a heading.
        for line in [
            "```claim`",
            "\\```claim",
            "# ```claim",
            "| ```claim |",
            "text ```claim",
            "\u{200b}```claim",
            "x\n\u{feff}```claim",
        ] {
            let at = 1 + line.matches('\n').count();
            assert_eq!(near(&format!("{line}\na\n")), [at], "{line:?}");
        }
        assert_eq!(near("```Claim\na\n```\n"), [1]);
        assert_eq!(near("``claim\na\n``\n"), [1]);
        assert_eq!(near("text\n\n    ```claim\n    a\n    ```\n"), [3]);
        assert_eq!(near("<!--\n```claim\na\n```\n-->\n"), [2]);
        // Inside an HTML block (a `<div>` on the line before): HTML to
        // CommonMark, and marked so, for the hint.
        let html = claim_blocks("<div>\n```claim\na = b\n```\n</div>\n");
        assert_eq!(html.near_misses.len(), 1);
        assert!(html.near_misses[0].in_html);
        assert!(!claim_blocks("``claim\na\n``\n").near_misses[0].in_html);
        // Not near misses: another language, inline code, a fence's content.
        assert!(near("```rust\nfn main() {}\n```\n").is_empty());
        assert!(near("``claim`` blocks\n").is_empty());
        assert!(near("a ```` ```claim ```` block\n").is_empty());
        assert!(near("````markdown\n```clam\n```\n````\n").is_empty());
    }
}
