//! The figures: their data (Fig. 3, the efficiency, the noise bands, the
//! schemes' error growth), drawn as SVG and written as pgfplots data.

pub mod curve;
pub mod data;
pub(crate) mod envelope;
pub(crate) mod noise_bands;
pub mod pgfplots;
pub mod scheme_growth;
pub mod svg;
