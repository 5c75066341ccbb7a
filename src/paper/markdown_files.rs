//! The Markdown files that `rotmod check` reads: a file as given, or every
//! `*.md` file (the extension in any case: `*.MD` too) under a folder and
//! its sub-folders, and their text.
//!
//! Every failure names the path and what was being done with it
//! ([`MarkdownError`]): a path that does not exist, a named pipe or a device
//! (never opened: a read would wait for a writer), a folder that cannot be
//! listed, a file that cannot be read or is not UTF-8.
//!
//! ```
//! use rotmod::paper::markdown_files::markdown_files;
//! let files = markdown_files("derivations".as_ref()).unwrap();
//! assert!(files.iter().all(|f| f.extension().unwrap() == "md"));
//! assert!(markdown_files("no/such/folder".as_ref()).is_err());
//! ```

use std::path::{Path, PathBuf};

/// Why the Markdown files of a path cannot be listed or read.
#[derive(Debug, thiserror::Error)]
pub enum MarkdownError {
    /// The path does not exist.
    #[error("{}: no such file or folder", shown_path(.path))]
    Missing {
        /// The path, as given or found.
        path: PathBuf,
    },
    /// The path is neither a regular file nor a folder.
    #[error("{}: {kind}, not a regular file: not opened (a read could wait for ever)", shown_path(.path))]
    NotAFile {
        /// The path, as given or found.
        path: PathBuf,
        /// What it is: "a named pipe", "a socket", "a device", "a folder", …
        kind: &'static str,
    },
    /// Its metadata, or a folder's entries, cannot be read.
    #[error("cannot list {}: {reason}", shown_path(.path))]
    List {
        /// The path that could not be listed.
        path: PathBuf,
        /// Why.
        reason: std::io::Error,
    },
    /// A file cannot be read.
    #[error("cannot read {}: {reason}", shown_path(.path))]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: std::io::Error,
    },
    /// A file is not UTF-8 text.
    #[error("cannot read {}: line {line} is not UTF-8 text", shown_path(.path))]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// The 1-based line of the first byte that is not UTF-8.
        line: usize,
    },
}

/// What a path that is neither a file nor a folder is.
fn kind(file_type: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if file_type.is_fifo() {
            return "a named pipe";
        }
        if file_type.is_socket() {
            return "a socket";
        }
        if file_type.is_block_device() || file_type.is_char_device() {
            return "a device";
        }
    }
    let _ = file_type;
    "a special file"
}

fn metadata(path: &Path) -> Result<std::fs::Metadata, MarkdownError> {
    std::fs::metadata(path).map_err(|source| match source.kind() {
        std::io::ErrorKind::NotFound => MarkdownError::Missing {
            path: path.to_path_buf(),
        },
        _ => MarkdownError::List {
            path: path.to_path_buf(),
            reason: source,
        },
    })
}

/// True for a name ending in `.md`, in any case: a file named `.md` too,
/// which has no extension for [`Path::extension`].
fn is_markdown(path: &Path) -> bool {
    path.file_name().is_some_and(|name| {
        let name = name.as_encoded_bytes();
        name.len() >= 3 && name[name.len() - 3..].eq_ignore_ascii_case(b".md")
    })
}

/// A path as printed in a report or a message: its control characters
/// escaped as Rust escapes them (`\n`, `\t`, `\u{1b}`), so that a file name
/// with a newline cannot split a report line or forge one.
///
/// ```
/// use rotmod::paper::markdown_files::shown_path;
/// assert_eq!(shown_path("a\nb.md".as_ref()), "a\\nb.md");
/// assert_eq!(shown_path("dérivé.md".as_ref()), "dérivé.md");
/// ```
pub fn shown_path(path: &Path) -> String {
    path.display()
        .to_string()
        .chars()
        .flat_map(|c| {
            let escaped: Vec<char> = if c.is_control() {
                c.escape_debug().collect()
            } else {
                vec![c]
            };
            escaped
        })
        .collect()
}

/// The Markdown files under `path` (itself if a file, whatever its name),
/// sorted, sub-folders included; symbolic links are followed (a loop is an
/// error). A `.md` entry that is not a regular file (a FIFO, a device) is
/// an error, not a read that would wait for ever.
pub fn markdown_files(path: &Path) -> Result<Vec<PathBuf>, MarkdownError> {
    let meta = metadata(path)?;
    if meta.is_file() {
        return Ok(vec![path.to_path_buf()]);
    }
    if !meta.is_dir() {
        return Err(MarkdownError::NotAFile {
            path: path.to_path_buf(),
            kind: kind(meta.file_type()),
        });
    }
    let mut files = Vec::new();
    let walk = walkdir::WalkDir::new(path)
        .follow_links(true)
        .sort_by_file_name();
    for entry in walk {
        let entry = entry.map_err(|e| {
            let at = e.path().unwrap_or(path).to_path_buf();
            MarkdownError::List {
                path: at,
                reason: e.into(),
            }
        })?;
        let file_type = entry.file_type();
        if file_type.is_dir() || !is_markdown(entry.path()) {
            continue;
        }
        if !file_type.is_file() {
            return Err(MarkdownError::NotAFile {
                path: entry.into_path(),
                kind: kind(file_type),
            });
        }
        files.push(entry.into_path());
    }
    files.sort();
    Ok(files)
}

/// The text of a Markdown file. A path that is not a regular file is
/// refused before it is opened: opening a named pipe waits for a writer.
pub fn read_markdown(path: &Path) -> Result<String, MarkdownError> {
    let meta = metadata(path)?;
    if !meta.is_file() {
        return Err(MarkdownError::NotAFile {
            path: path.to_path_buf(),
            kind: if meta.is_dir() {
                "a folder"
            } else {
                kind(meta.file_type())
            },
        });
    }
    let bytes = std::fs::read(path).map_err(|reason| MarkdownError::Read {
        path: path.to_path_buf(),
        reason,
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        MarkdownError::NotUtf8 {
            path: path.to_path_buf(),
            line: 1 + e.as_bytes()[..valid]
                .iter()
                .filter(|&&b| b == b'\n')
                .count(),
        }
    })
}
