//! `rotmod check`: the claim blocks of derivation files.

use std::path::PathBuf;

use super::Failure;

/// `count` and `noun`, with the noun's plural unless the count is 1.
fn counted(count: usize, noun: &str) -> String {
    if count == 1 {
        format!("1 {noun}")
    } else {
        format!("{count} {noun}s")
    }
}

pub fn check(paths: Vec<PathBuf>, verbose: bool) -> Result<String, Failure> {
    let paths = if paths.is_empty() {
        vec![PathBuf::from("derivations")]
    } else {
        paths
    };
    let mut results = Vec::new();
    // Files (or folders) without a claim: each one a failure of its own.
    let mut empty = Vec::new();
    let mut read = 0;
    let mut empty_folders = 0;
    // Each file once, however often it is named (`a.md a.md`, a file and
    // its folder): by canonical path.
    let mut seen = std::collections::HashSet::new();
    for path in &paths {
        let files = rotmod::paper::markdown_files::markdown_files(path)
            .map_err(|e| Failure::Input(e.into()))?;
        if files.is_empty() {
            empty_folders += 1;
            empty.push(format!(
                "no claims found in {}: it holds no Markdown (.md) file, sub-folders included",
                rotmod::paper::markdown_files::shown_path(path)
            ));
        }
        for file in files {
            let canonical = std::fs::canonicalize(&file).unwrap_or_else(|_| file.clone());
            if !seen.insert(canonical) {
                continue;
            }
            let text = rotmod::paper::markdown_files::read_markdown(&file)
                .map_err(|e| Failure::Input(e.into()))?;
            read += 1;
            match rotmod::paper::check::check_text(
                &text,
                &rotmod::paper::markdown_files::shown_path(&file),
            ) {
                Ok(checked) => results.extend(checked),
                Err(none) => empty.push(none.to_string()),
            }
        }
    }
    let fence_failures = results.iter().filter(|r| r.is_fence_failure()).count();
    let claims = results.len() - fence_failures;
    let failed = results.iter().filter(|r| r.failure.is_some()).count() - fence_failures;
    let mut out = String::new();
    for r in results.iter().filter(|r| verbose || r.failure.is_some()) {
        out.push_str(&format!("{r}\n"));
    }
    for line in &empty {
        out.push_str(&format!("{line}\n"));
    }
    out.push_str(&format!(
        "{} checked in {}, {failed} failed",
        counted(claims, "claim"),
        counted(read, "file"),
    ));
    if fence_failures > 0 {
        out.push_str(&format!("; {}", counted(fence_failures, "fence failure")));
    }
    let without_claims = empty.len() - empty_folders;
    if without_claims > 0 {
        out.push_str(&format!(
            "; {} without claims",
            counted(without_claims, "file")
        ));
    }
    if empty_folders > 0 {
        let folders = counted(empty_folders, "folder");
        out.push_str(&format!("; {folders} without Markdown files"));
    }
    out.push('\n');
    if failed > 0 || fence_failures > 0 || !empty.is_empty() {
        Err(Failure::Check(out))
    } else {
        Ok(out)
    }
}
