//! What a panel of a figure draws: a curve, what it shows ([`Role`]) and its
//! points, and a noise band ([`Band`]) around one.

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

/// One point of a band: the time, the curve's lower and upper value there
/// (the same for a curve drawn point by point), and σ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandPoint {
    /// Time, minutes.
    pub time: f64,
    /// The curve's lower value (the lower envelope, or the value).
    pub lower: f64,
    /// The curve's upper value.
    pub upper: f64,
    /// 1σ of the error from noise alone at that time, panel's unit.
    pub sigma: f64,
}

/// The noise band of one axis of a panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Band {
    /// The axis, `x` or `z`.
    pub axis: char,
    /// Its points, in time order.
    pub points: Vec<BandPoint>,
}
