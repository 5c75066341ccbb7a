//! The commands of `rotmod`, one file each, and how they fail.

pub mod args;
mod check;
mod derive;
mod derive_gyro;
mod derive_navigation;
mod derive_noise;
mod eval;
mod eval_noise;
mod eval_output;
mod export;
mod gyro_refusal;
pub mod navigation;
mod navigation_json;
pub mod output;
mod schemes;
mod schemes_navigation;
mod simulate;
mod verify;

pub use check::check;
pub use derive::derive;
pub use derive_gyro::derive_gyro;
pub use derive_navigation::derive_navigation;
pub use derive_noise::derive_noise;
pub use eval::eval;
pub use export::export;
pub use gyro_refusal::refuse_gyroscopes;
pub use schemes::schemes;
pub use schemes_navigation::schemes_navigation;
pub use simulate::simulate;
pub use verify::{verify, verify_numeric};

/// How a command ends other than in success. The exit codes are listed
/// in [`EXIT_CODES`].
pub enum Failure {
    /// Bad input (a file, a key, a value, a flag): a message on stderr, exit 2.
    Input(anyhow::Error),
    /// A check ran and failed; the report goes to stdout, exit 1.
    Check(String),
    /// The output could not be written (stdout, or the files of
    /// `reproduce`): a message on stderr, exit 3.
    Output(anyhow::Error),
    /// The reader of stdout went away (`rotmod … | head`): the work stops
    /// and the command exits quietly with 0, as `ripgrep` does under `head`.
    Closed,
}

/// The exit codes, as `rotmod --help` prints them.
pub const EXIT_CODES: &str = "\
Exit codes:
  0  success
  1  a check ran and failed (verify --numeric, check); its report is on stdout
  2  bad input: a scenario file, key or value, a flag or a combination of
     flags; the message on stderr names it
  3  the output could not be written (stdout, or a file of `reproduce`)
  128+N  `reproduce` ended by signal N (SIGINT 130, SIGTERM 143, SIGHUP
     129): its fresh folder removed, `--out` left as it was
A reader that closes stdout early (`rotmod ... | head -1`) ends the command
quietly with 0 (1 if it cuts short a failed check's report), not with a
panic, nor with 141 as a process killed by SIGPIPE: the reader chose to
stop, and under `set -o pipefail` that is not a failure.";
