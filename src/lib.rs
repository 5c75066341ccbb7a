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
//! scenarios and numbers ([`Scenario`], [`ClosedForms`]), and what
//! `rotmod eval` reports, in one call ([`evaluate`]).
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
pub use algebra::dimension::DimensionError;
pub use algebra::display::{Collected, Group};
pub use algebra::expr::{Expr, Monomial};
pub use algebra::latex::Latex;
pub use algebra::limits::{
    LimitError, MAX_DEPTH, MAX_DIGITS, MAX_EXPANDED_EXPONENT, MAX_MULTIPLE, MAX_POWER, MAX_TERMS,
};
pub use algebra::parse::parse_with;
pub use algebra::parse::{ParseError, ParseErrorKind};
pub use algebra::rational::{Rational, rational};
pub use algebra::symbol::{Angle, Axis, Dimension, Index, Symbol, SymbolKind, Var};
pub use algebra::trig::{Func, Trig};

// Layer 2: the model.
pub use model::derivation::{CheckError, Derivation, ErrorMatrices, derive, static_errors};
pub use model::frames::{
    AngleTreatment, Convention, Model, Periods, Variant, acceleration_error, acceleration_vector,
    angle_error_matrix, bias_vector, instrument_to_platform, nonorthogonality_matrix,
    platform_acceleration_error, platform_to_instrument, resolved_acceleration_error,
    scale_factor_matrix, static_acceleration_error,
};
pub use model::gyro::{GyroDerivation, Mount, angular_rate_error, relative_rate};
pub use model::noise::Noise;
pub use model::noise::derivation::{
    NOISE_LABELS, NoiseDerivationError, NoiseForms, NoisePlatform, NoiseProcess, derive_noise,
};
pub use model::noise::parameter::NoiseParameter;
pub use model::propagation::{
    Drive, ErrorState, ErrorStateSystem, Gain, Term, integrate_drives, integrate_signals,
    signal_gain,
};
pub use model::scenario::{MAX_FILE_SIZE, PAPER_EXPERIMENT, Scenario, ScenarioError};
pub use model::schedule::derivation::{ExactSegment, ScheduleDerivation, derive_schedule};
pub use model::schedule::exact::{
    MAX_SUPER_CYCLE, MAX_SUPER_CYCLE_SEGMENTS, ScheduleDerivationError, exact_decimal,
};
pub use model::schedule::gyro::{GyroScheduleDerivation, GyroStates};
pub use model::schedule::shapes::{
    Reorientation, SegmentShape, reoriented_exprs, reoriented_signals,
};
pub use model::schedule::{MAX_STAGES, Motion, Platform, Schedule, ScheduleError, Segment, Stage};
pub use model::signal::Signal;
pub use model::sources::{FAMILIES, Layout, SensedQuantity, Source, SourceFamily, block_error};
pub use model::symbols::{
    acceleration, angle_error, angle_error_argument, is_kind, var_named, vocabulary,
};

// Layer 3: numbers and the numeric proof.
pub use numeric::evaluation::{
    ByQuadrature, Evaluation, EvaluationError, MAX_SCAN_PERIODS, Maxima, NotScanned, Options,
    Warning, evaluate,
};
pub use numeric::forms::evaluate::{ClosedForms, Compiled, SERIES_ORDER, Stable, eval_direct};
pub use numeric::forms::maximum::{
    MIN_SAMPLES, Maximum, SAMPLES_PER_PERIOD, maximum_abs, maximum_abs_each,
};
pub use numeric::forms::run_maximum::{
    MAX_PERIOD_SAMPLES, MIN_SEGMENT_SAMPLES, REFINE_MARGIN, RunMaximum, RunMaximumError,
    SAMPLES_PER_TURN, TIE, run_maxima,
};
pub use numeric::forms::schedule::{
    BoundSchedule, ErrorVectors, Errors, PlatformForms, ScheduleForms,
};
pub use numeric::noise::covariance::{
    NoiseCovariance, noise_covariance, noise_covariance_reference, resolved_with_measured_angle,
};
pub use numeric::noise::error::{NOISE_ACCURACY, NOISE_ACCURACY_LIMIT, NoiseError};
pub use numeric::proof::collocation::{Collocation, LinearStep};
pub use numeric::proof::crosscheck::{
    ANGLE_ERROR, Case, Comparison, MAX_PERIODS, MAX_RELATIVE_TOLERANCE, RATE, TOLERANCE, cases,
    compare, tolerance, worst,
};
pub use numeric::proof::gyro_quadrature::{
    AttitudeErrors, GyroRunError, integrate_gyro, integrate_gyro_schedule,
};
pub use numeric::proof::gyro_rate::{GyroErrors, GyroMount, RateSegment, vee};
pub use numeric::proof::integrand::{IntegrandParts, error_matrices};
pub use numeric::proof::navigation_model::{
    NavigationError, NavigationSettings, NavigationState, Vertical, cross_matrix,
};
pub use numeric::proof::navigation_ode::{
    NavigationErrors, NavigationRunError, OdeSteps, STAGES, integrate_navigation,
};
pub use numeric::proof::orientation::{
    Turntable, cos_sin_degrees, rotation_about, rotation_x, rotation_y, rotation_z,
};
pub use numeric::proof::parameters::Parameters;
pub use numeric::proof::quadrature::{NODES, gauss_legendre};
pub use numeric::proof::quadrature_fallback::{
    DD_ROUNDING, MAX_QUADRATURE_WORK, QuadratureError, QuadratureValues, quadrature_at_end,
    quadrature_work,
};
pub use numeric::proof::rate_plan::RatePlan;
pub use numeric::proof::schedule_orientation::{
    MAX_CYCLES, ScheduleOrientation, ScheduleRunError, SegmentOrientation,
};
pub use numeric::proof::schedule_quadrature::{integrate, integrate_schedule};
pub use numeric::proof::sources::{block_error_numeric, source_error};
pub use numeric::readable::{plain, significant};
pub use numeric::real::dd::DoubleDouble;
pub use numeric::real::float::PHASE_EXACT_FROM;
pub use numeric::real::scalar::Number;
pub use numeric::real::scalar::Real;
pub use numeric::simulate::ensemble::{
    Ensemble, MonteCarlo, Spread, monte_carlo, monte_carlo_with,
};
pub use numeric::simulate::maxima::{
    MaximumSummary, NoiseMaxima, Peaks, Quantiles, Reach, noise_maxima,
};
pub use numeric::simulate::navigation_strapdown::{
    SIMULATION_STAGES, SimulatedNavigation, simulate_navigation,
};
pub use numeric::simulate::parallel::{PROGRESS_TICK, Progress};
pub use numeric::simulate::sampling::{Rows, Sampling, SimulateError};
pub use numeric::simulate::schedule::fastest_turn;
pub use numeric::simulate::strapdown::{
    StrapdownSteps, rodrigues, rotation_vector, simulate_strapdown,
};
pub use numeric::simulate::{SAMPLE_RATE, Sample, Series, SeriesRequest, Simulation, simulate};
pub use numeric::stats::chi_square::{chi_square_quantile, normal_cdf, sd_ratio_interval};

// Layer 4: the paper.
pub use paper::check::{CheckFailure, Checked, NoClaims, check_text};
pub use paper::claim::assumptions::Assumptions;
pub use paper::claim::error::ClaimError;
pub use paper::claim::eval::{DeriveError, MAX_INTEGRAND_DEGREE, ideal_case};
pub use paper::claim::{
    ClaimLine, Part, Quantity, Source as ClaimSource, Target, Transform, VectorKind,
};
pub use paper::claims::{Finding, PaperClaim, paper_claims, verify_paper};
pub use paper::counts::{Counts, Tally};
pub use paper::markdown_files::{MarkdownError, markdown_files, read_markdown, shown_path};
pub use paper::solve::Unsolvable;
pub use paper::stim300_noise::{
    BIAS_INSTABILITY as STIM300_BIAS_INSTABILITY, CORRELATION_TIMES as STIM300_CORRELATION_TIMES,
    SEED as STIM300_SEED, VELOCITY_RANDOM_WALK as STIM300_VELOCITY_RANDOM_WALK, stim300_noise,
};
pub use paper::table2::{ModeFigures, Row, table2};
pub use paper::table2_noise::{
    MaximumLaw, NOISE_RATE, NOISE_RUNS, NoiseRow, Table2Noise, Table2NoiseError, table2_noise,
    table2_noise_with,
};
pub use paper::verdict::{Alternative, Solved, Verdict, verdict};

// Layer 5: outputs.
pub use model::schedule::schemes::{EXAMPLE_SCHEMES, example_schemes, shipped_scheme};
pub use model::schedule::schemes::{SHIPPED_SCHEMES, Scheme, shipped_schemes};
pub use output::figures::curve::{Curve, Role};
pub use output::figures::data::{
    DETAIL_PERIODS, ENVELOPE_MIN_PERIODS, Efficiency, Fig3, Panel, efficiency, fig3,
};
pub use output::figures::pgfplots::PGF_POINTS;
pub use output::figures::scheme_growth::{
    GROWTH_POINTS, GROWTH_SAMPLES, GrowthCurve, SchemeGrowth,
};
pub use output::figures::svg::{efficiency_svg, fig3_svg};
pub use output::format::escape::escape;
pub use output::format::render::{
    ALIGN_END, ALIGN_PREAMBLE, Grouping, Quantities, json as derivation_json,
    latex as derivation_latex, latex_entry_rows, latex_matrix, latex_vector, matrices_json,
    quantities_latex, quantities_text, text as derivation_text,
};
pub use output::format::table::{Align, Cell, Table};
pub use output::reports::errata::markdown as errata_markdown;
pub use output::reports::out_folder::{ARTIFACTS, FolderError, is_artifact};
pub use output::reports::reproduce::{
    CROSSCHECK_PERIODS, FIG3_POINTS, Summary, check_numeric, reproduce,
};
pub use output::reports::reproduce_error::ReproduceError;
pub use output::reports::reproduce_work::{
    MAX_CLOSED_EVALUATIONS, MAX_SIMULATED_SAMPLES, Work as ReproduceWork,
};
pub use output::reports::schedule::{growth_law, schedule_json, schedule_latex, schedule_text};
pub use output::reports::schemes::{
    CycleErrors, OwnPlatformError, SchemeFigures, comparison_table, cycle_errors,
    figures as scheme_figures, figures_and_samples as scheme_figures_and_samples,
    own_platform_figures, parameters, residual_table,
};
pub use output::reports::schemes_section::{SCHEMES_MODEL, SchemesError, schemes_comparison};
pub use output::reports::sympy::{
    DATA_PREFIX, DATA_SUFFIX, EXPORTED_SCHEDULE_CHECKS, data as sympy_data, data_text,
    exported_examples, exported_schedules, script_with_data, sympy_script,
};
pub use output::reports::table2_noise::{
    RARE, finding as noise_finding, maximum_table as table2_maximum_table,
    sigma_table as table2_sigma_table,
};
pub use output::reports::tables::{table1, table2_table};
pub use output::reports::tex::matrices_tex;
pub use output::reports::verdicts::{
    detail as finding_detail, json as verdicts_json, legend as symbols_legend,
    summary as verdicts_summary, text as verdicts_text,
};
