//! Layer 4, the paper: the claim syntax, the paper's claims as data
//! (`paper.toml`), verdicts, the derivation checker, and Table 2.
//!
//! Builds on the layers below; Table 2 needs [`numeric`](crate::numeric) to
//! evaluate its figures, which is why the paper sits above the numbers.

pub mod check;
pub mod claim;
mod claim_blocks;
pub mod claims;
pub mod counts;
pub mod markdown_files;
pub mod solve;
pub mod stim300_noise;
pub mod table2;
pub mod table2_noise;
pub mod verdict;
