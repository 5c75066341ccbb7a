//! A `rotmod reproduce` ended by a signal leaves nothing behind: `--out`
//! as it was, and no staging folder (`.rotmod-new-*`) beside it. Before,
//! SIGINT ended the process before the staging folder's destructor ran, and
//! the folder stayed with every file written so far (hostile-18r: 52 files
//! after 6 s).

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The names in `dir` that start with `.rotmod-`.
fn staging_folders(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".rotmod-"))
        .collect()
}

#[test]
fn a_signal_leaves_no_staging_folder() {
    let dir = std::env::temp_dir().join(format!("rotmod-interrupted-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (signal, code) in [("INT", 130), ("TERM", 143)] {
        let mut run = Command::new(env!("CARGO_BIN_EXE_rotmod"))
            .args(["reproduce", "--out"])
            .arg(dir.join("out"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        // Signalled once its staging folder holds files: mid-run (a run
        // takes seconds; the first files come within a second).
        let started = Instant::now();
        let staged = loop {
            let folders = staging_folders(&dir);
            let written = folders
                .iter()
                .any(|f| std::fs::read_dir(dir.join(f)).is_ok_and(|mut d| d.next().is_some()));
            if written || started.elapsed() > Duration::from_secs(60) {
                break written;
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        assert!(staged, "no staging folder with files appeared in 60 s");
        let killed = Command::new("kill")
            .args([format!("-{signal}"), run.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let status = run.wait().unwrap();
        assert_eq!(status.code(), Some(code), "SIG{signal}: {status:?}");
        assert_eq!(staging_folders(&dir), Vec::<String>::new(), "SIG{signal}");
        assert!(!dir.join("out").exists(), "SIG{signal}: --out was made");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
