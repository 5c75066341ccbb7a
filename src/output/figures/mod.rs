//! The figures: their data (Fig. 3, the efficiency, the noise bands, the
//! schemes' error growth), drawn as SVG and written as pgfplots data.

pub(crate) mod curve;
pub(crate) mod data;
pub(crate) mod envelope;
pub(crate) mod noise_bands;
pub(crate) mod pgfplots;
pub(crate) mod scheme_growth;
pub(crate) mod svg;
