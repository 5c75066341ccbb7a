//! Numbers as a navigation engineer reads them: a few significant digits,
//! in plain decimals over the range errors usually take, in powers of ten
//! beyond it. The messages of the library and every text output of the
//! command line write their numbers with these.
//!
//! ```
//! use rotmod::numeric::readable::{plain, significant};
//! assert_eq!(significant(0.153_815, 4), "0.1538");
//! assert_eq!(plain(5400.0, 6), "5400");
//! ```

/// `x` to `digits` significant digits: `-0.02771`, `10.58`, `19038`,
/// `1.057e-7`; zero is `0`.
pub fn significant(x: f64, digits: usize) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return x.to_string();
    }
    let digits = digits.max(1);
    // The exponent after rounding: 9.9996 to 4 digits is 10.00, not 9.9996.
    let rounded: f64 = format!("{:.*e}", digits - 1, x)
        .parse()
        .expect("a formatted f64 parses");
    let exponent = rounded.abs().log10().floor() as i32;
    if (-3..6).contains(&exponent) {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        if decimals == 0 {
            // Every digit before the point is shown: 19038, not 19040.
            format!("{x:.0}")
        } else {
            format!("{rounded:.decimals$}")
        }
    } else {
        format!("{:.*e}", digits - 1, x)
    }
}

/// An input value as short as it reads: [`significant`] without the
/// trailing zeros, `0.63`, `5400`, `1e-3` → `0.001`.
pub fn plain(x: f64, digits: usize) -> String {
    let s = significant(x, digits);
    match s.split_once('e') {
        Some((mantissa, exponent)) if mantissa.contains('.') => format!(
            "{}e{exponent}",
            mantissa.trim_end_matches('0').trim_end_matches('.')
        ),
        None if s.contains('.') => s.trim_end_matches('0').trim_end_matches('.').to_string(),
        _ => s,
    }
}

#[cfg(test)]
mod tests {
    use super::{plain, significant};

    #[test]
    fn four_significant_digits() {
        let cases = [
            (0.0, "0"),
            (-0.0, "0"),
            (-0.027713530031316398, "-0.02771"),
            (10.576800, "10.58"),
            (19038.2, "19038"),
            (-19038.7, "-19039"),
            (124.2, "124.2"),
            (9.99996, "10.00"),
            (0.001, "0.001000"),
            (0.000_123_456, "1.235e-4"),
            (1.0576e7, "1.058e7"),
            (f64::INFINITY, "inf"),
        ];
        for (x, text) in cases {
            assert_eq!(significant(x, 4), text, "{x}");
        }
    }

    #[test]
    fn plain_drops_trailing_zeros() {
        let cases = [
            (5400.0, "5400"),
            (0.63, "0.63"),
            (1e-3, "0.001"),
            (2529.9108, "2529.91"),
            (1e160, "1e160"),
            (0.0, "0"),
        ];
        for (x, text) in cases {
            assert_eq!(plain(x, 6), text, "{x}");
        }
    }
}
