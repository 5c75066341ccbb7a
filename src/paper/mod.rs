//! Layer 4, the paper: the claim syntax, the paper's claims as data
//! (`paper.toml`), verdicts, the derivation checker, and Table 2.
//!
//! Builds on the layers below; Table 2 needs [`numeric`](crate::numeric) to
//! evaluate its figures, which is why the paper sits above the numbers.

pub(crate) mod check;
pub(crate) mod claim;
mod claim_blocks;
pub(crate) mod claims;
pub(crate) mod counts;
pub(crate) mod markdown_files;
pub(crate) mod solve;
pub(crate) mod stim300_noise;
pub(crate) mod table2;
pub(crate) mod table2_noise;
pub(crate) mod verdict;
