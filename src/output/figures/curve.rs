//! A curve of a figure: what it shows ([`Role`]) and its points.

/// What a curve shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The error itself, point by point.
    Value,
    /// The upper envelope: the largest value over each bin of whole
    /// platform periods.
    Upper,
    /// The lower envelope: the smallest value over each bin.
    Lower,
    /// The mean over each bin: the drift, without the oscillation.
    Mean,
}

impl Role {
    /// The curve's column in the `.dat` files, e.g. `x`, `xmax`, `zmean`.
    pub fn column(self, axis: char) -> String {
        let suffix = match self {
            Role::Value => "",
            Role::Upper => "max",
            Role::Lower => "min",
            Role::Mean => "mean",
        };
        format!("{axis}{suffix}")
    }

    pub(crate) fn words(self) -> &'static str {
        match self {
            Role::Value => "",
            Role::Upper => ", upper envelope",
            Role::Lower => ", lower envelope",
            Role::Mean => ", mean",
        }
    }
}

/// One curve: a label and (t, value) points.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// What the curve shows, for the legend.
    pub label: String,
    /// The axis of the error, `x` or `z`.
    pub axis: char,
    /// The error itself, or its envelope or mean over bins of periods.
    pub role: Role,
    /// (time in minutes, value in the panel's unit).
    pub points: Vec<(f64, f64)>,
}
