//! A run of a scene, whatever its dimension.

pub mod bench;
pub mod diagnostics;
pub mod output;
pub mod simulation;
pub mod standalone;
