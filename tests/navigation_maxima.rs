//! max |ψ_i|, |φ_i|, |δV_i|, |δS_i| over [0, T] through the navigation loop
//! (`numeric::navigation::maxima`) against a dense scan of the values at
//! T (`navigation_errors` at every point of a grid ten times finer, each
//! its own walk over the cycles from 0).

use rotmod::Scenario;
use rotmod::model::navigation::Navigation;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::numeric::navigation::maxima::{MAX_SCAN_SAMPLES, Maximum, navigation_maxima};
use rotmod::numeric::navigation::run::{NavigationRunError, navigation_errors};

fn scenario(platform: &str, duration: f64) -> Scenario {
    let mut s = Scenario::parse(
        include_str!("../scenarios/rins-tactical.toml"),
        "rins-tactical.toml",
    )
    .unwrap();
    if platform != "continuous" {
        s.platform = shipped_scheme(platform).unwrap().platform;
    }
    s.duration = duration;
    s
}

/// The twelve components at `t`.
fn at(s: &Scenario, nav: &Navigation, t: f64) -> [f64; 12] {
    let mut s = s.clone();
    s.duration = t;
    let e = navigation_errors::<f64>(&s, nav).unwrap();
    let phi = e.true_frame_attitude(nav);
    let (p, v, x) = (e.attitude, e.velocity, e.position);
    [
        p[0], p[1], p[2], phi[0], phi[1], phi[2], v[0], v[1], v[2], x[0], x[1], x[2],
    ]
}

fn check(platform: &str, duration: f64, dense_step: f64) {
    let nav = Navigation {
        latitude: Some(50.45),
        ..Navigation::default()
    };
    let s = scenario(platform, duration);
    let m = navigation_maxima(&s, &nav, MAX_SCAN_SAMPLES).unwrap();
    let found: Vec<Maximum> = [m.attitude, m.true_frame_attitude, m.velocity, m.position].concat();
    let mut dense = [0.0_f64; 12];
    let points = (duration / dense_step).round() as usize;
    for k in 1..=points {
        let v = at(&s, &nav, k as f64 * duration / points as f64);
        for i in 0..12 {
            dense[i] = dense[i].max(v[i].abs());
        }
    }
    for i in 0..12 {
        let (got, want) = (found[i].value, dense[i]);
        if want == 0.0 {
            // The held vertical's rows.
            assert_eq!(got, 0.0, "{platform} {i}");
            continue;
        }
        // Not below the dense scan (1e-9: the f64 walks' rounding), and
        // above it by no more than a peak between its points can rise:
        // (ν·δ)²/8 of the value, ν the fastest frequency, ≤ 1e-3 here.
        assert!(got >= want * (1.0 - 1e-9), "{platform} {i}: {got} < {want}");
        assert!(got <= want * (1.0 + 1e-3), "{platform} {i}: {got} > {want}");
        // The value is the component's at the time given (1e-9).
        let there = at(&s, &nav, found[i].time)[i].abs();
        assert!(
            (there - got).abs() <= 1e-9 * got,
            "{platform} {i}: {got} at {} is {there}",
            found[i].time
        );
    }
}

#[test]
fn the_maxima_are_the_dense_scans_under_continuous_rotation() {
    // One turn in 10 s: the scan's step is 0.62 s; the dense one 0.05 s.
    check("continuous", 200.0, 0.05);
}

#[test]
fn the_maxima_are_the_dense_scans_under_the_16_position_scheme() {
    check("dual-axis-16", 600.0, 0.25);
}

#[test]
fn a_scan_past_its_limit_is_refused() {
    let nav = Navigation::default();
    let s = scenario("continuous", 5400.0);
    let e = navigation_maxima(&s, &nav, 1000).unwrap_err();
    assert!(
        matches!(e, NavigationRunError::TooManySamples { limit: 1000, .. }),
        "{e}"
    );
    assert!(navigation_maxima(&s, &nav, 100_000).is_ok());
}
