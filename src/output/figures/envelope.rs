//! The envelope of a fast oscillation: upper and lower bound and mean over
//! bins of whole platform periods, so that a run of hundreds of periods
//! draws as a readable band and its drift, not as a solid block, and
//! cannot alias (every sample of a bin counts, none is skipped).

/// One bin: its middle time and the upper bound, lower bound and mean of
/// the samples in it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bin {
    pub(crate) middle: f64,
    pub(crate) upper: f64,
    pub(crate) lower: f64,
    pub(crate) mean: f64,
}

/// The bins of `samples` (time, value, in time order): bin k spans
/// `[k·width, (k+1)·width]`. Between samples the curve is taken as the
/// line through them, so a bin's envelope includes the values at its
/// edges and its mean is the trapezoidal integral over exactly the bin
/// (not a sample mean over a window a sample step short or long). Only
/// whole bins within the samples and ending by `end` are kept: the mean
/// of a part of a period is not the drift.
pub(crate) fn bins(samples: impl Iterator<Item = (f64, f64)>, width: f64, end: f64) -> Vec<Bin> {
    // A run of whole periods ends on an edge, up to the rounding of the
    // period: 1e-9 of a bin is far above that and far below a sample step.
    let slack = 1e-9 * width;
    let whole = ((end + slack) / width).floor() as usize;
    // upper, lower, integral, length covered
    let mut acc = vec![(f64::MIN, f64::MAX, 0.0, 0.0); whole];
    let point = |acc: &mut Vec<(f64, f64, f64, f64)>, k: usize, v: f64| {
        if let Some(a) = acc.get_mut(k) {
            a.0 = a.0.max(v);
            a.1 = a.1.min(v);
        }
    };
    let mut previous: Option<(f64, f64)> = None;
    for (t, v) in samples {
        let Some((mut t0, mut v0)) = previous else {
            point(&mut acc, ((t + slack) / width).floor() as usize, v);
            previous = Some((t, v));
            continue;
        };
        // The segment from the last sample, split at the edges it crosses.
        let mut k = ((t0 + slack) / width).floor() as usize;
        loop {
            let edge = (k + 1) as f64 * width;
            let (t1, v1) = if t <= edge + slack {
                (t, v)
            } else {
                (edge, v0 + (v - v0) * (edge - t0) / (t - t0))
            };
            if let Some(a) = acc.get_mut(k) {
                a.2 += (v0 + v1) / 2.0 * (t1 - t0);
                a.3 += t1 - t0;
            }
            point(&mut acc, k, v1);
            if t1 == t {
                break;
            }
            // The edge opens the next bin too.
            k += 1;
            point(&mut acc, k, v1);
            (t0, v0) = (t1, v1);
        }
        // A sample on an edge opens the next bin.
        if (t / width - (t / width).round()).abs() * width < slack {
            point(&mut acc, (t / width).round() as usize, v);
        }
        previous = Some((t, v));
    }
    (acc.into_iter().enumerate())
        .filter(|(_, a)| a.3 >= width - 2.0 * slack)
        .map(|(k, (upper, lower, integral, length))| Bin {
            middle: (k as f64 + 0.5) * width,
            upper,
            lower,
            mean: integral / length,
        })
        .collect()
}

/// Every `n`-th of `items` and the last one: markers that thin a series
/// without losing its end.
pub(crate) fn every_nth<T: Copy>(items: &[T], n: usize) -> Vec<T> {
    let n = n.max(1);
    let mut out: Vec<T> = items.iter().step_by(n).copied().collect();
    if !(items.len() - 1).is_multiple_of(n) {
        out.extend(items.last().copied());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_has_its_amplitude_as_envelope_and_its_drift_as_mean() {
        // sin(2πt) + t/10 over 5 periods of 1 s, sampled at 0.00137 s (not
        // a divisor of the period). The peak is a quarter period before
        // the middle of its bin and the trough a quarter after: upper and
        // lower are ±1 plus the drift at the middle, ∓0.025 (a quarter
        // period of drift), within 0.026 (the sampling of the peak). The
        // mean is the drift at the middle: the trapezoidal rule over the
        // exact bin is off by (2πh)²/12 of the amplitude, 6e-6.
        let h = 0.00137;
        let samples = (0..=(5.0 / h) as usize)
            .map(|i| i as f64 * h)
            .chain([5.0])
            .map(|t| (t, (std::f64::consts::TAU * t).sin() + t / 10.0));
        let b = bins(samples, 1.0, 5.0);
        assert_eq!(b.len(), 5);
        for (k, bin) in b.iter().enumerate() {
            let drift = (k as f64 + 0.5) / 10.0;
            assert!((bin.middle - (k as f64 + 0.5)).abs() < 1e-12);
            assert!((bin.upper - (1.0 + drift)).abs() < 0.026, "{bin:?}");
            assert!((bin.lower - (-1.0 + drift)).abs() < 0.026, "{bin:?}");
            assert!((bin.mean - drift).abs() < 1e-5, "{bin:?}");
        }
    }

    #[test]
    fn a_part_of_a_bin_is_left_out() {
        // 2.5 bins of a line: two bins, the half one dropped. The sample at
        // t = 1 closes bin 0 and opens bin 1.
        let samples = (0..=250).map(|i| (i as f64 / 100.0, i as f64));
        let b = bins(samples, 1.0, 2.5);
        assert_eq!(b.len(), 2);
        // Means to 1e-12: the roundings of 100 trapezoids.
        assert_eq!((b[0].lower, b[0].upper), (0.0, 100.0));
        assert_eq!((b[1].lower, b[1].upper), (100.0, 200.0));
        assert!(
            (b[0].mean - 50.0).abs() < 1e-12 && (b[1].mean - 150.0).abs() < 1e-12,
            "{b:?}"
        );
    }

    #[test]
    fn an_edge_between_samples_is_interpolated() {
        // Samples at 0, 0.75, 1.5 of the line v = t: bin 0 ends at 1, where
        // the line is 1.
        let b = bins([(0.0, 0.0), (0.75, 0.75), (1.5, 1.5)].into_iter(), 1.0, 1.5);
        assert_eq!(b.len(), 1);
        assert_eq!((b[0].lower, b[0].upper, b[0].mean), (0.0, 1.0, 0.5));
    }

    #[test]
    fn thinning_keeps_the_last_item() {
        assert_eq!(every_nth(&[0, 1, 2, 3, 4, 5, 6], 3), vec![0, 3, 6]);
        assert_eq!(every_nth(&[0, 1, 2, 3, 4, 5], 3), vec![0, 3, 5]);
        assert_eq!(every_nth(&[0, 1], 0), vec![0, 1]);
    }
}
