//! The folder `reproduce` writes (`--out`): refused when it is a file or
//! holds files of a user's own ([`ARTIFACTS`] are the names a run may
//! replace), filled as a fresh folder beside it, and put in its place in
//! one rename, so that no file of an earlier run stays and two runs at
//! once each install a whole folder.

use std::path::{Path, PathBuf};

/// The output folder could not be made or replaced.
#[derive(Debug, thiserror::Error)]
#[error("{path}: cannot write: {doing}: {reason}")]
pub struct FolderError {
    /// The folder given as `--out`.
    pub path: String,
    /// What was being done.
    pub doing: String,
    /// What the system said, or why it was not tried.
    pub reason: String,
}

/// The names of the files a run may leave in `--out`: those of the
/// README's table "What `reproduce` writes", and pdflatex's logs (kept when
/// a box runs off the page or the compile fails), a figure job's with its
/// job file. `*` stands for any text.
pub const ARTIFACTS: [&str; 34] = [
    "table1.tex",
    "table1.md",
    "table2.tex",
    "table2.md",
    "table2-noise.tex",
    "table2-maximum.tex",
    "table2-noise.md",
    "navigation.tex",
    "navigation.md",
    "navigation-efficiency.dat",
    "matrices.tex",
    "errata.md",
    "verdicts.tex",
    "fig3.svg",
    "fig3-*.dat",
    "efficiency.svg",
    "schemes.tex",
    "schemes.md",
    "schemes-growth.svg",
    "schemes-growth.dat",
    "gyro-schemes.tex",
    "gyro-schemes.md",
    "gyro-psi.svg",
    "gyro-psi.dat",
    "gyro-position.svg",
    "gyro-position.dat",
    "check_sympy.py",
    "report.tex",
    "report.pdf",
    "report.log",
    "report-figure-*.log",
    "report-figure-*.tex",
    "report.aux",
    "report.out",
];

/// Whether `name` is one of [`ARTIFACTS`].
pub fn is_artifact(name: &str) -> bool {
    ARTIFACTS
        .iter()
        .any(|pattern| match pattern.split_once('*') {
            Some((head, tail)) => {
                name.len() >= head.len() + tail.len()
                    && name.starts_with(head)
                    && name.ends_with(tail)
            }
            None => *pattern == name,
        })
}

fn folder_error(out: &Path, doing: &str, reason: impl std::fmt::Display) -> FolderError {
    FolderError {
        path: out.display().to_string(),
        doing: doing.to_string(),
        reason: reason.to_string(),
    }
}

/// The folder `out` will be made in: its parent, `.` for a bare name.
fn parent_of(out: &Path) -> &Path {
    match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Refuses an `out` that is not a folder, or a folder with anything in it
/// that a run does not write: the run replaces the whole folder, and must
/// not take a user's own files with it.
pub(crate) fn check_out(out: &Path) -> Result<(), FolderError> {
    if out.file_name().is_none() {
        return Err(folder_error(
            out,
            "replacing the output folder",
            "the path does not end in a folder name (reproduce replaces the whole folder: name a new or empty one, as out/)",
        ));
    }
    let meta = match std::fs::symlink_metadata(out) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(folder_error(out, "reading the output folder", e)),
        Ok(meta) => meta,
    };
    if !meta.is_dir() {
        return Err(folder_error(
            out,
            "making the output folder",
            "it is a file, not a folder (name a new or empty folder)",
        ));
    }
    let entries =
        std::fs::read_dir(out).map_err(|e| folder_error(out, "reading the output folder", e))?;
    for entry in entries {
        let entry = entry.map_err(|e| folder_error(out, "reading the output folder", e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if !is_file || !is_artifact(&name) {
            return Err(folder_error(
                out,
                "replacing the output folder",
                format!(
                    "it holds {name}, which reproduce does not write (reproduce replaces the whole folder: name a new or empty one)"
                ),
            ));
        }
    }
    Ok(())
}

/// How many times a run moves an earlier `out` aside before it gives up:
/// each retry means another run installed its folder in between.
const INSTALL_TRIES: usize = 100;

/// Makes `staging` the folder `out`, in one rename, moving an earlier
/// `out` aside (and deleting it) first. Two runs that install at the same
/// time each put a complete folder in place; the last one stays.
pub(crate) fn install(staging: tempfile::TempDir, out: &Path) -> Result<(), FolderError> {
    let parent = parent_of(out);
    for _ in 0..INSTALL_TRIES {
        match std::fs::rename(staging.path(), out) {
            Ok(()) => {
                // The folder is `out` now: nothing to delete.
                let _ = staging.keep();
                return Ok(());
            }
            Err(_) if out.is_dir() => {
                let aside = tempfile::Builder::new()
                    .prefix(".rotmod-old-")
                    .tempdir_in(parent)
                    .map_err(|e| folder_error(out, "moving the earlier output folder aside", e))?;
                match std::fs::rename(out, aside.path()) {
                    // Dropping `aside` deletes the earlier folder.
                    Ok(()) => drop(aside),
                    // Another run moved it first.
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                    Err(e) => {
                        return Err(folder_error(
                            out,
                            "moving the earlier output folder aside",
                            e,
                        ));
                    }
                }
            }
            Err(e) => {
                return Err(folder_error(
                    out,
                    "putting the new output folder in place",
                    e,
                ));
            }
        }
    }
    Err(folder_error(
        out,
        "putting the new output folder in place",
        format!("other runs replaced it {INSTALL_TRIES} times in a row"),
    ))
}

/// A fresh, empty folder beside `out` (in its parent, made if need be),
/// deleted when dropped unless [`install`]ed.
/// The staging folders of the runs under way in this process: a signal
/// ends the process before a folder's destructor runs, so the binary's
/// handler removes them ([`remove_staging_folders`]).
static STAGING: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

fn staging() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    // A panic while it was held leaves the list itself whole.
    STAGING
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Removes the staging folders of the runs under way, for a signal's
/// handler that then ends the process: `--out` stays as it was, and no
/// `.rotmod-new-*` folder is left beside it.
pub fn remove_staging_folders() {
    for path in staging().drain(..) {
        // A pdflatex job may still write into it (a child of this process,
        // which the signal did not end): removed again until it is gone,
        // for at most a second.
        for _ in 0..50 {
            if std::fs::remove_dir_all(&path).is_ok() || !path.exists() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
    }
}

/// The run whose staging folder is `path` is over (installed or dropped).
pub(crate) fn staging_done(path: &Path) {
    staging().retain(|p| p != path);
}

pub(crate) fn fresh_folder(out: &Path) -> Result<tempfile::TempDir, FolderError> {
    let parent = parent_of(out);
    std::fs::create_dir_all(parent).map_err(|e| {
        folder_error(
            out,
            &format!("making the folder it goes in, {}", parent.display()),
            e,
        )
    })?;
    let folder = tempfile::Builder::new()
        .prefix(".rotmod-new-")
        .tempdir_in(parent)
        .map_err(|e| {
            folder_error(
                out,
                &format!("making a fresh folder in {}", parent.display()),
                e,
            )
        })?;
    staging().push(folder.path().to_path_buf());
    Ok(folder)
}
