//! Results several test modules read and that are too costly to compute
//! more than once per run of the test binary.

use std::sync::OnceLock;

use rotmod::Scenario;
use rotmod::paper::table2::{Row, table2};
use rotmod::paper::table2_noise::{Table2Noise, table2_noise};

/// The paper's two modes: mode 1 static, mode 2 its experiment.
pub fn paper_modes() -> (Scenario, Scenario) {
    let mode2 = Scenario::paper_experiment();
    (mode2.with_rate(0.0), mode2)
}

/// Table 2 recomputed and its noise Monte-Carlo (about 3 s of CPU),
/// computed once for every test that reads them.
pub fn table2_with_noise() -> &'static (Vec<Row>, Table2Noise) {
    static FIGURES: OnceLock<(Vec<Row>, Table2Noise)> = OnceLock::new();
    FIGURES.get_or_init(|| {
        let (mode1, mode2) = paper_modes();
        let rows = table2(&mode1, &mode2);
        let noise = table2_noise(&rows, &mode1, &mode2).unwrap();
        (rows, noise)
    })
}
