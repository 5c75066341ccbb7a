//! The claim checker reads Markdown as CommonMark does (issue 20), and
//! `rotmod check` reads folders recursively and says what it read.
//! Each case below passed a false claim with exit 0 before.

use rotmod::paper::check::{CheckFailure, check_text};

use crate::cli::rotmod;

/// A true block, so that a skipped false claim would leave the text passing.
const TRUE_BLOCK: &str = "```claim\nint(D0x) = D0x*T\n```\n";
/// A false claim: the derived integral of D0x is D0x*T.
const FALSE_CLAIM: &str = "int(D0x) = 7*D0x*T";

/// (line, report) of every failure of `text`.
fn failures(text: &str) -> Vec<(usize, String)> {
    check_text(text, "t.md")
        .unwrap()
        .into_iter()
        .filter(|r| r.failure.is_some())
        .map(|r| (r.line, r.to_string()))
        .collect()
}

#[test]
fn a_byte_order_mark_does_not_hide_the_first_fence() {
    let text = format!("\u{feff}```claim\n{FALSE_CLAIM}\n```\n\n{TRUE_BLOCK}");
    assert_eq!(
        failures(&text),
        [(
            2,
            "t.md:2: FAILED: int(D0x) = 7*D0x*T: derived - claimed = -6*D0x*T".to_string()
        )]
    );
}

#[test]
fn the_language_is_the_first_word_of_the_info_string() {
    for info in ["claim title=\"x\"", "claim {.numbered}", "claim   "] {
        let text = format!("```{info}\n{FALSE_CLAIM}\n```\n\n{TRUE_BLOCK}");
        let found = failures(&text);
        assert_eq!(found.len(), 1, "{info}: {found:?}");
        assert_eq!(found[0].0, 2, "{info}");
        assert!(
            found[0].1.contains("derived - claimed"),
            "{info}: {found:?}"
        );
    }
}

#[test]
fn only_a_closing_fence_as_long_as_the_opening_one_closes_a_block() {
    // Inside a four-backtick block, ``` is a line of the block (a claim
    // line that cannot be parsed), and the claim after it is checked.
    let text = format!("````claim\nint(D0x) = D0x*T\n```\n{FALSE_CLAIM}\n````\n");
    let results = check_text(&text, "t.md").unwrap();
    let lines: Vec<(usize, bool)> = results
        .iter()
        .map(|r| (r.line, r.failure.is_some()))
        .collect();
    assert_eq!(lines, [(2, false), (3, true), (4, true)]);
    assert!(
        results[1].to_string().contains("``` is not a claim"),
        "{}",
        results[1]
    );
    assert!(
        results[2]
            .to_string()
            .contains("derived - claimed = -6*D0x*T"),
        "{}",
        results[2]
    );
}

/// Tildes, blockquotes and list items hold claim blocks for CommonMark:
/// their claims are counted and checked, with the line and the column in
/// the source (before: each was a fence failure, its claims unread).
#[test]
fn claims_in_tilde_fences_blockquotes_and_list_items_are_checked() {
    for (text, line) in [
        (format!("~~~claim\n{FALSE_CLAIM}\n~~~\n"), 2),
        (format!("> ```claim\n> {FALSE_CLAIM}\n> ```\n"), 2),
        (format!("- item\n\n  ```claim\n  {FALSE_CLAIM}\n  ```\n"), 4),
        (format!("1. ```claim\n   {FALSE_CLAIM}\n   ```\n"), 2),
        (format!("> - ```claim\n>   {FALSE_CLAIM}\n>   ```\n"), 2),
    ] {
        let results = check_text(&text, "t.md").unwrap();
        assert_eq!(results.len(), 1, "{text}");
        assert_eq!(results[0].line, line, "{text}");
        assert!(
            matches!(results[0].failure, Some(CheckFailure::Differs { .. })),
            "{text}: {}",
            results[0]
        );
    }
    // The column of a parse failure counts the blockquote's `> `.
    let text = "> ```claim\n> int(D0x) = D0x**T\n> ```\n";
    let r = check_text(text, "t.md").unwrap().remove(0);
    assert_eq!(r.column, Some(18), "{r}");
    assert_eq!(&text.lines().nth(1).unwrap()[17..18], "*");
}

/// ```Claim, ```clam, ``claim, a fence indented into an indented code block
/// or hidden in an HTML block: no claim block, so the fence fails at its
/// line, beside a valid block, and is named when the text has no claim.
#[test]
fn a_fence_that_opens_no_claim_block_fails_at_its_line() {
    for (fence, close) in [
        ("```Claim", "```"),
        ("```clam", "```"),
        ("``claim", "``"),
        ("    ```claim", "    ```"),
        ("<!--\n```claim", "```\n-->"),
    ] {
        let text = format!("{TRUE_BLOCK}\n{fence}\n{FALSE_CLAIM}\n{close}\n");
        let results = check_text(&text, "t.md").unwrap();
        let fence_line = 5 + fence.matches('\n').count();
        assert_eq!(results.len(), 2, "{fence}: {results:?}");
        assert_eq!(results[1].line, fence_line, "{fence}");
        assert_eq!(results[1].failure, Some(CheckFailure::Fence), "{fence}");
        let err = check_text(&text[TRUE_BLOCK.len()..], "t.md").unwrap_err();
        assert_eq!(err.near_miss.map(|(line, _)| line), Some(fence_line - 3));
    }
    // Fences that are the content of another block are not fences.
    let err = check_text("````markdown\n```clam\nx\n```\n````\n", "t.md").unwrap_err();
    assert_eq!(err.near_miss, None);
}

/// A scratch folder of Markdown files, removed first if left over.
fn folder(name: &str, files: &[(&str, &str)]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-check-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for (path, text) in files {
        let path = dir.join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    dir
}

#[test]
fn check_reads_sub_folders_and_upper_case_extensions_and_counts_the_files() {
    let false_block = format!("```claim\n{FALSE_CLAIM}\n```\n");
    let dir = folder(
        "recurse",
        &[
            ("a.md", TRUE_BLOCK),
            ("sub/deeper/b.md", &false_block),
            ("C.MD", &false_block),
            ("notes.txt", &false_block),
        ],
    );
    let (code, out, err) = rotmod(&["check", dir.to_str().unwrap()]);
    let out = out.replace(&format!("{}/", dir.display()), "");
    assert_eq!(code, 1, "{out}{err}");
    insta::assert_snapshot!(out, @r"
    C.MD:2: FAILED: int(D0x) = 7*D0x*T: derived - claimed = -6*D0x*T
    sub/deeper/b.md:2: FAILED: int(D0x) = 7*D0x*T: derived - claimed = -6*D0x*T
    3 claims checked in 3 files, 2 failed
    ");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn check_counts_in_the_singular_for_one() {
    let dir = folder("singular", &[("a.md", TRUE_BLOCK), ("empty.md", "")]);
    let (code, out, _) = rotmod(&["check", dir.join("a.md").to_str().unwrap()]);
    assert_eq!(
        (code, out.as_str()),
        (0, "1 claim checked in 1 file, 0 failed\n")
    );
    let (code, out, _) = rotmod(&["check", dir.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(
        out.ends_with("1 claim checked in 2 files, 0 failed; 1 file without claims\n"),
        "{out}"
    );
    let empty = folder("singular-empty", &[("notes.txt", "")]);
    let (code, out, _) = rotmod(&["check", empty.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(
        out.ends_with("0 claims checked in 0 files, 0 failed; 1 folder without Markdown files\n"),
        "{out}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&empty).unwrap();
}

/// OS errors name the path and what was being done, exit 2.
#[test]
fn check_says_what_it_could_not_read() {
    let dir = folder("unreadable", &[("bad.md", "")]);
    std::fs::write(dir.join("bad.md"), b"```claim\n\xff\n```\n").unwrap();
    let bad = dir.join("bad.md");
    let (code, _, err) = rotmod(&["check", bad.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(
        err.trim_end(),
        format!(
            "error: cannot read {}: line 2 is not UTF-8 text",
            bad.display()
        )
    );
    // A regular file whose read fails (as root, no permission bit refuses
    // a read; the kernel refuses this one at offset 0).
    #[cfg(target_os = "linux")]
    {
        let (code, _, err) = rotmod(&["check", "/proc/self/mem"]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.starts_with("error: cannot read /proc/self/mem: "),
            "{err}"
        );
    }
    let (code, _, err) = rotmod(&["check", "no/such/folder"]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(
        err.trim_end(),
        "error: no/such/folder: no such file or folder"
    );
    #[cfg(unix)]
    {
        // A dangling link named .md in a folder: the walk names it.
        let link = dir.join("gone.md");
        std::os::unix::fs::symlink(dir.join("nowhere"), &link).unwrap();
        std::fs::remove_file(&bad).unwrap();
        let (code, _, err) = rotmod(&["check", dir.to_str().unwrap()]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.starts_with(&format!("error: cannot list {}: ", link.display())),
            "{err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A named pipe given as a path, or found in a folder: an error naming it,
/// never a read that waits for a writer.
#[cfg(unix)]
#[test]
fn check_of_a_named_pipe_is_an_error_not_a_hang() {
    let dir = folder("fifo", &[]);
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("pipe.md");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(
        made.is_ok_and(|s| s.success()),
        "mkfifo is part of coreutils"
    );
    let message = format!(
        "error: {}: a named pipe, not a regular file: not opened (a read could wait for ever)",
        fifo.display()
    );
    for path in [&fifo, &dir] {
        let (code, _, err) = rotmod(&["check", path.to_str().unwrap()]);
        assert_eq!(
            (code, err.trim_end()),
            (2, message.as_str()),
            "{}",
            path.display()
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `rotmod check` (no argument) passes on `derivations/` with the counts the
/// README quotes.
#[test]
fn check_of_the_derivations_passes_with_the_readme_counts() {
    let (code, out, err) = rotmod(&["check"]);
    assert_eq!(code, 0, "{out}{err}");
    let readme = include_str!("../README.md");
    let quoted = format!("`{}`", out.trim_end());
    assert!(
        readme.replace("\n  ", " ").contains(&quoted),
        "README.md should quote {quoted}"
    );
}

/// A true and a false claim of the paper's static attitude error.
const T: &str = "static.dA[x] = D1x*a_x + alpha_xy*a_y + alpha_xz*a_z + D0x";
const F: &str = "static.dA[x] = 2*D1x*a_x + alpha_xy*a_y + alpha_xz*a_z + D0x";

/// (line, is a failure, is a fence failure) of each result.
fn outcomes(text: &str) -> Vec<(usize, bool, bool)> {
    check_text(text, "t.md")
        .unwrap()
        .iter()
        .map(|r| (r.line, r.failure.is_some(), r.is_fence_failure()))
        .collect()
}

/// A lone CR ends a line for CommonMark (§2.1), as LF and CRLF do: the
/// fence after it opens a claim block, a comment ends at it, a file of CR
/// line endings is read line by line (before: the false claim was skipped).
#[test]
fn a_lone_carriage_return_ends_a_line() {
    let text = format!("```claim\n{T}\n```\n\n```claim\r{F}\n```\n");
    assert_eq!(outcomes(&text), [(2, false, false), (6, true, false)]);
    let text = format!("```claim\n{T}\n# note\r{F}\n```\n");
    assert_eq!(outcomes(&text), [(2, false, false), (4, true, false)]);
    let text = format!("intro\r\r```claim\r{T}\r{F}\r```\r");
    assert_eq!(outcomes(&text), [(4, false, false), (5, true, false)]);
}

/// `claim{.x}` and `claim,x` are the whole language for CommonMark: no
/// claim block, so a fence failure, never a skip.
#[test]
fn a_language_with_attributes_attached_is_a_fence_failure() {
    for info in ["claim{.x}", "claim,x"] {
        let text = format!("```claim\n{T}\n```\n\n```{info}\n{F}\n```\n");
        assert_eq!(
            outcomes(&text),
            [(2, false, false), (5, true, true)],
            "{info}"
        );
    }
}

/// Every line where `claim` follows a fence-like run but no claim block
/// opens fails, and so does a claim block with nothing to check.
#[test]
fn fence_like_text_and_empty_claim_blocks_fail() {
    for line in [
        "```claim`",
        "\\```claim",
        "# ```claim",
        "| ```claim |",
        "text ```claim",
        "\u{feff}```claim",
        "\u{200b}```claim",
    ] {
        let text = format!("```claim\n{T}\n```\n\n{line}\n{F}\n```\n");
        assert_eq!(
            outcomes(&text),
            [(2, false, false), (5, true, true)],
            "{line:?}"
        );
    }
    // A lazy line ends the blockquote and its claim block: the block is
    // empty, the false claim a paragraph.
    let text = format!("```claim\n{T}\n```\n\n> ```claim\n{F}\n> ```\n");
    assert_eq!(outcomes(&text), [(2, false, false), (5, true, true)]);
    let r = check_text(&text, "t.md").unwrap().remove(1);
    assert_eq!(r.failure, Some(CheckFailure::EmptyBlock), "{r}");
    let text = format!("```claim\n{T}\n```\n\n```claim\n# only a comment\n\n```\n");
    assert_eq!(outcomes(&text), [(2, false, false), (5, true, true)]);
}

/// Near misses and empty blocks are counted apart from the claims; each
/// file is read once however often it is named; a file named `.md` is
/// Markdown; a newline in a name is printed escaped.
#[test]
fn check_counts_claims_and_fence_failures_apart_and_each_file_once() {
    let text = format!(
        "```claim\n{T}\n```\n\ntext\n\n    ```claim\n    {F}\n    ```\n\n~~claim\n{F}\n~~\n"
    );
    let dir = folder("apart", &[("a.md", &text), ("sub/.md", &text)]);
    let a = dir.join("a.md");
    let (code, out, err) = rotmod(&["check", a.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        out.ends_with("1 claim checked in 1 file, 0 failed; 2 fence failures\n"),
        "{out}"
    );
    let a = a.to_str().unwrap();
    let (code, out, err) = rotmod(&["check", a, a, dir.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        out.ends_with("2 claims checked in 2 files, 0 failed; 4 fence failures\n"),
        "{out}"
    );
    #[cfg(unix)]
    {
        let named = dir.join("two\nlines.md");
        std::fs::write(&named, format!("```claim\n{F}\n```\n")).unwrap();
        let (code, out, err) = rotmod(&["check", named.to_str().unwrap()]);
        assert_eq!(code, 1, "{out}{err}");
        let out = out.replace(&format!("{}/", dir.display()), "");
        assert!(out.starts_with("two\\nlines.md:2: FAILED: "), "{out}");
        assert_eq!(out.lines().count(), 2, "{out}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
