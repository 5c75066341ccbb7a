//! `rotmod eval --format json` of a scenario with `[navigation]`: the typed
//! output, its schema in docs/json.md (section "eval with [navigation]").

use serde::Serialize;

/// The loop's settings as used.
#[derive(Serialize)]
pub struct LoopJson {
    pub earth_radius: f64,
    pub earth_rate: f64,
    pub gravity: f64,
    pub latitude: Option<f64>,
    pub schuler: bool,
    pub schuler_period: f64,
    pub vertical: &'static str,
}

impl LoopJson {
    /// The settings of `nav`, with the Schuler period they give.
    pub fn of(nav: &rotmod::model::navigation::Navigation) -> LoopJson {
        LoopJson {
            earth_radius: nav.earth_radius,
            earth_rate: nav.earth_rate,
            gravity: nav.gravity,
            latitude: nav.latitude,
            schuler: nav.schuler,
            schuler_period: std::f64::consts::TAU / nav.schuler_frequency(),
            vertical: nav.vertical.name(),
        }
    }
}

/// 1σ at T of each 3-vector.
#[derive(Serialize)]
#[allow(non_snake_case)]
pub struct SigmaJson {
    pub dS: [f64; 3],
    pub dV: [f64; 3],
    pub phi: [f64; 3],
    pub psi: [f64; 3],
}

/// The noise's part: the inputs, the covariance and σ.
#[derive(Serialize)]
pub struct NavigationNoiseJson {
    /// 9×9 over (ψ x y z, δV x y z, δS x y z).
    pub covariance: Vec<[f64; 9]>,
    pub covariance_order: &'static str,
    pub gyro_noise: Option<GyroNoiseJson>,
    pub sigma: SigmaJson,
}

/// The `[gyro_noise]` table's values as used.
#[derive(Serialize)]
pub struct GyroNoiseJson {
    pub angle_random_walk: [f64; 3],
    pub bias_instability: [f64; 3],
    pub correlation_time: [f64; 3],
}

/// One maximum over [0, T].
#[derive(Serialize)]
pub struct MaximumJson {
    pub time: f64,
    pub value: f64,
}

/// max |x_i| over [0, T] with its time, x y z of each.
#[derive(Serialize)]
#[allow(non_snake_case)]
pub struct NavigationMaximaJson {
    pub dS: [MaximumJson; 3],
    pub dV: [MaximumJson; 3],
    pub phi: [MaximumJson; 3],
    pub psi: [MaximumJson; 3],
}

/// The units of the output's numbers.
#[derive(Serialize)]
#[allow(non_snake_case)]
pub struct NavigationUnitsJson {
    pub covariance: &'static str,
    pub dS: &'static str,
    pub dV: &'static str,
    pub duration: &'static str,
    pub earth_radius: &'static str,
    pub earth_rate: &'static str,
    pub gravity: &'static str,
    pub gyro_noise: &'static str,
    pub latitude: &'static str,
    pub phi: &'static str,
    pub psi: &'static str,
    pub schuler_period: &'static str,
    pub time: &'static str,
}

/// The whole output.
#[derive(Serialize)]
#[allow(non_snake_case)]
pub struct NavigationEvalJson {
    pub dS: [f64; 3],
    pub dV: [f64; 3],
    pub duration: f64,
    pub frame: &'static str,
    pub max_abs: Option<NavigationMaximaJson>,
    pub max_abs_note: Option<String>,
    pub navigation: LoopJson,
    pub noise: Option<NavigationNoiseJson>,
    pub phi: [f64; 3],
    pub psi: [f64; 3],
    pub scenario: String,
    pub scenario_file: String,
    pub units: NavigationUnitsJson,
}

/// The units, one table for every output.
pub const UNITS: NavigationUnitsJson = NavigationUnitsJson {
    covariance: "rad, m/s and m products in the order of covariance_order",
    dS: "m",
    dV: "m/s",
    duration: "s",
    earth_radius: "m",
    earth_rate: "rad/s",
    gravity: "m/s^2",
    gyro_noise: "angle_random_walk deg/sqrt(h), bias_instability deg/h (1 sigma), correlation_time s",
    latitude: "deg",
    phi: "rad",
    psi: "rad",
    schuler_period: "s",
    time: "s",
};
