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
    for path in &paths {
        let files = rotmod::markdown_files(path).map_err(|e| Failure::Input(e.into()))?;
        if files.is_empty() {
            empty_folders += 1;
            empty.push(format!(
                "no claims found in {}: it holds no Markdown (.md) file, sub-folders included",
                path.display()
            ));
        }
        for file in files {
            let text = rotmod::read_markdown(&file).map_err(|e| Failure::Input(e.into()))?;
            read += 1;
            match rotmod::check_text(&text, &file.display().to_string()) {
                Ok(checked) => results.extend(checked),
                Err(none) => empty.push(none.to_string()),
            }
        }
    }
    let failed = results.iter().filter(|r| r.failure.is_some()).count();
    let mut out = String::new();
    for r in results.iter().filter(|r| verbose || r.failure.is_some()) {
        out.push_str(&format!("{r}\n"));
    }
    for line in &empty {
        out.push_str(&format!("{line}\n"));
    }
    out.push_str(&format!(
        "{} checked in {}, {failed} failed",
        counted(results.len(), "claim"),
        counted(read, "file"),
    ));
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
    if failed > 0 || !empty.is_empty() {
        Err(Failure::Check(out))
    } else {
        Ok(out)
    }
}
