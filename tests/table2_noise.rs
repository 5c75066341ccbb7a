//! Table 2 against the STIM300 datasheet noise (src/paper/table2_noise.rs,
//! src/output/reports/table2_noise.rs): σ from the closed-form covariance, the
//! excess in σ from the table's own figures, the Monte-Carlo summary as
//! noise_maxima gives it, and the finding carrying the computed numbers.

use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::simulate::maxima::{Peaks, noise_maxima};
use rotmod::numeric::simulate::sampling::Sampling;
use rotmod::output::reports::table2_noise;
use rotmod::paper::stim300_noise;
use rotmod::paper::stim300_noise::stim300_noise;
use rotmod::paper::table2_noise::{NOISE_RATE, NOISE_RUNS};

use crate::fixtures::{paper_modes as modes, table2_with_noise as figures};

/// A determinism test: the table's σ is `noise_covariance`'s, computed the
/// same way, so equal to the last bit (it fails if the table computed σ
/// any other way, not if both were wrong).
#[test]
fn determinism_the_tables_sigma_is_noise_covariance_bit_for_bit() {
    let (_, noise) = figures();
    let (mode1, mode2) = modes();
    for (k, tau) in stim300_noise::CORRELATION_TIMES.into_iter().enumerate() {
        for (m, s) in [&mode1, &mode2].into_iter().enumerate() {
            let (dv, ds) = noise_covariance(&s.platform, &stim300_noise(tau), s.duration)
                .unwrap()
                .sigma();
            let expected = [dv.x, dv.z, ds.x * 1e-3, ds.z * 1e-3];
            for (row, want) in noise.rows.iter().zip(expected) {
                // The same computation: equal to the last bit.
                assert_eq!(
                    row.sigma[k][m],
                    want,
                    "{} tau {tau} mode {}",
                    row.quantity,
                    m + 1
                );
            }
        }
    }
}

#[test]
fn mode_2s_sigma_is_at_least_the_white_noise_alone() {
    // An independent bound: white noise dominates mode 2, and
    // sigma(dV(T)) is at least the static VRW·sqrt(T/1 h) of the datasheet's
    // 0.06 m/s/√h (rotation does not reduce it), to 1e-12 relative.
    let (_, noise) = figures();
    let white = 0.06 * (5400.0f64 / 3600.0).sqrt();
    assert!(noise.rows[0].sigma[0][1] >= white * (1.0 - 1e-12));
}

/// A determinism test (the same operations on the same numbers), and a
/// check that the excess follows the table's maximum.
#[test]
fn determinism_the_excess_in_sigma_is_the_tables_own_figures() {
    let (rows, noise) = figures();
    for (row, n) in rows.iter().zip(&noise.rows) {
        for mode in 0..2 {
            let m = &row.modes[mode];
            let excess = m.experiment.parse::<f64>().unwrap() - m.maximum;
            // Same operations on the same numbers: exact.
            assert_eq!(n.excess[mode], excess);
            for k in 0..2 {
                assert_eq!(n.excess_sigmas(k, mode), excess / n.sigma[k][mode]);
            }
        }
    }
    // A changed maximum changes the excess: the figure is not fixed.
    let mut changed = rows.clone();
    changed[0].modes[1].maximum += 0.01;
    assert!((changed[0].modes[1].excess() - rows[0].modes[1].excess() + 0.01).abs() < 1e-15);
}

/// A determinism test: the table's Monte-Carlo summary is `noise_maxima`'s
/// for the same seed, bit for bit, whatever the thread count.
#[test]
fn determinism_the_monte_carlo_summary_is_noise_maxima_for_the_same_seed() {
    let (rows, noise) = figures();
    let (_, mode2) = modes();
    let (k, tau) = (1, stim300_noise::CORRELATION_TIMES[1]);
    let mut noisy = mode2.clone();
    noisy.noise = Some(stim300_noise(tau));
    let sampling = Sampling::new(noisy.duration, NOISE_RATE).unwrap();
    let maxima = noise_maxima(&noisy, &sampling, NOISE_RUNS[1], &|_| ()).unwrap();
    let thresholds = Peaks {
        velocity: [rows[0].modes[1].excess(), 0.0, rows[1].modes[1].excess()],
        position: [
            rows[2].modes[1].excess() * 1e3,
            0.0,
            rows[3].modes[1].excess() * 1e3,
        ],
    };
    let s = maxima.summary(&thresholds);
    let want = [
        (s.quantiles.velocity[0], s.reach.velocity[0], 1.0),
        (s.quantiles.velocity[2], s.reach.velocity[2], 1.0),
        (s.quantiles.position[0], s.reach.position[0], 1e-3),
        (s.quantiles.position[2], s.reach.position[2], 1e-3),
    ];
    for (row, (q, reach, scale)) in noise.rows.iter().zip(want) {
        let law = row.maximum[k][1];
        // Deterministic for the seed whatever the thread count: exact.
        assert_eq!(law.median, q.median * scale, "{}", row.quantity);
        assert_eq!(law.p95, q.p95 * scale, "{}", row.quantity);
        assert_eq!(law.reach, reach.fraction, "{}", row.quantity);
        assert_eq!(law.standard_error, reach.standard_error, "{}", row.quantity);
    }
    assert_eq!(noise.runs, NOISE_RUNS);
    assert_eq!(noise.rate, NOISE_RATE);
}

#[test]
fn the_sampled_maximums_bias_is_small_against_sigma() {
    let (_, noise) = figures();
    let bias = noise.velocity_sampling_bias();
    // 0.5826·(0.06/60)·sqrt(0.1 s) at 10 Hz.
    assert!((bias - 0.5826e-3 * 0.1f64.sqrt()).abs() < 1e-12, "{bias}");
    for row in noise.rows.iter().filter(|r| r.unit == "m/s") {
        for k in 0..2 {
            for m in 0..2 {
                assert!(bias < 0.01 * row.sigma[k][m], "{} {bias}", row.quantity);
            }
        }
    }
}

#[test]
fn the_finding_carries_the_computed_numbers() {
    let (_, noise) = figures();
    let text = table2_noise::finding(noise);
    for row in &noise.rows {
        for k in 0..2 {
            let law = row.maximum[k][1];
            for figure in [
                format!("{:.2} σ", row.excess_sigmas(k, 1)),
                format!(
                    "{:.1} ± {:.1} %",
                    100.0 * law.reach,
                    100.0 * law.standard_error
                ),
                format!("excess {:.4} {}", row.excess[1], row.unit),
            ] {
                assert!(text.contains(&figure), "{figure} not in {text}");
            }
        }
    }
    assert!(
        text.contains(" In x, ") && text.contains(" In z, "),
        "{text}"
    );
    assert!(text.contains("300 runs, 10 Hz, seeds 1 + k"), "{text}");
    // Other numbers, another finding: nothing in it is fixed text.
    let mut other = noise.clone();
    other.rows[0].maximum[0][1].reach = 0.0;
    other.rows[0].maximum[1][1].reach = 0.0;
    other.rows[0].maximum[0][1].standard_error = 0.0;
    other.rows[0].maximum[1][1].standard_error = 0.0;
    let changed = table2_noise::finding(&other);
    assert_ne!(changed, text);
    assert!(
        changed.contains("it does not explain it alone"),
        "{changed}"
    );
}

#[test]
fn a_row_without_excess_shows_no_probability() {
    // Before: mode 1's V_z and S_z (the experiment under rotmod's maximum)
    // showed "100.0 ± 0.0 %" reached, which reads as a finding.
    let (rows, noise) = figures();
    let table = rotmod::output::reports::table2_noise::maximum_table(noise).markdown();
    let mut without = 0;
    for (r, line) in noise
        .rows
        .iter()
        .flat_map(|r| std::iter::repeat_n(r, 2 * stim300_noise::CORRELATION_TIMES.len()))
        .zip(
            table
                .lines()
                .filter(|l| l.starts_with("| V_") || l.starts_with("| S_")),
        )
    {
        let mode: usize = line.split('|').nth(2).unwrap().trim().parse().unwrap();
        if r.excess[mode - 1] <= 0.0 {
            without += 1;
            assert!(line.trim_end().ends_with("| no excess |"), "{line}");
        } else {
            assert!(line.trim_end().ends_with("% |"), "{line}");
        }
    }
    assert!(
        without > 0 && !rows.is_empty(),
        "the paper's table has rows without excess"
    );
}
