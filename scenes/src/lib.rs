#![forbid(unsafe_code)]
//! # springs-scenes
//!
//! Where pose graphs come from: files on disk today ([`g2o`], which reads and
//! writes both the g2o and the TORO 2-D formats), presets and synthetic worlds
//! later. Everything here is plain data — no solver types — so a converter can
//! turn it into a factor graph in one place.

pub mod apartment;
pub mod chapter;
pub mod g2o;
pub mod ill_conditioned;
#[cfg(feature = "serde")]
pub mod json;
pub mod ordering_identities;
pub mod outliers;
pub mod presets;
pub mod rng;
pub mod robustness;
pub mod scene;
pub mod synthetic;
