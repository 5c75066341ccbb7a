//! The command line's arguments: clap's view of the library's choices.
//!
//! The library's enums ([`rotmod::model::frames::Model`] and the others) know nothing of
//! clap; the mirrors here carry the help text and convert into them.

use std::path::PathBuf;

use clap::{ArgAction, Args, CommandFactory, FromArgMatches, Parser, Subcommand, ValueEnum};
use rotmod::model::frames::{AngleTreatment, Model, Periods};
use rotmod::output::format::render::Grouping;

/// Exact derivation and verification of rotation-modulation error formulas
/// for an INS whose accelerometers rotate about the vertical axis.
#[derive(Parser)]
#[command(name = "rotmod", version)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Evaluate the derived closed forms for a scenario: ΔV and ΔS at its
    /// duration T (and the attitude error psi with gyros), and the maximum
    /// of each |error| over [0, T] with its time.
    ///
    /// With a `[noise]` table, also the 1σ of each error at T from the noise
    /// alone (± in the text), from the closed-form covariance of (ΔV(T),
    /// ΔS(T)), which the JSON gives in full ("sigma", "covariance",
    /// "covariance_by_process"): white noise, Gauss–Markov bias and bias
    /// random walk, on any platform or schedule.
    ///
    /// With a `[gyroscopes]` table (mount "block" or "platform"), also the
    /// attitude error psi at T in rad and arcsec and max |psi| over [0, T]
    /// with its time; ΔV and ΔS then include the gyro terms (psi × A_P),
    /// and their maxima over [0, T] are the sum's, for any T (not given,
    /// with a note, where the gyro channel's forms are refused (for their
    /// size, or a cycle that never returns to C = I) and its quadrature gives the values at T only).
    ///
    /// With a `[navigation]` table (the Schuler loop, the Earth rate, a held
    /// or open vertical; frame P x north, y up, z east, gyros on the block),
    /// psi, phi = psi - dtheta, ΔV and ΔS at T through the loop, in closed
    /// form; with `[noise]` (and `[gyro_noise]` for the gyros: angle random
    /// walk, Gauss–Markov bias) their 1σ and the 9×9 covariance of (psi, ΔV,
    /// ΔS) at T; and max |psi|, |phi|, |ΔV|, |ΔS| over [0, T] with their
    /// times (a scan and golden section: the loop is not periodic).
    Eval {
        /// Scenario file (TOML).
        #[arg(long)]
        scenario: PathBuf,
        /// Treatment of the angle error in the transform (14)-(16).
        #[arg(long, value_enum, default_value_t = AngleArg::Exact)]
        dphi: AngleArg,
        /// Error model: the complete one (the default of every command), or
        /// the paper's (17) alone.
        #[arg(long, value_enum, default_value_t = ModelArg::Complete)]
        model: ModelArg,
        #[arg(long, value_enum, default_value_t = EvalFormat::Text)]
        format: EvalFormat,
        /// For a schedule whose exact forms are refused: the most steps
        /// (integrand values and cycles) of the double-double quadrature
        /// that gives its values at T instead.
        #[arg(long, default_value_t = rotmod::numeric::proof::quadrature_fallback::MAX_QUADRATURE_WORK)]
        max_quadrature_work: f64,
        /// With [navigation]: the most cycles of a schedule composed one by
        /// one (its orientation does not return to the start after 4
        /// cycles: a stage angle not a multiple of 90 deg); the work grows
        /// with them.
        #[arg(long, default_value_t = rotmod::numeric::navigation::run::MAX_CYCLES_WALKED)]
        max_cycles_walked: u64,
        /// With [navigation]: the most grid points of the scan for the
        /// maxima over [0, T] (8 per period of the fastest frequency; the
        /// work grows with T).
        #[arg(long, default_value_t = rotmod::numeric::navigation::maxima::MAX_SCAN_SAMPLES)]
        max_scan_samples: u64,
    },
    /// Print the derived error matrices; with --scenario of a rotation
    /// schedule, the errors after one cycle and the growth law over N cycles
    /// (of a continuous rotation, its forms for any T).
    Derive {
        /// A scenario: a schedule (`[[platform.stage]]` tables) is derived
        /// exactly, a continuous rotation (`rate`) for any T with its values
        /// named (--periods does not apply, and is refused with it).
        #[arg(long, conflicts_with = "periods")]
        scenario: Option<PathBuf>,
        /// Whole number of periods (the paper's (18)-(26)) or any T.
        #[arg(long, value_enum, default_value_t = PeriodsArg::Whole)]
        periods: PeriodsArg,
        #[arg(long, value_enum, default_value_t = AngleArg::Exact)]
        dphi: AngleArg,
        /// Error model: the complete one (the default of every command), or
        /// the paper's (17) alone, the model of its matrices (18)-(26).
        #[arg(long, value_enum, default_value_t = ModelArg::Complete)]
        model: ModelArg,
        /// How to split the entries (`order` needs `--dphi first-order`).
        #[arg(long, value_enum, default_value_t = GroupArg::Paper)]
        group: GroupArg,
        #[arg(long, value_enum, default_value_t = DeriveFormat::Text)]
        format: DeriveFormat,
        /// The exact covariance of (dV, dS) at T under sensor noise, per
        /// process (white, Gauss-Markov, random walk), for the static
        /// platform and continuous rotation; with --scenario, its platform
        /// only (a schedule has no symbolic form: an error).
        #[arg(long, conflicts_with_all = ["periods", "dphi", "model", "group"])]
        noise: bool,
        /// psi(T), dV(T), dS(T) per gyro parameter (G0, G1, gamma), exact,
        /// with w, T and A_P symbolic, for continuous rotation and both
        /// mounts (block: the gyros turn with the block; platform: fixed
        /// in P); --periods as for the matrices. With --scenario: of a
        /// turning platform, any T; of a static one (rate 0), the forms of
        /// C = I (the exact limit w -> 0); of a schedule, per cycle and per
        /// super-cycle (both mounts), with the growth law over super-cycles.
        #[arg(long, conflicts_with_all = ["noise", "dphi", "model", "group"])]
        gyro: bool,
        /// psi(T), dV(T), dS(T) per accelerometer and gyro parameter under
        /// the Schuler loop (issue 19): loop closed, no Earth rate, vertical
        /// held, gyros on the block, continuous rotation; exact, with w,
        /// w_s (the Schuler rate), T and A_P symbolic and the resonance
        /// factors Q_m = 1/(m^2 w^2 - w_s^2). With --scenario: of its
        /// platform (rate 0: C = I); a schedule, or a [navigation] table
        /// with a latitude, schuler = false or an open vertical, is refused.
        #[arg(long, conflicts_with_all = ["noise", "gyro", "periods", "dphi", "model", "group"])]
        navigation: bool,
    },
    /// Give a verdict on every printed formula of the paper; with
    /// --numeric, check every closed form against quadrature instead.
    Verify {
        #[arg(long, value_enum, default_value_t = VerifyFormat::Text)]
        format: VerifyFormat,
        /// Cross-check closed forms against double-double quadrature.
        #[arg(long)]
        numeric: bool,
        /// Run length in platform periods for --numeric (a positive number up to 1e10, where the tolerance reaches 1e-6 relative).
        #[arg(long, default_value_t = 1000.0, requires = "numeric")]
        periods: f64,
    },
    /// Simulate the run sample by sample and print the error time series.
    ///
    /// The platform turns continuously (`platform.rate`) or follows its
    /// schedule (`[[platform.stage]]`); a `[noise]` table adds sensor noise
    /// in the block's frame, resolved by the measured orientation. The CSV starts with `#` lines, the JSON with keys, that name the
    /// scenario, the model, the Δφ treatment, the sample rate, the points,
    /// the noise, the seed, the runs and the units. Rows are written as
    /// they are computed. Before it starts, the work (samples × runs) and
    /// its estimated time are stated on stderr, and work over an hour is
    /// refused without --force; a progress bar shows on stderr when it is
    /// a terminal. Sampling coarser than 20 samples per period of the
    /// rotation (of the fastest turn, for a schedule) draws a warning that
    /// says how far off it makes the result.
    ///
    /// With a `[gyroscopes]` table it runs the nonlinear INS instead (mount
    /// "block": the attitude integrated from the measured rate by exact
    /// rotation increments, steps of at most 2° and 5 s, --rate unused;
    /// mount "platform": P held by its gyros, sampled at --rate) and prints
    /// ψ, ΔV, ΔS at T, computed minus true, beside eval's first-order
    /// values and their difference (second order in the errors); --runs,
    /// --points and a [noise] table are refused with it (exit 2), and over
    /// 1e8 strapdown steps needs --force.
    ///
    /// With a `[navigation]` table it runs the nonlinear strapdown
    /// navigation on a rotating spherical Earth (gravity toward the centre,
    /// at the computed position with the loop closed; the vertical held on
    /// the sphere or open; gyros on the block; steps of at most 2° and 5 s,
    /// --rate unused) and prints, at --points times evenly spaced over
    /// [0, T] (default 200), ψ, φ, ΔV, ΔS computed minus true, the linear
    /// closed form of `rotmod eval` at that time (`linear_*`) and their
    /// gap (`gap_*`, second order in the errors). The vehicle is at rest:
    /// motion.acceleration must be [0, g, 0] with g = navigation.gravity;
    /// --runs, a [noise] table and mount = "platform" are refused (exit 2);
    /// over 1e8 steps or 10 000 rows needs --force.
    Simulate(SimulateArgs),
    /// Reproduce the paper: tables, matrices, errata, figures, report.
    Reproduce {
        /// Scenario file (default: the embedded paper experiment); its
        /// `[gyroscopes]` table, if any, gives the errors of the report's
        /// gyro section (else those of scenarios/rins-tactical.toml), which
        /// the paper's sections leave out.
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Output folder: replaced as a whole when the run succeeds (or when
        /// pdflatex fails, for its log), so it must be new, empty, or an
        /// earlier run's.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Run even when Fig. 3's work (the simulation over the whole run,
        /// the envelope of every period) is over its limit, 100 times the
        /// paper's 90-minute run.
        #[arg(long)]
        force: bool,
    },
    /// What each rotation scheme cancels: for every error parameter alone,
    /// the exact residual per cycle of each shipped scheme; then the errors
    /// at T of a scenario (default: scenarios/tactical-grade.toml) under
    /// each scheme, at T and at their maximum over [0, T].
    Schemes {
        /// The errors, motion and duration to compare the schemes on; with a
        /// `[gyroscopes]` table, also the gyros' part at T under each scheme
        /// (psi and the dV, dS the gyros add, as `rotmod eval` gives them).
        #[arg(long)]
        scenario: Option<PathBuf>,
        #[arg(long, value_enum, default_value_t = ModelArg::Complete)]
        model: ModelArg,
        #[arg(long, value_enum, default_value_t = TableFormat::Text)]
        format: TableFormat,
        /// For the scenario's own schedule when its exact forms are refused:
        /// the most steps of the quadrature that gives its values at T (as
        /// `eval --max-quadrature-work`).
        #[arg(long, default_value_t = rotmod::numeric::proof::quadrature_fallback::MAX_QUADRATURE_WORK)]
        max_quadrature_work: f64,
        /// Compare the schemes through the navigation loop instead: needs
        /// --scenario with a `[navigation]` table, whose settings (loop,
        /// latitude, vertical) are used; psi, dV, dS at T and their maxima
        /// over [0, T] under each shipped scheme and the scenario's own
        /// platform, as `rotmod eval` gives them.
        #[arg(long, requires = "scenario")]
        navigation: bool,
    },
    /// Export the derivation and the verdicts for an independent re-check.
    Export {
        /// What to export: `sympy`, a self-contained Python 3 script that
        /// rebuilds the model in SymPy and re-checks every entry and claim,
        /// and the per-cycle forms of the shipped schemes.
        #[arg(long, value_enum)]
        format: ExportFormat,
        /// Output file (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Check the claim blocks of derivation files (default: derivations/).
    ///
    /// Markdown is read as CommonMark reads it: a claim block is a fenced
    /// code block (three or more backticks or tildes) whose language is
    /// `claim`, in a blockquote or a list item too. A line that looks like a
    /// claim fence but opens no claim block (the language `clam` or `Claim`,
    /// two backticks, a fence indented into an indented code block) fails
    /// at its line. The summary says how many claims and files were read.
    Check {
        /// Markdown files, or folders searched with their sub-folders for
        /// *.md files (the extension in any case).
        paths: Vec<PathBuf>,
        /// Print every claim, not only failures.
        #[arg(long)]
        verbose: bool,
    },
}

/// Why every command defaults to `--model complete`, for `--help`.
pub const DEFAULT_MODEL: &str = "\
Default model: every command that takes --model (eval, derive, simulate)
defaults to `complete`. A real INS resolves the whole measured specific
force, the true acceleration with the accelerometer errors, through the
measured platform angle: an angle-sensor error dphi misresolves the true
acceleration too, and rotation does not average that error out (on the
tactical-grade scenario it is 0.108 m/s of the 0.154 m/s of dV_x at T).
The paper's model (17), `--model paper`, carries only the accelerometer
errors through the transforms: it is what the paper derives and what
`verify` checks its formulas against. With dphi = 0, as in the paper's
experiment, the two agree.";

/// The command line as clap parses it: the derived [`Cli`], with every
/// option that takes a value accepting a negative number as that value
/// (`--rate -1` is then refused by the command, naming the value, rather
/// than read as an unknown flag `-1`), and the default model and exit
/// codes in the long help.
pub fn command() -> clap::Command {
    let negative = |arg: clap::Arg| match arg.get_action() {
        ArgAction::Set | ArgAction::Append => arg.allow_negative_numbers(true),
        _ => arg,
    };
    Cli::command()
        .mut_subcommands(move |sub| sub.mut_args(negative))
        .after_long_help(format!("{DEFAULT_MODEL}\n\n{}", super::EXIT_CODES))
}

/// Parses the process's arguments with [`command`]; exits 2 on an error,
/// 0 for `--help` and `--version`, as clap does.
pub fn parse() -> Cli {
    let matches = command().get_matches();
    Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit())
}

#[derive(Clone, Copy, ValueEnum)]
pub enum TableFormat {
    Text,
    Markdown,
    Latex,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum ExportFormat {
    /// A self-contained Python 3 script, needing only sympy.
    Sympy,
}

/// The arguments of `rotmod simulate`.
#[derive(Args)]
pub struct SimulateArgs {
    #[arg(long)]
    pub scenario: PathBuf,
    /// Sample rate, Hz (default: 1000, a STIM300 output rate). The last
    /// sample is at exactly T: when T is not a whole number of steps, the
    /// last step is shorter.
    #[arg(long, default_value_t = rotmod::numeric::simulate::SAMPLE_RATE, allow_negative_numbers = true)]
    pub rate: f64,
    #[arg(long, value_enum, default_value_t = ModelArg::Complete)]
    pub model: ModelArg,
    /// Number of rows printed, t = 0 and t = T included (at least 2, at
    /// most the number of samples): the samples nearest to evenly spaced
    /// times [default: 200, or every sample of a shorter run].
    #[arg(long, conflicts_with = "runs")]
    pub points: Option<u64>,
    /// Monte-Carlo: the spread of dV(T), dS(T) over this many noisy runs
    /// (at least 1; a single run has no spread). Run k has the seed + k;
    /// the runs go in parallel, one thread per core (RAYON_NUM_THREADS to
    /// change it), and give the same bytes on any number of threads.
    /// Beside the spread: the closed-form 1 sigma at T from the noise (as
    /// eval gives it), the ratio sd/sigma, and the 99.9 % chi-square
    /// interval of that ratio for this many runs.
    #[arg(long)]
    pub runs: Option<u64>,
    #[arg(long, value_enum, default_value_t = SimulateFormat::Csv)]
    pub format: SimulateFormat,
    /// Run even when the work is estimated at over an hour.
    #[arg(long)]
    pub force: bool,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum VerifyFormat {
    Text,
    Json,
    Markdown,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum SimulateFormat {
    Csv,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum EvalFormat {
    Text,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum DeriveFormat {
    Text,
    Latex,
    Json,
}

/// Which error of the acceleration is integrated (mirrors [`rotmod::model::frames::Model`]).
#[derive(Clone, Copy, ValueEnum)]
pub enum ModelArg {
    /// Eq. (17): ΔA_P = C̃(K1 + K2)C·A_P + C̃·K0, the accelerometer errors
    /// carried through the transforms (the paper's model).
    Paper,
    /// C̃(I + K1 + K2)C·A_P + C̃·K0 − A_P: also the misresolution of the true
    /// acceleration by the angle error Δφ, as a real INS sees it (the default).
    Complete,
}

/// How C̃ treats the angle error Δφ (mirrors [`rotmod::model::frames::AngleTreatment`]).
#[derive(Clone, Copy, ValueEnum)]
pub enum AngleArg {
    /// Eq. (14), cos(ωt + Δφ) expanded with atoms cos Δφ, sin Δφ.
    Exact,
    /// Eqs. (15)-(16): C̃ ≈ Cᵀ − D, linear in Δφ.
    FirstOrder,
}

/// At which operating times T the result is stated (mirrors [`rotmod::model::frames::Periods`]).
#[derive(Clone, Copy, ValueEnum)]
pub enum PeriodsArg {
    /// T = n·2π/ω, the paper's simplification for (18)-(26).
    Whole,
    /// Any T: atoms cos(mωT), sin(mωT) remain.
    Any,
}

/// How the entries of the result are split (mirrors [`rotmod::output::format::render::Grouping`]).
#[derive(Clone, Copy, ValueEnum)]
pub enum GroupArg {
    /// As the paper: diagonal (K1^P), off-diagonal (K2^P), bias (K0^P).
    Paper,
    /// By error source: scale factor, non-orthogonality, bias.
    Source,
    /// By order in Δφ (0 and 1; needs `--dphi first-order`).
    Order,
}

impl From<ModelArg> for Model {
    fn from(m: ModelArg) -> Model {
        match m {
            ModelArg::Paper => Model::Paper,
            ModelArg::Complete => Model::Complete,
        }
    }
}

impl From<AngleArg> for AngleTreatment {
    fn from(a: AngleArg) -> AngleTreatment {
        match a {
            AngleArg::Exact => AngleTreatment::Exact,
            AngleArg::FirstOrder => AngleTreatment::FirstOrder,
        }
    }
}

impl From<PeriodsArg> for Periods {
    fn from(p: PeriodsArg) -> Periods {
        match p {
            PeriodsArg::Whole => Periods::Whole,
            PeriodsArg::Any => Periods::Any,
        }
    }
}

impl From<GroupArg> for Grouping {
    fn from(g: GroupArg) -> Grouping {
        match g {
            GroupArg::Paper => Grouping::Paper,
            GroupArg::Source => Grouping::Source,
            GroupArg::Order => Grouping::Order,
        }
    }
}
