//! # rotmod
//!
//! Executable proof of the error model of an inertial navigation system
//! whose accelerometer block rotates about the vertical axis
//! (auto-compensation of accelerometer errors).
//!
//! The crate derives, exactly, the velocity and position errors of eqs.
//! (7)-(8) and (18)-(26) from the model (4), (12)-(17): symbols
//! ([`Var`]) → exact expressions ([`Expr`]) → signals in time ([`Signal`])
//! → the model's matrices ([`Variant`], [`block_error`]) → the derivation ([`derive()`]) →
//! scenarios and numbers ([`Scenario`], [`ClosedForms`]).
//!
//! ```
//! use rotmod::{derive, Variant};
//! let d = derive(Variant::default());
//! // Over whole periods the y channel (the rotation axis) is not modulated.
//! assert_eq!(d.velocity_matrices().multiplicative[(1, 1)].to_string(), "D1y*T");
//! ```

#![warn(missing_docs)] // the public API is what a user reads: every item says what it is

// The module tree is the architecture: five layers, each importing only
// from the layers before it (checked by tests/layers.rs). The modules are
// private; the public API is the `pub use` block below, and nothing else.
mod algebra;
mod model;
mod numeric;
mod output;
mod paper;

// Layer 1: the exact algebra.
pub use algebra::cyclotomic::{MAX_PI_DENOMINATOR, pi_field_basis};
pub use algebra::display::{Collected, Group};
pub use algebra::expr::{DimensionError, Expr, Func, Monomial, Rational, Trig, rational};
pub use algebra::latex::Latex;
pub use algebra::limits::{
    LimitError, MAX_DEPTH, MAX_DIGITS, MAX_EXPANDED_EXPONENT, MAX_MULTIPLE, MAX_POWER, MAX_TERMS,
};
pub use algebra::noise_symbol::NoiseParameter;
pub use algebra::parse::{ParseError, ParseErrorKind};
pub use algebra::symbol::{Angle, Axis, Dimension, Source, Var};

// Layer 2: the model.
pub use model::derivation::{CheckError, Derivation, ErrorMatrices, derive, static_errors};
pub use model::frames::{
    AngleTreatment, Convention, Model, Periods, Variant, acceleration_error, acceleration_vector,
    angle_error_matrix, bias_vector, instrument_to_platform, nonorthogonality_matrix,
    platform_acceleration_error, platform_to_instrument, scale_factor_matrix,
    static_acceleration_error,
};
pub use model::noise::Noise;
pub use model::noise_derivation::{
    NOISE_LABELS, NoiseDerivationError, NoiseForms, NoisePlatform, NoiseProcess, derive_noise,
};
pub use model::scenario::{MAX_FILE_SIZE, PAPER_EXPERIMENT, Scenario, ScenarioError};
pub use model::schedule::{MAX_STAGES, Motion, Platform, Schedule, ScheduleError, Segment, Stage};
pub use model::schedule_derivation::{ExactSegment, ScheduleDerivation, derive_schedule};
pub use model::schedule_exact::{
    MAX_SUPER_CYCLE, MAX_SUPER_CYCLE_SEGMENTS, ScheduleDerivationError, exact_decimal,
};
pub use model::schedule_shapes::{
    Reorientation, SegmentShape, reoriented_exprs, reoriented_signals,
};
pub use model::signal::Signal;
pub use model::sources::block_error;

// Layer 3: numbers and the numeric proof.
pub use numeric::crosscheck::{
    ANGLE_ERROR, Case, Comparison, RATE, TOLERANCE, cases, compare, tolerance, worst,
};
pub use numeric::dd::DoubleDouble;
pub use numeric::evaluate::{
    ClosedForms, Compiled, PHASE_EXACT_FROM, Real, SERIES_ORDER, Stable, eval_direct,
};
pub use numeric::maximum::{
    MIN_SAMPLES, Maximum, SAMPLES_PER_PERIOD, maximum_abs, maximum_abs_each,
};
pub use numeric::noise_covariance::{
    NOISE_ACCURACY, NOISE_ACCURACY_LIMIT, NoiseCovariance, NoiseError, noise_covariance,
    noise_covariance_reference,
};
pub use numeric::orientation::{
    Turntable, cos_sin_degrees, rotation_about, rotation_x, rotation_y, rotation_z,
};
pub use numeric::quadrature::{NODES, Number, Parameters, gauss_legendre, integrate};
pub use numeric::quadrature_fallback::{
    DD_ROUNDING, MAX_QUADRATURE_WORK, QuadratureError, QuadratureValues, quadrature_at_end,
    quadrature_work,
};
pub use numeric::run_maximum::{
    MAX_PERIOD_SAMPLES, MIN_SEGMENT_SAMPLES, REFINE_MARGIN, RunMaximum, RunMaximumError,
    SAMPLES_PER_TURN, TIE, run_maxima,
};
pub use numeric::schedule_eval::{
    BoundSchedule, ErrorVectors, Errors, PlatformForms, ScheduleForms,
};
pub use numeric::schedule_orientation::{
    MAX_CYCLES, ScheduleOrientation, ScheduleRunError, SegmentOrientation,
};
pub use numeric::schedule_quadrature::{error_matrices, integrate_schedule};
pub use numeric::schedule_simulate::{fastest_turn, simulate_schedule};
pub use numeric::simulate::{
    Ensemble, MaximumSummary, MonteCarlo, NoiseMaxima, PROGRESS_TICK, Peaks, Progress, Quantiles,
    Reach, Rows, SAMPLE_RATE, Sample, Sampling, Series, SimulateError, Simulation, Spread,
    chi_square_quantile, monte_carlo, monte_carlo_with, noise_maxima, normal_cdf,
    resolved_with_measured_angle, sd_ratio_interval, simulate,
};
pub use numeric::sources::{NUMERIC_SOURCES, block_error_numeric, source_error};

// Layer 4: the paper.
pub use paper::check::{CheckFailure, Checked, NoClaims, check_text, markdown_files};
pub use paper::claim::{
    Assumptions, ClaimError, ClaimLine, Part, Quantity, Source as ClaimSource, Target, Transform,
    VectorKind,
};
pub use paper::claim_eval::{DeriveError, MAX_INTEGRAND_DEGREE, ideal_case};
pub use paper::claims::{Finding, PaperClaim, paper_claims, verify_paper};
pub use paper::counts::{Counts, Tally};
pub use paper::stim300_noise::{
    BIAS_INSTABILITY as STIM300_BIAS_INSTABILITY, CORRELATION_TIMES as STIM300_CORRELATION_TIMES,
    SEED as STIM300_SEED, VELOCITY_RANDOM_WALK as STIM300_VELOCITY_RANDOM_WALK, stim300_noise,
};
pub use paper::table2::{ModeFigures, Row, table2};
pub use paper::table2_noise::{
    MaximumLaw, NOISE_RATE, NOISE_RUNS, NoiseRow, Table2Noise, Table2NoiseError, table2_noise,
    table2_noise_with,
};
pub use paper::verdict::{Alternative, Solved, Unsolvable, Verdict, verdict};

// Layer 5: outputs.
pub use model::schemes::{EXAMPLE_SCHEMES, example_schemes, shipped_scheme};
pub use output::errata::markdown as errata_markdown;
pub use output::escape::escape;
pub use output::figure_data::{
    Curve, DETAIL_PERIODS, ENVELOPE_MIN_PERIODS, Efficiency, Fig3, Panel, Role, efficiency, fig3,
};
pub use output::figures::{efficiency_svg, fig3_svg};
pub use output::pgfplots::PGF_POINTS;
pub use output::render::{
    Grouping, Quantities, json as derivation_json, latex as derivation_latex, latex_matrix,
    latex_vector, matrices_json, quantities_latex, quantities_text, text as derivation_text,
};
pub use output::reproduce::{
    CROSSCHECK_PERIODS, FIG3_POINTS, ReproduceError, SCHEMES_MODEL, Summary, check_numeric,
    reproduce, schemes_comparison,
};
pub use output::schedule_report::{growth_law, schedule_json, schedule_latex, schedule_text};
pub use output::scheme_growth::{GROWTH_POINTS, GROWTH_SAMPLES, GrowthCurve, SchemeGrowth};
pub use output::schemes::{
    CycleErrors, OwnPlatformError, SHIPPED_SCHEMES, Scheme, SchemeFigures, comparison_table,
    cycle_errors, figures as scheme_figures, figures_and_samples as scheme_figures_and_samples,
    own_platform_figures, parameters, residual_table, shipped_schemes,
};
pub use output::sympy::{
    DATA_PREFIX, DATA_SUFFIX, data as sympy_data, data_text, script_with_data, sympy_script,
};
pub use output::table::{Align, Cell, Table};
pub use output::table2_noise::{
    RARE, finding as noise_finding, maximum_table as table2_maximum_table,
    sigma_table as table2_sigma_table,
};
pub use output::tables::{table1, table2_table};
pub use output::tex::matrices_tex;
pub use output::verdicts::{
    detail as finding_detail, json as verdicts_json, legend as symbols_legend,
    summary as verdicts_summary, text as verdicts_text,
};
