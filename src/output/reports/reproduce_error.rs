//! Why `reproduce` failed: the one error of its stages (the output folder,
//! writing, drawing, the numeric check, the schemes, Table 2's noise, pdflatex), in a file of
//! its own so that the PDF stage can return it without using `reproduce`.

/// Why `reproduce` failed.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// The output folder could not be made or replaced.
    #[error(transparent)]
    Folder(#[from] crate::output::reports::out_folder::FolderError),
    /// An artifact could not be written.
    #[error("{path}: cannot write: {reason}")]
    Write {
        /// The file.
        path: String,
        /// What the system said.
        reason: std::io::Error,
    },
    /// A figure could not be drawn.
    #[error("{path}: cannot draw: {reason}")]
    Draw {
        /// The figure's file.
        path: String,
        /// What the plotting library said.
        reason: String,
    },
    /// The closed forms and the quadrature disagree beyond the tolerance.
    #[error("closed forms vs quadrature: {detail} (tolerance {tolerance:.0e})")]
    Numeric {
        /// The worst entry over the tolerance, or that none was compared.
        detail: String,
        /// The tolerance it was held to.
        tolerance: f64,
    },
    /// A shipped scheme's errors could not be derived, or are not finite
    /// numbers for the scenario.
    #[error(transparent)]
    Schemes(#[from] crate::output::reports::schemes_section::SchemesError),
    /// Table 2's figures against the sensor noise could not be computed.
    #[error(transparent)]
    Noise(#[from] crate::paper::table2_noise::Table2NoiseError),
    /// The section "the same IMU in a navigating INS" could not be made.
    #[error("the navigating INS's section: {0}")]
    Navigation(String),
    /// pdflatex ran and did not make the PDF.
    #[error("{tex}: pdflatex failed: {reason} ({log})")]
    Pdf {
        /// The document compiled: report.tex, or a figure's job file,
        /// kept beside its log (the log's line numbers are its lines).
        tex: String,
        /// pdflatex's error message, or why the runs did not settle.
        reason: String,
        /// `log: PATH` of the log kept for the reader, or that pdflatex
        /// wrote none.
        log: String,
    },
}
