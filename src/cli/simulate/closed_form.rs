//! The closed-form σ beside a Monte-Carlo's sample spread: σ at T from
//! `noise_covariance` (what `eval` prints), the ratio sd/σ per component,
//! and the 99.9 % chi-square interval of that ratio for the number of runs.

use serde::Serialize;

use rotmod::Scenario;
use rotmod::model::noise::Noise;
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::simulate::ensemble::MonteCarlo;

/// The probability of the ratio's interval.
const CONFIDENCE: f64 = 0.999;

/// The `closed_form` key of `simulate`'s JSON (fields in sorted order, as
/// every JSON object of rotmod lists its keys; docs/json.md).
#[derive(Serialize)]
struct ClosedFormJson<'a> {
    #[serde(rename = "dS_ratio")]
    position_ratio: [Option<f64>; 3],
    #[serde(rename = "dS_sigma")]
    position_sigma: [f64; 3],
    #[serde(rename = "dV_ratio")]
    velocity_ratio: [Option<f64>; 3],
    #[serde(rename = "dV_sigma")]
    velocity_sigma: [f64; 3],
    interval_meaning: String,
    ratio_interval: Option<[f64; 2]>,
    ratio_interval_probability: f64,
    resolution: &'a str,
}

/// The closed form of one Monte-Carlo's scenario.
pub struct ClosedForm {
    /// 1σ of ΔV (m/s) and ΔS (m) per axis.
    sigma: [[f64; 3]; 2],
    /// How the closed form's resolution (true C) and the simulation's
    /// (measured C̃) compare here, in words.
    resolution: String,
}

/// How far the true C's σ is from the measured C̃'s, in words: the worst
/// relative difference over the components where both are > 0, and every
/// component that one of them gives as 0 while the other does not (a
/// relative difference would leave those out, and they are the largest).
fn true_c_difference(true_c: &nalgebra::Matrix6<f64>, measured: &nalgebra::Matrix6<f64>) -> String {
    const NAMES: [&str; 6] = ["dV_x", "dV_y", "dV_z", "dS_x", "dS_y", "dS_z"];
    let sigma = |m: &nalgebra::Matrix6<f64>, i: usize| m[(i, i)].max(0.0).sqrt();
    let mut worst: f64 = 0.0;
    let mut zero = Vec::new();
    for (i, name) in NAMES.iter().enumerate() {
        let (t, m) = (sigma(true_c, i), sigma(measured, i));
        if t > 0.0 && m > 0.0 {
            worst = worst.max((t / m - 1.0).abs());
        } else if t != m {
            zero.push(format!(
                "{name} sigma {t:.6e} with C against {m:.6e} with C~"
            ));
        }
    }
    let mut out = format!("off by up to {worst:.3e} relative");
    if !zero.is_empty() {
        out.push_str(&format!(", and {}", zero.join(", ")));
    }
    out
}

/// sd/σ, `None` where σ = 0 (then the spread must be 0 too).
fn ratio(sd: f64, sigma: f64) -> Option<f64> {
    (sigma > 0.0).then(|| sd / sigma)
}

/// Whether the x and z axes have the same noise, every process.
fn same_x_and_z(n: &Noise) -> bool {
    [
        n.velocity_random_walk,
        n.bias_instability,
        n.correlation_time,
        n.bias_random_walk,
    ]
    .iter()
    .all(|v| v.x == v.z)
}

impl ClosedForm {
    /// The closed form of `scenario`'s noise at T: an error message (the
    /// library's, naming the key) when it cannot be computed.
    pub fn new(scenario: &Scenario, noise: &Noise) -> Result<ClosedForm, String> {
        let true_c = noise_covariance(&scenario.platform, noise, scenario.duration)
            .map_err(|e| e.to_string())?;
        if let Some(w) = true_c.warning() {
            crate::cli::output::note(&format!("warning: {w}"));
        }
        let dphi = scenario.angle_error;
        let covariance = true_c.resolved_with_measured_angle(dphi);
        let (dv, ds) = covariance.sigma();
        let sigma = [[dv.x, dv.y, dv.z], [ds.x, ds.y, ds.z]];
        let head = "the closed form resolves the noise with the measured C~(t) = C(t)^T R_y(dphi)^T (14), as the simulation does";
        let resolution = if dphi == 0.0 {
            format!("{head}: C~ = C^T here, dphi = 0")
        } else if same_x_and_z(noise) {
            format!(
                "{head}: dphi = {dphi} rad turns the block-frame noise by R_y(dphi)^T, which leaves it unchanged here (the x and z noise are the same), so the true C(t) would give the same sigma"
            )
        } else {
            format!(
                "{head}: dphi = {dphi} rad turns the block-frame noise by R_y(dphi)^T, and the x and z noise differ here, so the true C(t) would give other sigmas: {} (G P G^T, G = diag(R_y(dphi)^T, R_y(dphi)^T), rotmod::numeric::noise::covariance::resolved_with_measured_angle)",
                true_c_difference(&true_c.total(), &covariance.total())
            )
        };
        Ok(ClosedForm { sigma, resolution })
    }

    /// The ratios sd/σ of `spread`, per quantity and axis (`None` for one
    /// run, or where σ = 0).
    fn ratios(&self, spread: &MonteCarlo) -> [[Option<f64>; 3]; 2] {
        let sd = [spread.velocity.sd, spread.position.sd];
        std::array::from_fn(|q| {
            std::array::from_fn(|i| sd[q].and_then(|sd| ratio(sd[i], self.sigma[q][i])))
        })
    }

    /// The components with σ = 0 but a spread: the closed form and the
    /// simulation disagree there (a warning, never silent).
    pub fn disagreements(&self, spread: &MonteCarlo) -> Vec<String> {
        let sd = [spread.velocity.sd, spread.position.sd];
        let mut out = Vec::new();
        for (q, name) in ["dV", "dS"].iter().enumerate() {
            let Some(sd) = sd[q] else { continue };
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                if self.sigma[q][i] == 0.0 && sd[i] != 0.0 {
                    out.push(format!(
                        "{name}_{axis}: the closed form gives sigma = 0 but the runs spread by {}",
                        sd[i]
                    ));
                }
            }
        }
        out
    }

    /// The `#` lines of the CSV that say what the σ and ratio columns are.
    pub fn csv_comments(&self, runs: u64) -> String {
        let mut out = String::from(
            "# sigma: 1 sigma at T from the noise alone in closed form (rotmod eval's, rotmod::numeric::noise::covariance::noise_covariance); ratio = sd / sigma\n",
        );
        out.push_str(&format!("# {}\n", interval_text(runs)));
        out.push_str(&format!("# resolution: {}\n", self.resolution));
        out
    }

    /// The σ and ratio columns of quantity `q` (0 ΔV, 1 ΔS), each led by
    /// a comma; a ratio left empty where it has no value.
    pub fn csv_columns(&self, spread: &MonteCarlo, q: usize) -> String {
        let ratios = self.ratios(spread)[q];
        let mut out = String::new();
        for s in self.sigma[q] {
            out.push_str(&format!(",{s}"));
        }
        for r in ratios {
            out.push_str(&format!(",{}", r.map_or(String::new(), |r| r.to_string())));
        }
        out
    }

    /// The `"closed_form"` key of the JSON, its line ending with a comma.
    pub fn json(&self, spread: &MonteCarlo) -> String {
        let [rv, rs] = self.ratios(spread);
        let interval =
            rotmod::numeric::stats::chi_square::sd_ratio_interval(spread.runs, CONFIDENCE);
        let value = ClosedFormJson {
            position_ratio: rs,
            position_sigma: self.sigma[1],
            velocity_ratio: rv,
            velocity_sigma: self.sigma[0],
            interval_meaning: interval_text(spread.runs),
            ratio_interval: interval.map(|(low, high)| [low, high]),
            ratio_interval_probability: CONFIDENCE,
            resolution: &self.resolution,
        };
        format!(
            "  \"closed_form\": {},\n",
            serde_json::to_string(&value).expect("JSON serialises")
        )
    }
}

/// What the interval of the ratio says, for `runs` runs.
fn interval_text(runs: u64) -> String {
    match rotmod::numeric::stats::chi_square::sd_ratio_interval(runs, CONFIDENCE) {
        None => "ratio interval: none for 1 run (no spread)".to_string(),
        Some((low, high)) => format!(
            "ratio interval: [{low:.4}, {high:.4}] holds each ratio with probability 99.9 % for {runs} runs when the closed form is right ((N - 1) sd^2 / sigma^2 is chi-square with N - 1 = {} degrees of freedom); all six at once with probability >= 99.4 %",
            runs - 1
        ),
    }
}
